// Stage 5 of the checker (see checker.hpp): the warnings (unused declarations, locations nobody
// can see, recursion without an action, triggers whose condition cannot become false again,
// robot actions that will need narrating), read from the IR and the symbol tables only.
#include "semantics/checker.hpp"

#include "semantics/components.hpp"

#include <algorithm>
#include <set>

namespace hatp::sema::detail {

void Checker::warnings() {
    warn_unobservable_locations();
    warn_recursion();
    warn_triggers();
    warn_narration();

    // Unused declarations: attributes, actions, tasks, types, enums and extern functions that
    // nothing refers to.
    // Only in a file without errors: a declaration whose uses failed to check is not unused.
    for (std::size_t s = 0; s < index_.symbols.size() && !errors_; ++s) {
        const Symbol& sym = index_.symbols[s];
        bool candidate = sym.kind == SymbolKind::attribute || sym.kind == SymbolKind::action || sym.kind == SymbolKind::task ||
                         sym.kind == SymbolKind::type || sym.kind == SymbolKind::enum_type || sym.kind == SymbolKind::function;
        if (!candidate || symbol_used_[s]) continue;
        // Attributes are used by reading or writing; the position attribute is used by the planner.
        if (sym.kind == SymbolKind::attribute && static_cast<std::size_t>(ir_->position_attribute) < ir_->attributes.size() &&
            ir_->attributes[static_cast<std::size_t>(ir_->position_attribute)].name == sym.name)
            continue;
        report(Severity::warning, code::unused_declaration, fmt::format("{} `{}` is never used", to_string(sym.kind), sym.name), sym.name_span);
    }
}

// The type of an attribute's location, from its IR (slots 0..n-1 are the attribute's
// parameters; quantifier variables appear only inside a quantifier, whose value is a `bool`).
ir::Type Checker::location_type(const ir::Attribute& attribute) const {
    const ir::Expr& e = ir_->exprs[static_cast<std::size_t>(attribute.location)];
    using Op = ir::Expr::Op;
    switch (e.op) {
    case Op::constant: return single(e.constant_type);
    case Op::variable:
        if (static_cast<std::size_t>(e.slot) < attribute.params.size()) return attribute.params[static_cast<std::size_t>(e.slot)].type;
        return {};
    case Op::self: return single(ir::type_agent);
    case Op::read: return ir_->instance_type(static_cast<ir::InstanceId>(e.value));
    case Op::read_indexed: return ir_->attributes[static_cast<std::size_t>(e.value)].type;
    case Op::call: return ir_->functions[static_cast<std::size_t>(e.value)].result;
    case Op::negate:
    case Op::add:
    case Op::sub:
    case Op::mul: return single(ir::type_int);
    default: return single(ir::type_bool);  // not, comparisons, and, or, quantifiers
    }
}

// W0002: an observable attribute is seen by the agents at its location, an inferable one judged
// there (X8.7); a location that is neither a place nor an agent is never anyone's position.
void Checker::warn_unobservable_locations() {
    for (const ir::Attribute& attribute : ir_->attributes) {
        const bool inferable = attribute.observability == ir::Observability::inferable;
        if (attribute.location == ir::no_expr || (attribute.observability != ir::Observability::observable && !inferable)) continue;
        const ir::Type type = location_type(attribute);
        if (type.bases.empty() || type.contains(ir::type_place) || type.contains(ir::type_agent)) continue;
        const ir::Expr& e = ir_->exprs[static_cast<std::size_t>(attribute.location)];
        report(Severity::warning, code::unobservable_location,
               fmt::format("the location of {} attribute `{}` is {}, which can never be an agent's position{}", inferable ? "inferable" : "observable",
                           attribute.name, a_type(type), inferable ? "" : ": no one will ever see it"),
               Span{e.source_begin, e.source_end});
    }
}

// A task that can expand into itself before any action is reached. The graph's nodes are ground
// task calls (task + argument values, arguments taken from the caller when they are its
// parameters, all values of the parameter's type when unknown), so recursion over distinct
// constants (`prepare(box1)` → `prepare(box2)` → …) is not reported.
void Checker::warn_recursion() {
    const auto& tasks = ir_->tasks;
    auto may_vanish = [&](const ir::Task& t) {
        return t.done != ir::no_expr || std::any_of(t.methods.begin(), t.methods.end(), [](auto& m) { return m.body.empty(); });
    };
    // First without arguments: t -> u when a method of t can reach u before any action. A ground
    // cycle (task and arguments) lies inside one strongly connected component of this graph, so
    // only the tasks of cyclic components are explored with their arguments, and only along
    // calls that stay in the component.
    std::vector<std::vector<std::int32_t>> calls(tasks.size());
    for (std::size_t t = 0; t < tasks.size(); ++t)
        for (const auto& m : tasks[t].methods)
            for (const auto& st : m.body) {
                if (st.is_action) break;
                calls[t].push_back(st.target);
                if (!may_vanish(tasks[static_cast<std::size_t>(st.target)])) break;
            }
    const Components components = strongly_connected_components(calls);
    auto component_of = [&](std::int32_t task) { return components.of[static_cast<std::size_t>(task)]; };

    // A ground node is a task with argument values, interned as [task, args…].
    using Ground = std::vector<ir::Value>;
    struct GroundHash {
        std::size_t operator()(const Ground& g) const {
            std::size_t h = 1469598103934665603ull;
            for (const ir::Value v : g) h = (h ^ static_cast<std::size_t>(v)) * 1099511628211ull;
            return h;
        }
    };
    std::unordered_map<Ground, std::int32_t, GroundHash> ids;
    std::vector<Ground> nodes;
    constexpr std::size_t max_nodes = 100000;
    constexpr std::size_t max_tuples = 256;
    // Argument tuples generated in all: past this the lint stops (it may then miss a warning,
    // never invent one), so that a small file of wide tasks cannot take minutes.
    constexpr std::size_t max_work = 500'000;
    std::size_t work = 0;
    auto intern = [&](Ground g) -> std::int32_t {
        auto [it, fresh] = ids.emplace(g, static_cast<std::int32_t>(nodes.size()));
        if (fresh) nodes.push_back(std::move(g));
        return it->second;
    };
    // Every combination of the options (at most max_tuples), each prefixed with the task.
    auto tuples = [&](std::int32_t task, const std::vector<std::vector<ir::Value>>& options) {
        std::vector<Ground> out{{task}};
        for (const auto& opts : options) {
            std::vector<Ground> next;
            for (const auto& prefix : out) {
                for (auto v : opts) {
                    if (next.size() >= max_tuples) break;
                    auto t = prefix;
                    t.push_back(v);
                    next.push_back(std::move(t));
                }
                if (next.size() >= max_tuples) break;
            }
            out = std::move(next);
        }
        work += out.size();
        return out;
    };
    // The methods of a task that may apply to given arguments. A guard that pins a parameter to
    // a constant (a conjunct `b == b3` of its top-level `and`, or the whole guard) makes
    // partial_eval 0 for every other value, so those methods are looked up by the argument's
    // value instead of evaluated for every ground call: a task with one method per constant,
    // called with each constant (boxes-chain), costs N, not N², evaluations.
    struct MethodIndex {
        std::vector<std::size_t> unpinned;
        std::vector<std::unordered_map<ir::Value, std::vector<std::size_t>>> pinned;  // per slot: value -> methods
    };
    std::unordered_map<std::int32_t, MethodIndex> method_indexes;
    auto pin_of = [&](ir::ExprId guard, std::size_t slots) -> std::optional<std::pair<std::size_t, ir::Value>> {
        const ir::Expr& g = ir_->exprs[static_cast<std::size_t>(guard)];
        const std::int32_t conjuncts = g.op == ir::Expr::Op::logical_and ? g.child_count : 1;
        for (std::int32_t k = 0; k < conjuncts; ++k) {
            const ir::Expr& c = g.op == ir::Expr::Op::logical_and
                                    ? ir_->exprs[static_cast<std::size_t>(ir_->expr_children[static_cast<std::size_t>(g.first_child + k)])]
                                    : g;
            if (c.op != ir::Expr::Op::eq) continue;
            const ir::Expr& a = ir_->exprs[static_cast<std::size_t>(ir_->expr_children[static_cast<std::size_t>(c.first_child)])];
            const ir::Expr& b = ir_->exprs[static_cast<std::size_t>(ir_->expr_children[static_cast<std::size_t>(c.first_child + 1)])];
            const ir::Expr* variable = a.op == ir::Expr::Op::variable ? &a : b.op == ir::Expr::Op::variable ? &b : nullptr;
            const ir::Expr* constant = a.op == ir::Expr::Op::constant ? &a : b.op == ir::Expr::Op::constant ? &b : nullptr;
            if (variable && constant && static_cast<std::size_t>(variable->slot) < slots)
                return std::make_pair(static_cast<std::size_t>(variable->slot), constant->value);
        }
        return std::nullopt;
    };
    auto method_index = [&](std::int32_t task) -> const MethodIndex& {
        auto [it, fresh] = method_indexes.try_emplace(task);
        if (fresh) {
            const ir::Task& t = tasks[static_cast<std::size_t>(task)];
            it->second.pinned.resize(t.params.size());
            for (std::size_t m = 0; m < t.methods.size(); ++m) {
                const auto pin = t.methods[m].guard == ir::no_expr ? std::nullopt : pin_of(t.methods[m].guard, t.params.size());
                if (pin) it->second.pinned[pin->first][pin->second].push_back(m);
                else it->second.unpinned.push_back(m);
            }
        }
        return it->second;
    };
    auto successors = [&](std::int32_t node) {
        std::vector<std::int32_t> out;
        const Ground ground = nodes[static_cast<std::size_t>(node)];
        const std::int32_t task = static_cast<std::int32_t>(ground[0]);
        const std::vector<ir::Value> args(ground.begin() + 1, ground.end());
        const ir::Task& caller = tasks[static_cast<std::size_t>(task)];
        const MethodIndex& index = method_index(task);
        std::vector<std::size_t> candidates = index.unpinned;
        for (std::size_t slot = 0; slot < index.pinned.size() && slot < args.size(); ++slot)
            if (auto pinned = index.pinned[slot].find(args[slot]); pinned != index.pinned[slot].end())
                candidates.insert(candidates.end(), pinned->second.begin(), pinned->second.end());
        std::sort(candidates.begin(), candidates.end());  // in the methods' order, as written
        for (const std::size_t method : candidates) {
            const ir::Method& m = caller.methods[method];
            if (m.guard != ir::no_expr) {
                auto holds = partial_eval(m.guard, args, ir_->agent_constant[caller.agent]);
                if (holds && *holds == 0) continue;  // this method never applies to these arguments
            }
            for (const auto& st : m.body) {
                if (st.is_action) break;
                const ir::Task& callee = tasks[static_cast<std::size_t>(st.target)];
                if (component_of(st.target) == component_of(task) && work <= max_work) {
                    std::vector<std::vector<ir::Value>> options;
                    for (std::size_t k = 0; k < st.args.size(); ++k) {
                        const ir::Expr& e = ir_->exprs[static_cast<std::size_t>(st.args[k])];
                        if (e.op == ir::Expr::Op::constant) options.push_back({e.value});
                        else if (e.op == ir::Expr::Op::variable && static_cast<std::size_t>(e.slot) < args.size())
                            options.push_back({args[static_cast<std::size_t>(e.slot)]});
                        else {
                            const auto& dom = k < callee.params.size() ? callee.params[k].domain : std::vector<ir::ConstId>{};
                            options.push_back(dom.empty() ? std::vector<ir::Value>{0} : std::vector<ir::Value>(dom.begin(), dom.end()));
                        }
                    }
                    for (auto& t : tuples(st.target, options))
                        if (nodes.size() < max_nodes) out.push_back(intern(std::move(t)));
                }
                if (!may_vanish(callee)) break;
            }
        }
        return out;
    };
    std::vector<std::int32_t> roots;
    for (std::size_t t = 0; t < tasks.size() && work <= max_work; ++t) {
        if (!components.cyclic[static_cast<std::size_t>(component_of(static_cast<std::int32_t>(t)))]) continue;
        std::vector<std::vector<ir::Value>> options;
        for (const auto& p : tasks[t].params)
            options.push_back(p.domain.empty() ? std::vector<ir::Value>{0} : std::vector<ir::Value>(p.domain.begin(), p.domain.end()));
        for (auto& tuple : tuples(static_cast<std::int32_t>(t), options)) roots.push_back(intern(std::move(tuple)));
    }
    std::vector<std::uint8_t> colour;  // 0 new, 1 on the path, 2 done
    std::set<std::int32_t> reported;
    for (auto root : roots) {
        colour.resize(nodes.size(), 0);
        if (colour[static_cast<std::size_t>(root)]) continue;
        struct Frame {
            std::int32_t node;
            std::vector<std::int32_t> next;
            std::size_t pos = 0;
        };
        std::vector<Frame> stack;
        colour[static_cast<std::size_t>(root)] = 1;
        stack.push_back({root, successors(root)});
        while (!stack.empty()) {
            Frame& f = stack.back();
            if (f.pos >= f.next.size()) {
                colour[static_cast<std::size_t>(f.node)] = 2;
                stack.pop_back();
                continue;
            }
            std::int32_t n = f.next[f.pos++];
            colour.resize(nodes.size(), 0);
            if (colour[static_cast<std::size_t>(n)] == 1) {
                const auto task = static_cast<std::int32_t>(nodes[static_cast<std::size_t>(n)][0]);
                if (reported.insert(task).second) {
                    const ir::Task& t = tasks[static_cast<std::size_t>(task)];
                    report(Severity::warning, code::recursion_without_action,
                           fmt::format("task `{}` can expand into itself before any action is reached: refinement may not terminate", t.name),
                           Span{t.source_begin, t.source_end});
                }
                continue;
            }
            if (colour[static_cast<std::size_t>(n)] == 2) continue;
            colour[static_cast<std::size_t>(n)] = 1;
            auto next = successors(n);
            stack.push_back({n, std::move(next)});
        }
    }
}

// X2: a trigger fires once each time its condition becomes true, so the trap is a condition
// that, once true, can never become false again: it then fires at most once, however often the
// situation would seem to call for it again. Seen statically when no action of either agent
// writes an attribute the condition reads, or when the condition is a bare `bool` attribute
// (or its negation) that every action only ever sets to the value making the condition true.
void Checker::warn_triggers() {
    // Per attribute: written at all, and the constant values written (-1: a non-constant value,
    // a `+=`/`-=`, or several different values).
    std::vector<bool> written(ir_->attributes.size(), false);
    std::vector<ir::Value> only_value(ir_->attributes.size(), -2);  // -2: none yet
    for (const auto& action : ir_->actions) {
        std::vector<std::int32_t> effects(action.effects.begin(), action.effects.end());
        while (!effects.empty()) {
            const ir::Effect& e = ir_->effects[static_cast<std::size_t>(effects.back())];
            effects.pop_back();
            if (e.kind == ir::Effect::Kind::if_else || e.kind == ir::Effect::Kind::forall) {
                effects.insert(effects.end(), e.then_effects.begin(), e.then_effects.end());
                effects.insert(effects.end(), e.else_effects.begin(), e.else_effects.end());
                continue;
            }
            const auto a = static_cast<std::size_t>(e.attribute);
            written[a] = true;
            const ir::Expr* value = e.value == ir::no_expr ? nullptr : &ir_->exprs[static_cast<std::size_t>(e.value)];
            const ir::Value v = e.kind == ir::Effect::Kind::assign && value && value->op == ir::Expr::Op::constant ? value->value : -1;
            only_value[a] = only_value[a] == -2 || only_value[a] == v ? v : -1;
        }
    }
    for (const ir::Trigger& t : ir_->triggers) {
        if (t.condition == ir::no_expr) continue;
        std::set<ir::AttrId> read;
        std::vector<ir::ExprId> work{t.condition};
        while (!work.empty()) {
            ir::ExprId id = work.back();
            work.pop_back();
            if (id == ir::no_expr) continue;
            const ir::Expr& e = ir_->exprs[static_cast<std::size_t>(id)];
            if (e.op == ir::Expr::Op::read) read.insert(ir_->instances[static_cast<std::size_t>(e.value)].attribute);
            if (e.op == ir::Expr::Op::read_indexed) read.insert(static_cast<ir::AttrId>(e.value));
            for (std::int32_t c = 0; c < e.child_count; ++c) work.push_back(ir_->expr_children[static_cast<std::size_t>(e.first_child + c)]);
        }
        if (read.empty()) continue;  // a constant condition: nothing to say beyond the obvious
        std::string why;
        const bool none_written = std::none_of(read.begin(), read.end(), [&](ir::AttrId a) { return written[static_cast<std::size_t>(a)]; });
        if (none_written) {
            why = "no action changes what it reads";
        } else {
            // `a` or `not a` for a bool attribute only ever set to the value that makes it true.
            const ir::Expr* cond = &ir_->exprs[static_cast<std::size_t>(t.condition)];
            bool wanted = true;
            if (cond->op == ir::Expr::Op::logical_not) {
                wanted = false;
                cond = &ir_->exprs[static_cast<std::size_t>(ir_->expr_children[static_cast<std::size_t>(cond->first_child)])];
            }
            if (cond->op == ir::Expr::Op::read) {
                const auto a = static_cast<std::size_t>(ir_->instances[static_cast<std::size_t>(cond->value)].attribute);
                if (ir_->attributes[a].type.is_bool() && only_value[a] == (wanted ? 1 : 0))
                    why = fmt::format("every action sets `{}` to {} only", ir_->attributes[a].name, wanted ? "true" : "false");
            }
        }
        if (!why.empty())
            report(Severity::warning, code::trigger_forever,
                   fmt::format("the condition of trigger `{}` can never become false again once true ({}): it fires at most once", t.name, why),
                   Span{t.source_begin, t.source_end});
    }
}

// W0008: the trap of a robot that has to narrate its own moves. A robot action's precondition
// is checked in the human's belief too (planning.md §4, §5): when it reads something the human
// cannot see by situation assessment (`inferable` or `hidden`), that a robot action changes,
// the human's belief of it goes stale whenever the robot changes it unseen — `hidden` always
// (X1), `inferable` when the robot does it away from the human or just before leaving it
// (co-presence is judged after each action) — and the robot must then tell the human before it
// acts. Only a change made by *another* robot action counts (an action that reads what it
// writes itself is usually done once). Reported once per robot action, at the first such read.
void Checker::warn_narration() {
    const std::size_t count = ir_->attributes.size();
    // Per attribute: the robot actions that write it (up to two are enough to know).
    std::vector<std::vector<std::size_t>> robot_writers(count);
    for (std::size_t index = 0; index < ir_->actions.size(); ++index) {
        const auto& action = ir_->actions[index];
        if (action.agent != ir::robot) continue;
        std::vector<std::int32_t> effects(action.effects.begin(), action.effects.end());
        while (!effects.empty()) {
            const ir::Effect& e = ir_->effects[static_cast<std::size_t>(effects.back())];
            effects.pop_back();
            effects.insert(effects.end(), e.then_effects.begin(), e.then_effects.end());
            effects.insert(effects.end(), e.else_effects.begin(), e.else_effects.end());
            if (e.kind == ir::Effect::Kind::if_else || e.kind == ir::Effect::Kind::forall) continue;
            auto& writers = robot_writers[static_cast<std::size_t>(e.attribute)];
            if (writers.size() < 2 && std::find(writers.begin(), writers.end(), index) == writers.end())
                writers.push_back(index);
        }
    }
    // A domain without a position attribute (an error reported elsewhere, E0405) has no
    // co-presence: the robot never moves away.
    const auto position = static_cast<std::size_t>(ir_->position_attribute);
    const bool robot_moves = ir_->position_attribute >= 0 && position < count &&
                             ir_->attributes[position].observability == ir::Observability::position &&
                             !robot_writers[position].empty();
    for (std::size_t index = 0; index < ir_->actions.size(); ++index) {
        const auto& action = ir_->actions[index];
        if (action.agent != ir::robot || action.pre == ir::no_expr) continue;
        std::vector<ir::ExprId> work{action.pre};
        while (!work.empty()) {
            const ir::Expr& e = ir_->exprs[static_cast<std::size_t>(work.back())];
            work.pop_back();
            ir::AttrId read = -1;
            if (e.op == ir::Expr::Op::read) read = ir_->instances[static_cast<std::size_t>(e.value)].attribute;
            if (e.op == ir::Expr::Op::read_indexed) read = static_cast<ir::AttrId>(e.value);
            const auto changed_elsewhere = [&](ir::AttrId a) {
                const auto& writers = robot_writers[static_cast<std::size_t>(a)];
                return std::any_of(writers.begin(), writers.end(), [&](std::size_t w) { return w != index; });
            };
            if (read >= 0 && changed_elsewhere(read)) {
                const ir::Attribute& attribute = ir_->attributes[static_cast<std::size_t>(read)];
                const bool hidden = attribute.observability == ir::Observability::hidden;
                const bool inferable = attribute.observability == ir::Observability::inferable;
                if (hidden || (inferable && robot_moves)) {
                    const std::string& name = attribute.name;
                    std::string message = fmt::format(
                        "robot action `{0}` needs `{1}` in its precondition, which the human {2}; after the robot changes `{1}` unseen, "
                        "it will have to tell the human (a communication, or UNRESOLVED without a channel) before each `{0}`",
                        action.name, name,
                        hidden ? "never learns by watching (it is `hidden`)"
                               : "cannot see (it is `inferable`): it learns it only by watching the robot change it, "
                                 "and it does not see what the robot does away from it or just before leaving "
                                 "(co-presence is judged after each action)");
                    auto& d = report(Severity::warning, code::robot_must_narrate, std::move(message), Span{e.source_begin, e.source_end});
                    d.notes.push_back(
                        {hidden ? fmt::format("to avoid it: if the human can see `{}`, make it `observable at …`; otherwise keep it out "
                                              "of the robot's preconditions",
                                              name)
                                : fmt::format("to avoid it: make `{}` `observable at …` where it can be seen, or keep it out of the "
                                              "robot's preconditions",
                                              name),
                         std::nullopt});
                    break;
                }
            }
            for (std::int32_t c = 0; c < e.child_count; ++c)
                work.push_back(ir_->expr_children[static_cast<std::size_t>(e.first_child + c)]);
        }
    }
}

} // namespace hatp::sema::detail
