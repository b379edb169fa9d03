// Refinement (planning.md §3): from an agent's agenda and a state to the alternatives the agent
// may take, each ending in an action, an empty agenda, a task without an applicable method, or
// a run-time error.
//
// Refining walks the agenda depth first, first method first: a task is replaced by the body of
// each method whose guard holds, a done action or task is skipped. Methods are found through the
// DomainIndex (a guard testing a parameter against a constant) or, for a task with many methods,
// the GuardCache (only the guards that read what changed are judged again). Each alternative
// carries the methods applied to reach it (a *method trail*, interned here) and the product of
// their weights (X5). The explanations of why an agent is inactive (IDL) live here too: they
// refine again.
#pragma once

#include "planner/guard_cache.hpp"
#include "planner/interner.hpp"
#include "planner/search_context.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace hatp::planner {

enum class AltKind : std::uint8_t { empty, both_empty, action, no_method, error };
struct Alt {
    AltKind kind = AltKind::empty;
    ListId list{};            // the agenda as refined (for `action`: the action in front)
    std::int32_t error = -1;  // Refiner::message(error) for `error`
    // The part of the agenda no expansion produced (a suffix of `list`): what follows the
    // expansion the first action came from (X8.3).
    ListId base{};
    std::int64_t weight = 1;    // X5: the product of the weights of the methods applied
    std::uint32_t methods = 0;  // the methods taken to reach it: a method trail (Refiner::trail_names)
};

class Refiner {
public:
    explicit Refiner(SearchContext& context);

    // The alternatives of `agent` refining `agenda` in `state` (`other_empty`: the other agent's
    // agenda is empty, so an empty one is BOTH_EMPTY). `state_id`: the stored vector whose values
    // `state` holds, or -1 (then no GuardCache).
    void refine(int agent, const std::vector<ir::Value>& state, ListId agenda, bool other_empty, std::vector<Alt>& out,
                std::int64_t state_id = -1);
    // Prepends the body's calls, arguments evaluated in `state` with the current slots, to `rest`.
    ListId push_subtasks(const std::vector<ir::Subtask>& body, const std::vector<ir::Value>& state, ir::ConstId self,
                         ListId rest);
    // An `error` alternative's message.
    const std::string& message(std::int32_t error) const { return messages_[static_cast<std::size_t>(error)]; }

    // Method trails (Alt::methods): the `task.method` names of a trail, outermost first.
    std::vector<std::string> trail_names(std::uint32_t trail) const;
    // Why `agent` is inactive in this state (an IDL explanation): what it waits for.
    std::string inactivity_reason(int agent, const StateKey& key, const std::vector<ir::Value>& truth,
                                  const std::vector<ir::Value>& belief);

    std::size_t bytes() const { return guards_.bytes(); }
    // Empty again, as constructed, for another search of the same domain (Search::reset).
    void clear();
    // Gives the method trails' memory to `workspace` (the refiner must not be used again).
    void release_to(SearchWorkspace& workspace) {
        SearchWorkspace::keep(workspace.trails, method_trails_.release());
        SearchWorkspace::keep(workspace.bodies, expansion_keys_.release());
        SearchWorkspace::keep(workspace.body_lists, std::move(expansions_));
    }

private:
    struct RefineFrame {
        ListId list{};
        std::int32_t ancestry = -1;  // innermost task expansion still in progress, or -1
        std::uint32_t expansions = 0;
        std::int32_t error = -1;     // a pending error alternative (a method whose guard failed to evaluate)
        ListId base{};               // see Alt::base
        std::int64_t weight = 1;     // see Alt::weight
        std::uint32_t methods = 0;   // see Alt::methods
    };
    struct Ancestor {
        CallId call{};
        std::uint32_t region_end = 0;  // the expansion is in progress while the list is longer than this
        std::int32_t parent = -1;
    };
    // `trail` followed by method `method` of task `task`.
    std::uint32_t extend_trail(std::uint32_t trail, std::int32_t task, std::size_t method);
    // Expanding task call `call` (of task `task`, refined by `agent`, followed by `rest`) with
    // its method `method`, reached through method trail `trail`: the trail extended by the
    // method, and the method's body pushed on `rest` (push_subtasks; `rest` for an empty body).
    struct MethodExpansion {
        std::uint32_t trail;
        ListId list;
    };
    MethodExpansion expand(std::uint32_t trail, std::int32_t task, std::uint32_t method, CallId call, int agent,
                           const std::vector<ir::Value>& state, ir::ConstId self, ListId rest);

    SearchContext& ctx_;
    const ir::Domain& domain_;
    Evaluator& eval_;
    StateSpace& space_;
    std::vector<ir::Value>& slots_;
    GuardCache guards_;
    // A trail is a linked list of (trail before it, task, method) cells, innermost method first;
    // id 0 is the empty trail.
    SequenceInterner method_trails_;
    std::vector<std::string> messages_;
    // expand's cache, one look-up per expansion: (trail, call, method and agent, rest) interned,
    // and by that id (two entries each) the extended trail and, when the body reads no state
    // (DomainIndex::body_reads_no_state), the list (no_list: not computed, or it reads state).
    SequenceInterner expansion_keys_;
    std::vector<std::uint32_t> expansions_;
    static constexpr std::uint32_t no_list = 0xffffffffu;

    // Scratch, reused across refinements.
    std::vector<RefineFrame> refine_stack_, method_frames_;
    std::vector<Ancestor> ancestors_;
    std::vector<CallId> subtask_calls_;
    std::vector<std::uint32_t> method_order_;
    std::vector<std::uint32_t> every_method_;  // 0, 1, 2, …: a task's methods without an index
};

} // namespace hatp::planner
