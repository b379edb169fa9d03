// "Did you mean": the closest of some known names to a mistyped one, for front ends that check
// names the library does not see (the command line's problem and sweep names). The same rule as
// the checker's suggestions: within a third of the name's length in edits, a swap of two
// adjacent letters counting as one, the alphabetically first among the closest.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hatp {

// The candidate to suggest for `name`, if one is close enough (never `name` itself).
std::optional<std::string> closest_name(std::string_view name, const std::vector<std::string>& candidates);

} // namespace hatp
