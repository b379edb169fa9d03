// The renderings of a policy behind `hatp::render_policy` (docs/planning.md: tree, plans, json, dot),
// with the helpers they share. All of them walk the policy with explicit stacks and bound their
// output, so a pathological policy (deep, or a DAG whose unfolding is huge) cannot exhaust the
// stack or the memory.
#pragma once

#include <hatp/hatp.hpp>

#include <cstddef>
#include <string>
#include <vector>

namespace hatp::render {

inline constexpr std::size_t max_branches = Policy::max_plans;  // `plans`: branches listed at most
inline constexpr std::size_t max_lines = 1'000'000;   // `tree`/`json`/`dot`: steps written at most

// The shortest text that reads back as the same double, without an exponent below 1e15
// (extensions X7): `8`, `2.5`, `0.7216796875`, `15.333333333333334`; never `-0`.
std::string number(double value);
// A node's or a policy's 2023 metrics as the reference prints them: `(com, human_wait, length,
// delay)`, e.g. `(1, 0, 7, 1)` or `(0.5, 0, 6.5, 0)`.
std::string metrics_tuple(const Metrics& metrics);
const char* status_name(PlanStatus status);
// X5: a human choice some of whose alternatives weigh more than 1; its alternatives' weights
// are then shown (every output leaves them out when they are all 1, as without weights).
bool shows_weights(const Policy& policy, const PolicyNode& node);

// `methods` as `a.b > c.d` (PolicyNode::methods), empty when there are none.
std::string methods_text(const std::vector<std::string>& methods);
// How a robot choice picks (what the tree, JSON and DOT say): `value` under 2022, `metrics` under 2023.
const char* selection_rule(const PolicyNode& choice);
// The text of divergences, `instance = believed (truth T)`, comma-separated.
std::string divergence_text(const std::vector<Divergence>& divergences);

std::string tree(const Policy& policy, const RenderOptions& options);
std::string plans(const Policy& policy);
std::string json(const Policy& policy, const RenderOptions& options);
std::string dot(const Policy& policy, const RenderOptions& options);
std::size_t dot_vertex_count_of(const Policy& policy, bool selected_only);

} // namespace hatp::render
