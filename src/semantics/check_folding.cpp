// Constant folding and constant evaluation for the checker (see checker.hpp): operators over
// constants, the constant values of problems, and the partial evaluation the lints use.
#include "semantics/checker.hpp"

#include <algorithm>

namespace hatp::sema::detail {

namespace {

bool checked_add(ir::Value a, ir::Value b, ir::Value& out) {
    return !__builtin_add_overflow(a, b, &out);
}
bool checked_sub(ir::Value a, ir::Value b, ir::Value& out) {
    return !__builtin_sub_overflow(a, b, &out);
}
bool checked_mul(ir::Value a, ir::Value b, ir::Value& out) {
    return !__builtin_mul_overflow(a, b, &out);
}

} // namespace

std::optional<ir::Value> fold_unary(ir::Expr::Op op, ir::Value a) {
    using Op = ir::Expr::Op;
    if (op == Op::logical_not) return a ? 0 : 1;
    ir::Value v;
    if (!checked_sub(0, a, v)) return std::nullopt;
    return v;
}

std::optional<ir::Value> fold_binary(ir::Expr::Op op, ir::Value x, ir::Value y) {
    using Op = ir::Expr::Op;
    ir::Value r = 0;
    switch (op) {
    case Op::logical_or: return x || y;
    case Op::logical_and: return x && y;
    case Op::eq: return x == y;
    case Op::ne: return x != y;
    case Op::lt: return x < y;
    case Op::le: return x <= y;
    case Op::gt: return x > y;
    case Op::ge: return x >= y;
    case Op::add: return checked_add(x, y, r) ? std::optional<ir::Value>(r) : std::nullopt;
    case Op::sub: return checked_sub(x, y, r) ? std::optional<ir::Value>(r) : std::nullopt;
    case Op::mul: return checked_mul(x, y, r) ? std::optional<ir::Value>(r) : std::nullopt;
    default: return std::nullopt;
    }
}

std::optional<std::pair<ir::Value, ir::Type>> Checker::constant_value(const syntax::Expr& e) {
    Scope scope;
    scope.self_context = "a problem";
    std::size_t marks = ir_->exprs.size();
    std::size_t child_marks = ir_->expr_children.size();
    bool errors_before = errors_;
    errors_ = false;
    Typed t = compile_expr(e, scope);
    bool failed = errors_;
    errors_ = errors_before || errors_;
    ir_->exprs.resize(marks); // a problem's values are data, not code: drop the nodes
    ir_->expr_children.resize(child_marks);
    if (failed || t.type.bases.empty()) return std::nullopt;
    if (!t.is_constant) {
        error(code::not_constant, "a problem's values must be constants (no attribute reads or functions)", e.span);
        return std::nullopt;
    }
    return std::make_pair(t.constant_value, t.type);
}

std::optional<ir::InstanceId> Checker::constant_instance(const syntax::LValue& lv) {
    const AttributeInfo* info = target_attribute(lv);
    if (!info) return std::nullopt;
    const ir::Attribute& attr = ir_->attributes[static_cast<std::size_t>(info->id)];
    if (info->refused) return std::nullopt; // too large, already reported
    ir::InstanceId instance = attr.first_instance;
    std::int32_t stride = attr.instance_count;
    for (std::size_t k = 0; k < lv.args.size(); ++k) {
        auto v = constant_value(lv.args[k]);
        if (!v) return std::nullopt;
        stride /= std::max<std::int32_t>(1, static_cast<std::int32_t>(attr.params[k].domain.size()));
        std::int32_t pos = (v->first >= 0 && static_cast<std::size_t>(v->first) < attr.domain_position[k].size() &&
                            !v->second.is_bool() && !v->second.is_int())
                               ? attr.domain_position[k][static_cast<std::size_t>(v->first)]
                               : -1;
        if (pos < 0) {
            error(code::type_mismatch,
                  fmt::format("argument {} of `{}` must be `{}`", k + 1, lv.attribute.text,
                              type_text(attr.params[k].type)),
                  lv.args[k].span);
            return std::nullopt;
        }
        instance += pos * stride;
    }
    return instance;
}

// Evaluates an expression knowing only the bound variables and `self`: attribute reads and
// function calls are unknown (nullopt), and `and`/`or` short-circuit on what is known.
std::optional<ir::Value> Checker::partial_eval(ir::ExprId id, const std::vector<ir::Value>& slots,
                                               ir::ConstId self) const {
    const ir::Expr& e = ir_->exprs[static_cast<std::size_t>(id)];
    auto child = [&](int k) { return ir_->expr_children[static_cast<std::size_t>(e.first_child + k)]; };
    using Op = ir::Expr::Op;
    switch (e.op) {
    case Op::constant: return e.value;
    case Op::variable:
        if (static_cast<std::size_t>(e.slot) < slots.size()) return slots[static_cast<std::size_t>(e.slot)];
        return std::nullopt;
    case Op::self: return self;
    case Op::logical_not: {
        auto a = partial_eval(child(0), slots, self);
        if (!a) return std::nullopt;
        return *a ? 0 : 1;
    }
    case Op::logical_and:
    case Op::logical_or: { // n children
        const bool is_and = e.op == Op::logical_and;
        bool all_known = true;
        for (std::int32_t k = 0; k < e.child_count; ++k) {
            const auto v = partial_eval(child(k), slots, self);
            if (v && *v == (is_and ? 0 : 1)) return is_and ? 0 : 1;
            all_known = all_known && v.has_value();
        }
        if (all_known) return is_and ? 1 : 0;
        return std::nullopt;
    }
    case Op::eq:
    case Op::ne: {
        auto a = partial_eval(child(0), slots, self);
        auto b = partial_eval(child(1), slots, self);
        if (!a || !b) return std::nullopt;
        return (*a == *b) == (e.op == Op::eq) ? 1 : 0;
    }
    default: return std::nullopt;
    }
}

} // namespace hatp::sema::detail
