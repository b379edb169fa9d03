// What every part of one search shares: the problem and its options, the evaluator and its slot
// buffer, the domain index, the state registry (StateSpace), the limits, and the tables steps
// and edges point into (failures, communication payloads).
//
// The search is split the way Fast Downward splits its own: the state registry (state_space.hpp,
// with the typed ids of ids.hpp), refinement (refinement.hpp), the human's beliefs (beliefs.hpp:
// divergences, situation assessment, the minimal-communication search), successor generation
// (successors.hpp, over the step records of steps.hpp), the results and the public policy built
// from them (policy_builder.hpp), and `Search` (search.hpp), which owns them all and runs the
// depth-first search. They talk through this context and through each other's small
// interfaces; none of them is usable on its own outside a Search. A sweep lends its searches
// memory through a SearchWorkspace (workspace.hpp).
#pragma once

#include "planner/domain_index.hpp"
#include "planner/evaluator.hpp"
#include "planner/state_space.hpp"
#include "planner/steps.hpp"
#include "semantics/ir.hpp"

#include <hatp/hatp.hpp>

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace hatp::planner {

// The node, time and memory limits of one search (or of one stepper request).
class Limits {
public:
    Limits(const PlanOptions& options, const Evaluator& eval) : options_(options), eval_(eval) {}
    // `bytes`: the memory the search holds now (checked against the memory budget).
    void set_memory_use(std::function<std::size_t()> bytes) { bytes_ = std::move(bytes); }
    // One more step of work (evaluation, refinement, communication trial); checks now and then.
    void tick() {
        if ((++work_ & 1023) == 0) check();
    }
    // One more search node, within --max-nodes (and the other limits now and then).
    void count_node();
    void check() const;
    // Every limit counts from now (a stepper request).
    void restart(bool keep_work = false);
    std::uint64_t nodes() const { return nodes_; }
    std::chrono::steady_clock::time_point started() const { return started_; }

private:
    const PlanOptions& options_;
    const Evaluator& eval_;
    std::function<std::size_t()> bytes_;
    std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
    std::uint64_t nodes_ = 0;
    std::uint64_t work_ = 0;
};

struct SearchContext {
    SearchContext(const ir::Domain& domain, const ir::Problem& problem, const PlanOptions& options,
                  const std::vector<HostFunction>& functions, const DomainIndex* given_index, SearchWorkspace* workspace);

    // Ready for another problem of the same domain with other options (Search::reset): every
    // table is emptied, so the search that follows is the one a new context would make.
    void reset(const ir::Problem& next_problem, const PlanOptions& next_options);

    const ir::Domain& domain;
    const ir::Problem* problem;  // never null
    PlanOptions options;
    std::unique_ptr<DomainIndex> own_index;  // when no index was given
    const DomainIndex& index;
    Evaluator eval;  // over index.program()
    bool observed;
    SearchWorkspace* const workspace;  // memory to take and give back (a sweep's), or null
    Limits limits;
    StateSpace space;
    // The evaluator's parameter slots: a call's arguments are loaded here before its guards,
    // preconditions and effects are evaluated (never held across a nested use).
    std::vector<ir::Value> slots;
    // Every failure a branch ended in (edges and results point into it).
    std::vector<Failure> failures;
    // Communications' (instance, value) pairs (StepRec::payload_begin/end).
    std::vector<std::pair<ir::InstanceId, ir::Value>> payloads;

    std::pair<bool, std::int32_t> load_call(CallId call) { return space.load_call(call, slots); }
    std::uint32_t add_failure(FailureKind kind, std::string step, std::string message = {}) {
        failures.push_back(Failure{kind, std::move(step), std::move(message)});
        return static_cast<std::uint32_t>(failures.size() - 1);
    }
};

// The human's divergences where stored vectors `truth` and `belief` differ, in instance order
// (equal ids are equal vectors: none).
std::vector<Divergence> divergences_between(const SearchContext& context, std::uint32_t truth, std::uint32_t belief);

// The public step of a stored one: names, argument texts, payload and the divergences after it.
Step make_step(const SearchContext& context, const StepRec& step);

// make_step for many steps (a policy's): the name and argument texts of an action met more than
// once are made once per call and copied for its other steps.
class StepMaker {
public:
    explicit StepMaker(const SearchContext& context) : ctx_(context) {}
    Step make(const StepRec& rec);

private:
    const SearchContext& ctx_;
    std::vector<std::int32_t> slot_of_call_;  // by CallId: index into `named_`, -1 (not met) or -2 (met once)
    std::vector<Step> named_;                 // an action step's name and arguments
};

} // namespace hatp::planner
