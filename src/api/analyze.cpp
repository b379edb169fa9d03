// `hatp::analyze`: the checker's diagnostics and symbol index for editors, without building a Domain.
#include "api/pipeline.hpp"
#include "common/keywords.hpp"

#include <fmt/format.h>

namespace hatp {

Analysis analyze(std::string_view text) {
    Analysis analysis;
    sema::CompileResult compiled = parse_and_check(text, analysis.diagnostics);
    for (auto& s : compiled.symbols.symbols) {
        SymbolInfo info;
        info.name = s.name;
        info.kind = sema::to_string(s.kind);
        info.name_span = s.name_span;
        info.decl_span = s.decl_span;
        info.detail = s.detail;
        if (s.location_span.end > s.location_span.begin && s.location_span.end <= text.size())
            info.detail += fmt::format(" at {}", text.substr(s.location_span.begin, s.location_span.end - s.location_span.begin));
        info.doc = s.doc;
        analysis.symbols.push_back(std::move(info));
    }
    for (auto& r : compiled.symbols.references)
        analysis.references.push_back({r.span, static_cast<std::uint32_t>(r.symbol)});
    return analysis;
}

const std::vector<std::string>& keywords() {
    // The reserved words, then the contextual ones (src/common/keywords.hpp).
    static const std::vector<std::string> words = [] {
        std::vector<std::string> all(lexicon::reserved_words.begin(), lexicon::reserved_words.end());
        all.insert(all.end(), lexicon::contextual_words.begin(), lexicon::contextual_words.end());
        return all;
    }();
    return words;
}

} // namespace hatp
