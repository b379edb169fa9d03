#include "planner/search.hpp"

#include "planner/planner.hpp"

#include <algorithm>
#include <limits>
#include <new>
#include <unordered_map>
#include <utility>

namespace hatp::planner {

using ir::Value;

namespace {

// A refinement that expands more tasks than this on one path ends in ERROR (planning.md §3.5).
constexpr std::uint32_t max_expansions = 10000;
// Beyond these, a single refinement or communication search is cut short as a LIMIT: they keep a
// pathological domain from running for ever when no limit was given.
constexpr std::uint64_t max_refinement_alternatives = 1'000'000;
constexpr std::uint64_t max_alignment_trials = 4'000'000;
// Memory the search may use before it stops with LIMIT instead of being killed.
constexpr std::size_t memory_budget = std::size_t{1} << 30;
// Steps, divergences and payload entries the returned policy may hold (each one costs about a
// hundred bytes of strings): beyond this the policy is not materialised and the result is LIMIT.
constexpr std::size_t policy_budget = 8'000'000;
// The node limit bounds the search's work, and evaluating, refining and looking for a
// communication are work too: this many steps (expression nodes evaluated, effects collected,
// refinement steps, communication sets tried) count as one more node, so no single huge
// evaluation, refinement or communication search can run past --max-nodes. Ordinary domains take
// far fewer per node (each example problem, fewer than this for its whole plan).
constexpr std::uint64_t steps_per_node = 100'000;
// Policy nodes built between two checks of the time and memory limits.
constexpr std::size_t policy_nodes_per_check = 1024;

} // namespace

Search::Search(const ir::Domain& domain, const ir::Problem& problem, const PlanOptions& options,
               const std::vector<HostFunction>& functions, const DomainIndex* index)
    : domain_(domain),
      problem_(problem),
      options_(options),
      eval_(domain, functions),
      own_index_(index ? nullptr : std::make_unique<DomainIndex>(domain)),
      index_(index ? *index : *own_index_),
      guards_(domain),
      observed_(options.beliefs == BeliefModel::observed),
      started_(std::chrono::steady_clock::now()) {
    const std::int64_t sentinel[2] = {-1, -1};
    empty_list_ = lists_.intern(sentinel, 2);
    method_trails_.intern(nullptr, 0);  // id 0: no method
    list_length_.push_back(0);

    role_of_constant_.assign(domain.constants.size(), -1);
    role_of_constant_[static_cast<std::size_t>(domain.agent_constant[ir::robot])] = ir::robot;
    role_of_constant_[static_cast<std::size_t>(domain.agent_constant[ir::human])] = ir::human;

    for (std::size_t i = 0; i < domain.instances.size(); ++i) {
        const auto& attribute = domain.attributes[static_cast<std::size_t>(domain.instances[i].attribute)];
        if (attribute.observability == ir::Observability::position ||
            (attribute.observability == ir::Observability::observable && domain.instances[i].location != ir::no_expr)) {
            observable_.push_back(static_cast<ir::InstanceId>(i));
            refutable_.push_back(attribute.refutable ? 1 : 0);
            any_refutable_ = any_refutable_ || attribute.refutable;
        }
        hidden_instance_.push_back(attribute.observability == ir::Observability::hidden ? 1 : 0);
    }
    triggers_of_.resize(2);
    for (std::size_t t = 0; t < domain.triggers.size(); ++t)
        triggers_of_[static_cast<std::size_t>(domain.triggers[t].agent)].push_back(static_cast<std::int32_t>(t));

    std::size_t slots = 1;
    for (const auto& a : domain.actions) slots = std::max({slots, a.params.size(), static_cast<std::size_t>(a.slot_count)});
    for (const auto& t : domain.tasks) slots = std::max({slots, t.params.size(), static_cast<std::size_t>(t.slot_count)});
    for (const auto& t : domain.triggers) slots = std::max(slots, static_cast<std::size_t>(t.slot_count));
    for (const auto& a : domain.attributes) slots = std::max(slots, a.params.size());
    slots_.assign(slots + 1, 0);
    eval_.set_step_check([this] { check_limits(); });
}

// ---------------------------------------------------------------------------------------------
// Limits

void Search::tick() {
    if ((++work_ & 1023) == 0) check_limits();
}

void Search::count_node() {
    if (options_.max_nodes > 0 && nodes_ >= options_.max_nodes)
        throw LimitReached{"node limit of " + std::to_string(options_.max_nodes) + " reached"};
    ++nodes_;
    if ((nodes_ & 1023) == 0) check_limits();
}

void Search::check_limits() {
    if (options_.max_nodes > 0 && nodes_ + (eval_.steps() + work_) / steps_per_node > options_.max_nodes)
        throw LimitReached{"node limit of " + std::to_string(options_.max_nodes) + " reached (" +
                           std::to_string(steps_per_node) + " steps of evaluation or refinement count as one node)"};
    if (options_.timeout_seconds > 0) {
        const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - started_;
        if (elapsed.count() > options_.timeout_seconds)
            throw LimitReached{"timeout of " + std::to_string(options_.timeout_seconds) + " s reached"};
    }
    const std::size_t bytes = vectors_.bytes() + calls_.bytes() + lists_.bytes() + states_.bytes() +
                              links_.capacity() * sizeof(Link) + steps_.capacity() * sizeof(StepRec) +
                              frames_.capacity() * sizeof(Frame) + edge_stack_.capacity() * sizeof(Edge) +
                              head_stack_.capacity() * sizeof(Head) + payloads_.capacity() * sizeof(payloads_[0]) +
                              choices_.capacity() * sizeof(ChoiceRec) + failures_.capacity() * sizeof(FailureRec) +
                              status_.capacity() * (sizeof(Status) + 6 * sizeof(std::uint32_t)) +
                              (visited_pool_.capacity() + visited_stack_.capacity()) * sizeof(std::uint32_t) +
                              guards_.bytes() + bytes_2023();
    if (bytes > memory_budget) throw LimitReached{"memory budget of the search exhausted"};
}

// ---------------------------------------------------------------------------------------------
// Calls and agendas

std::uint32_t Search::intern_call(bool is_action, std::int32_t target, const Value* args, std::size_t count) {
    std::int64_t buffer[17];
    std::vector<std::int64_t> many;
    std::int64_t* out = buffer;
    if (count + 1 > 17) {
        many.resize(count + 1);
        out = many.data();
    }
    out[0] = static_cast<std::int64_t>(target) * 2 + (is_action ? 1 : 0);
    for (std::size_t k = 0; k < count; ++k) out[k + 1] = args[k];
    return calls_.intern(out, count + 1);
}

std::uint32_t Search::cons(std::uint32_t call, std::uint32_t rest) {
    const std::int64_t cell[2] = {call, rest};
    const std::size_t before = lists_.size();
    const std::uint32_t id = lists_.intern(cell, 2);
    if (lists_.size() != before) list_length_.push_back(list_length_[rest] + 1);
    return id;
}

std::pair<bool, std::int32_t> Search::load_call(std::uint32_t call) {
    const auto seq = calls_.get(call);
    for (std::size_t k = 1; k < seq.size(); ++k) slots_[k - 1] = seq[k];
    return {(seq[0] & 1) != 0, static_cast<std::int32_t>(seq[0] >> 1)};
}

std::string Search::call_text(std::uint32_t call) const {
    const auto seq = calls_.get(call);
    const bool is_action = (seq[0] & 1) != 0;
    const auto target = static_cast<std::size_t>(seq[0] >> 1);
    const auto& params = is_action ? domain_.actions[target].params : domain_.tasks[target].params;
    std::string text = is_action ? domain_.actions[target].name : domain_.tasks[target].name;
    text += '(';
    for (std::size_t k = 1; k < seq.size(); ++k) {
        if (k > 1) text += ',';
        text += k - 1 < params.size() ? domain_.value_text(params[k - 1].type, seq[k]) : std::to_string(seq[k]);
    }
    text += ')';
    return text;
}

std::string Search::step_text(int agent, std::uint32_t call) const {
    return (agent == ir::robot ? "R:" : "H:") + call_text(call);
}

// Prepends the body's calls, arguments evaluated in `state` with the current slots, to `rest`.
std::uint32_t Search::push_subtasks(const std::vector<ir::Subtask>& body, const std::vector<Value>& state,
                                    ir::ConstId self, std::uint32_t rest) {
    // Evaluate every argument first (left to right), then build the list from its end.
    std::vector<std::uint32_t>& calls = subtask_calls_;
    calls.resize(body.size());
    Value args[16];
    for (std::size_t s = 0; s < body.size(); ++s) {
        const auto& sub = body[s];
        const auto& params = sub.is_action ? domain_.actions[static_cast<std::size_t>(sub.target)].params
                                           : domain_.tasks[static_cast<std::size_t>(sub.target)].params;
        const auto& name = sub.is_action ? domain_.actions[static_cast<std::size_t>(sub.target)].name
                                         : domain_.tasks[static_cast<std::size_t>(sub.target)].name;
        std::vector<Value> many;
        Value* values = args;
        if (sub.args.size() > 16) {
            many.resize(sub.args.size());
            values = many.data();
        }
        for (std::size_t k = 0; k < sub.args.size(); ++k) {
            values[k] = eval_.eval(sub.args[k], state.data(), slots_.data(), self);
            if (k < params.size() && !eval_.value_in_type(params[k].type, values[k]))
                throw RuntimeError{"argument " + std::to_string(k + 1) + " of `" + name + "` is " +
                                   eval_.value_text(values[k]) + ", outside its type `" +
                                   eval_.type_text(params[k].type) + "`"};
        }
        calls[s] = intern_call(sub.is_action, sub.target, values, sub.args.size());
    }
    std::uint32_t list = rest;
    for (std::size_t s = body.size(); s-- > 0;) list = cons(calls[s], list);
    return list;
}

// ---------------------------------------------------------------------------------------------
// Refinement (planning.md §3)

void Search::refine(int agent, const std::vector<Value>& state, std::uint32_t agenda, bool other_empty,
                    std::vector<Alt>& out, std::int64_t state_id) {
    out.clear();
    ancestors_.clear();
    refine_stack_.clear();
    refine_stack_.push_back(RefineFrame{agenda, -1, 0, -1, agenda, 1, 0});
    const ir::ConstId self = domain_.agent_constant[agent];
    while (!refine_stack_.empty()) {
        RefineFrame frame = refine_stack_.back();
        refine_stack_.pop_back();
        if (frame.error >= 0) {
            out.push_back(Alt{AltKind::error, frame.list, frame.error, frame.base, frame.weight, frame.methods});
            continue;
        }
        for (;;) {
            tick();
            if (frame.list == empty_list_) {
                out.push_back(Alt{other_empty ? AltKind::both_empty : AltKind::empty, frame.list, -1, frame.base, frame.weight, frame.methods});
                break;
            }
            // Leave the expansions the list has used up.
            while (frame.ancestry >= 0 &&
                   list_length_[frame.list] <= ancestors_[static_cast<std::size_t>(frame.ancestry)].region_end)
                frame.ancestry = ancestors_[static_cast<std::size_t>(frame.ancestry)].parent;
            const std::uint32_t call = head(frame.list);
            try {
                const auto [is_action, target] = load_call(call);
                if (is_action) {
                    const auto& action = domain_.actions[static_cast<std::size_t>(target)];
                    if (action.done != ir::no_expr && eval_.holds(action.done, state.data(), slots_.data(), self)) {
                        if (frame.base == frame.list) frame.base = tail(frame.list);
                        frame.list = tail(frame.list);
                        continue;
                    }
                    out.push_back(Alt{AltKind::action, frame.list, -1, frame.base, frame.weight, frame.methods});
                    break;
                }
                const auto& task = domain_.tasks[static_cast<std::size_t>(target)];
                if (task.done != ir::no_expr && eval_.holds(task.done, state.data(), slots_.data(), self)) {
                    if (frame.base == frame.list) frame.base = tail(frame.list);
                    frame.list = tail(frame.list);
                    continue;
                }
                for (std::int32_t a = frame.ancestry; a >= 0; a = ancestors_[static_cast<std::size_t>(a)].parent)
                    if (ancestors_[static_cast<std::size_t>(a)].call == call)
                        throw RuntimeError{"task `" + call_text(call) +
                                           "` is expanded again before any action (recursion)"};
                if (frame.expansions >= max_expansions)
                    throw RuntimeError{"refinement expands more than " + std::to_string(max_expansions) +
                                       " tasks before reaching an action (at `" + call_text(call) + "`)"};
                const std::uint32_t rest = tail(frame.list);
                method_frames_.clear();
                // The methods a parameter test does not rule out (DomainIndex), else all of them.
                // Or, for a task with many methods, those whose guard may hold (GuardCache).
                const auto args = calls_.get(call);
                const std::vector<std::uint32_t>* order = &method_order_;
                const std::vector<std::uint8_t>* known = nullptr;
                if (!index_.candidate_methods(target, args.data() + 1, args.size() - 1, method_order_)) {
                    GuardCache::Selection selection{nullptr, nullptr};
                    if (state_id >= 0)
                        selection = guards_.select(call, target, static_cast<std::uint32_t>(state_id), state, vectors_,
                                                   [&](std::uint32_t m) {
                                                       load_call(call);
                                                       return eval_.holds(task.methods[m].guard, state.data(), slots_.data(), self);
                                                   });
                    if (selection.methods) {
                        order = selection.methods;
                        known = selection.known;
                    } else {
                        method_order_.resize(task.methods.size());
                        for (std::size_t m = 0; m < task.methods.size(); ++m) method_order_[m] = static_cast<std::uint32_t>(m);
                    }
                }
                for (const auto m : *order) {
                    const auto& method = task.methods[m];
                    const bool known_to_hold = known && (*known)[m] == GuardCache::holds;
                    load_call(call);
                    // A task taken from the agenda itself: its expansion ends where the agenda goes on.
                    RefineFrame next{rest, frame.ancestry, frame.expansions + 1, -1,
                                     frame.base == frame.list ? rest : frame.base, frame.weight, frame.methods};
                    if (method.weight != 1 && __builtin_mul_overflow(frame.weight, method.weight, &next.weight))
                        throw LimitReached{"the product of the method weights along a refinement exceeds 64 bits"};
                    try {
                        if (!known_to_hold && !eval_.holds(method.guard, state.data(), slots_.data(), self)) continue;
                        next.methods = extend_trail(frame.methods, target, m);
                        if (!method.body.empty()) {
                            next.list = push_subtasks(method.body, state, self, rest);
                            ancestors_.push_back(Ancestor{call, list_length_[rest], frame.ancestry});
                            next.ancestry = static_cast<std::int32_t>(ancestors_.size() - 1);
                        }
                    } catch (const RuntimeError& e) {
                        messages_.push_back(e.message);
                        next = RefineFrame{frame.list, -1, 0, static_cast<std::int32_t>(messages_.size() - 1), frame.base, frame.weight, frame.methods};
                    }
                    method_frames_.push_back(next);
                }
                if (method_frames_.empty()) {
                    out.push_back(Alt{AltKind::no_method, frame.list, -1, frame.base, frame.weight, frame.methods});
                    break;
                }
                // Depth first, first method first: push in reverse.
                for (std::size_t m = method_frames_.size(); m-- > 0;) refine_stack_.push_back(method_frames_[m]);
                break;
            } catch (const RuntimeError& e) {
                messages_.push_back(e.message);
                out.push_back(Alt{AltKind::error, frame.list, static_cast<std::int32_t>(messages_.size() - 1), frame.base, frame.weight, frame.methods});
                break;
            }
        }
        if (out.size() > max_refinement_alternatives)
            throw LimitReached{"a refinement produced more than " + std::to_string(max_refinement_alternatives) +
                               " alternatives"};
    }
}

// ---------------------------------------------------------------------------------------------
// Divergence (planning.md §5)

// X8.8: a run-time error while comparing an action's effects (a value outside an attribute's
// type) is that action's error: the branch's failure names the action's step.
bool Search::effects_differ(std::uint32_t call, const std::vector<Value>& truth, const std::vector<Value>& belief) {
    try {
        return effects_differ_unchecked(call, truth, belief);
    } catch (const RuntimeError& e) {
        throw ActionError{call, e.message};
    }
}

bool Search::effects_differ_unchecked(std::uint32_t call, const std::vector<Value>& truth,
                                      const std::vector<Value>& belief) {
    writes_ready_ = false;
    const auto [is_action, target] = load_call(call);
    const auto& action = domain_.actions[static_cast<std::size_t>(target)];
    const ir::ConstId self = domain_.agent_constant[action.agent];
    const bool pre_belief = eval_.holds(action.pre, belief.data(), slots_.data(), self);
    load_call(call);
    const bool pre_truth = eval_.holds(action.pre, truth.data(), slots_.data(), self);
    if (pre_belief != pre_truth) return true;
    if (!pre_belief) return false;
    if (action.cost_expr != ir::no_expr && action_cost(call, belief) != action_cost(call, truth)) return true;
    load_call(call);
    eval_.collect_writes(action, belief.data(), slots_.data(), self, writes_b_);
    load_call(call);
    eval_.collect_writes(action, truth.data(), slots_.data(), self, writes_a_);
    writes_ready_ = true;
    // Δ(T, X) = Δ(T, Y) exactly when X = Y, so compare the two results directly: they can only
    // differ where one of the write lists writes (each writes an instance at most once), so only
    // those instances are computed, in the order performing the lists would compute them (the
    // same run-time error first).
    if (written_a_.size() != domain_.instances.size()) {
        written_a_.assign(domain_.instances.size(), -1);
        written_b_.assign(domain_.instances.size(), -1);
    }
    for (const auto* target_state : {&truth, &belief}) {
        const std::vector<Value>& target = *target_state;
        results_b_.clear();
        for (const Write& w : writes_b_) results_b_.push_back(eval_.result_of(w, target[static_cast<std::size_t>(w.instance)]));
        results_a_.clear();
        for (const Write& w : writes_a_) results_a_.push_back(eval_.result_of(w, target[static_cast<std::size_t>(w.instance)]));
        for (std::size_t k = 0; k < writes_a_.size(); ++k)
            written_a_[static_cast<std::size_t>(writes_a_[k].instance)] = static_cast<std::int32_t>(k);
        for (std::size_t k = 0; k < writes_b_.size(); ++k)
            written_b_[static_cast<std::size_t>(writes_b_[k].instance)] = static_cast<std::int32_t>(k);
        // The value of instance i in T with X's writes performed, and in T with Y's.
        const auto with_b = [&](std::size_t i) { return written_b_[i] >= 0 ? results_b_[static_cast<std::size_t>(written_b_[i])] : target[i]; };
        const auto with_a = [&](std::size_t i) { return written_a_[i] >= 0 ? results_a_[static_cast<std::size_t>(written_a_[i])] : target[i]; };
        bool differ = false;
        for (const Write& w : writes_b_) differ = differ || with_b(static_cast<std::size_t>(w.instance)) != with_a(static_cast<std::size_t>(w.instance));
        for (const Write& w : writes_a_) differ = differ || with_b(static_cast<std::size_t>(w.instance)) != with_a(static_cast<std::size_t>(w.instance));
        for (const Write& w : writes_a_) written_a_[static_cast<std::size_t>(w.instance)] = -1;
        for (const Write& w : writes_b_) written_b_[static_cast<std::size_t>(w.instance)] = -1;
        if (differ) return true;
    }
    return false;
}

// "The refined lists" (planning.md §5, X8.3): the first call and the rest of the expansion it
// came from, not the agenda beyond that expansion (which is the same in belief and truth). A call
// taken straight from the agenda is compared alone.
bool Search::refined_lists_differ(const Alt& a, const Alt& b) const {
    if (a.list == empty_list_ || b.list == empty_list_) return a.list != b.list;
    const auto part = [&](const Alt& alt) {
        const std::uint32_t produced = list_length_[alt.list] - list_length_[alt.base];
        return produced == 0 ? 1u : produced;
    };
    std::uint32_t count = part(a);
    if (count != part(b)) return true;
    for (std::uint32_t x = a.list, y = b.list; count-- > 0; x = tail(x), y = tail(y))
        if (head(x) != head(y)) return true;
    return false;
}

bool Search::refinements_differ(const std::vector<Alt>& believed, const std::vector<Alt>& truthful,
                                const std::vector<Value>& truth, const std::vector<Value>& belief) {
    if (believed.size() != truthful.size()) return true;
    for (std::size_t k = 0; k < believed.size(); ++k)
        if (believed[k].kind != truthful[k].kind || refined_lists_differ(believed[k], truthful[k])) return true;
    for (const auto& alt : believed)
        if (alt.kind == AltKind::action && effects_differ(head(alt.list), truth, belief)) return true;
    return false;
}

template <class StillDiffers>
bool Search::minimal_alignment(const std::vector<Value>& truth, const std::vector<Value>& belief,
                               StillDiffers still_differs, std::vector<ir::InstanceId>& chosen) {
    chosen.clear();
    if (!domain_.channel.exists) return false;
    // Only divergences the comparison can read (DomainIndex::readable): a minimal set holds no
    // other, so leaving them out finds the same set in the same order.
    std::vector<ir::InstanceId>& candidates = candidates_;
    candidates.clear();
    for (std::size_t i = 0; i < truth.size(); ++i)
        if (truth[i] != belief[i] && i < domain_.channel.about_instance.size() && domain_.channel.about_instance[i] &&
            index_.readable(static_cast<ir::InstanceId>(i)))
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
            tick();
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

bool Search::action_alignment(std::uint32_t call, const std::vector<Value>& truth, const std::vector<Value>& belief,
                              std::vector<ir::InstanceId>& chosen) {
    return minimal_alignment(
        truth, belief, [&](const std::vector<Value>& aligned) { return effects_differ(call, truth, aligned); }, chosen);
}

Search::StepRec Search::communication(const std::vector<ir::InstanceId>& chosen, const std::vector<Value>& truth,
                                      std::vector<Value>& belief, std::int64_t truth_like, std::int64_t belief_like) {
    StepRec step;
    step.agent = ir::robot;
    step.kind = StepKind::communicate;
    step.cost = domain_.channel.cost;
    step.payload_begin = static_cast<std::uint32_t>(payloads_.size());
    for (const auto i : chosen) {
        payloads_.emplace_back(i, truth[static_cast<std::size_t>(i)]);
        belief[static_cast<std::size_t>(i)] = truth[static_cast<std::size_t>(i)];
    }
    step.payload_end = static_cast<std::uint32_t>(payloads_.size());
    step.truth = intern_vector(truth, truth_like);
    step.belief = intern_vector(belief, belief_like);
    return step;
}

// ---------------------------------------------------------------------------------------------
// Observation

void Search::situation_assessment(const std::vector<Value>& truth, std::vector<Value>& belief,
                                  const std::vector<std::uint32_t>* only) {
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
        if (location >= 0 && location < static_cast<Value>(role_of_constant_.size()) &&
            role_of_constant_[static_cast<std::size_t>(location)] >= 0)
            location = state[static_cast<std::size_t>(
                domain_.position_instance[role_of_constant_[static_cast<std::size_t>(location)]])];
        return location;
    };
    if (any_refutable_) {
        // X4: both rules read the same belief, the one before this assessment.
        belief_before_ = belief;
        for (std::size_t k = 0; k < observable_.size(); ++k) {
            const auto i = observable_[k];
            if (location_in(truth, i) == here || (refutable_[k] && location_in(belief_before_, i) == here))
                belief[static_cast<std::size_t>(i)] = truth[static_cast<std::size_t>(i)];
        }
        return;
    }
    // Instances observed at a fixed place or with an agent: a copy, no location to evaluate.
    if (only) {
        for (const auto i : *only) {
            const Value at = index_.fixed_location(static_cast<ir::InstanceId>(i));
            if (at == DomainIndex::no_fixed_location) continue;
            const Value where =
                at >= 0 ? at : truth[static_cast<std::size_t>(domain_.position_instance[at == DomainIndex::agent_location(ir::robot) ? ir::robot : ir::human])];
            if (where == here) belief[i] = truth[i];
        }
    } else {
        for (const auto i : index_.observed_at(here)) belief[static_cast<std::size_t>(i)] = truth[static_cast<std::size_t>(i)];
        for (int role : {ir::robot, ir::human})
            if (truth[static_cast<std::size_t>(domain_.position_instance[role])] == here)
                for (const auto i : index_.observed_with(role)) belief[static_cast<std::size_t>(i)] = truth[static_cast<std::size_t>(i)];
    }
    for (const auto i : index_.observed_elsewhere())
        if (location_in(truth, i) == here) belief[static_cast<std::size_t>(i)] = truth[static_cast<std::size_t>(i)];
}

const std::vector<std::uint32_t>* Search::assessment_candidates(const Key& key) {
    // Beyond this many divergences, assessing everything is as cheap.
    if (!vectors_.differences(key.truth, key.belief, domain_.instances.size() / 8 + 16, assess_only_)) return nullptr;
    for (const Write& w : writes_a_) assess_only_.push_back(static_cast<std::uint32_t>(w.instance));
    for (const Write& w : writes_b_) assess_only_.push_back(static_cast<std::uint32_t>(w.instance));
    return &assess_only_;
}

void Search::load_into(std::uint32_t id, std::vector<Value>& buffer, std::int64_t* held) {
    if (*held >= 0 && buffer.size() == vectors_.get(id).size() &&
        vectors_.differences(static_cast<std::uint32_t>(*held), id, buffer.size() / 8 + 16, loaded_changes_)) {
        const auto values = vectors_.get(id);
        for (const auto i : loaded_changes_) buffer[i] = values[i];
    } else {
        vectors_.load(id, buffer);
    }
    *held = id;
}

bool Search::copresent(const std::vector<Value>& truth) const {
    return truth[static_cast<std::size_t>(domain_.position_instance[ir::robot])] ==
           truth[static_cast<std::size_t>(domain_.position_instance[ir::human])];
}

// ---------------------------------------------------------------------------------------------
// States and steps (planning.md §4)

Search::Key Search::decode(std::uint32_t state) const {
    const auto seq = states_.get(state);
    Key key{};
    key.truth = static_cast<std::uint32_t>(seq[0]);
    key.belief = static_cast<std::uint32_t>(seq[1]);
    key.agenda[0] = static_cast<std::uint32_t>(seq[2]);
    key.agenda[1] = static_cast<std::uint32_t>(seq[3]);
    key.turn = static_cast<int>(seq[4]);
    key.inactive[0] = static_cast<int>(seq[5]);
    key.inactive[1] = static_cast<int>(seq[6]);
    key.armed = static_cast<std::uint32_t>(seq[7]);
    return key;
}

std::uint32_t Search::intern_state(const Key& key) {
    const std::int64_t seq[8] = {key.truth, key.belief,      key.agenda[0],   key.agenda[1],
                                 key.turn,  key.inactive[0], key.inactive[1], key.armed};
    const std::uint32_t id = states_.intern(seq, 8);
    if (id >= status_.size()) {
        status_.push_back(Status::fresh);
        depth_.push_back(0);
        result_.push_back(0);
        visited_of_.emplace_back(0, 0);
        above_of_.emplace_back(0, 0);
    }
    return id;
}

void Search::fail_edge(Edge& edge, FailureKind kind, std::string step, std::string message) {
    failures_.push_back(FailureRec{kind, std::move(step), std::move(message)});
    edge.outcome = Outcome::failure;
    edge.target = static_cast<std::uint32_t>(failures_.size() - 1);
}

void Search::finish_both_empty(const Key& key, int actor, Edge& edge) {
    edge.outcome = Outcome::success;
    if (problem_.goal == ir::no_expr) return;
    const char* agent = actor == ir::robot ? "R" : "H";
    try {
        load_vector(key.truth, scratch_a_);
        if (eval_.holds(problem_.goal, scratch_a_.data(), slots_.data(), domain_.agent_constant[ir::robot])) return;
        fail_edge(edge, FailureKind::goal, "",
                  "the agendas are done but the goal `" + problem_.goal_text + "` does not hold");
    } catch (const RuntimeError& e) {
        fail_edge(edge, FailureKind::error, agent, "evaluating the goal: " + e.message);
    }
}

std::int64_t Search::action_cost(std::uint32_t call, const std::vector<Value>& state) {
    const auto [is_action, target] = load_call(call);
    const auto& action = domain_.actions[static_cast<std::size_t>(target)];
    if (action.cost_expr == ir::no_expr) return action.cost;
    const Value cost = eval_.eval(action.cost_expr, state.data(), slots_.data(), domain_.agent_constant[action.agent]);
    if (cost < 0)
        throw RuntimeError{"the cost of `" + call_text(call) + "` is " + std::to_string(cost) + ", below 0"};
    return cost;
}

void Search::check_triggers(const std::vector<Value>& truth, const std::vector<Value>& belief,
                            std::vector<Value>& armed, std::uint32_t agenda[2]) {
    for (int agent : {ir::robot, ir::human}) {
        const auto& triggers = triggers_of_[static_cast<std::size_t>(agent)];
        if (triggers.empty()) continue;
        const std::vector<Value>& view = agent == ir::robot ? truth : belief;
        const ir::ConstId self = domain_.agent_constant[agent];
        std::int32_t fired[64];
        std::vector<std::int32_t> many;
        std::size_t count = 0;
        for (const auto t : triggers) {
            const auto& trigger = domain_.triggers[static_cast<std::size_t>(t)];
            const bool holds = eval_.holds(trigger.condition, view.data(), slots_.data(), self);
            Value& bit = armed[static_cast<std::size_t>(t)];
            if (bit != 0 && holds) {
                bit = 0;
                if (count < 64) fired[count] = t;
                else many.push_back(t);
                ++count;
            } else if (bit == 0 && !holds) {
                bit = 1;
            }
        }
        // The first firing trigger's subtasks end up first: push from the last.
        for (std::size_t k = count; k-- > 0;) {
            const auto t = k < 64 ? fired[k] : many[k - 64];
            agenda[agent] = push_subtasks(domain_.triggers[static_cast<std::size_t>(t)].body, view, self, agenda[agent]);
        }
    }
}

void Search::expand(std::uint32_t state, Expansion& out) {
    out.has_pre_step = false;
    out.pre_failure = -1;
    out.edges_begin = out.edges_end = static_cast<std::uint32_t>(edge_stack_.size());
    const Key key = decode(state);
    if (key.turn == ir::human) human_turn(key, out);
    else robot_turn(key, out);
}

void Search::human_turn(const Key& key, Expansion& out) {
    load_into(key.truth, turn_truth_, &turn_truth_held_);
    load_into(key.belief, turn_belief_, &turn_belief_held_);
    Key current = key;
    const bool other_empty = key.agenda[ir::robot] == empty_list_;
    try {
        refine(ir::human, turn_belief_, key.agenda[ir::human], other_empty, alts_believed_, key.belief);
        if (observed_ && options_.communicate) {  // PlanOptions::communicate: the stepper's counterfactuals
            refine(ir::human, turn_truth_, key.agenda[ir::human], other_empty, alts_truthful_, key.truth);
            if (refinements_differ(alts_believed_, alts_truthful_, turn_truth_, turn_belief_)) {
                const bool found = minimal_alignment(
                    turn_truth_, turn_belief_,
                    [&](const std::vector<Value>& aligned) {
                        refine(ir::human, aligned, key.agenda[ir::human], other_empty, alts_trial_);
                        return refinements_differ(alts_trial_, alts_truthful_, turn_truth_, aligned);
                    },
                    chosen_);
                if (!found) {
                    const Alt& first = alts_believed_.front();
                    failures_.push_back(FailureRec{FailureKind::unresolved,
                                                   first.kind == AltKind::action ? step_text(ir::human, head(first.list))
                                                                                 : std::string("H:WAIT"),
                                                   "the human's relevant belief divergence cannot be communicated: " +
                                                       unresolved_reason(turn_truth_, turn_belief_)});
                    out.pre_failure = static_cast<std::int32_t>(failures_.size() - 1);
                    return;
                }
                out.has_pre_step = true;
                turn_belief_held_ = -1;
                out.pre_step = communication(chosen_, turn_truth_, turn_belief_, key.truth, key.belief);
                turn_belief_held_ = out.pre_step.belief;
                current.belief = out.pre_step.belief;
                current.inactive[ir::robot] = 0;  // a communication is a robot step that is neither WAIT nor IDLE
                refine(ir::human, turn_belief_, key.agenda[ir::human], other_empty, alts_believed_, out.pre_step.belief);
            }
        }
    } catch (const RuntimeError& e) {
        failures_.push_back(FailureRec{FailureKind::error, "H", e.message});
        out.pre_failure = static_cast<std::int32_t>(failures_.size() - 1);
        return;
    } catch (const ActionError& e) {
        failures_.push_back(FailureRec{FailureKind::error, step_text(ir::human, e.call), e.message});
        out.pre_failure = static_cast<std::int32_t>(failures_.size() - 1);
        return;
    }
    // Taking an alternative never refines, so the buffer stays valid; the edges are reserved
    // first so that references into the stack stay valid too.
    edge_stack_.resize(out.edges_begin + alts_believed_.size());
    out.edges_end = static_cast<std::uint32_t>(edge_stack_.size());
    for (std::size_t k = 0; k < alts_believed_.size(); ++k)
        take_human_alternative(current, alts_believed_[k], edge_stack_[out.edges_begin + k]);
}

void Search::take_human_alternative(const Key& key, const Alt& alt, Edge& edge) {
    edge.methods = alt.methods;
    // The buffers are about to change: until finish_step interns them, they hold no stored vector.
    load_into(key.truth, next_truth_, &next_truth_held_);
    load_into(key.belief, next_belief_, &next_belief_held_);
    next_truth_held_ = next_belief_held_ = -1;
    edge.weight = alt.weight;
    StepRec step;
    step.agent = ir::human;
    switch (alt.kind) {
    case AltKind::both_empty:
        finish_both_empty(key, ir::human, edge);
        return;
    case AltKind::error:
        fail_edge(edge, FailureKind::error, "H:" + call_text(head(alt.list)), messages_[static_cast<std::size_t>(alt.error)]);
        return;
    case AltKind::empty:
        step.kind = StepKind::idle;
        step.cost = domain_.idle_cost[ir::human];
        finish_step(key, ir::human, step, true, next_truth_, next_belief_, alt.list, false, edge);
        return;
    case AltKind::no_method:
        step.kind = StepKind::wait;
        step.cost = domain_.wait_cost[ir::human];
        finish_step(key, ir::human, step, true, next_truth_, next_belief_, alt.list, false, edge);
        return;
    case AltKind::action: break;
    }
    const std::uint32_t call = head(alt.list);
    try {
        const auto [is_action, target] = load_call(call);
        const auto& action = domain_.actions[static_cast<std::size_t>(target)];
        const ir::ConstId self = domain_.agent_constant[ir::human];
        if (!eval_.holds(action.pre, next_belief_.data(), slots_.data(), self)) {
            step.kind = StepKind::wait;
            step.cost = domain_.wait_cost[ir::human];
            finish_step(key, ir::human, step, true, next_truth_, next_belief_, alt.list, false, edge);
            return;
        }
        load_call(call);
        if (!eval_.holds(action.pre, next_truth_.data(), slots_.data(), self)) {
            fail_edge(edge, FailureKind::na, step_text(ir::human, call),
                      "`" + call_text(call) + "` is not applicable in the true state");
            return;
        }
        const std::int64_t cost = action_cost(call, next_belief_);  // X6: in the actor's own state
        load_call(call);
        eval_.collect_writes(action, next_belief_.data(), slots_.data(), self, writes_b_);
        load_call(call);
        eval_.collect_writes(action, next_truth_.data(), slots_.data(), self, writes_a_);
        eval_.perform(writes_b_, next_belief_);
        eval_.perform(writes_a_, next_truth_);
        if (observed_) situation_assessment(next_truth_, next_belief_, assessment_candidates(key));
        step.kind = StepKind::action;
        step.call = call;
        step.cost = cost;
        finish_step(key, ir::human, step, false, next_truth_, next_belief_, tail(alt.list), false, edge);
    } catch (const RuntimeError& e) {
        fail_edge(edge, FailureKind::error, step_text(ir::human, call), e.message);
    }
}

void Search::robot_turn(const Key& key, Expansion& out) {
    load_into(key.truth, turn_truth_, &turn_truth_held_);
    try {
        refine(ir::robot, turn_truth_, key.agenda[ir::robot], key.agenda[ir::human] == empty_list_, alts_believed_, key.truth);
    } catch (const RuntimeError& e) {
        failures_.push_back(FailureRec{FailureKind::error, "R", e.message});
        out.pre_failure = static_cast<std::int32_t>(failures_.size() - 1);
        return;
    }
    edge_stack_.resize(out.edges_begin + alts_believed_.size());
    out.edges_end = static_cast<std::uint32_t>(edge_stack_.size());
    for (std::size_t k = 0; k < alts_believed_.size(); ++k)
        take_robot_alternative(key, alts_believed_[k], edge_stack_[out.edges_begin + k]);
}

void Search::take_robot_alternative(const Key& key, const Alt& alt, Edge& edge) {
    edge.methods = alt.methods;
    // The buffers are about to change: until finish_step interns them, they hold no stored vector.
    load_into(key.truth, next_truth_, &next_truth_held_);
    load_into(key.belief, next_belief_, &next_belief_held_);
    next_truth_held_ = next_belief_held_ = -1;
    edge.weight = alt.weight;
    StepRec step;
    step.agent = ir::robot;
    switch (alt.kind) {
    case AltKind::both_empty:
        finish_both_empty(key, ir::robot, edge);
        return;
    case AltKind::error:
        fail_edge(edge, FailureKind::error, "R:" + call_text(head(alt.list)), messages_[static_cast<std::size_t>(alt.error)]);
        return;
    case AltKind::empty:
        step.kind = StepKind::idle;
        step.cost = domain_.idle_cost[ir::robot];
        finish_step(key, ir::robot, step, true, next_truth_, next_belief_, alt.list, false, edge);
        return;
    case AltKind::no_method:
        step.kind = StepKind::wait;
        step.cost = domain_.wait_cost[ir::robot];
        finish_step(key, ir::robot, step, true, next_truth_, next_belief_, alt.list, false, edge);
        return;
    case AltKind::action: break;
    }
    const std::uint32_t call = head(alt.list);
    try {
        bool communicated = false;
        // Effects compared and found equal with the action applicable in both states: writes_a_ and
        // writes_b_ already hold its writes in the truth and in the belief.
        bool differs = false, compared_equal = false;
        if (observed_ && options_.communicate) {
            differs = effects_differ(call, next_truth_, next_belief_);
            compared_equal = !differs && writes_ready_;
        }
        if (differs) {
            const std::vector<Value> truth = next_truth_;
            const bool found = minimal_alignment(
                truth, next_belief_,
                [&](const std::vector<Value>& aligned) { return effects_differ(call, truth, aligned); }, chosen_);
            if (!found) {
                fail_edge(edge, FailureKind::unresolved, step_text(ir::robot, call),
                          "the effects of `" + call_text(call) +
                              "` differ in the human's belief, and no communication can align them: " +
                              unresolved_reason(truth, next_belief_));
                return;
            }
            edge.steps[0] = communication(chosen_, next_truth_, next_belief_, key.truth, key.belief);
            edge.step_count = 1;
            communicated = true;
        }
        const auto [is_action, target] = load_call(call);
        const auto& action = domain_.actions[static_cast<std::size_t>(target)];
        const ir::ConstId self = domain_.agent_constant[ir::robot];
        if (!compared_equal) {
            if (!eval_.holds(action.pre, next_truth_.data(), slots_.data(), self)) {
                step.kind = StepKind::wait;
                step.cost = domain_.wait_cost[ir::robot];
                finish_step(key, ir::robot, step, true, next_truth_, next_belief_, alt.list, communicated, edge);
                return;
            }
            load_call(call);
            if (!eval_.holds(action.pre, next_belief_.data(), slots_.data(), self)) {
                fail_edge(edge, FailureKind::na, step_text(ir::robot, call),
                          "`" + call_text(call) + "` is not applicable in the human's belief");
                return;
            }
        }
        const std::int64_t cost = action_cost(call, next_truth_);  // X6: in the robot's state, the truth
        if (!compared_equal) {
            load_call(call);
            eval_.collect_writes(action, next_truth_.data(), slots_.data(), self, writes_a_);
            // The human's update is computed from its belief before the action.
            load_call(call);
            eval_.collect_writes(action, next_belief_.data(), slots_.data(), self, writes_b_);
        }
        eval_.perform(writes_a_, next_truth_);
        // Co-presence is judged after the action: the human never sees the robot leave.
        if (!observed_ || copresent(next_truth_)) {
            // X1: watching never reveals a hidden instance.
            if (observed_)
                writes_b_.erase(std::remove_if(writes_b_.begin(), writes_b_.end(),
                                               [&](const Write& w) {
                                                   return hidden_instance_[static_cast<std::size_t>(w.instance)] != 0;
                                               }),
                                writes_b_.end());
            eval_.perform(writes_b_, next_belief_);
        }
        if (observed_) situation_assessment(next_truth_, next_belief_, assessment_candidates(key));
        step.kind = StepKind::action;
        step.call = call;
        step.cost = cost;
        finish_step(key, ir::robot, step, false, next_truth_, next_belief_, tail(alt.list), communicated, edge);
    } catch (const RuntimeError& e) {
        edge.step_count = 0;
        fail_edge(edge, FailureKind::error, step_text(ir::robot, call), e.message);
    } catch (const ActionError& e) {
        edge.step_count = 0;
        fail_edge(edge, FailureKind::error, step_text(ir::robot, call), e.message);
    }
}

void Search::finish_step(const Key& key, int actor, StepRec step, bool inactive, std::vector<Value>& truth,
                         std::vector<Value>& belief, std::uint32_t actor_agenda, bool robot_communicated,
                         Edge& edge) {
    Key next = key;
    next.agenda[actor] = actor_agenda;
    step.truth = intern_vector(truth, key.truth);
    step.belief = intern_vector(belief, key.belief);
    if (&truth == &next_truth_) next_truth_held_ = step.truth;
    if (&belief == &next_belief_) next_belief_held_ = step.belief;
    edge.steps[edge.step_count++] = step;
    if (robot_communicated) next.inactive[ir::robot] = 0;
    next.inactive[actor] = inactive ? std::min(next.inactive[actor] + 1, 2) : 0;
    // X2: triggers fire on the rising edge of their condition.
    try {
        if (!domain_.triggers.empty()) {
            load_vector(key.armed, armed_scratch_);
            check_triggers(truth, belief, armed_scratch_, next.agenda);
            next.armed = intern_vector(armed_scratch_);
        }
    } catch (const RuntimeError& e) {
        fail_edge(edge, FailureKind::error, make_step(step).text(), e.message);
        return;
    }
    if (next.inactive[ir::robot] >= 2 && next.inactive[ir::human] >= 2) {
        fail_edge(edge, FailureKind::idl, make_step(step).text(),
                  "both agents are inactive: the robot " + inactivity_reason(ir::robot, next, truth, belief) +
                      "; the human " + inactivity_reason(ir::human, next, truth, belief));
        return;
    }
    next.truth = step.truth;
    next.belief = step.belief;
    next.turn = 1 - actor;
    edge.outcome = Outcome::child;
    edge.target = intern_state(next);
}

// ---------------------------------------------------------------------------------------------
// Chains and the depth-first search (planning.md §6)

std::uint32_t Search::step_link(const StepRec& step, std::uint32_t next) {
    steps_.push_back(step);
    Link link;
    link.kind = Link::Kind::step;
    link.next = next;
    link.ref = static_cast<std::uint32_t>(steps_.size() - 1);
    link.value = Rational(step.cost) + links_[next].value;
    link.solved = links_[next].solved;
    link.first_failure = links_[next].first_failure;
    links_.push_back(link);
    return static_cast<std::uint32_t>(links_.size() - 1);
}

std::uint32_t Search::terminal_link(Link::Kind kind, std::uint32_t ref, bool solved) {
    Link link;
    link.kind = kind;
    link.ref = ref;
    link.solved = solved;
    if (kind == Link::Kind::failure) link.first_failure = static_cast<std::int32_t>(ref);
    links_.push_back(link);
    return static_cast<std::uint32_t>(links_.size() - 1);
}

std::uint32_t Search::edge_chain(const Edge& edge, std::uint32_t rest) {
    for (std::size_t k = edge.step_count; k-- > 0;) rest = step_link(edge.steps[k], rest);
    return rest;
}

std::uint32_t Search::finish_frame(Frame& frame) {
    const Expansion& e = frame.expansion;
    const Head* heads = head_stack_.data() + frame.heads_begin;
    const std::size_t count = head_stack_.size() - frame.heads_begin;
    std::uint32_t head_link = 0;
    if (e.pre_failure >= 0) {
        head_link = terminal_link(Link::Kind::failure, static_cast<std::uint32_t>(e.pre_failure), false);
    } else if (count == 0) {
        failures_.push_back(FailureRec{FailureKind::error, "", "no alternative to refine"});
        head_link = terminal_link(Link::Kind::failure, static_cast<std::uint32_t>(failures_.size() - 1), false);
    } else if (count == 1) {
        head_link = heads[0].link;
    } else {
        const int turn = decode(frame.state).turn;
        ChoiceRec choice;
        choice.kind = turn == ir::robot ? ChoiceKind::robot : ChoiceKind::human;
        for (std::size_t k = 0; k < count; ++k) {
            choice.heads.push_back(heads[k].link);
            choice.methods.push_back(heads[k].methods);
        }
        Link link;
        link.kind = Link::Kind::choice;
        if (choice.kind == ChoiceKind::robot) {
            // The cheapest solved child (ties: the first); with none solved, the cheapest.
            std::int32_t best = -1, cheapest = -1;
            for (std::size_t k = 0; k < count; ++k) {
                const Link& child = links_[heads[k].link];
                if (cheapest < 0 || child.value < links_[heads[cheapest].link].value)
                    cheapest = static_cast<std::int32_t>(k);
                if (child.solved && (best < 0 || child.value < links_[heads[best].link].value))
                    best = static_cast<std::int32_t>(k);
            }
            choice.selected = best;
            link.solved = best >= 0;
            link.value = links_[heads[best >= 0 ? best : cheapest].link].value;
        } else {
            // X5: the weighted mean (with every weight 1, the plain mean).
            Rational sum;
            std::int64_t total = 0;
            link.solved = true;
            for (std::size_t k = 0; k < count; ++k) {
                sum += links_[heads[k].link].value * heads[k].weight;
                if (__builtin_add_overflow(total, heads[k].weight, &total)) throw RationalOverflow{};
                link.solved = link.solved && links_[heads[k].link].solved;
                choice.weights.push_back(heads[k].weight);
            }
            link.value = sum.divided_by(total);
        }
        if (!link.solved) link.first_failure = choice_first_failure(heads, count);
        choices_.push_back(std::move(choice));
        link.ref = static_cast<std::uint32_t>(choices_.size() - 1);
        links_.push_back(link);
        head_link = static_cast<std::uint32_t>(links_.size() - 1);
    }
    if (e.has_pre_step) head_link = step_link(e.pre_step, head_link);
    return head_link;
}

std::uint32_t Search::search_from(std::uint32_t root) {
    auto push = [&](std::uint32_t state) {
        if (options_.max_nodes > 0 && nodes_ >= options_.max_nodes)
            throw LimitReached{"node limit of " + std::to_string(options_.max_nodes) + " reached"};
        ++nodes_;
        if ((nodes_ & 1023) == 0) check_limits();
        Frame frame;
        frame.state = state;
        frame.min_loop = std::numeric_limits<std::uint32_t>::max();
        frame.heads_begin = static_cast<std::uint32_t>(head_stack_.size());
        frame.visited_begin = static_cast<std::uint32_t>(visited_stack_.size());
        expand(state, frame.expansion);
        status_[state] = Status::on_stack;
        depth_[state] = static_cast<std::uint32_t>(frames_.size());
        frames_.push_back(frame);
    };
    // A search may be resumed from other states of the same Search (the stepper does): when a
    // limit interrupts this one, leave no state marked as on the path and no half-built frame.
    const std::size_t edges_base = edge_stack_.size();
    const std::size_t heads_base = head_stack_.size();
    try {
        const std::uint32_t result = search_loop(push, root);
        visited_stack_.clear();
        return result;
    } catch (...) {
        for (const Frame& frame : frames_) status_[frame.state] = Status::fresh;
        frames_.clear();
        edge_stack_.resize(edges_base);
        head_stack_.resize(heads_base);
        visited_stack_.clear();
        throw;
    }
}

template <class Push>
std::uint32_t Search::search_loop(Push& push, std::uint32_t root) {
    push(root);
    std::uint32_t finished = 0;
    while (!frames_.empty()) {
        const std::size_t top = frames_.size() - 1;
        Frame& frame = frames_[top];
        const Expansion& expansion = frame.expansion;
        const std::uint32_t edge_index = expansion.edges_begin + frame.next;
        if (expansion.pre_failure < 0 && edge_index < expansion.edges_end) {
            const Edge& edge = edge_stack_[edge_index];
            if (edge.outcome == Outcome::child) {
                const std::uint32_t child = edge.target;
                if (status_[child] == Status::on_stack) {
                    failures_.push_back(FailureRec{FailureKind::loop,
                                                   edge.step_count ? make_step(edge.steps[edge.step_count - 1]).text() : "",
                                                   "the branch comes back to a state already on its path"});
                    const std::uint32_t leaf =
                        terminal_link(Link::Kind::failure, static_cast<std::uint32_t>(failures_.size() - 1), false);
                    head_stack_.push_back(Head{edge_chain(edge, leaf), true, edge.weight, edge.methods});
                    frame.min_loop = std::min(frame.min_loop, depth_[child]);
                    visited_stack_.push_back(child);
                    ++frame.next;
                } else if ((status_[child] == Status::shared || status_[child] == Status::path_dependent) &&
                           reusable_here(child)) {
                    frame.min_loop = std::min(frame.min_loop, reuse_record(child));
                    head_stack_.push_back(Head{edge_chain(edge, result_[child]), false, edge.weight, edge.methods});
                    ++frame.next;
                } else {
                    push(child);  // invalidates `frame` and `edge`
                }
                continue;
            }
            const std::uint32_t leaf = edge.outcome == Outcome::success
                                           ? terminal_link(Link::Kind::success, 0, true)
                                           : terminal_link(Link::Kind::failure, edge.target, false);
            head_stack_.push_back(Head{edge_chain(edge, leaf), edge.outcome == Outcome::failure, edge.weight, edge.methods});
            ++frame.next;
            continue;
        }
        // Every alternative is evaluated: this state's chain is complete.
        const std::uint32_t result = finish_frame(frame);
        const std::uint32_t state = frame.state;
        const auto depth = static_cast<std::uint32_t>(top);
        const std::uint32_t min_loop = frame.min_loop;
        result_[state] = result;
        // A result that depended on a LOOP to a state above this one is reused only where the
        // same states are above it again (sharing.cpp).
        status_[state] = min_loop < depth ? Status::path_dependent : Status::shared;
        store_record(state, frame.visited_begin, depth);
        head_stack_.resize(frame.heads_begin);
        edge_stack_.resize(expansion.edges_begin);
        frames_.pop_back();
        finished = result;
        if (!frames_.empty()) {
            Frame& parent = frames_.back();
            const Edge& edge = edge_stack_[parent.expansion.edges_begin + parent.next];
            head_stack_.push_back(Head{edge_chain(edge, result), false, edge.weight, edge.methods});
            parent.min_loop = std::min(parent.min_loop, min_loop);
            ++parent.next;
        }
    }
    return finished;
}

// ---------------------------------------------------------------------------------------------
// The public policy

Step Search::make_step(const StepRec& rec) const {
    Step step;
    step.agent = rec.agent == ir::robot ? AgentRole::robot : AgentRole::human;
    step.kind = rec.kind;
    step.cost = rec.cost;
    if (rec.kind == StepKind::action) {
        const auto seq = calls_.get(rec.call);
        const auto& action = domain_.actions[static_cast<std::size_t>(seq[0] >> 1)];
        step.name = action.name;
        for (std::size_t k = 1; k < seq.size(); ++k)
            step.args.push_back(k - 1 < action.params.size() ? domain_.value_text(action.params[k - 1].type, seq[k])
                                                             : std::to_string(seq[k]));
    }
    for (auto p = rec.payload_begin; p < rec.payload_end; ++p)
        step.payload.push_back(InstanceValue{domain_.instances[static_cast<std::size_t>(payloads_[p].first)].text,
                                             domain_.value_text(payloads_[p].first, payloads_[p].second)});
    if (rec.truth != rec.belief) {  // equal ids: equal vectors, no divergence
        const auto truth = vectors_.get(rec.truth);
        const auto belief = vectors_.get(rec.belief);
        for (std::size_t i = 0; i < truth.size(); ++i)
            if (truth[i] != belief[i])
                step.divergences.push_back(Divergence{domain_.instances[i].text,
                                                      domain_.value_text(static_cast<ir::InstanceId>(i), belief[i]),
                                                      domain_.value_text(static_cast<ir::InstanceId>(i), truth[i])});
    }
    return step;
}

Policy Search::build_policy(std::uint32_t root_link, std::uint32_t root_state) {
    Policy policy;
    std::unordered_map<std::uint32_t, std::uint32_t> node_of_link;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pending;  // (chain head, node)
    auto node_for = [&](std::uint32_t head_link) {
        const auto found = node_of_link.find(head_link);
        if (found != node_of_link.end()) return found->second;
        const auto index = static_cast<std::uint32_t>(policy.nodes.size());
        policy.nodes.emplace_back();
        node_of_link.emplace(head_link, index);
        pending.emplace_back(head_link, index);
        return index;
    };
    policy.root = node_for(root_link);
    std::size_t materialised = 0;
    std::size_t built = 0;
    while (!pending.empty()) {
        if (++built % policy_nodes_per_check == 0) check_limits();
        const auto [head_link, index] = pending.back();
        pending.pop_back();
        std::uint32_t l = head_link;
        std::vector<Step> steps;
        while (links_[l].kind == Link::Kind::step) {
            steps.push_back(make_step(steps_[links_[l].ref]));
            materialised += 1 + steps.back().divergences.size() + steps.back().payload.size();
            if (materialised > policy_budget)
                throw LimitReached{"the policy is too large to return (more than " + std::to_string(policy_budget) +
                                   " steps, divergences and payload entries)"};
            l = links_[l].next;
        }
        const Link terminal = links_[l];
        std::vector<std::uint32_t> children;
        std::optional<std::uint32_t> selected;
        std::optional<Failure> failure;
        ChoiceKind kind = ChoiceKind::none;
        if (terminal.kind == Link::Kind::failure) {
            const FailureRec& f = failures_[terminal.ref];
            failure = Failure{f.kind, f.step, f.message};
        } else if (terminal.kind == Link::Kind::choice) {
            const ChoiceRec& choice = choices_[terminal.ref];
            kind = choice.kind;
            for (std::size_t k = 0; k < choice.heads.size(); ++k) {
                const std::uint32_t child = node_for(choice.heads[k]);
                children.push_back(child);
                if (k < choice.weights.size()) policy.nodes[child].weight = static_cast<std::uint64_t>(choice.weights[k]);
                if (k < choice.methods.size() && choice.methods[k] != 0) policy.nodes[child].methods = trail_names(choice.methods[k]);
            }
            if (choice.selected >= 0) selected = static_cast<std::uint32_t>(choice.selected);
        }
        PolicyNode& node = policy.nodes[index];
        node.steps = std::move(steps);
        node.choice = kind;
        node.children = std::move(children);
        node.selected_child = selected;
        node.failure = std::move(failure);
        node.solved = links_[head_link].solved;
        node.value = links_[head_link].value.to_double();
        if (kind != ChoiceKind::none) node.choice_value = terminal.value.to_double();
        if (l < terminal_extra_.size() && terminal_extra_[l].set) {  // the 2023 rules (search_2023.cpp)
            node.metrics = terminal_extra_[l].metrics;
            if (terminal.kind == Link::Kind::success && terminal_extra_[l].diverges) policy.non_rel_div = true;
        }
    }
    const Link& root = links_[root_link];
    policy.cost = root.value.to_double();
    policy.status = root.solved ? PlanStatus::solved : PlanStatus::unsolved;
    if (!root.solved && root.first_failure >= 0) {
        const FailureRec& f = failures_[static_cast<std::size_t>(root.first_failure)];
        policy.failure = Failure{f.kind, f.step, f.message};
    }
    const Key key = decode(root_state);
    const auto truth = vectors_.get(key.truth);
    const auto belief = vectors_.get(key.belief);
    for (std::size_t i = 0; i < truth.size(); ++i)
        if (truth[i] != belief[i])
            policy.initial_divergences.push_back(Divergence{domain_.instances[i].text,
                                                            domain_.value_text(static_cast<ir::InstanceId>(i), belief[i]),
                                                            domain_.value_text(static_cast<ir::InstanceId>(i), truth[i])});
    return policy;
}

Policy Search::run() {
    Policy policy;
    if (const std::string invalid = invalid_2023_options(); !invalid.empty()) {
        policy.failure = Failure{FailureKind::error, "", invalid};
        PolicyNode node;
        node.failure = policy.failure;
        policy.nodes.push_back(std::move(node));
        return policy;
    }
    try {
        std::optional<Failure> initial_error;
        const std::uint32_t root = explore_root(initial_error);
        if (initial_error && initial_error->kind == FailureKind::limit) throw LimitReached{initial_error->message};
        std::uint32_t root_link = 0;
        if (initial_error) {
            failures_.push_back(FailureRec{initial_error->kind, initial_error->step, initial_error->message});
            root_link = terminal_link(Link::Kind::failure, static_cast<std::uint32_t>(failures_.size() - 1), false);
        } else {
            root_link = options_.semantics == Semantics::v2023 ? search_2023(root) : search_from(root);
        }
        policy = build_policy(root_link, root);
        if (options_.semantics == Semantics::v2023) summarise_2023(policy);
    } catch (const LimitReached& stopped) {  // RationalOverflow included
        policy = Policy{};
        policy.status = PlanStatus::limit;
        policy.failure = Failure{FailureKind::limit, "", stopped.what()};
        PolicyNode node;
        node.failure = policy.failure;
        policy.nodes.push_back(std::move(node));
        policy.root = 0;
    }
    policy.stats.nodes = nodes_;
    policy.stats.states = states_.size();
    policy.stats.millis =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started_).count();
    return policy;
}

Policy plan(const ir::Domain& domain, const ir::Problem& problem, const PlanOptions& options,
            const std::vector<HostFunction>& functions, const DomainIndex* index) {
    try {
        Search search(domain, problem, options, functions, index);
        return search.run();
    } catch (const std::bad_alloc&) {
        // The search is gone with its memory, so there is room to say what happened.
        Policy policy;
        policy.status = PlanStatus::limit;
        policy.failure = Failure{FailureKind::limit, "", out_of_memory_message("planning `" + problem.name + "`")};
        PolicyNode node;
        node.failure = policy.failure;
        policy.nodes.push_back(std::move(node));
        return policy;
    }
}

} // namespace hatp::planner
