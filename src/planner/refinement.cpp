#include "planner/refinement.hpp"

#include "common/errors.hpp"

#include <algorithm>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace hatp::planner {

using ir::Value;

namespace {

// A refinement that expands more tasks than this on one path ends in ERROR (planning.md §3.5).
constexpr std::uint32_t max_expansions = 10000;
// Beyond this, a single refinement is cut short as a LIMIT: it keeps a pathological domain from
// running for ever when no limit was given.
constexpr std::uint64_t max_refinement_alternatives = 1'000'000;

} // namespace

Refiner::Refiner(SearchContext& context)
    : ctx_(context),
      domain_(context.domain),
      eval_(context.eval),
      space_(context.space),
      slots_(context.slots),
      guards_(context.domain),
      method_trails_(context.workspace ? std::move(context.workspace->trails) : InternerStorage{}),
      expansion_keys_(context.workspace ? std::move(context.workspace->bodies) : InternerStorage{}),
      expansions_(SearchWorkspace::take(context.workspace, &SearchWorkspace::body_lists)) {
    method_trails_.intern(nullptr, 0);  // id 0: no method
}

void Refiner::clear() {
    constexpr std::size_t table = SearchWorkspace::max_kept_table, bytes = SearchWorkspace::max_kept_bytes;
    guards_.clear();
    method_trails_.clear(table, bytes);
    method_trails_.intern(nullptr, 0);  // id 0: no method
    messages_.clear();
    expansion_keys_.clear(table, bytes);
    if (expansions_.capacity() * sizeof(std::uint32_t) > bytes) std::vector<std::uint32_t>().swap(expansions_);
    expansions_.clear();
}

ListId Refiner::push_subtasks(const std::vector<ir::Subtask>& body, const std::vector<Value>& state, ir::ConstId self,
                              ListId rest) {
    // Evaluate every argument first (left to right), then build the list from its end.
    std::vector<CallId>& calls = subtask_calls_;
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
        calls[s] = space_.intern_call(sub.is_action, sub.target, values, sub.args.size());
    }
    ListId list = rest;
    for (std::size_t s = body.size(); s-- > 0;) list = space_.cons(calls[s], list);
    return list;
}

void Refiner::refine(int agent, const std::vector<Value>& state, ListId agenda, bool other_empty, std::vector<Alt>& out,
                     std::int64_t state_id) {
    out.clear();
    ancestors_.clear();
    refine_stack_.clear();
    refine_stack_.push_back(RefineFrame{agenda, -1, 0, -1, agenda, 1, 0});
    const ir::ConstId self = domain_.agent_constant[agent];
    const ListId empty_list = space_.empty_list();
    while (!refine_stack_.empty()) {
        RefineFrame frame = refine_stack_.back();
        refine_stack_.pop_back();
        if (frame.error >= 0) {
            out.push_back(Alt{AltKind::error, frame.list, frame.error, frame.base, frame.weight, frame.methods});
            continue;
        }
        for (;;) {
            ctx_.limits.tick();
            if (frame.list == empty_list) {
                out.push_back(Alt{other_empty ? AltKind::both_empty : AltKind::empty, frame.list, -1, frame.base, frame.weight, frame.methods});
                break;
            }
            // Leave the expansions the list has used up.
            while (frame.ancestry >= 0 &&
                   space_.length(frame.list) <= ancestors_[static_cast<std::size_t>(frame.ancestry)].region_end)
                frame.ancestry = ancestors_[static_cast<std::size_t>(frame.ancestry)].parent;
            const CallId call = space_.head(frame.list);
            try {
                const auto [is_action, target] = ctx_.load_call(call);
                if (is_action) {
                    const auto& action = domain_.actions[static_cast<std::size_t>(target)];
                    if (action.done != ir::no_expr && eval_.holds(action.done, state.data(), slots_.data(), self)) {
                        if (frame.base == frame.list) frame.base = space_.tail(frame.list);
                        frame.list = space_.tail(frame.list);
                        continue;
                    }
                    out.push_back(Alt{AltKind::action, frame.list, -1, frame.base, frame.weight, frame.methods});
                    break;
                }
                const auto& task = domain_.tasks[static_cast<std::size_t>(target)];
                if (task.done != ir::no_expr && eval_.holds(task.done, state.data(), slots_.data(), self)) {
                    if (frame.base == frame.list) frame.base = space_.tail(frame.list);
                    frame.list = space_.tail(frame.list);
                    continue;
                }
                for (std::int32_t a = frame.ancestry; a >= 0; a = ancestors_[static_cast<std::size_t>(a)].parent)
                    if (ancestors_[static_cast<std::size_t>(a)].call == call)
                        throw RuntimeError{"task `" + space_.call_text(call) +
                                           "` is expanded again before any action (recursion)"};
                if (frame.expansions >= max_expansions)
                    throw RuntimeError{"refinement expands more than " + std::to_string(max_expansions) +
                                       " tasks before reaching an action (at `" + space_.call_text(call) + "`)"};
                const ListId rest = space_.tail(frame.list);
                method_frames_.clear();
                // The methods a parameter test does not rule out (DomainIndex), else all of them.
                // Or, for a task with many methods, those whose guard may hold (GuardCache).
                const auto args = space_.call(call);
                std::span<const std::uint32_t> order;
                const std::vector<std::uint8_t>* known = nullptr;
                if (ctx_.index.candidate_methods(target, args.data() + 1, args.size() - 1, method_order_)) {
                    order = method_order_;
                } else {
                    GuardCache::Selection selection{nullptr, nullptr};
                    if (state_id >= 0)
                        selection = guards_.select(call.value, target, static_cast<std::uint32_t>(state_id), space_.vectors(),
                                                   [&](std::uint32_t m) {
                                                       ctx_.load_call(call);
                                                       return eval_.holds(task.methods[m].guard, state.data(), slots_.data(), self);
                                                   });
                    if (selection.methods) {
                        order = *selection.methods;
                        known = selection.known;
                    } else {
                        // Every method, in declaration order.
                        for (std::size_t m = every_method_.size(); m < task.methods.size(); ++m)
                            every_method_.push_back(static_cast<std::uint32_t>(m));
                        order = std::span<const std::uint32_t>(every_method_.data(), task.methods.size());
                    }
                }
                for (const auto m : order) {
                    const auto& method = task.methods[m];
                    const bool known_to_hold = known && (*known)[m] == GuardCache::holds;
                    ctx_.load_call(call);
                    std::int64_t weight = frame.weight;
                    if (method.weight != 1 && __builtin_mul_overflow(frame.weight, method.weight, &weight))
                        throw LimitReached{"the product of the method weights along a refinement exceeds 64 bits"};
                    try {
                        if (!known_to_hold && !eval_.holds(method.guard, state.data(), slots_.data(), self)) continue;
                        const MethodExpansion expansion = expand(frame.methods, target, m, call, agent, state, self, rest);
                        // A task taken from the agenda itself: its expansion ends where the agenda goes on.
                        RefineFrame next{rest, frame.ancestry, frame.expansions + 1, -1,
                                         frame.base == frame.list ? rest : frame.base, weight, expansion.trail};
                        if (!method.body.empty()) {
                            next.list = expansion.list;
                            ancestors_.push_back(Ancestor{call, space_.length(rest), frame.ancestry});
                            next.ancestry = static_cast<std::int32_t>(ancestors_.size() - 1);
                        }
                        method_frames_.push_back(next);
                    } catch (const RuntimeError& e) {
                        messages_.push_back(e.message);
                        method_frames_.push_back(RefineFrame{frame.list, -1, 0, static_cast<std::int32_t>(messages_.size() - 1),
                                                             frame.base, frame.weight, frame.methods});
                    }
                }
                if (method_frames_.empty()) {
                    out.push_back(Alt{AltKind::no_method, frame.list, -1, frame.base, frame.weight, frame.methods});
                    break;
                }
                // One applicable method (the usual case): go on with it at once, as popping it next would.
                if (method_frames_.size() == 1 && method_frames_[0].error < 0) {
                    frame = method_frames_[0];
                    continue;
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

Refiner::MethodExpansion Refiner::expand(std::uint32_t trail, std::int32_t task, std::uint32_t method, CallId call, int agent,
                                   const std::vector<Value>& state, ir::ConstId self, ListId rest) {
    const auto& body = domain_.tasks[static_cast<std::size_t>(task)].methods[method].body;
    const std::int64_t key[4] = {trail, call.value, static_cast<std::int64_t>(method) * 2 + agent, rest.value};
    const std::size_t at = 2 * static_cast<std::size_t>(expansion_keys_.intern(key, 4));
    if (at >= expansions_.size()) {
        expansions_.resize(at + 2, no_list);
        expansions_[at] = extend_trail(trail, task, method);
    }
    MethodExpansion out{expansions_[at], rest};
    if (body.empty()) return out;
    if (expansions_[at + 1] != no_list) {
        out.list = ListId{expansions_[at + 1]};
        return out;
    }
    out.list = push_subtasks(body, state, self, rest);  // may throw: no list is kept then
    // The same call, method, agent and rest always give the same list when the body reads no state.
    if (ctx_.index.body_reads_no_state(task, method)) expansions_[at + 1] = out.list.value;
    return out;
}

std::uint32_t Refiner::extend_trail(std::uint32_t trail, std::int32_t task, std::size_t method) {
    const std::int64_t cell[3] = {trail, task, static_cast<std::int64_t>(method)};
    return method_trails_.intern(cell, 3);
}

std::vector<std::string> Refiner::trail_names(std::uint32_t trail) const {
    std::vector<std::string> names;
    for (std::uint32_t t = trail; t != 0;) {
        const auto cell = method_trails_.get(t);
        const auto& task = domain_.tasks[static_cast<std::size_t>(cell[1])];
        names.push_back(task.name + "." + task.methods[static_cast<std::size_t>(cell[2])].name);
        t = static_cast<std::uint32_t>(cell[0]);
    }
    std::reverse(names.begin(), names.end());  // outermost first
    return names;
}

// Only called when a branch ends in IDL, so it may refine again (into its own buffer).
std::string Refiner::inactivity_reason(int agent, const StateKey& key, const std::vector<Value>& truth,
                                       const std::vector<Value>& belief) {
    const std::vector<Value>& view = agent == ir::robot ? truth : belief;
    const char* whose = agent == ir::robot ? "the true state" : "its belief";
    std::vector<Alt> alts;
    try {
        refine(agent, view, key.agenda[agent], false, alts);
    } catch (const RuntimeError& e) {
        return "cannot refine its agenda (" + e.message + ")";
    }
    std::string reasons;
    std::size_t shown = 0;
    for (const Alt& alt : alts) {
        std::string reason;
        switch (alt.kind) {
        case AltKind::empty:
        case AltKind::both_empty: reason = "has nothing left to do"; break;
        case AltKind::error: reason = "meets an error (" + message(alt.error) + ")"; break;
        case AltKind::no_method: {
            const CallId call = space_.head(alt.list);
            const std::int32_t target = ctx_.load_call(call).second;
            const auto& task = domain_.tasks[static_cast<std::size_t>(target)];
            std::string guards;
            for (const auto& method : task.methods) guards += (guards.empty() ? "`" : ", `") + method.name + "`";
            reason = "waits for task `" + space_.call_text(call) + "`, which has no applicable method" +
                     (guards.empty() ? std::string() : " in " + std::string(whose) + " (guards of " + guards + " false)");
            break;
        }
        case AltKind::action: {
            const CallId call = space_.head(alt.list);
            reason = "waits for `" + space_.call_text(call) + "`, whose precondition is false in " + whose;
            break;
        }
        }
        if (reasons.find(reason) != std::string::npos) continue;
        if (++shown > 3) {
            reasons += ", …";
            break;
        }
        reasons += (reasons.empty() ? "" : ", or ") + reason;
    }
    return reasons.empty() ? "has no alternative" : reasons;
}

} // namespace hatp::planner
