// `hatp::analyze`: the checker's diagnostics and symbol index for editors, without building a Domain.
#include "api/pipeline.hpp"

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
            info.detail += " at " + std::string(text.substr(s.location_span.begin, s.location_span.end - s.location_span.begin));
        info.doc = s.doc;
        analysis.symbols.push_back(std::move(info));
    }
    for (auto& r : compiled.symbols.references)
        analysis.references.push_back({r.span, static_cast<std::uint32_t>(r.symbol)});
    return analysis;
}

const std::vector<std::string>& keywords() {
    static const std::vector<std::string> words = {
        "domain", "place", "type", "object", "enum", "agent", "controllable", "uncontrollable", "attribute",
        "observable", "inferable", "hidden", "action", "task", "method", "trigger", "by", "when", "pre", "done",
        "effect", "cost", "if", "else", "and", "or", "not", "true", "false", "bool", "int", "self", "problem",
        "init", "belief", "agenda", "first", "sweep", "of", "vary", "communicate", "about", "extern", "function",
        "exists", "forall", "at", "position", "wait", "idle", "delay", "goal", "refutable", "weight"};
    return words;
}

} // namespace hatp
