#include "planner/beliefs.hpp"

#include <string>
#include <vector>

namespace hatp::planner {

using ir::Value;

Beliefs::Beliefs(SearchContext& context)
    : ctx_(context), domain_(context.domain), eval_(context.eval), space_(context.space), slots_(context.slots) {}

// ---------------------------------------------------------------------------------------------
// Divergence (planning.md §5)

// X8.8: a run-time error while comparing an action's effects (a value outside an attribute's
// type) is that action's error: the branch's failure names the action's step.
bool Beliefs::effects_differ(CallId call, const std::vector<Value>& truth, const std::vector<Value>& belief, bool same) {
    try {
        return same ? effects_differ_same(call, truth, belief) : effects_differ_unchecked(call, truth, belief);
    } catch (const RuntimeError& e) {
        throw ActionError{call, e.message};
    }
}

// Equal truth and belief: each evaluation effects_differ_unchecked makes in the belief gives what
// it gives in the truth, so the effects are equal and its first run-time error is the belief's.
// The same evaluations are made once, in the same order, and the same writes are left.
bool Beliefs::effects_differ_same(CallId call, const std::vector<Value>& truth, const std::vector<Value>& belief,
                                  ComparedAction* record) {
    writes.ready = false;
    const auto [is_action, target] = ctx_.load_call(call);
    const auto& action = domain_.actions[static_cast<std::size_t>(target)];
    const ir::ConstId self = domain_.agent_constant[action.agent];
    const std::uint64_t steps_before = eval_.steps();
    const bool applicable = eval_.holds(action.pre, belief.data(), slots_.data(), self);
    const std::uint64_t steps_pre = eval_.steps();
    if (record) {
        record->applicable = applicable;
        record->pre_steps = steps_pre - steps_before;
    }
    if (!applicable) return false;
    const std::int64_t cost = action.cost_expr != ir::no_expr ? action_cost(call, belief) : action.cost;
    ctx_.load_call(call);
    eval_.collect_writes(action, belief.data(), slots_.data(), self, writes.belief);
    writes.truth = writes.belief;
    writes.ready = true;
    if (record) {
        record->cost = cost;
        record->effect_steps = eval_.steps() - steps_pre;
        record->writes_begin = static_cast<std::uint32_t>(compared_writes.size());
        compared_writes.insert(compared_writes.end(), writes.belief.begin(), writes.belief.end());
        record->writes_end = static_cast<std::uint32_t>(compared_writes.size());
    }
    for (const Write& w : writes.belief) eval_.result_of(w, truth[static_cast<std::size_t>(w.instance)]);
    return false;
}

bool Beliefs::effects_differ_unchecked(CallId call, const std::vector<Value>& truth, const std::vector<Value>& belief) {
    writes.ready = false;
    const auto [is_action, target] = ctx_.load_call(call);
    const auto& action = domain_.actions[static_cast<std::size_t>(target)];
    const ir::ConstId self = domain_.agent_constant[action.agent];
    const bool pre_belief = eval_.holds(action.pre, belief.data(), slots_.data(), self);
    ctx_.load_call(call);
    const bool pre_truth = eval_.holds(action.pre, truth.data(), slots_.data(), self);
    if (pre_belief != pre_truth) return true;
    if (!pre_belief) return false;
    if (action.cost_expr != ir::no_expr && action_cost(call, belief) != action_cost(call, truth)) return true;
    ctx_.load_call(call);
    eval_.collect_writes(action, belief.data(), slots_.data(), self, writes.belief);
    ctx_.load_call(call);
    eval_.collect_writes(action, truth.data(), slots_.data(), self, writes.truth);
    writes.ready = true;
    // Δ(T, X) = Δ(T, Y) exactly when X = Y, so compare the two results directly: they can only
    // differ where one of the write lists writes (each writes an instance at most once), so only
    // those instances are computed, in the order performing the lists would compute them (the
    // same run-time error first).
    if (written_truth_.size() != domain_.instances.size()) {
        written_truth_.assign(domain_.instances.size(), -1);
        written_belief_.assign(domain_.instances.size(), -1);
    }
    const std::vector<Write>& writes_t = writes.truth;
    const std::vector<Write>& writes_b = writes.belief;
    for (const auto* target_state : {&truth, &belief}) {
        const std::vector<Value>& target = *target_state;
        results_belief_.clear();
        for (const Write& w : writes_b) results_belief_.push_back(eval_.result_of(w, target[static_cast<std::size_t>(w.instance)]));
        results_truth_.clear();
        for (const Write& w : writes_t) results_truth_.push_back(eval_.result_of(w, target[static_cast<std::size_t>(w.instance)]));
        for (std::size_t k = 0; k < writes_t.size(); ++k)
            written_truth_[static_cast<std::size_t>(writes_t[k].instance)] = static_cast<std::int32_t>(k);
        for (std::size_t k = 0; k < writes_b.size(); ++k)
            written_belief_[static_cast<std::size_t>(writes_b[k].instance)] = static_cast<std::int32_t>(k);
        // The value of instance i in T with X's writes performed, and in T with Y's.
        const auto with_b = [&](std::size_t i) {
            return written_belief_[i] >= 0 ? results_belief_[static_cast<std::size_t>(written_belief_[i])] : target[i];
        };
        const auto with_t = [&](std::size_t i) {
            return written_truth_[i] >= 0 ? results_truth_[static_cast<std::size_t>(written_truth_[i])] : target[i];
        };
        bool differ = false;
        for (const Write& w : writes_b) differ = differ || with_b(static_cast<std::size_t>(w.instance)) != with_t(static_cast<std::size_t>(w.instance));
        for (const Write& w : writes_t) differ = differ || with_b(static_cast<std::size_t>(w.instance)) != with_t(static_cast<std::size_t>(w.instance));
        for (const Write& w : writes_t) written_truth_[static_cast<std::size_t>(w.instance)] = -1;
        for (const Write& w : writes_b) written_belief_[static_cast<std::size_t>(w.instance)] = -1;
        if (differ) return true;
    }
    return false;
}

// "The refined lists" (planning.md §5, X8.3): the first call and the rest of the expansion it
// came from, not the agenda beyond that expansion (which is the same in belief and truth). A call
// taken straight from the agenda is compared alone.
bool Beliefs::refined_lists_differ(const Alt& a, const Alt& b) const {
    const ListId empty_list = space_.empty_list();
    if (a.list == empty_list || b.list == empty_list) return a.list != b.list;
    const auto part = [&](const Alt& alt) {
        const std::uint32_t produced = space_.length(alt.list) - space_.length(alt.base);
        return produced == 0 ? 1u : produced;
    };
    std::uint32_t count = part(a);
    if (count != part(b)) return true;
    for (ListId x = a.list, y = b.list; count-- > 0; x = space_.tail(x), y = space_.tail(y))
        if (space_.head(x) != space_.head(y)) return true;
    return false;
}

bool Beliefs::refinements_differ(const std::vector<Alt>& believed, const std::vector<Alt>& truthful,
                                 const std::vector<Value>& truth, const std::vector<Value>& belief, bool same) {
    if (believed.size() != truthful.size()) return true;
    for (std::size_t k = 0; k < believed.size(); ++k)
        if (believed[k].kind != truthful[k].kind || refined_lists_differ(believed[k], truthful[k])) return true;
    if (same) {
        // Equal states: nothing differs, but each action's evaluations are kept for taking it.
        compared_valid = false;
        compared.assign(believed.size(), ComparedAction{});
        compared_writes.clear();
        for (std::size_t k = 0; k < believed.size(); ++k) {
            if (believed[k].kind != AltKind::action) continue;
            const CallId call = space_.head(believed[k].list);
            try {
                effects_differ_same(call, truth, belief, &compared[k]);
            } catch (const RuntimeError& e) {
                throw ActionError{call, e.message};
            }
        }
        compared_valid = true;
        return false;
    }
    for (const auto& alt : believed)
        if (alt.kind == AltKind::action && effects_differ(space_.head(alt.list), truth, belief)) return true;
    return false;
}

bool Beliefs::action_alignment(CallId call, const std::vector<Value>& truth, const std::vector<Value>& belief,
                               std::vector<ir::InstanceId>& chosen) {
    return minimal_alignment(
        truth, belief, [&](const std::vector<Value>& aligned) { return effects_differ(call, truth, aligned); }, chosen);
}

StepRec Beliefs::communication(const std::vector<ir::InstanceId>& chosen, const std::vector<Value>& truth,
                               std::vector<Value>& belief, std::int64_t truth_like, std::int64_t belief_like) {
    StepRec step;
    step.agent = ir::robot;
    step.kind = StepKind::communicate;
    step.cost = domain_.channel.cost;
    step.payload_begin = static_cast<std::uint32_t>(ctx_.payloads.size());
    for (const auto i : chosen) {
        ctx_.payloads.emplace_back(i, truth[static_cast<std::size_t>(i)]);
        belief[static_cast<std::size_t>(i)] = truth[static_cast<std::size_t>(i)];
    }
    step.payload_end = static_cast<std::uint32_t>(ctx_.payloads.size());
    step.truth = space_.intern_vector(truth, truth_like);
    step.belief = space_.intern_vector(belief, belief_like);
    return step;
}

std::string Beliefs::unresolved_reason(const std::vector<Value>& truth, const std::vector<Value>& belief) const {
    if (!domain_.channel.exists) return "the domain has no `communicate` declaration";
    std::string excluded, included;
    for (std::size_t i = 0; i < truth.size() && i < belief.size(); ++i) {
        if (truth[i] == belief[i]) continue;
        const bool communicable = i < domain_.channel.about_instance.size() && domain_.channel.about_instance[i];
        std::string& list = communicable ? included : excluded;
        list += (list.empty() ? "`" : ", `") + domain_.instances[i].text + "`";
    }
    if (!excluded.empty())
        return "the `communicate` declaration's `about` list excludes " + excluded +
               (included.empty() ? std::string() : " (communicating " + included + " is not enough)");
    if (!included.empty()) return "communicating " + included + " does not remove the difference";
    return "the human's belief does not diverge in any attribute the robot may tell";
}

std::int64_t Beliefs::action_cost(CallId call, const std::vector<Value>& state) {
    const auto [is_action, target] = ctx_.load_call(call);
    const auto& action = domain_.actions[static_cast<std::size_t>(target)];
    if (action.cost_expr == ir::no_expr) return action.cost;
    const Value cost = eval_.eval(action.cost_expr, state.data(), slots_.data(), domain_.agent_constant[action.agent]);
    if (cost < 0)
        throw RuntimeError{"the cost of `" + space_.call_text(call) + "` is " + std::to_string(cost) + ", below 0"};
    return cost;
}

// ---------------------------------------------------------------------------------------------
// Observation

void Beliefs::situation_assessment(const std::vector<Value>& truth, std::vector<Value>& belief,
                                   const std::vector<std::uint32_t>* only) {
    const DomainIndex& index = ctx_.index;
    const Value here = truth[static_cast<std::size_t>(domain_.position_instance[ir::human])];
    // Where instance `i` is according to `state`: its location expression (or, for the position
    // attribute, its value), an agent meaning that agent's position in the same state.
    const auto location_in = [&](const std::vector<Value>& state, ir::InstanceId i) {
        const auto& instance = domain_.instances[static_cast<std::size_t>(i)];
        Value location = state[static_cast<std::size_t>(i)];
        if (instance.location != ir::no_expr) {
            for (std::size_t k = 0; k < instance.args.size(); ++k) slots_[k] = instance.args[k];
            location = eval_.eval(instance.location, state.data(), slots_.data(), domain_.agent_constant[ir::robot]);
        }
        if (const int role = index.role_of(location); role >= 0)
            location = state[static_cast<std::size_t>(domain_.position_instance[role])];
        return location;
    };
    if (index.any_refutable()) {
        // X4: both rules read the same belief, the one before this assessment.
        const std::vector<ir::InstanceId>& observable = index.observable();
        belief_before_ = belief;
        for (std::size_t k = 0; k < observable.size(); ++k) {
            const auto i = observable[k];
            if (location_in(truth, i) == here || (index.refutable()[k] && location_in(belief_before_, i) == here))
                belief[static_cast<std::size_t>(i)] = truth[static_cast<std::size_t>(i)];
        }
        return;
    }
    // Instances observed at a fixed place or with an agent: a copy, no location to evaluate.
    if (only) {
        for (const auto i : *only) {
            const Value at = index.fixed_location(static_cast<ir::InstanceId>(i));
            if (at == DomainIndex::no_fixed_location) continue;
            const Value where =
                at >= 0 ? at : truth[static_cast<std::size_t>(domain_.position_instance[at == DomainIndex::agent_location(ir::robot) ? ir::robot : ir::human])];
            if (where == here) belief[i] = truth[i];
        }
    } else {
        for (const auto i : index.observed_at(here)) belief[static_cast<std::size_t>(i)] = truth[static_cast<std::size_t>(i)];
        for (int role : {ir::robot, ir::human})
            if (truth[static_cast<std::size_t>(domain_.position_instance[role])] == here)
                for (const auto i : index.observed_with(role)) belief[static_cast<std::size_t>(i)] = truth[static_cast<std::size_t>(i)];
    }
    for (const auto i : index.observed_elsewhere())
        if (location_in(truth, i) == here) belief[static_cast<std::size_t>(i)] = truth[static_cast<std::size_t>(i)];
}

const std::vector<std::uint32_t>* Beliefs::assessment_candidates(const StateKey& key) {
    // Beyond this many divergences, assessing everything is as cheap.
    if (!space_.vectors().differences(key.truth, key.belief, domain_.instances.size() / 8 + 16, assess_only_)) return nullptr;
    for (const Write& w : writes.truth) assess_only_.push_back(static_cast<std::uint32_t>(w.instance));
    for (const Write& w : writes.belief) assess_only_.push_back(static_cast<std::uint32_t>(w.instance));
    return &assess_only_;
}

bool Beliefs::copresent(const std::vector<Value>& truth) const {
    return truth[static_cast<std::size_t>(domain_.position_instance[ir::robot])] ==
           truth[static_cast<std::size_t>(domain_.position_instance[ir::human])];
}

} // namespace hatp::planner
