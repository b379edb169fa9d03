#include "semantics/suggest.hpp"

#include <algorithm>

namespace hatp::sema {

std::size_t suggestion_distance(std::string_view name) { return std::max<std::size_t>(1, name.size() / 3); }

std::size_t bounded_edit_distance(std::string_view a, std::string_view b, std::size_t limit) {
    const std::size_t gap = a.size() > b.size() ? a.size() - b.size() : b.size() - a.size();
    if (gap > limit) return limit + 1;
    // Three rows of the optimal-string-alignment table (Levenshtein plus adjacent transpositions),
    // reused: this runs up to a million times per check.
    thread_local std::vector<std::size_t> before, previous, row;
    before.assign(b.size() + 1, 0);
    previous.resize(b.size() + 1);
    row.resize(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) previous[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        row[0] = i;
        std::size_t smallest = row[0];
        for (std::size_t j = 1; j <= b.size(); ++j) {
            row[j] = std::min({previous[j] + 1, row[j - 1] + 1, previous[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
                row[j] = std::min(row[j], before[j - 2] + 1);  // `mvoe` → `move` is one edit
            smallest = std::min(smallest, row[j]);
        }
        // Row minima never decrease, so every path through this row is already too long.
        if (smallest > limit) return limit + 1;
        std::swap(before, previous);
        std::swap(previous, row);
    }
    return std::min(previous[b.size()], limit + 1);
}

SuggestionIndex::SuggestionIndex(std::vector<std::string> candidates) : names_(std::move(candidates)) {
    // Sorted, so that among equally close candidates the alphabetically first wins, whatever
    // order (a hash table's, say) the candidates came in.
    std::sort(names_.begin(), names_.end());
    names_.erase(std::unique(names_.begin(), names_.end()), names_.end());
    for (std::size_t k = 0; k < names_.size(); ++k) {
        const std::size_t length = names_[k].size();
        if (by_length_.size() <= length) by_length_.resize(length + 1);
        by_length_[length].push_back(static_cast<std::uint32_t>(k));
    }
}

std::optional<Suggestion> SuggestionIndex::closest(std::string_view name, SuggestionBudget& budget) {
    if (auto known = remembered_.find(std::string(name)); known != remembered_.end()) return known->second;
    const std::size_t allowed = suggestion_distance(name);
    std::size_t best_distance = allowed + 1;
    std::size_t best = names_.size();
    const std::size_t shortest = name.size() > allowed ? name.size() - allowed : 0;
    const std::size_t longest = std::min(name.size() + allowed, by_length_.empty() ? 0 : by_length_.size() - 1);
    bool exhausted = false;
    for (std::size_t length = shortest; length <= longest && !by_length_.empty(); ++length) {
        const std::size_t gap = length > name.size() ? length - name.size() : name.size() - length;
        for (const std::uint32_t k : by_length_[length]) {
            if (gap > best_distance || (gap == best_distance && k > best)) continue;  // cannot win
            if (budget.comparisons_left == 0) {
                exhausted = true;
                break;
            }
            --budget.comparisons_left;
            const std::size_t distance = bounded_edit_distance(name, names_[k], best_distance);
            if (distance < best_distance || (distance == best_distance && distance <= allowed && k < best)) {
                best_distance = distance;
                best = k;
            }
        }
        if (exhausted) break;
    }
    if (exhausted) return std::nullopt;  // not the closest for sure: better none than a wrong one
    std::optional<Suggestion> result;
    if (best < names_.size()) result = Suggestion{names_[best], best_distance};
    remembered_.emplace(std::string(name), result);
    return result;
}

std::optional<Suggestion> closest_of(std::string_view name, const std::vector<std::string>& candidates,
                                     SuggestionBudget& budget) {
    SuggestionIndex index(candidates);
    return index.closest(name, budget);
}

}  // namespace hatp::sema
