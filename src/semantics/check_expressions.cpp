// Stage 2 of the checker (see checker.hpp): expressions, assignment targets, effects and subtask
// calls, type-checked and emitted as IR.
#include "semantics/checker.hpp"

#include "semantics/limits.hpp"
#include "semantics/operators.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace hatp::sema::detail {

ir::ExprId Checker::emit(ir::Expr e, const std::vector<ir::ExprId>& children, Span span) {
    e.first_child = static_cast<std::int32_t>(ir_->expr_children.size());
    e.child_count = static_cast<std::int32_t>(children.size());
    e.source_begin = span.begin;
    e.source_end = span.end;
    ir_->expr_children.insert(ir_->expr_children.end(), children.begin(), children.end());
    ir_->exprs.push_back(e);
    return static_cast<ir::ExprId>(ir_->exprs.size() - 1);
}

std::int32_t Checker::push_quantifier_domain(const syntax::Name& type_name, ir::Type& type_out) {
    // X8.6: any finite type, `bool` included (false, then true); `int` is not finite.
    if (type_name.text == "bool") {
        type_out = single(ir::type_bool);
        ir_->domains.push_back({0, 1});
        return static_cast<std::int32_t>(ir_->domains.size() - 1);
    }
    auto b = resolve_base_type(type_name, false);
    if (!b) {
        type_out = {};
        ir_->domains.push_back({});
    } else {
        type_out = single(*b);
        ir_->domains.push_back(ir_->base_types[static_cast<std::size_t>(*b)].constants);
    }
    return static_cast<std::int32_t>(ir_->domains.size() - 1);
}

void Checker::enter_quantifier(Scope& scope, std::int32_t domain, Span span) {
    ++scope.quantifier_depth;
    if (scope.quantifier_depth == limits::max_quantifier_nesting + 1)
        error(code::quantifiers_too_deep,
              fmt::format("quantifiers nested {} deep; at most {} are supported", scope.quantifier_depth, limits::max_quantifier_nesting),
              span);
    const std::uint64_t before = scope.quantifier_product;
    const std::uint64_t size = ir_->domains[static_cast<std::size_t>(domain)].size();
    scope.quantifier_product = limits::saturating_product(before, size);
    if (before <= limits::max_quantifier_product && scope.quantifier_product > limits::max_quantifier_product)
        error(code::quantifiers_too_large,
              fmt::format("nested quantifiers range over {} combinations; at most {} are supported in one expression or effect",
                          limits::count_text(scope.quantifier_product), limits::max_quantifier_product),
              span);
}

// Compiles an expression tree bottom-up with an explicit stack (the parser bounds nesting, but
// the checker does not rely on it).
Typed Checker::compile_expr(const syntax::Expr& root, Scope& scope) {
    struct Frame {
        const syntax::Expr* e;
        std::size_t next_child = 0;
        std::vector<Typed> kids;
        bool scoped = false;  // a quantifier variable was pushed for this frame
        std::uint64_t saved_product = 1;  // the scope's quantifier product outside this quantifier
    };
    std::vector<Frame> stack;
    stack.push_back({&root, 0, {}, false});
    Typed result;
    while (!stack.empty()) {
        Frame& f = stack.back();
        bool is_quantifier = f.e->kind == syntax::Expr::Kind::exists || f.e->kind == syntax::Expr::Kind::forall;
        if (is_quantifier && !f.scoped) {
            f.scoped = true;
            Variable v;
            v.name = f.e->name.text;
            v.slot = scope.next_slot++;
            scope.max_slot = std::max(scope.max_slot, scope.next_slot);
            std::int32_t dom = push_quantifier_domain(f.e->type_name, v.type);
            f.saved_product = scope.quantifier_product;
            enter_quantifier(scope, dom, f.e->span);
            v.symbol = add_symbol(SymbolKind::parameter, f.e->name, f.e->span, fmt::format("{} : {}", v.name, type_text(v.type)), {});
            symbol_used_[static_cast<std::size_t>(v.symbol)] = true;
            scope.variables.push_back(v);
            // Remember the domain in an extra pseudo-kid consumed by compile_expr_node.
            Typed marker;
            marker.constant_value = dom;
            marker.id = v.slot;
            f.kids.push_back(marker);
        }
        if (f.next_child < f.e->args.size()) {
            const syntax::Expr* child = &f.e->args[f.next_child++];
            stack.push_back({child, 0, {}, false});
            continue;
        }
        Typed t = compile_expr_node(*f.e, scope, f.kids);
        if (f.scoped) {
            scope.variables.pop_back();
            --scope.next_slot;
            --scope.quantifier_depth;
            scope.quantifier_product = f.saved_product;
        }
        stack.pop_back();
        if (stack.empty()) result = t;
        else stack.back().kids.push_back(t);
    }
    return result;
}

Typed Checker::compile_expr_node(const syntax::Expr& e, Scope& scope, const std::vector<Typed>& kids) {
    using K = syntax::Expr::Kind;
    using Op = ir::Expr::Op;
    Typed out;
    auto child_ids = [&](std::size_t from = 0) {
        std::vector<ir::ExprId> ids;
        for (std::size_t k = from; k < kids.size(); ++k) ids.push_back(kids[k].id);
        return ids;
    };
    auto constant = [&](ir::Value v, ir::Type t) {
        ir::Expr node;
        node.op = Op::constant;
        node.value = v;
        node.constant_type = t.bases.empty() ? ir::type_int : t.bases[0];
        out.id = emit(node, {}, e.span);
        out.type = std::move(t);
        out.is_constant = true;
        out.constant_value = v;
        return out;
    };
    auto error_result = [&]() {
        ir::Expr node;
        node.op = Op::constant;
        out.id = emit(node, {}, e.span);
        out.type = {};
        return out;
    };
    // An operator node (its type already in `out`): its value when `foldable` (constant, well
    // typed operands), an overflow being an error; otherwise the node itself.
    auto folded_or_emitted = [&](const ir::Expr& node, bool foldable, auto fold) {
        if (!foldable) {
            out.id = emit(node, child_ids(), e.span);
            return out;
        }
        const std::optional<ir::Value> v = fold();
        if (!v) {
            error(code::constant_overflow, "integer overflow in a constant expression", e.span);
            return error_result();
        }
        return constant(*v, out.type);
    };
    switch (e.kind) {
    case K::boolean: return constant(e.bool_value ? 1 : 0, single(ir::type_bool));
    case K::integer: return constant(e.int_value, single(ir::type_int));
    case K::self: {
        if (scope.self_role < 0) {
            error(code::self_outside,
                  fmt::format("`self` is only meaningful inside an action, a task or a trigger{}",
                              scope.self_context ? fmt::format(", not in {}", scope.self_context) : std::string()),
                  e.span);
            return error_result();
        }
        ir::Expr node;
        node.op = Op::self;
        out.id = emit(node, {}, e.span);
        out.type = single(ir::type_agent);
        return out;
    }
    case K::name: {
        for (auto it = scope.variables.rbegin(); it != scope.variables.rend(); ++it) {
            if (it->name == e.name.text) {
                reference(e.name.span, it->symbol);
                ir::Expr node;
                node.op = Op::variable;
                node.slot = it->slot;
                out.id = emit(node, {}, e.span);
                out.type = it->type;
                return out;
            }
        }
        if (auto c = constants_.find(e.name.text); c != constants_.end()) {
            reference(e.name.span, constant_symbol_[static_cast<std::size_t>(c->second)]);
            return constant(c->second, single(ir_->constants[static_cast<std::size_t>(c->second)].type));
        }
        if (auto a = attributes_.find(e.name.text); a != attributes_.end()) {
            reference(e.name.span, a->second.symbol);
            const ir::Attribute& attr = ir_->attributes[static_cast<std::size_t>(a->second.id)];
            if (!attr.params.empty()) {
                error(code::wrong_argument_count,
                      fmt::format("attribute `{}` takes {}, written here without any", e.name.text, counted(attr.params.size(), "argument")),
                      e.span);
                return error_result();
            }
            if (a->second.refused) return error_result();  // too large, already reported
            ir::Expr node;
            node.op = Op::read;
            node.value = attr.first_instance;
            out.id = emit(node, {}, e.span);
            out.type = attr.type;
            return out;
        }
        auto& d = error(code::unknown_name, fmt::format("unknown name `{}`", e.name.text), e.name.span);
        std::vector<std::string> variables;
        for (auto& v : scope.variables) variables.push_back(v.name);
        auto best = names_index(NameSet::values).closest(e.name.text, suggestion_budget_);
        if (auto variable = closest_of(e.name.text, variables, suggestion_budget_);
            variable && (!best || variable->distance < best->distance))
            best = variable;
        if (best) add_suggestion(d, best->name);
        return error_result();
    }
    case K::call: {
        if (auto a = attributes_.find(e.name.text); a != attributes_.end()) {
            reference(e.name.span, a->second.symbol);
            const ir::Attribute& attr = ir_->attributes[static_cast<std::size_t>(a->second.id)];
            if (attr.params.size() != kids.size()) {
                error(code::wrong_argument_count, fmt::format("attribute `{}` takes {}, {} given", e.name.text, counted(attr.params.size(), "argument"), kids.size()),
                      e.span);
                return error_result();
            }
            if (a->second.refused) return error_result();  // too large, already reported
            bool all_constant = true;
            ir::InstanceId instance = attr.first_instance;
            std::int32_t stride = attr.instance_count;
            for (std::size_t k = 0; k < kids.size(); ++k) {
                if (!overlaps(kids[k].type, attr.params[k].type)) {
                    error(code::type_mismatch, argument_mismatch(k, e.name.text, attr.params[k].type, kids[k].type), e.args[k].span);
                    return error_result();
                }
                stride /= std::max<std::int32_t>(1, static_cast<std::int32_t>(attr.params[k].domain.size()));
                if (!kids[k].is_constant) {
                    all_constant = false;
                    continue;
                }
                auto v = kids[k].constant_value;
                std::int32_t pos = (v >= 0 && static_cast<std::size_t>(v) < attr.domain_position[k].size())
                                       ? attr.domain_position[k][static_cast<std::size_t>(v)] : -1;
                if (pos < 0) {
                    error(code::type_mismatch, fmt::format("argument {} of `{}` must be `{}`", k + 1, e.name.text, type_text(attr.params[k].type)),
                          e.args[k].span);
                    return error_result();
                }
                instance += pos * stride;
            }
            ir::Expr node;
            if (all_constant) {
                node.op = Op::read;
                node.value = instance;
                out.id = emit(node, {}, e.span);
            } else {
                node.op = Op::read_indexed;
                node.value = a->second.id;
                out.id = emit(node, child_ids(), e.span);
            }
            out.type = attr.type;
            return out;
        }
        if (auto f = functions_.find(e.name.text); f != functions_.end()) {
            reference(e.name.span, f->second.symbol);
            const ir::ExternFunction& fn = ir_->functions[static_cast<std::size_t>(f->second.index)];
            if (fn.params.size() != kids.size()) {
                error(code::wrong_argument_count, fmt::format("function `{}` takes {}, {} given", e.name.text, counted(fn.params.size(), "argument"), kids.size()),
                      e.span);
                return error_result();
            }
            for (std::size_t k = 0; k < kids.size(); ++k) {
                if (!overlaps(kids[k].type, fn.params[k].type)) {
                    error(code::type_mismatch, argument_mismatch(k, e.name.text, fn.params[k].type, kids[k].type), e.args[k].span);
                    return error_result();
                }
            }
            ir::Expr node;
            node.op = Op::call;
            node.value = f->second.index;
            out.id = emit(node, child_ids(), e.span);
            out.type = fn.result;
            return out;
        }
        if (constants_.count(e.name.text) || std::any_of(scope.variables.begin(), scope.variables.end(), [&](auto& v) { return v.name == e.name.text; })) {
            error(code::value_as_function, fmt::format("`{}` is a value, not an attribute or a function: it takes no arguments", e.name.text),
                  e.name.span);
            return error_result();
        }
        auto& d = error(code::unknown_attribute, fmt::format("unknown attribute or function `{}`", e.name.text), e.name.span);
        suggest_from(d, e.name.text, NameSet::attributes_and_functions);
        return error_result();
    }
    case K::unary: {
        const Typed& a = kids[0];
        ir::Expr node;
        if (e.unary_op == UnaryOp::logical_not) {
            if (!a.type.bases.empty() && !a.type.is_bool())
                error(code::type_mismatch, fmt::format("`not` needs a `bool`, found `{}`", type_text(a.type)), e.args[0].span);
            node.op = Op::logical_not;
            out.type = single(ir::type_bool);
        } else {
            if (!a.type.bases.empty() && !a.type.is_int())
                error(code::type_mismatch, fmt::format("`-` needs an `int`, found `{}`", type_text(a.type)), e.args[0].span);
            node.op = Op::negate;
            out.type = single(ir::type_int);
        }
        return folded_or_emitted(node, a.is_constant && (node.op == Op::logical_not || a.type.is_int()),
                                 [&] { return fold_unary(node.op, a.constant_value); });
    }
    case K::binary: {
        const Typed& a = kids[0];
        const Typed& b = kids[1];
        ir::Expr node;
        auto need = [&](const Typed& t, std::size_t k, bool want_int, const char* op) {
            bool ok = t.type.bases.empty() || (want_int ? t.type.is_int() : t.type.is_bool());
            if (!ok)
                error(code::type_mismatch, fmt::format("`{}` needs `{}` operands, found `{}`", op, want_int ? "int" : "bool", type_text(t.type)),
                      e.args[k].span);
            return ok;
        };
        const std::string op_spelling(syntax::spelling(e.binary_op));
        const char* op = op_spelling.c_str();
        bool foldable = false;  // both operands constant and well typed
        switch (e.binary_op) {
        case BinaryOp::logical_or:
        case BinaryOp::logical_and: {
            // A flat chain of n operands (the parser's n-ary `and`/`or`): one n-ary IR node,
            // folded when every operand is a constant.
            const bool is_or = e.binary_op == BinaryOp::logical_or;
            bool ok = true, all_constant = true, folded = !is_or;
            for (std::size_t k = 0; k < kids.size(); ++k) {
                ok = need(kids[k], k, false, op) && ok;
                all_constant = all_constant && kids[k].is_constant;
                folded = is_or ? (folded || kids[k].constant_value) : (folded && kids[k].constant_value);
            }
            node.op = is_or ? Op::logical_or : Op::logical_and;
            out.type = single(ir::type_bool);
            if (ok && all_constant) return constant(folded ? 1 : 0, out.type);
            break;
        }
        case BinaryOp::eq:
        case BinaryOp::ne: {
            foldable = comparable(a.type, b.type);
            if (!foldable) {
                error(code::not_comparable, fmt::format("cannot compare `{}` with `{}`", type_text(a.type), type_text(b.type)), e.span);
            }
            node.op = ir::ir_op(e.binary_op);
            out.type = single(ir::type_bool);
            break;
        }
        case BinaryOp::lt:
        case BinaryOp::le:
        case BinaryOp::gt:
        case BinaryOp::ge: {
            bool ok = need(a, 0, true, op) & need(b, 1, true, op);
            node.op = ir::ir_op(e.binary_op);
            out.type = single(ir::type_bool);
            foldable = ok;
            break;
        }
        case BinaryOp::add:
        case BinaryOp::sub:
        case BinaryOp::mul: {
            bool ok = need(a, 0, true, op) & need(b, 1, true, op);
            node.op = ir::ir_op(e.binary_op);
            out.type = single(ir::type_int);
            foldable = ok;
            break;
        }
        }
        return folded_or_emitted(node, foldable && a.is_constant && b.is_constant,
                                 [&] { return fold_binary(node.op, a.constant_value, b.constant_value); });
    }
    case K::exists:
    case K::forall: {
        // kids[0] is the marker pushed by compile_expr: its id is the slot, its value the domain.
        const Typed& body = kids[1];
        if (!body.type.bases.empty() && !body.type.is_bool())
            error(code::type_mismatch,
                  fmt::format("the body of `{}` must be a `bool`, found `{}`", e.kind == K::exists ? "exists" : "forall", type_text(body.type)),
                  e.args[0].span);
        ir::Expr node;
        node.op = e.kind == K::exists ? Op::exists : Op::forall;
        node.slot = kids[0].id;
        node.quantifier_domain = static_cast<std::int32_t>(kids[0].constant_value);
        out.id = emit(node, {body.id}, e.span);
        out.type = single(ir::type_bool);
        return out;
    }
    }
    return error_result();
}

Typed Checker::expect_bool(const syntax::Expr& e, Scope& scope, const char* where) {
    Typed t = compile_expr(e, scope);
    if (!t.type.bases.empty() && !t.type.is_bool())
        error(code::type_mismatch, fmt::format("{} must be a `bool`, found `{}`", where, type_text(t.type)), e.span);
    return t;
}

// The attribute an assignment target or a sweep dimension names, with its argument count
// checked; nullptr (diagnosed) when unknown or mis-applied.
const AttributeInfo* Checker::target_attribute(const syntax::LValue& lv) {
    auto a = attributes_.find(lv.attribute.text);
    if (a == attributes_.end()) {
        auto& d = error(code::unknown_attribute, fmt::format("unknown attribute `{}`", lv.attribute.text), lv.attribute.span);
        suggest_from(d, lv.attribute.text, NameSet::attributes);
        return nullptr;
    }
    reference(lv.attribute.span, a->second.symbol);
    const ir::Attribute& attr = ir_->attributes[static_cast<std::size_t>(a->second.id)];
    if (attr.params.size() != lv.args.size()) {
        error(code::wrong_argument_count,
              fmt::format("attribute `{}` takes {}, {} given", lv.attribute.text, counted(attr.params.size(), "argument"), lv.args.size()), lv.span);
        return nullptr;
    }
    return &a->second;
}

std::optional<std::pair<ir::AttrId, std::vector<Typed>>> Checker::compile_lvalue(const syntax::LValue& lv, Scope& scope) {
    const AttributeInfo* info = target_attribute(lv);
    if (!info) return std::nullopt;
    const ir::Attribute& attr = ir_->attributes[static_cast<std::size_t>(info->id)];
    std::vector<Typed> args;
    bool ok = true;
    for (std::size_t k = 0; k < lv.args.size(); ++k) {
        Typed t = compile_expr(lv.args[k], scope);
        if (!overlaps(t.type, attr.params[k].type)) {
            error(code::type_mismatch, argument_mismatch(k, lv.attribute.text, attr.params[k].type, t.type), lv.args[k].span);
            ok = false;
        }
        args.push_back(t);
    }
    if (!ok) return std::nullopt;
    return std::make_pair(info->id, std::move(args));
}

std::vector<std::int32_t> Checker::compile_effects(const std::vector<syntax::Effect>& effects, Scope& scope) {
    std::vector<std::int32_t> out;
    for (const auto& e : effects) {
        std::int32_t id = compile_effect(e, scope);
        if (id >= 0) out.push_back(id);
    }
    return out;
}

std::int32_t Checker::compile_effect(const syntax::Effect& e, Scope& scope) {
    using K = syntax::Effect::Kind;
    ir::Effect effect;
    switch (e.kind) {
    case K::assign:
    case K::add:
    case K::subtract: {
        auto target = compile_lvalue(e.target, scope);
        Typed value = compile_expr(e.value, scope);
        if (!target) return -1;
        const ir::Attribute& attr = ir_->attributes[static_cast<std::size_t>(target->first)];
        if (e.kind != K::assign) {
            if (!attr.type.is_int()) {
                error(code::increment_on_non_int,
                      fmt::format("`{}` needs an `int` attribute; `{}` is `{}`", e.kind == K::add ? "+=" : "-=", attr.name, type_text(attr.type)),
                      e.target.span);
                return -1;
            }
            if (!value.type.bases.empty() && !value.type.is_int()) {
                error(code::type_mismatch, fmt::format("the amount must be an `int`, found `{}`", type_text(value.type)), e.value.span);
                return -1;
            }
        } else if (!overlaps(value.type, attr.type)) {
            error(code::type_mismatch, fmt::format("cannot assign {} to `{}`, which is `{}`", a_type(value.type), attr.name, type_text(attr.type)),
                  e.value.span);
            return -1;
        }
        effect.kind = e.kind == K::assign ? ir::Effect::Kind::assign : e.kind == K::add ? ir::Effect::Kind::add : ir::Effect::Kind::subtract;
        effect.attribute = target->first;
        for (auto& t : target->second) effect.args.push_back(t.id);
        effect.value = value.id;
        break;
    }
    case K::if_else: {
        Typed cond = expect_bool(e.condition, scope, "the condition of `if`");
        effect.kind = ir::Effect::Kind::if_else;
        effect.condition = cond.id;
        effect.then_effects = compile_effects(e.then_effects, scope);
        effect.else_effects = compile_effects(e.else_effects, scope);
        break;
    }
    case K::forall: {
        effect.kind = ir::Effect::Kind::forall;
        Variable v;
        v.name = e.variable.text;
        v.slot = scope.next_slot++;
        scope.max_slot = std::max(scope.max_slot, scope.next_slot);
        effect.quantifier_domain = push_quantifier_domain(e.variable_type, v.type);
        const std::uint64_t saved_product = scope.quantifier_product;
        enter_quantifier(scope, effect.quantifier_domain, e.span);
        effect.slot = v.slot;
        v.symbol = add_symbol(SymbolKind::parameter, e.variable, e.span, fmt::format("{} : {}", v.name, type_text(v.type)), {});
        symbol_used_[static_cast<std::size_t>(v.symbol)] = true;
        scope.variables.push_back(v);
        effect.then_effects = compile_effects(e.then_effects, scope);
        scope.variables.pop_back();
        --scope.next_slot;
        --scope.quantifier_depth;
        scope.quantifier_product = saved_product;
        break;
    }
    }
    ir_->effects.push_back(std::move(effect));
    return static_cast<std::int32_t>(ir_->effects.size() - 1);
}

std::optional<Checker::CallTarget> Checker::call_target(const std::string& name, int role) {
    if (auto t = task_index_.find({name, role}); t != task_index_.end())
        return CallTarget{{false, t->second}, &ir_->tasks[static_cast<std::size_t>(t->second)].params, tasks_.at({name, role}).symbol};
    if (auto a = actions_.find(name); a != actions_.end() && a->second.index[role] >= 0)
        return CallTarget{{true, a->second.index[role]}, &ir_->actions[static_cast<std::size_t>(a->second.index[role])].params, a->second.symbol};
    return std::nullopt;
}

void Checker::report_missing_call_target(const syntax::SubtaskCall& call, int role, const char* where) {
    // Declared for an agent that does not exist: already reported there.
    if (owned_by_unknown_agent_.count(call.name.text)) return;
    if (actions_.count(call.name.text) || task_symbol_by_name_.count(call.name.text)) {
        auto& d = error(code::subtask_of_other_agent, fmt::format("agent `{}` has no action or task `{}`", agent_name(role), call.name.text),
                        call.name.span);
        d.notes.push_back({fmt::format("`{}` is declared for another agent; {} belongs to the {}", call.name.text, where,
                                       role == ir::robot ? "robot" : "human"),
                           std::nullopt});
        return;
    }
    auto& d = error(code::unknown_action_or_task, fmt::format("unknown action or task `{}`", call.name.text), call.name.span);
    suggest_from(d, call.name.text, NameSet::actions_and_tasks);
}

// The arguments are checked once; the target is looked up for each role, and what is wrong for
// a later role but not for the first (a task of the same name with other parameters, or none)
// is reported too, once.
CheckedCall Checker::check_call(const syntax::SubtaskCall& call, const std::vector<int>& roles, Scope& scope, const char* where) {
    CheckedCall checked;
    const int first_role = roles.front();
    const std::optional<CallTarget> first = call_target(call.name.text, first_role);
    if (!first) {
        report_missing_call_target(call, first_role, where);
    } else {
        reference(call.name.span, first->symbol);
        if (first->params->size() != call.args.size()) {
            error(code::wrong_argument_count,
                  fmt::format("`{}` takes {}, {} given", call.name.text, counted(first->params->size(), "argument"), call.args.size()), call.span);
            return checked;
        }
    }
    std::vector<ir::Type> types;
    for (const auto& arg : call.args) {
        Typed t = compile_expr(arg, scope);
        checked.args.push_back(t.id);
        types.push_back(std::move(t.type));
    }
    // The argument mismatches reported for the first role, so that another role whose
    // parameter has the same type does not repeat them.
    std::vector<std::string> reported(call.args.size());
    auto arguments_fit = [&](const std::vector<ir::Param>& params) {
        bool ok = true;
        for (std::size_t k = 0; k < call.args.size(); ++k) {
            if (overlaps(types[k], params[k].type)) continue;
            std::string message = argument_mismatch(k, call.name.text, params[k].type, types[k]);
            if (message != reported[k]) error(code::type_mismatch, message, call.args[k].span);
            reported[k] = std::move(message);
            ok = false;
        }
        return ok;
    };
    if (first && arguments_fit(*first->params)) checked.target[first_role] = first->target;
    for (std::size_t r = 1; r < roles.size(); ++r) {
        const int role = roles[r];
        const std::optional<CallTarget> target = call_target(call.name.text, role);
        if (!target) {
            if (first) report_missing_call_target(call, role, where);  // else reported for the first role
            continue;
        }
        if (!first || target->symbol != first->symbol) reference(call.name.span, target->symbol);
        if (target->params->size() != call.args.size()) {
            error(code::wrong_argument_count,
                  fmt::format("`{}` of agent `{}` takes {}, {} given", call.name.text, agent_name(role), counted(target->params->size(), "argument"),
                              call.args.size()),
                  call.span);
            continue;
        }
        if (arguments_fit(*target->params)) checked.target[role] = target->target;
    }
    return checked;
}

std::optional<ir::Subtask> Checker::compile_subtask(const syntax::SubtaskCall& call, int role, Scope& scope, const char* where) {
    return lower_call(check_call(call, {role}, scope, where), role, PoolShift{});
}

} // namespace hatp::sema::detail
