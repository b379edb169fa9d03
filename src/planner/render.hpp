// The renderings of a policy behind `hatp::render_policy` (tools.md: tree, plans, json, dot),
// with the helpers they share. All of them walk the policy with explicit stacks and bound their
// output, so a pathological policy (deep, or a DAG whose unfolding is huge) cannot exhaust the
// stack or the memory.
#pragma once

#include <hatp/hatp.hpp>

#include <cstddef>
#include <string>

namespace hatp::render {

inline constexpr std::size_t max_branches = 100'000;  // `plans`: branches listed at most
inline constexpr std::size_t max_lines = 1'000'000;   // `tree`/`json`/`dot`: steps written at most

std::string number(double value);  // `8`, `2.5`
const char* status_name(PlanStatus status);

std::string tree(const Policy& policy);
std::string plans(const Policy& policy);
std::string json(const Policy& policy);
std::string dot(const Policy& policy);

} // namespace hatp::render
