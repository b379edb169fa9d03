// The search behind `planner::plan` (planning.md §3–§6): the orchestration of the parts in
// search_context.hpp.
//
// A search state (state_space.hpp) is explored depth-first with an explicit stack: Successors
// gives each state's turn as edges, the search evaluates them child first, and PolicyBuilder
// keeps each state's result as a chain of links. A state already evaluated is shared (DAG)
// wherever that gives the plain tree search's answer (sharing.cpp), and searched again
// elsewhere; what the search knows about a state (on the path, its depth, its result, its
// sharing record) is one StateInfo in a side table by StateId. The 2023 rules' search is a tree
// search over the same parts (search_2023.cpp); the stepper walks the same states one turn at a
// time (explore.cpp).
#pragma once

#include "planner/beliefs.hpp"
#include "planner/domain_index.hpp"
#include "planner/policy_builder.hpp"
#include "planner/refinement.hpp"
#include "planner/search_context.hpp"
#include "planner/state_space.hpp"
#include "planner/successors.hpp"
#include "semantics/ir.hpp"

#include <hatp/hatp.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <unordered_set>
#include <utility>
#include <vector>

namespace hatp::planner {

class Search {
public:
    // `index`: the domain's DomainIndex when the caller keeps one for many problems (a sweep),
    // else null (the search makes its own).
    Search(const ir::Domain& domain, const ir::Problem& problem, const PlanOptions& options,
           const std::vector<HostFunction>& functions, const DomainIndex* index = nullptr,
           SearchWorkspace* workspace = nullptr);
    // Gives its memory back to the workspace it was given.
    ~Search();
    Search(const Search&) = delete;
    Search& operator=(const Search&) = delete;
    Policy run();
    // What `run` would give a sweep, without building the policy (planner.hpp, PlanOutline);
    // with `plans`, the policy's plan texts too.
    PlanOutline run_outline(bool plans = false);
    // A sweep's next problem: the search becomes the one a new Search of `problem` with
    // `options` (same domain, functions, index and workspace) would be, keeping its memory.
    // Whether this search can be reset for a search with these parts, and is small enough to keep.
    bool reusable_for(const ir::Domain& domain, const std::vector<HostFunction>& functions, const DomainIndex* index) const;
    void reset(const ir::Problem& problem, const PlanOptions& options);

    // ==== exploration interface, used by the stepper (src/api/stepper.cpp) ====================
    // Defined in explore.cpp. The stepper walks the joint tree one turn at a time over this
    // Search's interned states: it builds the root (or any state) itself, asks for a turn's
    // alternatives with what the policy selects among them (searching from that state when it
    // has not been evaluated yet), and renders the policy from any state.
    struct ExploreAlternative {
        std::vector<Step> steps;  // the alternative's own steps (a robot action may follow its communication)
        std::vector<std::string> methods;  // the methods that produced it (PolicyNode::methods)
        enum class End : std::uint8_t { state, success, failure } end = End::state;
        StateId state{};  // End::state: the state it leads to
        std::optional<Failure> failure;  // End::failure
        VectorId truth{}, belief{};  // after its last step
        bool solved = false;  // what follows this alternative (itself included) is solved
        double value = 0;
        std::optional<Metrics> metrics;  // 2023 rules: from the explored state
        bool delaying = false;           // 2023 rules with delay: the state it leads to is delaying (§9.4 D4)
        std::int64_t weight = 1;         // X5: the edge's weight (meaningful at a human turn)
    };
    struct ExploreTurn {
        int actor = 0;
        std::optional<Step> communication;  // human turn: the robot's communication before every alternative
        VectorId truth{}, belief{};  // before the alternatives (after the communication)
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
    StateId explore_root(std::optional<Failure>& error);
    // `state` with its truth and belief replaced (same agendas, turn and inactivity); with
    // `assess`, in the observed model, the human then observes what it can (situation
    // assessment). A run-time error in that assessment is returned in `error` (no state made).
    StateId explore_replace(StateId state, const std::vector<ir::Value>& truth, std::vector<ir::Value> belief,
                            bool assess, std::optional<Failure>& error);
    // The same state as `other`'s `state`, interned here (a search with other options).
    StateId explore_import(const Search& other, StateId state);
    // The turn at `state`; false (with the limit's message) when a limit stopped the search or
    // memory ran out; the search stays usable. `delaying` (2023 rules with delay): the position
    // was reached inside a DELAY alternative and is still delaying (ExploreAlternative::delaying
    // of the step that led there).
    bool explore_turn(StateId state, ExploreTurn& out, std::string& error, bool delaying = false);
    // The policy from `state` (searched when needed); a LIMIT policy when a limit stopped it.
    Policy explore_policy(StateId state, bool delaying = false);
    void explore_values(VectorId vector, std::vector<ir::Value>& out) const { ctx_.space.load_vector(vector.value, out); }
    VectorId explore_truth(StateId state) const { return VectorId{decode(state).truth}; }
    VectorId explore_belief(StateId state) const { return VectorId{decode(state).belief}; }
    int explore_actor(StateId state) const { return decode(state).turn; }
    std::vector<std::string> explore_agenda(StateId state, int agent) const;
    // ==== end of the exploration interface ====================================================

private:
    using Key = StateKey;
    using Link = PolicyBuilder::Link;
    using ChoiceRec = PolicyBuilder::ChoiceRec;

    // ---- states and their search information (side table by StateId)
    enum class Status : std::uint8_t { fresh, on_stack, shared, path_dependent };
    struct StateInfo {
        Status status = Status::fresh;
        std::uint32_t depth = 0;   // on_stack: its depth on the path
        std::uint32_t result = 0;  // shared or path_dependent: the head of its chain
        // Sharing (sharing.cpp): the result's recorded cyclic states (a range of visited_pool_),
        // and the subset of them that was above it.
        std::pair<std::uint32_t, std::uint32_t> visited{0, 0}, above{0, 0};
    };
    StateInfo& info(StateId state) { return info_[state.value]; }
    const StateInfo& info(StateId state) const { return info_[state.value]; }
    // Every interned state has its StateInfo (successors intern states on their own).
    void grow_info() {
        if (info_.size() < ctx_.space.state_count()) info_.resize(ctx_.space.state_count());
    }
    StateId intern_state(const Key& key);
    Key decode(StateId state) const { return ctx_.space.decode(state); }

    // ---- the 2022 depth-first search (planning.md §6)
    // One state on the depth-first path. Its edges and the chains of its finished alternatives
    // are kept on two shared stacks (Successors::edges(), `head_stack_`), so a deep path costs a
    // few dozen bytes per state and no allocation.
    struct Frame {
        StateId state{};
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
    std::uint32_t finish_frame(Frame& frame);
    std::uint32_t search_from(StateId root);
    // The problem's initial state (into `root`) and the head of its result chain: searched, or
    // the failure of its situation assessment. Throws LimitReached.
    std::uint32_t search_root(StateId& root);
    template <class Push>
    std::uint32_t search_loop(Push& push, StateId root);
    void abandon_turn(std::size_t edges_before);  // after a limit in explore_turn
    // A turn's alternative as the stepper shows it: `steps_before` (the turn's shared
    // communications), then the edge's own steps, and where they lead.
    ExploreAlternative explore_alternative(const Edge& edge, std::vector<Step> steps_before, VectorId truth_before,
                                           VectorId belief_before) const;
    std::size_t bytes_in_use() const;

    // ---- the 2023 rules (planning.md §9), in search_2023.cpp
    // Branch counts from the root (§9.3.1).
    struct Counts {
        std::uint32_t com = 0, human_wait = 0, length = 0, delay = 0;
        void add(const StepRec& step);
        Metrics metrics() const;
    };
    struct Head2023 {
        std::uint32_t link = 0;
        bool direct_failure = false;
        Metrics metrics;
        std::int64_t weight = 1;    // X5: the alternative's weight
        std::uint32_t methods = 0;  // its edge's methods
    };
    // One turn on the depth-first path of the 2023 search (a tree: see search_2023.cpp).
    struct Frame2023 {
        StateId state{};
        bool delaying = false;           // §9.4 D4: the branch is postponing the robot's action
        bool children_delaying = false;  // its own alternatives go on delaying (D5: not at a choice)
        Key key{};                       // at the start of the turn
        Key turn_key{};                  // after the turn's communications
        std::uint32_t pre_begin = 0, pre_end = 0;      // the turn's communications, in pre_stack_
        std::int32_t pre_failure = -1;
        std::uint32_t edges_begin = 0, edges_end = 0;  // its own alternatives, in Successors::edges()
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
    bool explore_turn_2023(StateId state, ExploreTurn& out, std::string& error, bool delaying);
    std::uint32_t search_2023(StateId root, bool delaying = false);
    bool push_2023(StateId state, bool delaying, const Counts& counts);
    void request_delay_2023();
    void abandon_delay_2023();
    std::pair<std::uint32_t, Metrics> finish_frame_2023(Frame2023& frame);
    std::uint32_t terminal_2023(Link::Kind kind, std::uint32_t ref, bool solved, const Metrics& metrics, bool diverges);
    std::size_t bytes_2023() const;

    // ---- sharing that never changes an answer (X8.1, docs/planning.md §6), in sharing.cpp
    // A stored result equals the plain tree search's wherever the states it visited that are on
    // the path are the same as when it was computed (for a shared result: none). States whose
    // own search met no LOOP anywhere below them can never be on such a path (they would lie on
    // a cycle through themselves), so only the *cyclic* states are recorded: for each result, the
    // sorted cyclic states it visited (StateInfo::visited, a range of `visited_pool_`; empty for
    // a loop-free result, which is shared everywhere as before) and the sorted subset of them
    // that was above it (StateInfo::above). While a state is searched its frame collects them on
    // `visited_stack_`.
    bool reusable_here(StateId state) const;
    void store_record(StateId state, std::uint32_t visited_begin, std::uint32_t depth);
    std::uint32_t reuse_record(StateId child);

    const std::vector<HostFunction>& functions_;
    const DomainIndex* given_index_;
    SearchContext ctx_;
    Refiner refiner_;
    Beliefs beliefs_;
    Successors successors_;
    PolicyBuilder results_;

    std::vector<StateInfo> info_;  // by StateId
    std::vector<Frame> frames_;
    std::vector<Head> head_stack_;
    std::vector<std::uint32_t> visited_pool_;
    std::vector<std::uint32_t> visited_stack_;
    std::vector<std::uint32_t> record_;  // scratch: one result's record before it is stored

    // The 2023 search's path and results (search_2023.cpp).
    std::vector<Frame2023> frames_2023_;
    std::vector<StepRec> pre_stack_;
    std::vector<Head2023> heads_2023_;
    std::unordered_set<std::uint64_t> on_path_2023_;  // (state << 1 | delaying) of the turns on the path
    std::vector<std::uint32_t> request_log_;         // the frame each DELAY request went to, in order
    std::vector<ir::Value> delaying_truth_;          // scratch: push_2023's co-presence test
    Key root_key_2023_{};  // the problem's initial state (§9.4 D1), set by explore_root
    RootTurn2023 root_turn_2023_;
};

} // namespace hatp::planner
