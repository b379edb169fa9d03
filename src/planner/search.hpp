// The search behind `planner::plan` (planning.md §3–§6).
//
// A search state is (truth, human belief, both agendas, who acts next, how many of each agent's
// last steps were WAIT/IDLE), interned as a handful of ids: truths and beliefs are interned
// vectors, agendas interned persistent lists of interned calls. The joint tree is explored
// depth-first with an explicit stack; a state already evaluated is shared (DAG) wherever that
// gives the plain tree search's answer (sharing.cpp), and searched again elsewhere. Values are
// exact fractions (rational.hpp).
//
// Results are built bottom-up as *chains*: immutable linked cells (a step followed by the rest,
// or a terminal: success, failure, choice). A state's result is the head of its chain, and a
// parent's chain points into its child's, so a plan of 200,000 steps costs 200,000 cells and no
// copying. `build_policy` turns the root chain into the public `Policy` (runs of steps between
// choices).
#pragma once

#include "planner/domain_index.hpp"
#include "planner/evaluator.hpp"
#include "planner/guard_cache.hpp"
#include "planner/interner.hpp"
#include "planner/rational.hpp"
#include "planner/vector_store.hpp"
#include "semantics/ir.hpp"

#include <hatp/hatp.hpp>

#include <chrono>
#include <memory>
#include <cstdint>
#include <string>
#include <unordered_set>
#include <vector>

namespace hatp::planner {

class Search {
public:
    // `index`: the domain's DomainIndex when the caller keeps one for many problems (a sweep),
    // else null (the search makes its own).
    Search(const ir::Domain& domain, const ir::Problem& problem, const PlanOptions& options,
           const std::vector<HostFunction>& functions, const DomainIndex* index = nullptr);
    Policy run();

    // ==== exploration interface, used by the stepper (src/api/stepper.cpp) ====================
    // Defined in explore.cpp. The stepper walks the joint tree one turn at a time over this
    // Search's interned states: it builds the root (or any state) itself, asks for a turn's
    // alternatives with what the policy selects among them (searching from that state when it
    // has not been evaluated yet), and renders the policy from any state.
    struct ExploreAlternative {
        std::vector<Step> steps;  // the alternative's own steps (a robot action may follow its communication)
        std::vector<std::string> methods;  // the methods that produced it (PolicyNode::methods)
        enum class End : std::uint8_t { state, success, failure } end = End::state;
        std::uint32_t state = 0;  // End::state: the state it leads to
        std::optional<Failure> failure;  // End::failure
        std::uint32_t truth = 0, belief = 0;  // vector ids after its last step
        bool solved = false;  // what follows this alternative (itself included) is solved
        double value = 0;
        std::optional<Metrics> metrics;  // 2023 rules: from the explored state
        bool delaying = false;           // 2023 rules with delay: the state it leads to is delaying (§9.4 D4)
        std::int64_t weight = 1;         // X5: the edge's weight (meaningful at a human turn)
    };
    struct ExploreTurn {
        int actor = 0;
        std::optional<Step> communication;  // human turn: the robot's communication before every alternative
        std::uint32_t truth = 0, belief = 0;  // vector ids before the alternatives (after the communication)
        std::optional<Failure> failure;     // the turn fails before offering any alternative
        std::vector<ExploreAlternative> alternatives;
        std::int32_t selected = -1;         // robot turn: the policy's pick (-1: none is solved)
        // 2023 rules: a robot turn that started with a communication is valued as a human choice
        // (§9.2.2), so the policy takes every alternative and picks none.
        ChoiceKind choice = ChoiceKind::none;
        bool solved = false;                // the policy from this state
        double value = 0;
        std::optional<Failure> first_failure;
    };
    // The problem's initial state (situation assessment in the observed model); a run-time error
    // in that assessment is returned in `error` and the state is then the unassessed one.
    std::uint32_t explore_root(std::optional<Failure>& error);
    // `state` with its truth and belief replaced (same agendas, turn and inactivity); with
    // `assess`, in the observed model, the human then observes what it can (situation
    // assessment). A run-time error in that assessment is returned in `error` (no state made).
    std::uint32_t explore_replace(std::uint32_t state, const std::vector<ir::Value>& truth,
                                  std::vector<ir::Value> belief, bool assess, std::optional<Failure>& error);
    // The same state as `other`'s `state`, interned here (a search with other options).
    std::uint32_t explore_import(const Search& other, std::uint32_t state);
    // The turn at `state`; false (with the limit's message) when a limit stopped the search or
    // memory ran out; the search stays usable. `delaying` (2023 rules with delay): the position
    // was reached inside a DELAY alternative and is still delaying (ExploreAlternative::delaying
    // of the step that led there).
    bool explore_turn(std::uint32_t state, ExploreTurn& out, std::string& error, bool delaying = false);
    // The policy from `state` (searched when needed); a LIMIT policy when a limit stopped it.
    Policy explore_policy(std::uint32_t state, bool delaying = false);
    void explore_values(std::uint32_t vector_id, std::vector<ir::Value>& out) const { load_vector(vector_id, out); }
    std::uint32_t explore_truth(std::uint32_t state) const { return decode(state).truth; }
    std::uint32_t explore_belief(std::uint32_t state) const { return decode(state).belief; }
    int explore_actor(std::uint32_t state) const { return decode(state).turn; }
    std::vector<std::string> explore_agenda(std::uint32_t state, int agent) const;
    // ==== end of the exploration interface ====================================================

private:
    // ---- refinement (§3)
    enum class AltKind : std::uint8_t { empty, both_empty, action, no_method, error };
    struct Alt {
        AltKind kind = AltKind::empty;
        std::uint32_t list = 0;   // the agenda as refined (for `action`: the action in front)
        std::int32_t error = -1;  // index into messages_ for `error`
        // The part of the agenda no expansion produced (a suffix of `list`): what follows the
        // expansion the first action came from (X8.3).
        std::uint32_t base = 0;
        std::int64_t weight = 1;  // X5: the product of the weights of the methods applied
        std::uint32_t methods = 0;  // the methods taken to reach it: an id in method_trails_
    };
    struct RefineFrame {
        std::uint32_t list = 0;
        std::int32_t ancestry = -1;  // innermost task expansion still in progress, or -1
        std::uint32_t expansions = 0;
        std::int32_t error = -1;     // a pending error alternative (a method whose guard failed to evaluate)
        std::uint32_t base = 0;      // see Alt::base
        std::int64_t weight = 1;     // see Alt::weight
        std::uint32_t methods = 0;   // see Alt::methods
    };
    struct Ancestor {
        std::uint32_t call = 0;
        std::uint32_t region_end = 0;  // the expansion is in progress while the list is longer than this
        std::int32_t parent = -1;
    };
    // `state_id`: the stored vector whose values `state` holds, or -1 (then no GuardCache).
    void refine(int agent, const std::vector<ir::Value>& state, std::uint32_t agenda, bool other_empty,
                std::vector<Alt>& out, std::int64_t state_id = -1);
    bool refinements_differ(const std::vector<Alt>& believed, const std::vector<Alt>& truthful,
                            const std::vector<ir::Value>& truth, const std::vector<ir::Value>& belief);
    bool refined_lists_differ(const Alt& a, const Alt& b) const;
    struct ActionError {  // a RuntimeError while computing `call`'s effects
        std::uint32_t call;
        std::string message;
    };
    bool effects_differ_unchecked(std::uint32_t call, const std::vector<ir::Value>& truth, const std::vector<ir::Value>& belief);
    bool effects_differ(std::uint32_t call, const std::vector<ir::Value>& truth, const std::vector<ir::Value>& belief);
    // The smallest set of communicable divergences (increasing size, then lexicographic) whose
    // alignment makes `still_differs` false; false when there is none.
    template <class StillDiffers>
    bool minimal_alignment(const std::vector<ir::Value>& truth, const std::vector<ir::Value>& belief,
                           StillDiffers still_differs, std::vector<ir::InstanceId>& chosen);
    // The same for a robot action's effects (§5, "Robot turn").
    bool action_alignment(std::uint32_t call, const std::vector<ir::Value>& truth,
                          const std::vector<ir::Value>& belief, std::vector<ir::InstanceId>& chosen);

    // ---- steps (§4)
    struct StepRec {
        std::uint8_t agent = 0;
        StepKind kind = StepKind::action;
        std::uint32_t call = 0;  // action steps: the call
        std::uint32_t payload_begin = 0, payload_end = 0;
        std::int64_t cost = 0;
        std::uint32_t truth = 0, belief = 0;  // after the step
    };
    enum class Outcome : std::uint8_t { child, success, failure };
    struct Edge {
        StepRec steps[2];
        std::uint8_t step_count = 0;
        Outcome outcome = Outcome::success;
        std::uint32_t target = 0;  // child: state id; failure: index into failures_
        std::int64_t weight = 1;   // X5: the alternative's weight (Alt::weight)
        std::uint32_t methods = 0;  // the alternative's Alt::methods
    };
    // What a state's turn produced: an optional communication before every alternative (human
    // turn), or a failure before any; the alternatives' edges live in `edge_stack_`.
    struct Expansion {
        bool has_pre_step = false;
        std::int32_t pre_failure = -1;
        StepRec pre_step;
        std::uint32_t edges_begin = 0, edges_end = 0;
    };
    struct Key {
        std::uint32_t truth, belief, agenda[2];
        int turn;
        int inactive[2];
        std::uint32_t armed;  // X2: vector id of the triggers' armed bits (1 armed), in declaration order
    };
    Key decode(std::uint32_t state) const;
    std::uint32_t intern_state(const Key& key);
    void expand(std::uint32_t state, Expansion& out);
    void human_turn(const Key& key, Expansion& out);
    void robot_turn(const Key& key, Expansion& out);
    void take_human_alternative(const Key& key, const Alt& alt, Edge& edge);
    void take_robot_alternative(const Key& key, const Alt& alt, Edge& edge);
    // Records the step, runs triggers and the deadlock check, and sets the edge's outcome.
    void finish_step(const Key& key, int actor, StepRec step, bool inactive, std::vector<ir::Value>& truth,
                     std::vector<ir::Value>& belief, std::uint32_t actor_agenda, bool robot_communicated, Edge& edge);
    void fail_edge(Edge& edge, FailureKind kind, std::string step, std::string message = {});
    // X3: a BOTH_EMPTY alternative: success when the goal holds in the truth, GOAL otherwise.
    void finish_both_empty(const Key& key, int actor, Edge& edge);
    // X2: checks every trigger against its agent's view (robot: truth, human: belief): an armed
    // one that holds fires (its subtasks, with those of the other triggers firing at this check,
    // go in front of the agent's agenda, in declaration order) and is disarmed; a disarmed one
    // that does not hold is armed again. `armed` is updated in place.
    void check_triggers(const std::vector<ir::Value>& truth, const std::vector<ir::Value>& belief,
                        std::vector<ir::Value>& armed, std::uint32_t agenda[2]);
    // X6: an action's cost in the actor's state `state` (the call's arguments loaded).
    std::int64_t action_cost(std::uint32_t call, const std::vector<ir::Value>& state);
    // `only`: a list of instances outside which truth and belief already agree (or agreeing does
    // not matter); then only those of them observed at a fixed place or with an agent are
    // looked at (DomainIndex), besides the instances whose location is evaluated.
    void situation_assessment(const std::vector<ir::Value>& truth, std::vector<ir::Value>& belief,
                              const std::vector<std::uint32_t>* only = nullptr);
    // The instances situation assessment must look at after a step from `key` that wrote
    // `writes_a_` and `writes_b_`: where the key's truth and belief differ, and what was written.
    const std::vector<std::uint32_t>* assessment_candidates(const Key& key);
    // Loads stored vector `id` into `buffer`, which holds stored vector `*held` (or -1: unknown):
    // only the positions where the two differ are copied. `*held` becomes `id`.
    void load_into(std::uint32_t id, std::vector<ir::Value>& buffer, std::int64_t* held);
    bool copresent(const std::vector<ir::Value>& truth) const;
    // `truth_like`/`belief_like`: stored vectors the results are computed from (VectorStore::intern).
    StepRec communication(const std::vector<ir::InstanceId>& chosen, const std::vector<ir::Value>& truth,
                          std::vector<ir::Value>& belief, std::int64_t truth_like = -1, std::int64_t belief_like = -1);

    // ---- calls and agendas
    std::uint32_t intern_call(bool is_action, std::int32_t target, const ir::Value* args, std::size_t count);
    std::uint32_t cons(std::uint32_t call, std::uint32_t tail);
    std::uint32_t head(std::uint32_t list) const { return static_cast<std::uint32_t>(lists_.at(list, 0)); }
    std::uint32_t tail(std::uint32_t list) const { return static_cast<std::uint32_t>(lists_.at(list, 1)); }
    // Loads the call's arguments into slots 0..n-1; returns (is_action, target).
    std::pair<bool, std::int32_t> load_call(std::uint32_t call);
    std::uint32_t push_subtasks(const std::vector<ir::Subtask>& body, const std::vector<ir::Value>& state,
                                ir::ConstId self, std::uint32_t rest);
    std::string call_text(std::uint32_t call) const;
    // Method trails (Alt::methods): `trail` followed by method `method` of task `task`, and the
    // `task.method` names of a trail.
    std::uint32_t extend_trail(std::uint32_t trail, std::int32_t task, std::size_t method);
    std::vector<std::string> trail_names(std::uint32_t trail) const;
    // Why `agent` is inactive in this state (an IDL explanation): what it waits for.
    std::string inactivity_reason(int agent, const Key& key, const std::vector<ir::Value>& truth,
                                  const std::vector<ir::Value>& belief);
    // Why no communication could resolve a divergence (an UNRESOLVED explanation).
    std::string unresolved_reason(const std::vector<ir::Value>& truth, const std::vector<ir::Value>& belief) const;
    std::string step_text(int agent, std::uint32_t call) const;
    // `like`: a stored vector `v` was computed from, so that only the chunks that changed are hashed.
    std::uint32_t intern_vector(const std::vector<ir::Value>& v, std::int64_t like = -1) {
        return vectors_.intern(v.data(), v.size(), like);
    }
    void load_vector(std::uint32_t id, std::vector<ir::Value>& out) const { vectors_.load(id, out); }

    // ---- results (§6)
    struct Link {
        enum class Kind : std::uint8_t { step, success, failure, choice } kind = Kind::success;
        bool solved = false;
        std::uint32_t next = 0;
        std::uint32_t ref = 0;  // step: index into steps_; failure: failures_; choice: choices_
        std::int32_t first_failure = -1;
        Rational value;  // exact (X8.2): ties are ties
    };
    struct ChoiceRec {
        ChoiceKind kind = ChoiceKind::none;
        std::vector<std::uint32_t> heads;
        std::vector<std::int64_t> weights;  // X5: a human choice's alternatives' weights (else empty)
        std::vector<std::uint32_t> methods;  // parallel to heads: each alternative's Alt::methods
        std::int32_t selected = -1;
    };
    struct FailureRec {
        FailureKind kind = FailureKind::na;
        std::string step;
        std::string message;
    };
    // One state on the depth-first path. Its edges and the chains of its finished alternatives
    // are kept on two shared stacks (`edge_stack_`, `head_stack_`), so a deep path costs a few
    // dozen bytes per state and no allocation.
    struct Frame {
        std::uint32_t state = 0;
        std::uint32_t next = 0;      // the next edge to evaluate, relative to edges_begin
        std::uint32_t min_loop = 0;  // the shallowest stack depth a LOOP below here went back to
        std::uint32_t heads_begin = 0;
        std::uint32_t visited_begin = 0;  // where its cyclic states start on `visited_stack_`
        Expansion expansion;
    };
    struct Head {
        std::uint32_t link = 0;
        bool direct_failure = false;  // the alternative failed on its own first step
        std::int64_t weight = 1;      // X5: the alternative's weight
        std::uint32_t methods = 0;    // its edge's methods
    };
    std::uint32_t step_link(const StepRec& step, std::uint32_t next);
    std::uint32_t terminal_link(Link::Kind kind, std::uint32_t ref, bool solved);
    std::uint32_t edge_chain(const Edge& edge, std::uint32_t tail);
    std::uint32_t finish_frame(Frame& frame);
    // The failure an unsolved choice names (planning.md §6): a failure on an alternative's own
    // first step comes first, in alternative order; then the alternatives' deeper failures, one
    // alternative after the other. `heads` are the 2022 or the 2023 search's (link, direct_failure).
    template <class ChoiceHead>
    std::int32_t choice_first_failure(const ChoiceHead* heads, std::size_t count) const {
        for (std::size_t k = 0; k < count; ++k)
            if (heads[k].direct_failure && links_[heads[k].link].first_failure >= 0) return links_[heads[k].link].first_failure;
        for (std::size_t k = 0; k < count; ++k)
            if (!links_[heads[k].link].solved && links_[heads[k].link].first_failure >= 0)
                return links_[heads[k].link].first_failure;
        return -1;
    }
    std::uint32_t search_from(std::uint32_t root);
    template <class Push>
    std::uint32_t search_loop(Push& push, std::uint32_t root);
    Policy build_policy(std::uint32_t root_link, std::uint32_t root_state);
    void abandon_turn(std::size_t edges_before);  // after a limit in explore_turn
    Step make_step(const StepRec& step) const;
    // A turn's alternative as the stepper shows it: `steps_before` (the turn's shared
    // communications), then the edge's own steps, and where they lead.
    ExploreAlternative explore_alternative(const Edge& edge, std::vector<Step> steps_before, std::uint32_t truth_before,
                                           std::uint32_t belief_before) const;

    // ---- the 2023 rules (planning.md §9), in search_2023.cpp
    // Branch counts from the root (§9.3.1).
    struct Counts {
        std::uint32_t com = 0, human_wait = 0, length = 0, delay = 0;
        void add(const StepRec& step);
        Metrics metrics() const;
    };
    // What a terminal link (success, failure, choice) carries under 2023: the metrics of the
    // branch(es) through it, and for a success whether the human's belief still diverges there.
    struct TerminalExtra {
        bool set = false;
        bool diverges = false;
        Metrics metrics;
    };
    struct Head2023 {
        std::uint32_t link = 0;
        bool direct_failure = false;
        Metrics metrics;
        std::int64_t weight = 1;  // X5: the alternative's weight
        std::uint32_t methods = 0;    // its edge's methods
    };
    // One turn on the depth-first path of the 2023 search (a tree: see search_2023.cpp).
    struct Frame2023 {
        std::uint32_t state = 0;
        bool delaying = false;           // §9.4 D4: the branch is postponing the robot's action
        bool children_delaying = false;  // its own alternatives go on delaying (D5: not at a choice)
        Key key{};                       // at the start of the turn
        Key turn_key{};                  // after the turn's communications
        std::uint32_t pre_begin = 0, pre_end = 0;      // the turn's communications, in pre_stack_
        std::int32_t pre_failure = -1;
        std::uint32_t edges_begin = 0, edges_end = 0;  // its own alternatives, in edge_stack_
        std::vector<Edge> delay_edges;                 // D3: its DELAY alternatives, in request order
        std::vector<std::uint32_t> delay_for;          // ... the own alternative each one postpones
        std::vector<std::uint8_t> delay_abandoned;     // ... D6
        std::size_t log_mark = 0;        // request_log_'s size when its current DELAY alternative began
        std::uint32_t next = 0;
        std::uint32_t heads_begin = 0;
        Counts after_pre;                // counts from the root through the turn's communications
    };
    // The root turn of the last search_2023, kept for the stepper (explore_turn_2023).
    struct RootTurn2023 {
        std::vector<StepRec> communications;
        std::vector<Edge> edges;          // its own alternatives, then its DELAY alternatives
        std::vector<Head2023> heads;      // their results, in the same order
        std::uint32_t link = 0;           // the root's chain
        std::int32_t pre_failure = -1;
        std::size_t own = 0;              // how many of `edges` are its own alternatives
        bool children_delaying = false;   // its own alternatives go on delaying
    };
    bool explore_turn_2023(std::uint32_t state, ExploreTurn& out, std::string& error, bool delaying);
    std::string invalid_2023_options() const;
    std::uint32_t search_2023(std::uint32_t root, bool delaying = false);
    bool push_2023(std::uint32_t state, bool delaying, const Counts& counts);
    void robot_turn_2023(const Key& key, Frame2023& frame);
    void request_delay_2023();
    void abandon_delay_2023();
    std::pair<std::uint32_t, Metrics> finish_frame_2023(Frame2023& frame);
    std::uint32_t terminal_2023(Link::Kind kind, std::uint32_t ref, bool solved, const Metrics& metrics, bool diverges);
    void summarise_2023(Policy& policy) const;
    std::size_t bytes_2023() const;

    // ---- limits
    void tick();
    void check_limits();
    void count_node();  // one more search node, within --max-nodes (and the other limits now and then)

    const ir::Domain& domain_;
    const ir::Problem& problem_;
    PlanOptions options_;
    Evaluator eval_;
    std::unique_ptr<DomainIndex> own_index_;  // when no index was given
    const DomainIndex& index_;
    GuardCache guards_;
    bool observed_;
    std::chrono::steady_clock::time_point started_;

    VectorStore vectors_;  // truths and beliefs
    SequenceInterner calls_, lists_, states_;
    SequenceInterner method_trails_;  // (task, method) pairs, outermost first; id 0 is the empty trail
    std::vector<std::int64_t> trail_scratch_;
    std::vector<std::uint32_t> list_length_;
    std::uint32_t empty_list_ = 0;
    std::vector<ir::InstanceId> observable_;        // instances situation assessment may update
    std::vector<std::uint8_t> refutable_;           // per instance of observable_: X4 refutable
    bool any_refutable_ = false;
    std::vector<std::uint8_t> hidden_instance_;     // per instance: X1, not learned by watching
    std::vector<ir::Value> armed_scratch_, belief_before_;
    std::vector<int> role_of_constant_;             // ConstId -> 0/1/-1
    std::vector<std::vector<std::int32_t>> triggers_of_;  // per agent, trigger indices in order

    enum class Status : std::uint8_t { fresh, on_stack, shared, path_dependent };
    std::vector<Status> status_;
    std::vector<std::uint32_t> depth_;
    std::vector<std::uint32_t> result_;
    std::vector<Frame> frames_;
    std::vector<Edge> edge_stack_;
    std::vector<Head> head_stack_;

    // Sharing that never changes an answer (X8.1, docs/planning.md §6). A stored result equals the
    // plain tree search's wherever the states it visited that are on the path are the same as
    // when it was computed (for a shared result: none). States whose own search met no LOOP
    // anywhere below them can never be on such a path (they would lie on a cycle through
    // themselves), so only the *cyclic* states are recorded: for each result, the sorted cyclic
    // states it visited (`visited_of_`, a range of `visited_pool_`; empty for a loop-free result,
    // which is shared everywhere as before) and the sorted subset of them that was above it
    // (`above_of_`). While a state is searched its frame collects them on `visited_stack_`.
    // Defined in sharing.cpp.
    bool reusable_here(std::uint32_t state) const;
    void store_record(std::uint32_t state, std::uint32_t visited_begin, std::uint32_t depth);
    std::uint32_t reuse_record(std::uint32_t child);
    std::vector<std::pair<std::uint32_t, std::uint32_t>> visited_of_, above_of_;
    std::vector<std::uint32_t> visited_pool_;
    std::vector<std::uint32_t> visited_stack_;
    std::vector<std::uint32_t> record_;  // scratch: one result's record before it is stored

    std::vector<Link> links_;
    std::vector<StepRec> steps_;
    std::vector<ChoiceRec> choices_;
    std::vector<FailureRec> failures_;
    std::vector<std::pair<ir::InstanceId, ir::Value>> payloads_;
    std::vector<std::string> messages_;

    // Scratch, reused across steps (never held across a nested use).
    std::vector<ir::Value> slots_;
    std::vector<ir::Value> truth_, belief_, next_truth_, next_belief_, aligned_, scratch_a_, scratch_b_;
    std::vector<Write> writes_a_, writes_b_;
    bool writes_ready_ = false;  // the last effects_differ left the action's writes in writes_a_/writes_b_
    std::vector<ir::Value> results_a_, results_b_;     // effects_differ: the written values
    std::vector<std::int32_t> written_a_, written_b_;  // ... per instance, its write's index or -1
    std::vector<Alt> alts_believed_, alts_truthful_, alts_trial_;
    std::vector<RefineFrame> refine_stack_;
    std::vector<Ancestor> ancestors_;
    std::vector<RefineFrame> method_frames_;
    std::vector<ir::InstanceId> chosen_;
    std::vector<std::uint32_t> subtask_calls_;
    std::vector<std::uint32_t> method_order_;
    std::vector<ir::InstanceId> candidates_;
    std::vector<std::size_t> pick_;
    std::vector<std::uint32_t> assess_only_, loaded_changes_;
    // The stored vectors next_truth_ and next_belief_ hold (finish_step interns them), or -1.
    std::int64_t next_truth_held_ = -1, next_belief_held_ = -1;
    // The 2022 turn's own copies of the state's truth and belief (human_turn, robot_turn), and
    // the stored vectors they hold: only those functions touch them.
    std::vector<ir::Value> turn_truth_, turn_belief_;
    std::int64_t turn_truth_held_ = -1, turn_belief_held_ = -1;

    // The 2023 search's path and results (search_2023.cpp).
    std::vector<Frame2023> frames_2023_;
    std::vector<StepRec> pre_stack_;
    std::vector<Head2023> heads_2023_;
    std::unordered_set<std::uint64_t> on_path_2023_;  // (state << 1 | delaying) of the turns on the path
    std::vector<std::uint32_t> request_log_;         // the frame each DELAY request went to, in order
    std::vector<TerminalExtra> terminal_extra_;      // by link id
    Key root_key_2023_{};  // the problem's initial state (§9.4 D1), set by explore_root
    RootTurn2023 root_turn_2023_;

    std::uint64_t nodes_ = 0;
    std::uint64_t work_ = 0;
};

} // namespace hatp::planner
