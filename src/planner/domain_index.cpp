#include "planner/domain_index.hpp"

#include <algorithm>
#include <map>

namespace hatp::planner {

using ir::Expr;
using ir::Value;

namespace {

// `p == c` or `c == p` for a parameter slot p (< params) and a constant c.
bool parameter_test(const ir::Domain& domain, ir::ExprId id, std::size_t params, std::int32_t& param, Value& value) {
    const Expr& e = domain.exprs[static_cast<std::size_t>(id)];
    if (e.op == Expr::Op::logical_and && e.child_count > 0)  // the first operand of a chain decides first
        return parameter_test(domain, domain.expr_children[static_cast<std::size_t>(e.first_child)], params, param, value);
    if (e.op != Expr::Op::eq || e.child_count != 2) return false;
    const Expr& a = domain.exprs[static_cast<std::size_t>(domain.expr_children[static_cast<std::size_t>(e.first_child)])];
    const Expr& b = domain.exprs[static_cast<std::size_t>(domain.expr_children[static_cast<std::size_t>(e.first_child + 1)])];
    const Expr* variable = a.op == Expr::Op::variable ? &a : b.op == Expr::Op::variable ? &b : nullptr;
    const Expr* constant = a.op == Expr::Op::constant ? &a : b.op == Expr::Op::constant ? &b : nullptr;
    if (!variable || !constant || variable->slot < 0 || static_cast<std::size_t>(variable->slot) >= params) return false;
    param = variable->slot;
    value = constant->value;
    return true;
}

} // namespace

namespace {

// Whether evaluating `id` never reads the state (no attribute read, no extern function).
bool reads_no_state(const ir::Domain& domain, ir::ExprId id) {
    const Expr& e = domain.exprs[static_cast<std::size_t>(id)];
    if (e.op == Expr::Op::read || e.op == Expr::Op::read_indexed || e.op == Expr::Op::call) return false;
    for (std::int32_t k = 0; k < e.child_count; ++k)
        if (!reads_no_state(domain, domain.expr_children[static_cast<std::size_t>(e.first_child + k)])) return false;
    return true;
}

} // namespace

DomainIndex::DomainIndex(const ir::Domain& domain) : program_(domain) {
    // ---- method bodies whose arguments read no state
    pure_bodies_.resize(domain.tasks.size());
    for (std::size_t t = 0; t < domain.tasks.size(); ++t)
        for (const auto& method : domain.tasks[t].methods) {
            bool pure = true;
            for (const auto& subtask : method.body)
                for (const auto arg : subtask.args) pure = pure && reads_no_state(domain, arg);
            pure_bodies_[t].push_back(pure ? 1 : 0);
        }

    // ---- situation assessment
    at_place_.resize(domain.constants.size());
    with_agent_.resize(2);
    fixed_location_.assign(domain.instances.size(), no_fixed_location);
    for (std::size_t i = 0; i < domain.instances.size(); ++i) {
        const auto& instance = domain.instances[i];
        const auto& attribute = domain.attributes[static_cast<std::size_t>(instance.attribute)];
        const bool observable = attribute.observability == ir::Observability::position ||
                                (attribute.observability == ir::Observability::observable && instance.location != ir::no_expr);
        if (!observable) continue;
        const auto id = static_cast<ir::InstanceId>(i);
        if (instance.location == ir::no_expr) {
            elsewhere_.push_back(id);
            continue;
        }
        const Expr& location = domain.exprs[static_cast<std::size_t>(instance.location)];
        if (location.op != Expr::Op::constant || location.value < 0 ||
            static_cast<std::size_t>(location.value) >= domain.constants.size()) {
            elsewhere_.push_back(id);
            continue;
        }
        const int role = domain.role_of_constant(static_cast<ir::ConstId>(location.value));
        if (role >= 0) with_agent_[static_cast<std::size_t>(role)].push_back(id);
        else at_place_[static_cast<std::size_t>(location.value)].push_back(id);
        fixed_location_[i] = role >= 0 ? agent_location(role) : location.value;
    }

    // ---- observation rules and triggers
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
        hidden_.push_back(attribute.observability == ir::Observability::hidden ? 1 : 0);
    }
    for (std::size_t t = 0; t < domain.triggers.size(); ++t)
        triggers_of_[static_cast<std::size_t>(domain.triggers[t].agent)].push_back(static_cast<std::int32_t>(t));

    // ---- method selection
    selection_.resize(domain.tasks.size());
    for (std::size_t t = 0; t < domain.tasks.size(); ++t) {
        const auto& task = domain.tasks[t];
        std::vector<std::int32_t> param_of(task.methods.size(), -1);
        std::vector<Value> value_of(task.methods.size(), 0);
        std::map<std::int32_t, std::size_t> tests_on;
        for (std::size_t m = 0; m < task.methods.size(); ++m) {
            if (task.methods[m].guard == ir::no_expr) continue;
            if (parameter_test(domain, task.methods[m].guard, task.params.size(), param_of[m], value_of[m]))
                ++tests_on[param_of[m]];
        }
        // Index on the parameter most methods test, when that saves trying several of them.
        std::int32_t best = -1;
        std::size_t most = 0;
        for (const auto& [param, count] : tests_on)
            if (count > most) best = param, most = count;
        if (most < 4) continue;
        MethodSelection& selection = selection_[t];
        selection.param = best;
        for (std::size_t m = 0; m < task.methods.size(); ++m) {
            if (param_of[m] == best) selection.by_value[value_of[m]].push_back(static_cast<std::uint32_t>(m));
            else selection.always.push_back(static_cast<std::uint32_t>(m));
        }
    }

    // ---- readable instances: every attribute an expression of a task or an action reads
    std::vector<std::uint8_t> attribute_read(domain.attributes.size(), 0);
    std::vector<ir::ExprId> pending;
    auto expression = [&](ir::ExprId id) {
        if (id != ir::no_expr) pending.push_back(id);
    };
    std::vector<std::int32_t> effects;
    for (const auto& action : domain.actions) {
        expression(action.pre);
        expression(action.done);
        expression(action.cost_expr);  // X6: the comparison of an action's effects compares its cost too
        effects.insert(effects.end(), action.effects.begin(), action.effects.end());
    }
    while (!effects.empty()) {
        const ir::Effect& effect = domain.effects[static_cast<std::size_t>(effects.back())];
        effects.pop_back();
        attribute_read[static_cast<std::size_t>(effect.attribute)] = 1;  // `+=` reads its target
        for (const auto arg : effect.args) expression(arg);
        expression(effect.value);
        expression(effect.condition);
        effects.insert(effects.end(), effect.then_effects.begin(), effect.then_effects.end());
        effects.insert(effects.end(), effect.else_effects.begin(), effect.else_effects.end());
    }
    for (const auto& task : domain.tasks) {
        expression(task.done);
        for (const auto& method : task.methods) {
            expression(method.guard);
            for (const auto& sub : method.body)
                for (const auto arg : sub.args) expression(arg);
        }
    }
    while (!pending.empty()) {
        const Expr& e = domain.exprs[static_cast<std::size_t>(pending.back())];
        pending.pop_back();
        if (e.op == Expr::Op::read)
            attribute_read[static_cast<std::size_t>(domain.instances[static_cast<std::size_t>(e.value)].attribute)] = 1;
        else if (e.op == Expr::Op::read_indexed)
            attribute_read[static_cast<std::size_t>(e.value)] = 1;
        for (std::int32_t k = 0; k < e.child_count; ++k)
            pending.push_back(domain.expr_children[static_cast<std::size_t>(e.first_child + k)]);
    }
    readable_.resize(domain.instances.size());
    for (std::size_t i = 0; i < domain.instances.size(); ++i)
        readable_[i] = attribute_read[static_cast<std::size_t>(domain.instances[i].attribute)];
}

bool DomainIndex::candidate_methods(std::int32_t task, const Value* args, std::size_t count,
                                    std::vector<std::uint32_t>& out) const {
    const MethodSelection& selection = selection_[static_cast<std::size_t>(task)];
    if (selection.param < 0 || static_cast<std::size_t>(selection.param) >= count) return false;
    out.clear();
    const auto found = selection.by_value.find(args[selection.param]);
    if (found == selection.by_value.end()) {
        out = selection.always;
        return true;
    }
    std::merge(selection.always.begin(), selection.always.end(), found->second.begin(), found->second.end(),
               std::back_inserter(out));
    return true;
}

} // namespace hatp::planner
