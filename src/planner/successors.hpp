// Successor generation (planning.md §4–§5, X2, X3): a state's turn as the edges it offers.
//
// The agent whose turn it is refines its agenda (the robot in the truth, the human in its
// belief); on the human's turn in the observed model, a relevant divergence is first removed by
// the smallest communication, shared by every alternative. Each alternative becomes an edge: its
// steps (a robot action may follow its own communication) and where they lead, a child state, a
// success or a failure. Taking an alternative starts the same way for both agents (the edge's
// bookkeeping, BOTH_EMPTY, ERROR, IDLE and WAIT); only taking an action differs (who must find it
// applicable, who sees its effects). After every step the triggers are checked (X2) and the
// deadlock of two inactive agents ends the branch (IDL).
#pragma once

#include "planner/beliefs.hpp"
#include "planner/refinement.hpp"
#include "planner/search_context.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace hatp::planner {

// What a state's turn produced: an optional communication before every alternative (human
// turn), or a failure before any; the alternatives' edges live in Successors::edges().
struct Expansion {
    bool has_pre_step = false;
    std::int32_t pre_failure = -1;  // index into SearchContext::failures
    StepRec pre_step;
    std::uint32_t edges_begin = 0, edges_end = 0;
};

class Successors {
public:
    Successors(SearchContext& context, Refiner& refiner, Beliefs& beliefs);

    // The stack every turn's edges are pushed on (the depth-first search pops them).
    std::vector<Edge>& edges() { return edge_stack_; }
    const std::vector<Edge>& edges() const { return edge_stack_; }
    // Gives its buffers' memory to `workspace` (the successors must not be used again).
    void release_to(SearchWorkspace& workspace);
    // Ready for another search (Search::reset): no edges, and the buffers hold no stored vector.
    void clear() {
        edge_stack_.clear();
        next_truth_held_ = next_belief_held_ = turn_truth_held_ = turn_belief_held_ = -1;
    }

    // `state`'s turn (2022 rules); its edges are pushed on edges().
    void expand(const StateKey& key, Expansion& out);
    void human_turn(const StateKey& key, Expansion& out);
    // The 2023 robot turn (planning.md §9.1): communications before the alternatives split, as
    // long as some alternative's effects differ. Pushes them on `communications`, sets
    // `turn_key` to the state after them (or `key`), `pre_failure` when the turn fails before any
    // alternative, and pushes the alternatives' edges from `edges_begin`.
    void robot_turn_2023(const StateKey& key, std::vector<StepRec>& communications, StateKey& turn_key,
                         std::int32_t& pre_failure, std::uint32_t edges_begin);
    // X2: checks every trigger against its agent's view (robot: truth, human: belief): an armed
    // one that holds fires (its subtasks, with those of the other triggers firing at this check,
    // go in front of the agent's agenda, in declaration order) and is disarmed; a disarmed one
    // that does not hold is armed again. `armed` is updated in place.
    void check_triggers(const std::vector<ir::Value>& truth, const std::vector<ir::Value>& belief,
                        std::vector<ir::Value>& armed, ListId agenda[2]);

private:
    void robot_turn(const StateKey& key, Expansion& out);
    // The part of taking an alternative both agents share; true when it finished the edge (the
    // alternative is not an action).
    bool take_non_action(int agent, const StateKey& key, const Alt& alt, Edge& edge);
    void take_human_alternative(const StateKey& key, const Alt& alt, Edge& edge);
    void take_robot_alternative(const StateKey& key, const Alt& alt, Edge& edge);
    // What the step's buffers are known to hold, so that they need not be compared or interned
    // again: nothing known, `key`'s own vectors (the step changed neither), the truth changed
    // only where the action wrote (Beliefs::writes.truth), or besides, in the belief, the same
    // values as in the truth.
    enum class Known : std::uint8_t { nothing, unchanged, truth_written, belief_is_truth };
    // Records the step, runs triggers and the deadlock check, and sets the edge's outcome.
    void finish_step(const StateKey& key, int actor, StepRec step, bool inactive, std::vector<ir::Value>& truth,
                     std::vector<ir::Value>& belief, ListId actor_agenda, bool robot_communicated, Edge& edge,
                     Known known = Known::nothing);
    void fail_edge(Edge& edge, FailureKind kind, std::string step, std::string message = {});
    // X3: a BOTH_EMPTY alternative: success when the goal holds in the truth, GOAL otherwise.
    void finish_both_empty(const StateKey& key, int actor, Edge& edge);

    SearchContext& ctx_;
    const ir::Domain& domain_;
    Evaluator& eval_;
    StateSpace& space_;
    std::vector<ir::Value>& slots_;
    Refiner& refiner_;
    Beliefs& beliefs_;
    std::vector<Edge> edge_stack_;

    // Scratch, reused across steps (never held across a nested use).
    std::vector<Alt> alts_believed_, alts_truthful_, alts_trial_;
    std::vector<ir::InstanceId> chosen_;
    std::vector<std::uint32_t> written_chunks_;
    std::vector<ir::Value> armed_scratch_, goal_state_, truth_2023_, belief_2023_;
    // The buffers an alternative's step is computed in, and the stored vectors they hold
    // (finish_step interns them), or -1.
    std::vector<ir::Value> next_truth_, next_belief_;
    std::int64_t next_truth_held_ = -1, next_belief_held_ = -1;
    // The 2022 turn's own copies of the state's truth and belief (human_turn, robot_turn), and
    // the stored vectors they hold: only those functions touch them.
    std::vector<ir::Value> turn_truth_, turn_belief_;
    std::int64_t turn_truth_held_ = -1, turn_belief_held_ = -1;
};

} // namespace hatp::planner
