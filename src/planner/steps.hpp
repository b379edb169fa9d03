// Steps and edges as the search stores them: small flat records pointing into the search's
// tables (calls, stored vectors, payloads, failures). The public `Step` is made from a StepRec
// only when the policy is built (search_context.hpp, make_step).
#pragma once

#include "planner/ids.hpp"

#include <hatp/hatp.hpp>

#include <cstdint>

namespace hatp::planner {

// One step of a branch as the search stores it (the public `Step` is made from it only when the
// policy is built).
struct StepRec {
    std::uint8_t agent = 0;
    StepKind kind = StepKind::action;
    CallId call{};  // action steps: the call
    std::uint32_t payload_begin = 0, payload_end = 0;  // communication: its range of SearchContext::payloads
    std::int64_t cost = 0;
    std::uint32_t truth = 0, belief = 0;  // after the step
};

// One alternative of a turn: its steps (a robot action may follow its communication) and where
// they lead.
enum class Outcome : std::uint8_t { child, success, failure };
struct Edge {
    StepRec steps[2];
    std::uint8_t step_count = 0;
    Outcome outcome = Outcome::success;
    StateId child{};            // Outcome::child: the state it leads to
    std::uint32_t failure = 0;  // Outcome::failure: index into SearchContext::failures
    std::int64_t weight = 1;    // X5: the alternative's weight (Alt::weight)
    std::uint32_t methods = 0;  // the alternative's Alt::methods
};

} // namespace hatp::planner
