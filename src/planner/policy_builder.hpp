// The search's results and the public policy built from them (planning.md §6).
//
// Results are built bottom-up as *chains*: immutable linked cells (a step followed by the rest,
// or a terminal: success, failure, choice). A state's result is the head of its chain, and a
// parent's chain points into its child's, so a plan of 200,000 steps costs 200,000 cells and no
// copying. `build_policy` turns a chain into the public `Policy` (runs of steps between choices).
// Values are exact fractions (rational.hpp). Under the 2023 rules terminal links also carry the
// branch metrics (TerminalExtra).
#pragma once

#include "planner/planner.hpp"
#include "planner/rational.hpp"
#include "planner/refinement.hpp"
#include "planner/search_context.hpp"

#include <hatp/hatp.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace hatp::planner {

// Appends `make_step(context, step).text()` to `out`, without making the public step.
void append_step_text(const SearchContext& context, const StepRec& step, std::string& out);

class PolicyBuilder {
public:
    struct Link {
        enum class Kind : std::uint8_t { step, success, failure, choice } kind = Kind::success;
        bool solved = false;
        std::uint32_t next = 0;
        std::uint32_t ref = 0;  // step: a stored step; failure: SearchContext::failures; choice: choice(ref)
        std::int32_t first_failure = -1;
        Rational value;  // exact (X8.2): ties are ties
    };
    struct ChoiceRec {
        ChoiceKind kind = ChoiceKind::none;
        std::vector<std::uint32_t> heads;
        std::vector<std::int64_t> weights;   // X5: a human choice's alternatives' weights (else empty)
        std::vector<std::uint32_t> methods;  // parallel to heads: each alternative's Alt::methods
        std::int32_t selected = -1;
    };
    // What a terminal link (success, failure, choice) carries under 2023: the metrics of the
    // branch(es) through it, and for a success whether the human's belief still diverges there.
    struct TerminalExtra {
        bool set = false;
        bool diverges = false;
        Metrics metrics;
    };

    PolicyBuilder(SearchContext& context, const Refiner& refiner)
        : ctx_(context), refiner_(refiner), steps_(SearchWorkspace::take(context.workspace, &SearchWorkspace::steps)) {}
    // Empty again, for another search (Search::reset).
    void clear() {
        links_.clear();
        steps_.clear();
        choices_.clear();
        terminal_extra_.clear();
    }
    // Gives its buffers' memory to `workspace` (the builder must not be used again).
    void release_to(SearchWorkspace& workspace) { SearchWorkspace::keep(workspace.steps, std::move(steps_)); }

    const Link& link(std::uint32_t id) const { return links_[id]; }
    const ChoiceRec& choice(std::uint32_t id) const { return choices_[id]; }
    // `step` followed by the chain `next`.
    std::uint32_t step_link(const StepRec& step, std::uint32_t next);
    std::uint32_t terminal_link(Link::Kind kind, std::uint32_t ref, bool solved);
    // A choice's link (`link` holds its kind, value, solved and first failure).
    std::uint32_t choice_link(ChoiceRec choice, Link link);
    // The edge's steps followed by `tail`.
    std::uint32_t edge_chain(const Edge& edge, std::uint32_t tail);
    // 2023: the metrics a terminal or choice link carries.
    void set_extra(std::uint32_t link, const TerminalExtra& extra);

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

    // The public policy of the chain `root_link`, from the state `root` (its initial divergences).
    Policy build_policy(std::uint32_t root_link, const StateKey& root);
    // What `build_policy(root_link, …)` would give a sweep (planner.hpp), without building it:
    // the same LIMIT when that policy would be too large to return. With `plans`, also that
    // policy's Policy::plans (plan_texts).
    PlanOutline outline(std::uint32_t root_link, bool plans = false) const;
    // Appends `Policy::plans(&truncated)` of the policy `build_policy(root_link, …)` would make
    // to `out` and returns `truncated` (plan_texts.cpp).
    bool plan_texts(std::uint32_t root_link, std::vector<std::string>& out) const;
    // 2023: the policy's metrics and flags, from its root node.
    static void summarise_2023(Policy& policy);

    std::size_t bytes() const {
        return links_.capacity() * sizeof(Link) + steps_.capacity() * sizeof(StepRec) +
               choices_.capacity() * sizeof(ChoiceRec) + ctx_.failures.capacity() * sizeof(Failure) +
               ctx_.payloads.capacity() * sizeof(ctx_.payloads[0]);
    }
    std::size_t extra_bytes() const { return terminal_extra_.capacity() * sizeof(TerminalExtra); }

private:
    SearchContext& ctx_;
    const Refiner& refiner_;
    std::vector<Link> links_;
    std::vector<StepRec> steps_;
    std::vector<ChoiceRec> choices_;
    std::vector<TerminalExtra> terminal_extra_;  // by link id
};

} // namespace hatp::planner
