// Sweeps: the product of a sweep's dimensions, one planner problem per combination.
//
// A `sweep NAME of BASE { vary … }` declaration (language.md §2.9) stands for N problems, N the
// product of its dimensions' sizes. Problem n is numbered like a mixed-radix number whose first
// digit is the first `vary`, so a sweep written in the reference experiment's order reproduces
// its numbering. `instantiate` builds problem n as an ordinary `ir::Problem`; `Domain::sweep`
// (in sweep.cpp) plans every problem of the requested shard in each requested belief model, on
// several threads when asked, handing the rows over in index order as they are ready (kept, or
// streamed to `SweepOptions::on_row`); `SweepWriter` and `render_sweep` print them as the
// paper's Table 1, as TSV or as JSON, row by row or from a whole result.
#pragma once

#include "planner/planner.hpp"
#include "semantics/ir.hpp"

#include <hatp/hatp.hpp>

#include <cstdint>
#include <vector>

namespace hatp::sweeps {

// The value index chosen in each dimension for problem n (first dimension first).
// Requires n < sweep.problem_count().
std::vector<std::size_t> digits(const ir::Sweep& sweep, std::uint64_t n);

// Problem n of the sweep: the base problem, truth dimensions applied to its initial state, the
// human's belief overrides of the base problem kept, then the belief dimensions applied (a
// belief dimension replaces a base override of the same instance), and `vary first` setting who
// acts first. Named `SWEEP[n]`. Requires n < sweep.problem_count().
ir::Problem instantiate(const ir::Domain& domain, const ir::Sweep& sweep, std::uint64_t n);

// The Table-1 columns of one plan: its result (`S` or the failure kind) and whether some branch
// of its printed policy (the branches `Policy::plans` lists) has a communication / a human WAIT.
// A sweep's rows come from the outline (below); this is what the tests compare them with.
SweepRow::Outcome summarise(const Policy& policy);
// The same columns from a plan's outline (planner.hpp), with the outline's plans (empty unless
// it was asked for them). Takes the outline's plan texts.
SweepRow::Outcome summarise(planner::PlanOutline&& plan);

}  // namespace hatp::sweeps
