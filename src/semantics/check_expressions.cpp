// Stage 2 of the checker (see checker.hpp): expressions, assignment targets, effects and subtask
// calls, type-checked and emitted as IR.
#include "semantics/checker.hpp"

#include "semantics/limits.hpp"
#include "semantics/operators.hpp"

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

std::int32_t Checker::push_quantifier_domain(const syntax::Name& type_name, std::int32_t& symbol_out, ir::Type& type_out) {
    symbol_out = -1;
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
        error(code::quantifiers_too_deep, "quantifiers nested " + std::to_string(scope.quantifier_depth) + " deep; at most " +
                           std::to_string(limits::max_quantifier_nesting) + " are supported",
              span);
    const std::uint64_t before = scope.quantifier_product;
    const std::uint64_t size = ir_->domains[static_cast<std::size_t>(domain)].size();
    scope.quantifier_product = limits::saturating_product(before, size);
    if (before <= limits::max_quantifier_product && scope.quantifier_product > limits::max_quantifier_product)
        error(code::quantifiers_too_large, "nested quantifiers range over " + limits::count_text(scope.quantifier_product) +
                           " combinations; at most " + std::to_string(limits::max_quantifier_product) +
                           " are supported in one expression or effect",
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
            std::int32_t dummy;
            std::int32_t dom = push_quantifier_domain(f.e->type_name, dummy, v.type);
            f.saved_product = scope.quantifier_product;
            enter_quantifier(scope, dom, f.e->span);
            v.symbol = add_symbol(SymbolKind::parameter, f.e->name, f.e->span, v.name + " : " + type_text(v.type), {});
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
    switch (e.kind) {
    case K::boolean: return constant(e.bool_value ? 1 : 0, single(ir::type_bool));
    case K::integer: return constant(e.int_value, single(ir::type_int));
    case K::self: {
        if (scope.self_role < 0) {
            error(code::self_outside, std::string("`self` is only meaningful inside an action, a task or a trigger") +
                               (scope.self_context ? std::string(", not in ") + scope.self_context : std::string()),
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
                error(code::wrong_argument_count, "attribute `" + e.name.text + "` takes " + std::to_string(attr.params.size()) +
                                   " argument" + (attr.params.size() == 1 ? "" : "s") + ", written here without any",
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
        auto& d = error(code::unknown_name, "unknown name `" + e.name.text + "`", e.name.span);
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
                error(code::wrong_argument_count, "attribute `" + e.name.text + "` takes " + std::to_string(attr.params.size()) + " argument" +
                                   (attr.params.size() == 1 ? "" : "s") + ", " + std::to_string(kids.size()) + " given",
                      e.span);
                return error_result();
            }
            if (a->second.refused) return error_result();  // too large, already reported
            bool all_constant = true;
            ir::InstanceId instance = attr.first_instance;
            std::int32_t stride = attr.instance_count;
            for (std::size_t k = 0; k < kids.size(); ++k) {
                if (!overlaps(kids[k].type, attr.params[k].type)) {
                    error(code::type_mismatch, "argument " + std::to_string(k + 1) + " of `" + e.name.text + "` must be `" +
                                       type_text(attr.params[k].type) + "`, found `" + type_text(kids[k].type) + "`",
                          e.args[k].span);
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
                    error(code::type_mismatch, "argument " + std::to_string(k + 1) + " of `" + e.name.text + "` must be `" +
                                       type_text(attr.params[k].type) + "`", e.args[k].span);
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
            f->second.used = true;
            const ir::ExternFunction& fn = ir_->functions[static_cast<std::size_t>(f->second.index)];
            if (fn.params.size() != kids.size()) {
                error(code::wrong_argument_count, "function `" + e.name.text + "` takes " + std::to_string(fn.params.size()) + " argument" +
                                   (fn.params.size() == 1 ? "" : "s") + ", " + std::to_string(kids.size()) + " given",
                      e.span);
                return error_result();
            }
            for (std::size_t k = 0; k < kids.size(); ++k) {
                if (!overlaps(kids[k].type, fn.params[k].type)) {
                    error(code::type_mismatch, "argument " + std::to_string(k + 1) + " of `" + e.name.text + "` must be `" +
                                       type_text(fn.params[k].type) + "`, found `" + type_text(kids[k].type) + "`",
                          e.args[k].span);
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
            error(code::value_as_function, "`" + e.name.text + "` is a value, not an attribute or a function: it takes no arguments", e.name.span);
            return error_result();
        }
        auto& d = error(code::unknown_attribute, "unknown attribute or function `" + e.name.text + "`", e.name.span);
        suggest_from(d, e.name.text, NameSet::attributes_and_functions);
        return error_result();
    }
    case K::unary: {
        const Typed& a = kids[0];
        ir::Expr node;
        if (e.unary_op == UnaryOp::logical_not) {
            if (!a.type.bases.empty() && !a.type.is_bool())
                error(code::type_mismatch, "`not` needs a `bool`, found `" + type_text(a.type) + "`", e.args[0].span);
            node.op = Op::logical_not;
            out.type = single(ir::type_bool);
        } else {
            if (!a.type.bases.empty() && !a.type.is_int())
                error(code::type_mismatch, "`-` needs an `int`, found `" + type_text(a.type) + "`", e.args[0].span);
            node.op = Op::negate;
            out.type = single(ir::type_int);
        }
        if (a.is_constant && (node.op == Op::logical_not || a.type.is_int())) {
            auto v = fold_unary(node.op, a.constant_value);
            if (!v) {
                error(code::constant_overflow, "integer overflow in a constant expression", e.span);
                return error_result();
            }
            return constant(*v, out.type);
        }
        out.id = emit(node, child_ids(), e.span);
        return out;
    }
    case K::binary: {
        const Typed& a = kids[0];
        const Typed& b = kids[1];
        ir::Expr node;
        auto need = [&](const Typed& t, std::size_t k, bool want_int, const char* op) {
            bool ok = t.type.bases.empty() || (want_int ? t.type.is_int() : t.type.is_bool());
            if (!ok)
                error(code::type_mismatch, std::string("`") + op + "` needs " + (want_int ? "`int`" : "`bool`") + " operands, found `" +
                                   type_text(t.type) + "`", e.args[k].span);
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
                error(code::not_comparable, "cannot compare `" + type_text(a.type) + "` with `" + type_text(b.type) + "`", e.span);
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
        if (foldable && a.is_constant && b.is_constant) {
            auto v = fold_binary(node.op, a.constant_value, b.constant_value);
            if (!v) {
                error(code::constant_overflow, "integer overflow in a constant expression", e.span);
                return error_result();
            }
            return constant(*v, out.type);
        }
        out.id = emit(node, child_ids(), e.span);
        return out;
    }
    case K::exists:
    case K::forall: {
        // kids[0] is the marker pushed by compile_expr: its id is the slot, its value the domain.
        const Typed& body = kids[1];
        if (!body.type.bases.empty() && !body.type.is_bool())
            error(code::type_mismatch, std::string("the body of `") + (e.kind == K::exists ? "exists" : "forall") +
                               "` must be a `bool`, found `" + type_text(body.type) + "`", e.args[0].span);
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
        error(code::type_mismatch, std::string(where) + " must be a `bool`, found `" + type_text(t.type) + "`", e.span);
    return t;
}

// The attribute an assignment target or a sweep dimension names, with its argument count
// checked; nullptr (diagnosed) when unknown or mis-applied.
const AttributeInfo* Checker::target_attribute(const syntax::LValue& lv) {
    auto a = attributes_.find(lv.attribute.text);
    if (a == attributes_.end()) {
        auto& d = error(code::unknown_attribute, "unknown attribute `" + lv.attribute.text + "`", lv.attribute.span);
        suggest_from(d, lv.attribute.text, NameSet::attributes);
        return nullptr;
    }
    reference(lv.attribute.span, a->second.symbol);
    const ir::Attribute& attr = ir_->attributes[static_cast<std::size_t>(a->second.id)];
    if (attr.params.size() != lv.args.size()) {
        error(code::wrong_argument_count, "attribute `" + lv.attribute.text + "` takes " + std::to_string(attr.params.size()) + " argument" +
                           (attr.params.size() == 1 ? "" : "s") + ", " + std::to_string(lv.args.size()) + " given",
              lv.span);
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
            error(code::type_mismatch, "argument " + std::to_string(k + 1) + " of `" + lv.attribute.text + "` must be `" +
                               type_text(attr.params[k].type) + "`, found `" + type_text(t.type) + "`", lv.args[k].span);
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
                error(code::increment_on_non_int, std::string("`") + (e.kind == K::add ? "+=" : "-=") + "` needs an `int` attribute; `" +
                                   attr.name + "` is `" + type_text(attr.type) + "`", e.target.span);
                return -1;
            }
            if (!value.type.bases.empty() && !value.type.is_int()) {
                error(code::type_mismatch, "the amount must be an `int`, found `" + type_text(value.type) + "`", e.value.span);
                return -1;
            }
        } else if (!overlaps(value.type, attr.type)) {
            error(code::type_mismatch, "cannot assign " + a_type(value.type) + " to `" + attr.name + "`, which is `" +
                               type_text(attr.type) + "`", e.value.span);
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
        std::int32_t dummy;
        effect.quantifier_domain = push_quantifier_domain(e.variable_type, dummy, v.type);
        const std::uint64_t saved_product = scope.quantifier_product;
        enter_quantifier(scope, effect.quantifier_domain, e.span);
        effect.slot = v.slot;
        v.symbol = add_symbol(SymbolKind::parameter, e.variable, e.span, v.name + " : " + type_text(v.type), {});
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

std::optional<ir::Subtask> Checker::compile_subtask(const syntax::SubtaskCall& call, int role, Scope& scope, const char* where) {
    const std::vector<ir::Param>* params = nullptr;
    ir::Subtask st;
    const char* role_word = role == ir::robot ? "robot" : "human";
    std::string agent_name;
    for (auto& a : agents_)
        if (a.second == role) agent_name = a.first;
    if (auto t = task_index_.find({call.name.text, role}); t != task_index_.end()) {
        st.is_action = false;
        st.target = t->second;
        params = &ir_->tasks[static_cast<std::size_t>(t->second)].params;
        reference(call.name.span, tasks_[{call.name.text, role}].symbol);
    } else if (auto a = actions_.find(call.name.text); a != actions_.end() && a->second.index[role] >= 0) {
        st.is_action = true;
        st.target = a->second.index[role];
        params = &ir_->actions[static_cast<std::size_t>(st.target)].params;
        reference(call.name.span, a->second.symbol);
        a->second.used = true;
    } else if (owned_by_unknown_agent_.count(call.name.text)) {
        // declared for an agent that does not exist: already reported there
        for (auto& arg : call.args) compile_expr(arg, scope);
        return std::nullopt;
    } else if (a != actions_.end() || task_symbol_by_name_.count(call.name.text)) {
        auto& d = error(code::subtask_of_other_agent, "agent `" + agent_name + "` has no action or task `" + call.name.text + "`", call.name.span);
        d.notes.push_back({std::string("`") + call.name.text + "` is declared for another agent; " + where +
                               " belongs to the " + role_word, std::nullopt});
        for (auto& arg : call.args) compile_expr(arg, scope);
        return std::nullopt;
    } else {
        auto& d = error(code::unknown_action_or_task, "unknown action or task `" + call.name.text + "`", call.name.span);
        suggest_from(d, call.name.text, NameSet::actions_and_tasks);
        for (auto& arg : call.args) compile_expr(arg, scope);
        return std::nullopt;
    }
    if (params->size() != call.args.size()) {
        error(code::wrong_argument_count, "`" + call.name.text + "` takes " + std::to_string(params->size()) + " argument" +
                           (params->size() == 1 ? "" : "s") + ", " + std::to_string(call.args.size()) + " given",
              call.span);
        return std::nullopt;
    }
    bool ok = true;
    for (std::size_t k = 0; k < call.args.size(); ++k) {
        Typed t = compile_expr(call.args[k], scope);
        if (!overlaps(t.type, (*params)[k].type)) {
            error(code::type_mismatch, "argument " + std::to_string(k + 1) + " of `" + call.name.text + "` must be `" +
                               type_text((*params)[k].type) + "`, found `" + type_text(t.type) + "`", call.args[k].span);
            ok = false;
        }
        st.args.push_back(t.id);
    }
    if (!ok) return std::nullopt;
    return st;
}

} // namespace hatp::sema::detail
