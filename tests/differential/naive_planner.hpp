// A second, deliberately naive planner for the differential test.
//
// Written straight from the planning semantics (docs/planning.md §3–§6) over the IR, sharing no
// code with src/planner/search.cpp beyond the IR and the expression evaluator: a plain recursive
// tree search in which every branch is followed separately, states are plain vectors compared
// element by element, the path is a vector scanned for LOOP, and values are exact fractions. It
// is slow on purpose (no sharing, no interning); the real planner must give the same outcome,
// value and plans on every problem the generator produces.
#pragma once

#include "semantics/ir.hpp"

#include <hatp/hatp.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace differential {

struct NaiveResult {
    bool finished = true;  // false: the node budget ran out (the problem is skipped)
    bool solved = false;
    double value = 0;      // the exact value converted once
    std::optional<hatp::FailureKind> failure;  // the first failure (planning.md §6) when unsolved
    std::vector<std::string> plans;            // branches, `plans` format, in policy order
};

NaiveResult naive_plan(const hatp::ir::Domain& domain, const hatp::ir::Problem& problem, hatp::BeliefModel beliefs,
                       std::uint64_t node_budget);

} // namespace differential
