// "Did you mean": the known name closest to an unknown one, fast enough for files with thousands
// of names and thousands of mistakes.
//
// A name is suggested when it is within a third of the unknown name's length in edit distance
// (at least one edit; swapping two adjacent letters counts as one, so `mvoe` suggests `move`);
// among the closest, the alphabetically first wins, so suggestions do not depend on the order
// candidates are given in. Candidates are indexed
// by length, so only those whose length is within that distance are compared, and each
// comparison stops as soon as it cannot beat the best so far. A `SuggestionBudget` shared by one
// check bounds the comparisons in all: past it, unknown names get no suggestion (the error is
// still reported), so a file of nothing but mistakes is checked in bounded time.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace hatp::sema {

struct SuggestionBudget {
    std::uint64_t comparisons_left = 1'000'000;
};

struct Suggestion {
    std::string name;
    std::size_t distance = 0;
};

class SuggestionIndex {
public:
    SuggestionIndex() = default;
    explicit SuggestionIndex(std::vector<std::string> candidates);

    // The closest candidate, if any is close enough. Lookups of the same name are remembered.
    std::optional<Suggestion> closest(std::string_view name, SuggestionBudget& budget);

private:
    std::vector<std::string> names_;                      // in the order given
    std::vector<std::vector<std::uint32_t>> by_length_;   // indices into names_, ascending
    std::unordered_map<std::string, std::optional<Suggestion>> remembered_;
};

// The largest edit distance a suggestion for `name` may have.
std::size_t suggestion_distance(std::string_view name);

// The edit distance (optimal string alignment) of `a` and `b` when it is at most `limit`, otherwise limit + 1.
std::size_t bounded_edit_distance(std::string_view a, std::string_view b, std::size_t limit);

// For a one-off candidate set (no index kept).
std::optional<Suggestion> closest_of(std::string_view name, const std::vector<std::string>& candidates,
                                     SuggestionBudget& budget);

}  // namespace hatp::sema
