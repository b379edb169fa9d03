// The public "did you mean" helper (declared in hatp/hatp.hpp), over the checker's suggestion index.
#include <hatp/hatp.hpp>

#include "semantics/suggest.hpp"

namespace hatp {

std::optional<std::string> closest_name(std::string_view name, const std::vector<std::string>& candidates) {
    sema::SuggestionBudget budget;
    const auto suggestion = sema::closest_of(name, candidates, budget);
    if (!suggestion || suggestion->name == name) return std::nullopt;
    return suggestion->name;
}

} // namespace hatp
