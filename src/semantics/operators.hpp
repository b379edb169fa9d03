// The IR column of the operator table (parser/operators.hpp has spelling, precedence and AST
// operator): which IR operator each AST operator lowers to, and back, so that the IR dump spells
// IR operators through the one table.
#pragma once

#include "semantics/ir.hpp"

#include <parser/operators.hpp>

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

namespace hatp::ir {

// Indexed like syntax::binary_operators and syntax::unary_operators.
inline constexpr std::array<Expr::Op, 11> binary_ir_ops = {
    Expr::Op::logical_or, Expr::Op::logical_and, Expr::Op::eq,  Expr::Op::ne,  Expr::Op::lt, Expr::Op::le,
    Expr::Op::gt,         Expr::Op::ge,          Expr::Op::add, Expr::Op::sub, Expr::Op::mul};
inline constexpr std::array<Expr::Op, 2> unary_ir_ops = {Expr::Op::logical_not, Expr::Op::negate};
static_assert(binary_ir_ops.size() == syntax::binary_operators.size() &&
              unary_ir_ops.size() == syntax::unary_operators.size());

constexpr Expr::Op ir_op(syntax::BinaryOp op) {
    return binary_ir_ops[static_cast<std::size_t>(op)];
}
constexpr Expr::Op ir_op(syntax::UnaryOp op) {
    return unary_ir_ops[static_cast<std::size_t>(op)];
}

// The source spelling of an IR operator; none for the nodes that are not operators.
constexpr std::optional<std::string_view> spelling(Expr::Op op) {
    for (std::size_t i = 0; i < unary_ir_ops.size(); ++i)
        if (unary_ir_ops[i] == op) return syntax::unary_operators[i].spelling;
    for (std::size_t i = 0; i < binary_ir_ops.size(); ++i)
        if (binary_ir_ops[i] == op) return syntax::binary_operators[i].spelling;
    return std::nullopt;
}

} // namespace hatp::ir
