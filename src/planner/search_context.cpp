#include "planner/search_context.hpp"

#include "common/errors.hpp"

#include <algorithm>

namespace hatp::planner {

namespace {

// Memory the search may use before it stops with LIMIT instead of being killed.
constexpr std::size_t memory_budget = std::size_t{1} << 30;
// The node limit bounds the search's work, and evaluating, refining and looking for a
// communication are work too: this many steps (expression nodes evaluated, effects collected,
// refinement steps, communication sets tried) count as one more node, so no single huge
// evaluation, refinement or communication search can run past --max-nodes. Ordinary domains take
// far fewer per node (each example problem, fewer than this for its whole plan).
constexpr std::uint64_t steps_per_node = 100'000;

std::size_t slot_count(const ir::Domain& domain) {
    std::size_t slots = 1;
    for (const auto& a : domain.actions) slots = std::max({slots, a.params.size(), static_cast<std::size_t>(a.slot_count)});
    for (const auto& t : domain.tasks) slots = std::max({slots, t.params.size(), static_cast<std::size_t>(t.slot_count)});
    for (const auto& t : domain.triggers) slots = std::max(slots, static_cast<std::size_t>(t.slot_count));
    for (const auto& a : domain.attributes) slots = std::max(slots, a.params.size());
    return slots + 1;
}

} // namespace

void Limits::count_node() {
    if (options_.max_nodes > 0 && nodes_ >= options_.max_nodes)
        throw LimitReached{"node limit of " + std::to_string(options_.max_nodes) + " reached"};
    ++nodes_;
    if ((nodes_ & 1023) == 0) check();
}

void Limits::check() const {
    if (options_.max_nodes > 0 && nodes_ + (eval_.steps() + work_) / steps_per_node > options_.max_nodes)
        throw LimitReached{"node limit of " + std::to_string(options_.max_nodes) + " reached (" +
                           std::to_string(steps_per_node) + " steps of evaluation or refinement count as one node)"};
    if (options_.timeout_seconds > 0) {
        const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - started_;
        if (elapsed.count() > options_.timeout_seconds)
            throw LimitReached{"timeout of " + std::to_string(options_.timeout_seconds) + " s reached"};
    }
    if (bytes_ && bytes_() > memory_budget) throw LimitReached{"memory budget of the search exhausted"};
}

void Limits::restart(bool keep_work) {
    started_ = std::chrono::steady_clock::now();
    nodes_ = 0;
    if (!keep_work) work_ = 0;
}

SearchContext::SearchContext(const ir::Domain& domain_, const ir::Problem& problem_, const PlanOptions& options_,
                             const std::vector<HostFunction>& functions, const DomainIndex* given_index,
                             SearchWorkspace* workspace_)
    : domain(domain_),
      problem(&problem_),
      options(options_),
      own_index(given_index ? nullptr : std::make_unique<DomainIndex>(domain_)),
      index(given_index ? *given_index : *own_index),
      eval(index.program(), functions),
      observed(options_.beliefs == BeliefModel::observed),
      workspace(workspace_),
      limits(options, eval),
      space(domain_, workspace_),
      slots(slot_count(domain_), 0) {
    eval.set_step_check([this] { limits.check(); });
}

void SearchContext::reset(const ir::Problem& next_problem, const PlanOptions& next_options) {
    problem = &next_problem;
    options = next_options;
    observed = options.beliefs == BeliefModel::observed;
    limits.restart();
    eval.reset_steps();
    space.clear();
    std::fill(slots.begin(), slots.end(), 0);
    failures.clear();
    payloads.clear();
}

Step make_step(const SearchContext& context, const StepRec& rec) {
    const ir::Domain& domain = context.domain;
    Step step;
    step.agent = rec.agent == ir::robot ? AgentRole::robot : AgentRole::human;
    step.kind = rec.kind;
    step.cost = rec.cost;
    if (rec.kind == StepKind::action) {
        const auto seq = context.space.call(rec.call);
        const auto& action = domain.actions[static_cast<std::size_t>(seq[0] >> 1)];
        step.name = action.name;
        for (std::size_t k = 1; k < seq.size(); ++k)
            step.args.push_back(k - 1 < action.params.size() ? domain.value_text(action.params[k - 1].type, seq[k])
                                                             : std::to_string(seq[k]));
    }
    for (auto p = rec.payload_begin; p < rec.payload_end; ++p)
        step.payload.push_back(InstanceValue{domain.instances[static_cast<std::size_t>(context.payloads[p].first)].text,
                                             domain.value_text(context.payloads[p].first, context.payloads[p].second)});
    step.divergences = divergences_between(context, rec.truth, rec.belief);
    return step;
}

Step StepMaker::make(const StepRec& rec) {
    if (rec.kind != StepKind::action) return make_step(ctx_, rec);
    if (slot_of_call_.size() <= rec.call.value) slot_of_call_.resize(rec.call.value + 1, -1);
    std::int32_t& slot = slot_of_call_[rec.call.value];
    // A call's first step is made whole: only a call met again is worth keeping the texts of.
    if (slot == -1) {
        slot = -2;
        return make_step(ctx_, rec);
    }
    if (slot == -2) {
        StepRec bare;
        bare.kind = StepKind::action;
        bare.call = rec.call;
        named_.push_back(make_step(ctx_, bare));
        slot = static_cast<std::int32_t>(named_.size() - 1);
    }
    const Step& named = named_[static_cast<std::size_t>(slot)];
    Step step;
    step.agent = rec.agent == ir::robot ? AgentRole::robot : AgentRole::human;
    step.kind = rec.kind;
    step.cost = rec.cost;
    step.name = named.name;
    step.args = named.args;
    for (auto p = rec.payload_begin; p < rec.payload_end; ++p)
        step.payload.push_back(InstanceValue{ctx_.domain.instances[static_cast<std::size_t>(ctx_.payloads[p].first)].text,
                                             ctx_.domain.value_text(ctx_.payloads[p].first, ctx_.payloads[p].second)});
    step.divergences = divergences_between(ctx_, rec.truth, rec.belief);
    return step;
}

std::vector<Divergence> divergences_between(const SearchContext& context, std::uint32_t truth_id, std::uint32_t belief_id) {
    std::vector<Divergence> out;
    if (truth_id == belief_id) return out;
    const ir::Domain& domain = context.domain;
    const auto truth = context.space.vectors().get(truth_id);
    const auto belief = context.space.vectors().get(belief_id);
    for (std::size_t i = 0; i < truth.size(); ++i)
        if (truth[i] != belief[i])
            out.push_back(Divergence{domain.instances[i].text, domain.value_text(static_cast<ir::InstanceId>(i), belief[i]),
                                     domain.value_text(static_cast<ir::InstanceId>(i), truth[i])});
    return out;
}

} // namespace hatp::planner
