// Help notes for misspelt keywords (see keyword_suggestions.hpp).
#include "semantics/keyword_suggestions.hpp"

#include "semantics/suggest.hpp"

#include <fmt/format.h>

#include <string>

namespace hatp::sema {

void suggest_misspelt_keywords(const syntax::Module& module, std::string_view text, std::vector<Diagnostic>& diagnostics) {
    SuggestionBudget budget;
    for (const syntax::ExpectedKeyword& expected : module.expected_keywords) {
        if (expected.found.end > text.size() || expected.found.begin >= expected.found.end) continue;
        const std::string_view word = text.substr(expected.found.begin, expected.found.end - expected.found.begin);
        const std::vector<std::string> keywords(expected.words.begin(), expected.words.end());
        const auto closest = closest_of(word, keywords, budget);
        if (!closest || closest->name == word) continue;
        for (Diagnostic& d : diagnostics) {
            if (d.span.begin != expected.found.begin || d.span.end != expected.found.end || d.code.rfind("E01", 0) != 0)
                continue;
            d.notes.push_back({fmt::format("did you mean `{}`?", closest->name), std::nullopt, NoteKind::help,
                               Replacement{expected.found, closest->name}});
            break;
        }
    }
}

} // namespace hatp::sema
