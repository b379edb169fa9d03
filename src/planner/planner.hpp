// The HATP/EHDA planner: from a compiled domain and one problem to a policy tree.
//
// `plan` explores the whole joint tree of the robot's and the human's refinements as
// docs/planning.md describes it, in either belief model, and returns the policy as the
// public `hatp::Policy` data. It reads the IR only (never the AST), owns its search state, and
// never prints. The IR is shared and immutable, so several plans may run at once.
#pragma once

#include "semantics/ir.hpp"

#include <hatp/hatp.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace hatp::planner {

// `functions[i]` implements `domain.functions[i]` (an empty std::function: not provided; a call
// then ends the branch with failure ERROR).
// `index`: the domain's DomainIndex (planner/domain_index.hpp), when the caller plans many
// problems of one domain (a sweep) and builds it once; null: the plan builds its own.
// `workspace`: memory an earlier plan on this thread left (planner/workspace.hpp), taken and
// given back; null: the plan allocates its own.
class DomainIndex;
struct SearchWorkspace;
Policy plan(const ir::Domain& domain, const ir::Problem& problem, const PlanOptions& options,
            const std::vector<HostFunction>& functions, const DomainIndex* index = nullptr,
            SearchWorkspace* workspace = nullptr);

// What a sweep's row needs of a plan, without its `Policy`: the result, the root's cost, the
// robot's communications and the human's WAIT steps in the printed policy (the branches
// `Policy::plans` lists, each shared node counted once), under the 2023 rules the policy's
// metrics and non_rel_div, and on request (`plans`) the plan texts, exactly as they would be
// read from the policy `plan` returns.
struct PlanOutline {
    PlanStatus status = PlanStatus::unsolved;
    std::optional<Failure> failure;  // as Policy::failure
    double cost = 0;
    std::uint64_t communications = 0;
    std::uint64_t human_wait_steps = 0;
    std::optional<Metrics> metrics;  // as Policy::metrics (the 2023 rules)
    bool non_rel_div = false;        // as Policy::non_rel_div
    std::vector<std::string> plans;  // with `plans`: as Policy::plans(&plans_truncated)
    bool plans_truncated = false;
};
PlanOutline plan_outline(const ir::Domain& domain, const ir::Problem& problem, const PlanOptions& options,
                         const std::vector<HostFunction>& functions, const DomainIndex* index = nullptr,
                         SearchWorkspace* workspace = nullptr, bool plans = false);

// Why `options` cannot be planned with, or empty: delay needs the 2023 rules, and the 2023 rules
// the observed model (planning.md §9). `plan` then returns an unsolved policy whose failure is
// ERROR with this message.
std::string invalid_options(const PlanOptions& options);

} // namespace hatp::planner
