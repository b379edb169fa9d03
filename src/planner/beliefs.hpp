// The human's belief against the truth (planning.md §5): whether a divergence matters, the
// smallest communication that removes what matters, and what the human learns by watching
// (situation assessment, §4).
//
// A divergence matters when the human's refinement in its belief differs from its refinement in
// the truth (the refined lists, or an action's effects), or, on the robot's turn, when the
// robot's action has different effects in the two. The minimal-communication search tries sets
// of communicable divergences by increasing size, then lexicographically, and only over the
// divergences some task or action can read (DomainIndex::readable): a minimal set never holds an
// unread one, so the set found, and its order, are the same.
#pragma once

#include "common/errors.hpp"
#include "planner/refinement.hpp"
#include "planner/search_context.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace hatp::planner {

class Beliefs {
public:
    explicit Beliefs(SearchContext& context);
    // Ready for another search (Search::reset): no writes are kept.
    void clear() { writes.ready = false; }

    // A RuntimeError while comparing `call`'s effects (X8.8: the failure names the action's step).
    struct ActionError {
        CallId call;
        std::string message;
    };
    // The writes of the last action whose effects were compared or collected: in the truth and
    // in the belief. `ready`: the last effects_differ found the action applicable in both and
    // left its writes here (a robot action compared equal reuses them).
    struct ActionWrites {
        std::vector<Write> truth, belief;
        bool ready = false;
    };
    ActionWrites writes;

    // Whether `call`'s effects (its applicability, cost and writes) differ between the truth and
    // the belief; throws ActionError on a run-time error. `same`: the two hold equal values (then
    // they cannot differ, and only the belief's evaluations are made, for their errors and writes).
    bool effects_differ(CallId call, const std::vector<ir::Value>& truth, const std::vector<ir::Value>& belief,
                        bool same = false);
    // Whether the human's refinements in belief and truth differ (§5, "Human turn"); `same` as
    // for effects_differ.
    bool refinements_differ(const std::vector<Alt>& believed, const std::vector<Alt>& truthful,
                            const std::vector<ir::Value>& truth, const std::vector<ir::Value>& belief, bool same = false);
    // The smallest set of communicable divergences (increasing size, then lexicographic) whose
    // alignment makes `still_differs` false; false when there is none.
    template <class StillDiffers>
    bool minimal_alignment(const std::vector<ir::Value>& truth, const std::vector<ir::Value>& belief,
                           StillDiffers still_differs, std::vector<ir::InstanceId>& chosen);
    // The same for a robot action's effects (§5, "Robot turn").
    bool action_alignment(CallId call, const std::vector<ir::Value>& truth, const std::vector<ir::Value>& belief,
                          std::vector<ir::InstanceId>& chosen);
    // The communication of `chosen` (their true values go into `belief`), as a robot step.
    // `truth_like`/`belief_like`: stored vectors the results are computed from (VectorStore::intern).
    StepRec communication(const std::vector<ir::InstanceId>& chosen, const std::vector<ir::Value>& truth,
                          std::vector<ir::Value>& belief, std::int64_t truth_like = -1, std::int64_t belief_like = -1);
    // Why no communication could resolve a divergence (an UNRESOLVED explanation).
    std::string unresolved_reason(const std::vector<ir::Value>& truth, const std::vector<ir::Value>& belief) const;

    // X6: an action's cost in the actor's state `state`.
    std::int64_t action_cost(CallId call, const std::vector<ir::Value>& state);

    // The human observes what is where it is. `only`: a list of instances outside which truth and
    // belief already agree (or agreeing does not matter); then only those of them observed at a
    // fixed place or with an agent are looked at (DomainIndex), besides the instances whose
    // location is evaluated.
    void situation_assessment(const std::vector<ir::Value>& truth, std::vector<ir::Value>& belief,
                              const std::vector<std::uint32_t>* only = nullptr);
    // The instances situation assessment must look at after a step from `key` that wrote
    // `writes`: where the key's truth and belief differ, and what was written.
    const std::vector<std::uint32_t>* assessment_candidates(const StateKey& key);
    bool copresent(const std::vector<ir::Value>& truth) const;
    // X1: watching never reveals a hidden instance.
    bool hidden(ir::InstanceId instance) const { return ctx_.index.hidden(instance); }

private:
    bool effects_differ_unchecked(CallId call, const std::vector<ir::Value>& truth, const std::vector<ir::Value>& belief);
    bool effects_differ_same(CallId call, const std::vector<ir::Value>& truth, const std::vector<ir::Value>& belief);
    bool refined_lists_differ(const Alt& a, const Alt& b) const;

    static constexpr std::uint64_t max_alignment_trials = 4'000'000;

    SearchContext& ctx_;
    const ir::Domain& domain_;
    Evaluator& eval_;
    StateSpace& space_;
    std::vector<ir::Value>& slots_;

    // Scratch, reused across calls (never held across a nested use).
    std::vector<ir::Value> belief_before_, aligned_;
    std::vector<ir::Value> results_truth_, results_belief_;     // effects_differ: the written values
    std::vector<std::int32_t> written_truth_, written_belief_;  // ... per instance, its write's index or -1
    std::vector<ir::InstanceId> candidates_;
    std::vector<std::size_t> pick_;
    std::vector<std::uint32_t> assess_only_;
};

template <class StillDiffers>
bool Beliefs::minimal_alignment(const std::vector<ir::Value>& truth, const std::vector<ir::Value>& belief,
                                StillDiffers still_differs, std::vector<ir::InstanceId>& chosen) {
    chosen.clear();
    if (!domain_.channel.exists) return false;
    // Only divergences the comparison can read (DomainIndex::readable): a minimal set holds no
    // other, so leaving them out finds the same set in the same order.
    std::vector<ir::InstanceId>& candidates = candidates_;
    candidates.clear();
    for (std::size_t i = 0; i < truth.size(); ++i)
        if (truth[i] != belief[i] && i < domain_.channel.about_instance.size() && domain_.channel.about_instance[i] &&
            ctx_.index.readable(static_cast<ir::InstanceId>(i)))
            candidates.push_back(static_cast<ir::InstanceId>(i));
    const std::size_t n = candidates.size();
    std::vector<std::size_t>& pick = pick_;
    std::uint64_t trials = 0;
    for (std::size_t size = 1; size <= n; ++size) {
        pick.resize(size);
        for (std::size_t k = 0; k < size; ++k) pick[k] = k;
        for (;;) {
            if (++trials > max_alignment_trials)
                throw LimitReached{"the search for a minimal communication tried more than " +
                                   std::to_string(max_alignment_trials) + " sets"};
            ctx_.limits.tick();
            aligned_ = belief;
            for (const auto k : pick) aligned_[static_cast<std::size_t>(candidates[k])] = truth[static_cast<std::size_t>(candidates[k])];
            if (!still_differs(aligned_)) {
                for (const auto k : pick) chosen.push_back(candidates[k]);
                return true;
            }
            // Next combination in lexicographic order.
            std::size_t k = size;
            while (k > 0 && pick[k - 1] == n - size + k - 1) --k;
            if (k == 0) break;
            ++pick[k - 1];
            for (std::size_t j = k; j < size; ++j) pick[j] = pick[j - 1] + 1;
        }
    }
    return false;
}

} // namespace hatp::planner
