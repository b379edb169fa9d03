// Stage 5 of the checker (see checker.hpp): the warnings (unused declarations, recursion without
// an action, triggers that can fire forever), read from the IR and the symbol tables.
#include "semantics/checker.hpp"

#include "semantics/components.hpp"

#include <algorithm>
#include <set>

namespace hatp::sema::detail {

void Checker::warnings() {
    warn_recursion();
    warn_triggers();

    // Unused declarations: attributes, actions, tasks, types, enums and extern functions that
    // nothing refers to.
    // Only in a file without errors: a declaration whose uses failed to check is not unused.
    for (std::size_t s = 0; s < index_.symbols.size() && !errors_; ++s) {
        const Symbol& sym = index_.symbols[s];
        bool candidate = sym.kind == SymbolKind::attribute || sym.kind == SymbolKind::action || sym.kind == SymbolKind::task ||
                         sym.kind == SymbolKind::type || sym.kind == SymbolKind::enum_type || sym.kind == SymbolKind::function;
        if (!candidate || symbol_used_[s]) continue;
        // Attributes are used by reading or writing; the position attribute is used by the planner.
        if (sym.kind == SymbolKind::attribute && attributes_.count(sym.name) &&
            attributes_[sym.name].decl->observability == syntax::Observability::position)
            continue;
        report(Severity::warning, "W0001", std::string(to_string(sym.kind)) + " `" + sym.name + "` is never used", sym.name_span);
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
    auto successors = [&](std::int32_t node) {
        std::vector<std::int32_t> out;
        const Ground ground = nodes[static_cast<std::size_t>(node)];
        const std::int32_t task = static_cast<std::int32_t>(ground[0]);
        const std::vector<ir::Value> args(ground.begin() + 1, ground.end());
        const ir::Task& caller = tasks[static_cast<std::size_t>(task)];
        for (const auto& m : caller.methods) {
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
                    auto it = tasks_.find({t.name, t.agent});
                    if (it != tasks_.end())
                        report(Severity::warning, "W0003", "task `" + t.name + "` can expand into itself before any action is reached: refinement may not terminate",
                               it->second.decl->name.span);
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

// A trigger fires after every step while its condition holds; warn when nothing it can lead
// to writes anything its condition reads.
void Checker::warn_triggers() {
    // What each action writes, and what each task can lead to writing through any method at
    // any depth, computed once for all triggers: per component of the task-call graph, in an
    // order where every component comes after those it calls. Attribute sets are bit sets.
    const auto& tasks = ir_->tasks;
    const std::size_t words = (ir_->attributes.size() + 63) / 64;
    using Bits = std::vector<std::uint64_t>;
    auto set_bit = [](Bits& bits, ir::AttrId a) { bits[static_cast<std::size_t>(a) / 64] |= std::uint64_t{1} << (a % 64); };
    auto has_bit = [](const Bits& bits, ir::AttrId a) { return (bits[static_cast<std::size_t>(a) / 64] >> (a % 64)) & 1; };
    auto merge = [](Bits& into, const Bits& from) {
        for (std::size_t w = 0; w < into.size(); ++w) into[w] |= from[w];
    };
    std::vector<Bits> action_writes(ir_->actions.size(), Bits(words, 0));
    for (std::size_t a = 0; a < ir_->actions.size(); ++a) {
        std::vector<std::int32_t> effects(ir_->actions[a].effects.begin(), ir_->actions[a].effects.end());
        while (!effects.empty()) {
            const ir::Effect& e = ir_->effects[static_cast<std::size_t>(effects.back())];
            effects.pop_back();
            if (e.kind == ir::Effect::Kind::if_else || e.kind == ir::Effect::Kind::forall) {
                effects.insert(effects.end(), e.then_effects.begin(), e.then_effects.end());
                effects.insert(effects.end(), e.else_effects.begin(), e.else_effects.end());
            } else {
                set_bit(action_writes[a], e.attribute);
            }
        }
    }
    std::vector<std::vector<std::int32_t>> calls(tasks.size());
    for (std::size_t t = 0; t < tasks.size(); ++t)
        for (const auto& m : tasks[t].methods)
            for (const auto& st : m.body)
                if (!st.is_action) calls[t].push_back(st.target);
    const Components components = strongly_connected_components(calls);
    std::vector<std::vector<std::int32_t>> members(static_cast<std::size_t>(components.count));
    for (std::size_t t = 0; t < tasks.size(); ++t) members[static_cast<std::size_t>(components.of[t])].push_back(static_cast<std::int32_t>(t));
    std::vector<Bits> component_writes(static_cast<std::size_t>(components.count), Bits(words, 0));
    for (std::size_t c = 0; c < members.size(); ++c) {
        Bits& writes = component_writes[c];
        for (const std::int32_t t : members[c])
            for (const auto& m : tasks[static_cast<std::size_t>(t)].methods)
                for (const auto& st : m.body) {
                    if (st.is_action) merge(writes, action_writes[static_cast<std::size_t>(st.target)]);
                    else if (static_cast<std::size_t>(components.of[static_cast<std::size_t>(st.target)]) != c)
                        merge(writes, component_writes[static_cast<std::size_t>(components.of[static_cast<std::size_t>(st.target)])]);
                }
    }

    std::size_t k = 0;
    for (const auto& decl : module_.decls) {
        const auto* trig = std::get_if<syntax::TriggerDecl>(&decl.body);
        if (!trig) continue;
        const ir::Trigger& t = ir_->triggers[k++];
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
        Bits written(words, 0);
        for (const auto& st : t.body)
            merge(written, st.is_action ? action_writes[static_cast<std::size_t>(st.target)]
                                        : component_writes[static_cast<std::size_t>(components.of[static_cast<std::size_t>(st.target)])]);
        bool can_stop = std::any_of(read.begin(), read.end(), [&](ir::AttrId a) { return has_bit(written, a) != 0; });
        if (!can_stop)
            report(Severity::warning, "W0004", "trigger `" + trig->name.text + "` can fire forever: nothing it does changes what its condition reads",
                   trig->name.span);
    }
}

} // namespace hatp::sema::detail
