// Stage 3 of the checker (see checker.hpp): extern functions, attributes, actions, tasks and
// triggers, checked and lowered to IR. An action or a task both agents share is checked once,
// emitting the first agent's IR; the second agent's is a copy of that stretch of the IR pools
// (copy_pools), with its subtask calls resolved to its own actions and tasks.
#include "semantics/checker.hpp"

#include "parser/expr_text.hpp"

#include "semantics/limits.hpp"

#include <fmt/ranges.h>

#include <algorithm>
#include <limits>
#include <set>

namespace hatp::sema::detail {

namespace {

// `name(p: type, …) by a, b` as written: the hover text of an action or a task.
std::string written_signature(const syntax::Name& name, const std::vector<syntax::Param>& params, const std::vector<syntax::Name>& agents) {
    std::vector<std::string> written_params, written_agents;
    for (const auto& p : params)
        written_params.push_back(fmt::format("{}: {}", p.name.text, p.type.alternatives.empty() ? "?" : p.type.alternatives[0].text));
    for (const auto& a : agents) written_agents.push_back(a.text);
    return fmt::format("{}({}) by{}{}", name.text, fmt::join(written_params, ", "), agents.empty() ? "" : " ", fmt::join(written_agents, ", "));
}

} // namespace

void Checker::lower_attributes() {
    std::vector<AttributeInfo*> ordered;
    for (auto& [_, a] : attributes_) ordered.push_back(&a);
    std::sort(ordered.begin(), ordered.end(), [](auto* a, auto* b) { return a->decl->name.span.begin < b->decl->name.span.begin; });
    const syntax::AttributeDecl* position = nullptr;
    // The sizes first: every attribute's instance count (saturated: 16 parameters over 16
    // constants do not wrap around) and their total, so that a domain past the total limit is
    // refused before a single instance is built (E0601, reported once, where the total crosses).
    std::vector<ir::Attribute> resolved;
    std::vector<std::uint64_t> counts;
    std::uint64_t total = 0;
    bool too_many_in_all = false;
    for (auto* info : ordered) {
        const auto& decl = *info->decl;
        ir::Attribute attr;
        attr.name = decl.name.text;
        Scope scope;
        attr.params = resolve_params(decl.params, "attribute", scope, false);
        attr.type = resolve_type(decl.type, true);
        attr.observability = static_cast<ir::Observability>(decl.observability);
        attr.refutable = decl.refutable;  // X4 (the grammar allows it after `observable` only)
        std::uint64_t product = 1;
        for (auto& p : attr.params) product = limits::saturating_product(product, p.domain.size());  // 0 when a type failed
        if (product > limits::max_instances) {
            // Say where the number comes from: one factor per parameter, its type's size.
            std::vector<std::size_t> factors;
            for (auto& p : attr.params) factors.push_back(p.domain.size());
            error(code::parameter_type_not_allowed,
                  fmt::format("attribute `{}` would have {} {}; at most {} are supported", attr.name, fmt::join(factors, " × "),
                              product == std::numeric_limits<std::uint64_t>::max() ? "instances (more than 18446744073709551615)"
                                                                                   : fmt::format("= {} instances", product),
                              limits::max_instances),
                  decl.name.span);
            product = 0;
            info->refused = true;
        } else if (!too_many_in_all && total + product > limits::max_instances) {
            error(code::too_many_instances,
                  fmt::format("attribute `{}` brings the domain to {} attribute instances; at most {} are supported in all", attr.name,
                              total + product, limits::max_instances),
                  decl.name.span);
            too_many_in_all = true;
        }
        total += product;
        resolved.push_back(std::move(attr));
        counts.push_back(product);
    }
    // Types and instances, so that locations and defaults may read any attribute.
    for (std::size_t a = 0; a < ordered.size(); ++a) {
        AttributeInfo* info = ordered[a];
        const auto& decl = *info->decl;
        ir::Attribute attr = std::move(resolved[a]);
        attr.first_instance = static_cast<ir::InstanceId>(ir_->instances.size());
        if (too_many_in_all) info->refused = true;
        const std::int64_t count = info->refused ? 0 : static_cast<std::int64_t>(counts[a]);
        attr.instance_count = static_cast<std::int32_t>(count);
        // Each parameter's table from constant id to position in its domain, as long as its
        // largest id needs (ids beyond it are outside the type); none for a refused attribute.
        for (auto& p : attr.params) {
            std::vector<std::int32_t> pos;
            if (!info->refused) {
                std::size_t size = 0;
                for (const auto c : p.domain) size = std::max(size, static_cast<std::size_t>(c) + 1);
                pos.assign(size, -1);
                for (std::size_t k = 0; k < p.domain.size(); ++k) pos[static_cast<std::size_t>(p.domain[k])] = static_cast<std::int32_t>(k);
            }
            attr.domain_position.push_back(std::move(pos));
        }
        info->id = static_cast<ir::AttrId>(ir_->attributes.size());
        // Instances: first parameter most significant.
        for (std::int64_t n = 0; n < count; ++n) {
            ir::Instance inst;
            inst.attribute = info->id;
            std::int64_t rest = n;
            inst.args.resize(attr.params.size());
            for (std::size_t k = attr.params.size(); k-- > 0;) {
                auto size = static_cast<std::int64_t>(attr.params[k].domain.size());
                inst.args[k] = attr.params[k].domain[static_cast<std::size_t>(rest % size)];
                rest /= size;
            }
            inst.text = attr.name;
            if (!inst.args.empty()) {
                inst.text += "(";
                for (std::size_t k = 0; k < inst.args.size(); ++k) {
                    if (k) inst.text += ',';
                    inst.text += ir_->constants[static_cast<std::size_t>(inst.args[k])].name;
                }
                inst.text += ")";
            }
            ir_->instances.push_back(std::move(inst));
        }
        std::vector<std::string> params;
        for (const auto& p : attr.params) params.push_back(fmt::format("{}: {}", p.name, type_text(p.type)));
        static const char* obs[] = {"observable", "observable position", "inferable", "hidden"};
        index_.symbols[static_cast<std::size_t>(info->symbol)].detail =
            fmt::format("attribute {}{} : {} {}{}", attr.name, decl.has_parens ? fmt::format("({})", fmt::join(params, ", ")) : std::string(),
                        type_text(attr.type), obs[static_cast<int>(decl.observability)], decl.refutable ? " refutable" : "");
        if (decl.location) index_.symbols[static_cast<std::size_t>(info->symbol)].location_span = decl.location->span;
        if (decl.observability == syntax::Observability::position) {
            if (position) {
                auto& d = error(code::second_position_attribute,
                                fmt::format("a second position attribute `{}`: exactly one attribute is `observable position`", attr.name),
                                decl.observability_span);
                d.notes.push_back({"the position attribute is declared here", position->name.span});
            } else {
                position = &decl;
                ir_->position_attribute = info->id;
                bool right = attr.params.size() == 1 && attr.params[0].type.bases == std::vector<ir::BaseTypeId>{ir::type_agent} &&
                             attr.type.bases == std::vector<ir::BaseTypeId>{ir::type_place};
                if (!right) error(code::position_signature, "the position attribute must have the signature `(a: agent) : place`", decl.name.span);
            }
        }
        ir_->attributes.push_back(std::move(attr));
    }
    if (!position) error(code::no_position_attribute, "no position attribute: declare one as `attribute at(a: agent) : place observable position;`", Span{});
    else if (have_agents_ && !errors_) {
        const ir::Attribute& pos = ir_->attributes[static_cast<std::size_t>(ir_->position_attribute)];
        for (int r = 0; r < 2; ++r)
            ir_->position_instance[r] = pos.first_instance + pos.domain_position[0][static_cast<std::size_t>(ir_->agent_constant[r])];
    }
    // Locations and defaults.
    for (auto* info : ordered) {
        const auto& decl = *info->decl;
        ir::Attribute& attr = ir_->attributes[static_cast<std::size_t>(info->id)];
        if (decl.location) {
            Scope scope;
            scope.self_context = "an attribute's location";
            for (std::size_t k = 0; k < decl.params.size(); ++k)
                scope.variables.push_back({decl.params[k].name.text, static_cast<std::int32_t>(k), attr.params[k].type, -1});
            scope.next_slot = scope.max_slot = static_cast<std::int32_t>(decl.params.size());
            Typed loc = compile_expr(*decl.location, scope);
            // An observable or inferable attribute's location that can never be an agent's
            // position is a lint (W0002, check_lints.cpp), from the IR recorded here.
            const bool seen_at = decl.observability == syntax::Observability::observable ||
                                 decl.observability == syntax::Observability::inferable;
            if (!loc.type.bases.empty() && !seen_at && !loc.type.contains(ir::type_place) && !loc.type.contains(ir::type_agent))
                error(code::type_mismatch, fmt::format("a location must be a `place` or an `agent`, found `{}`", type_text(loc.type)),
                      decl.location->span);
            if (!loc.type.bases.empty()) attr.location = loc.id;  // well typed (else already reported)
            if (decl.observability == syntax::Observability::observable)
                for (std::int32_t n = 0; n < attr.instance_count; ++n)
                    ir_->instances[static_cast<std::size_t>(attr.first_instance + n)].location = loc.id;
        }
    }
}

void Checker::lower_functions() {
    std::vector<const FunctionInfo*> ordered(functions_.size());
    for (const auto& [_, f] : functions_) ordered[static_cast<std::size_t>(f.index)] = &f;
    for (const FunctionInfo* f : ordered) {
        ir::ExternFunction fn;
        fn.name = f->decl->name.text;
        Scope scope;
        fn.params = resolve_params(f->decl->params, "extern function", scope, true);
        fn.result = resolve_type(f->decl->result, true);
        std::vector<std::string> params;
        for (const auto& p : fn.params) params.push_back(fmt::format("{}: {}", p.name, type_text(p.type)));
        index_.symbols[static_cast<std::size_t>(f->symbol)].detail =
            fmt::format("extern function {}({}) : {}", fn.name, fmt::join(params, ", "), type_text(fn.result));
        ir_->functions.push_back(std::move(fn));
    }
}

void Checker::lower_actions() {
    std::vector<ActionInfo*> ordered;
    for (auto& [_, a] : actions_) ordered.push_back(&a);
    std::sort(ordered.begin(), ordered.end(), [](auto* a, auto* b) { return a->decl->name.span.begin < b->decl->name.span.begin; });
    for (auto* info : ordered) {
        const auto& decl = *info->decl;
        std::vector<int> roles = resolve_agents(decl.agents);
        auto twice = [&](std::size_t n, const char* clause, Span second) {
            if (n > 1) error(code::clause_twice, fmt::format("`{}` is given twice in action `{}`", clause, decl.name.text), second);
        };
        if (decl.pre.size() > 1) twice(decl.pre.size(), "pre", decl.pre[1].span);
        if (decl.done.size() > 1) twice(decl.done.size(), "done", decl.done[1].span);
        if (decl.cost.size() > 1) twice(decl.cost.size(), "cost", decl.cost[1].span);
        if (decl.effects.size() > 1) twice(decl.effects.size(), "effect", decl.effect_spans[1]);
        std::int64_t cost = decl.cost.empty() ? 1 : decl.cost[0].value;
        if (cost < 0) {
            error(code::negative_cost, fmt::format("a cost must be 0 or more, found {}", cost), decl.cost[0].span);
            cost = 0;
        }
        index_.symbols[static_cast<std::size_t>(info->symbol)].detail =
            fmt::format("action {}{}", written_signature(decl.name, decl.params, decl.agents),
                        decl.cost_expression ? fmt::format(", cost {}", syntax::expr_text(*decl.cost_expression)) : std::string());  // X6
        if (!roles.empty()) lower_action_declaration(*info, roles, cost);  // else no agent of it is declared: reported above
    }
}

// Checked once, emitting the first role's IR; the other role's is a copy.
void Checker::lower_action_declaration(ActionInfo& info, const std::vector<int>& roles, std::int64_t cost) {
    const syntax::ActionDecl& decl = *info.decl;
    const PoolMark begin = pool_mark();
    ir::Action checked;
    checked.name = decl.name.text;
    checked.cost = cost;
    Scope scope;
    scope.self_role = roles.front();
    checked.params = resolve_params(decl.params, "action", scope, false);
    if (!decl.pre.empty()) checked.pre = expect_bool(decl.pre[0], scope, "a precondition").id;
    if (!decl.done.empty()) checked.done = expect_bool(decl.done[0], scope, "a `done` condition").id;
    for (const auto& block : decl.effects) {
        auto ids = compile_effects(block, scope);
        checked.effects.insert(checked.effects.end(), ids.begin(), ids.end());
    }
    if (decl.cost_expression) checked.cost_expr = lower_cost_expression(*decl.cost_expression, scope);
    checked.slot_count = scope.max_slot;
    const PoolMark end = pool_mark();
    for (std::size_t k = 0; k < roles.size(); ++k) {
        const PoolShift shift = k == 0 ? PoolShift{} : copy_pools(begin, end);
        ir::Action action = checked;
        action.agent = roles[k];
        action.pre = shift.expr(checked.pre);
        action.done = shift.expr(checked.done);
        for (auto& e : action.effects) e = shift.effect(e);
        action.cost_expr = shift.expr(checked.cost_expr);
        info.index[roles[k]] = static_cast<std::int32_t>(ir_->actions.size());
        ir_->actions.push_back(std::move(action));
    }
}

PoolShift Checker::copy_pools(const PoolMark& from, const PoolMark& to) {
    const PoolShift shift{static_cast<std::int32_t>(ir_->exprs.size() - from.exprs),
                          static_cast<std::int32_t>(ir_->effects.size() - from.effects)};
    const auto child_shift = static_cast<std::int32_t>(ir_->expr_children.size() - from.children);
    const auto domain_shift = static_cast<std::int32_t>(ir_->domains.size() - from.domains);
    for (std::size_t d = from.domains; d < to.domains; ++d) {
        std::vector<ir::ConstId> domain = ir_->domains[d];
        ir_->domains.push_back(std::move(domain));
    }
    for (std::size_t c = from.children; c < to.children; ++c) ir_->expr_children.push_back(shift.expr(ir_->expr_children[c]));
    for (std::size_t x = from.exprs; x < to.exprs; ++x) {
        ir::Expr e = ir_->exprs[x];
        e.first_child += child_shift;
        if (e.op == ir::Expr::Op::exists || e.op == ir::Expr::Op::forall) e.quantifier_domain += domain_shift;
        ir_->exprs.push_back(e);
    }
    for (std::size_t f = from.effects; f < to.effects; ++f) {
        ir::Effect e = ir_->effects[f];
        for (auto& a : e.args) a = shift.expr(a);
        e.value = shift.expr(e.value);
        e.condition = shift.expr(e.condition);
        for (auto& t : e.then_effects) t = shift.effect(t);
        for (auto& t : e.else_effects) t = shift.effect(t);
        if (e.kind == ir::Effect::Kind::forall) e.quantifier_domain += domain_shift;
        ir_->effects.push_back(std::move(e));
    }
    return shift;
}

std::optional<ir::Subtask> Checker::lower_call(const CheckedCall& call, int role, const PoolShift& shift) {
    const auto& target = call.target[role];
    if (!target) return std::nullopt;
    ir::Subtask st;
    st.is_action = target->is_action;
    st.target = target->index;
    for (const auto arg : call.args) st.args.push_back(shift.expr(arg));
    return st;
}

void Checker::lower_tasks() {
    // Number every (task, agent) first so that bodies can refer to tasks declared later.
    std::vector<std::pair<const std::pair<std::string, int>*, TaskInfo*>> ordered;
    for (auto& [key, info] : tasks_) ordered.push_back({&key, &info});
    std::sort(ordered.begin(), ordered.end(), [](auto& a, auto& b) {
        if (a.second->decl->name.span.begin != b.second->decl->name.span.begin)
            return a.second->decl->name.span.begin < b.second->decl->name.span.begin;
        return a.first->second < b.first->second;
    });
    for (auto& [key, info] : ordered) {
        task_index_[*key] = static_cast<std::int32_t>(ir_->tasks.size());
        ir::Task t;
        t.name = key->first;
        t.agent = key->second;
        ir_->tasks.push_back(std::move(t));
    }
    // Parameters first (a body may call a task declared further down), resolved once per
    // declaration; the scope they make is the one its body is checked in.
    struct Parameters {
        Scope scope;
        std::vector<ir::Param> params;
    };
    std::map<const syntax::TaskDecl*, Parameters> parameters;
    for (auto& [key, info] : ordered) {
        auto [resolved, fresh] = parameters.try_emplace(info->decl);
        if (fresh) resolved->second.params = resolve_params(info->decl->params, "task", resolved->second.scope, false);
        ir::Task& t = ir_->tasks[static_cast<std::size_t>(task_index_[*key])];
        t.params = resolved->second.params;
        t.source_begin = info->decl->name.span.begin;
        t.source_end = info->decl->name.span.end;
    }
    for (const TaskInfo& declared : task_decls_) {
        const syntax::TaskDecl* task = declared.decl;
        std::vector<int> roles = resolve_agents(task->agents);
        std::vector<std::string> method_list;
        for (const auto& m : task->methods) method_list.push_back(m.name.text);
        index_.symbols[static_cast<std::size_t>(declared.symbol)].detail =
            fmt::format("task {}, methods:{}{}", written_signature(task->name, task->params, task->agents), method_list.empty() ? "" : " ",
                        fmt::join(method_list, " "));
        if (task->methods.empty())
            error(code::task_without_method,
                  fmt::format("task `{}` has no method: give it at least one `method NAME {{ ... }}` (an empty body `{{ }}` means nothing to do)",
                              task->name.text),
                  task->name.span);
        if (task->done.size() > 1)
            error(code::clause_twice, fmt::format("`done` is given twice in task `{}`", task->name.text), task->done[1].span);
        std::set<std::string> method_names;
        for (auto& m : task->methods) {
            if (!method_names.insert(m.name.text).second)
                error(code::duplicate_declaration, fmt::format("duplicate method `{}` in task `{}`", m.name.text, task->name.text), m.name.span);
            add_symbol(SymbolKind::method, m.name, m.span,
                       fmt::format("method {}{} of task {}", m.name.text, m.weight ? fmt::format(" weight {}", m.weight->value) : std::string(),
                                   task->name.text),
                       m.doc);
            symbol_used_.back() = true;
        }
        // The agents this declaration is lowered for (not one whose task of this name is an
        // earlier declaration: a duplicate, reported when collected).
        roles.erase(std::remove_if(roles.begin(), roles.end(), [&](int role) {
                        auto it = tasks_.find({task->name.text, role});
                        return it == tasks_.end() || it->second.decl != task;
                    }),
                    roles.end());
        if (!roles.empty()) lower_task_declaration(*task, roles, parameters.at(task).scope);
    }
}

// Checked once, emitting the first role's IR, each subtask call resolved for every role; then
// lowered per agent, the second role's IR a copy of the first's.
void Checker::lower_task_declaration(const syntax::TaskDecl& task, const std::vector<int>& roles, Scope scope) {
    struct CheckedMethod {
        ir::ExprId guard = ir::no_expr;
        std::int64_t weight = 1;
        std::vector<CheckedCall> body;
    };
    const PoolMark begin = pool_mark();
    scope.self_role = roles.front();
    ir::ExprId done = ir::no_expr;
    if (!task.done.empty()) done = expect_bool(task.done[0], scope, "a `done` condition").id;
    std::vector<CheckedMethod> methods;
    for (const auto& m : task.methods) {
        CheckedMethod method;
        method.weight = method_weight(m);
        if (m.guard) method.guard = expect_bool(*m.guard, scope, "a method guard").id;
        for (const auto& call : m.body) method.body.push_back(check_call(call, roles, scope, "this method"));
        methods.push_back(std::move(method));
    }
    const PoolMark end = pool_mark();
    for (std::size_t k = 0; k < roles.size(); ++k) {
        const PoolShift shift = k == 0 ? PoolShift{} : copy_pools(begin, end);
        ir::Task& target = ir_->tasks[static_cast<std::size_t>(task_index_.at({task.name.text, roles[k]}))];
        target.done = shift.expr(done);
        for (std::size_t n = 0; n < methods.size(); ++n) {
            ir::Method method;
            method.name = task.methods[n].name.text;
            method.weight = methods[n].weight;
            method.guard = shift.expr(methods[n].guard);
            for (const auto& call : methods[n].body)
                if (auto st = lower_call(call, roles[k], shift)) method.body.push_back(std::move(*st));
            target.methods.push_back(std::move(method));
        }
        target.slot_count = scope.max_slot;
    }
}

void Checker::lower_triggers() {
    for (const auto& decl : module_.decls) {
        const auto* trig = std::get_if<syntax::TriggerDecl>(&decl.body);
        if (!trig) continue;
        int role = resolve_agent(trig->agent);
        Scope scope;
        scope.self_role = role < 0 ? ir::robot : role;
        ir::Trigger t;
        t.name = trig->name.text;
        t.source_begin = trig->name.span.begin;
        t.source_end = trig->name.span.end;
        t.agent = role < 0 ? ir::robot : role;
        t.condition = expect_bool(trig->condition, scope, "a trigger condition").id;
        for (const auto& call : trig->body)
            if (role >= 0)
                if (auto st = compile_subtask(call, role, scope, "this trigger")) t.body.push_back(std::move(*st));
        t.slot_count = scope.max_slot;
        ir_->triggers.push_back(std::move(t));
    }
}

} // namespace hatp::sema::detail
