// The expression operators, one row each: spelling, precedence and AST operator. The parser's
// lowering reads an operator's spelling through it, the AST dump and the sweep headers print it
// with it, and the checker names operators in messages and maps them to IR operators
// (semantics/operators.hpp adds that column) from it.
//
// Precedence is binding strength, higher binds tighter, as in the grammar's levels:
// or < and < comparisons < + - < * < unary `not` `-` < primary. Comparisons do not chain; `and`
// and `or` make flat chains; the others are left-associative.
#pragma once

#include <parser/ast.hpp>

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

namespace hatp::syntax {

struct BinaryOperator {
    BinaryOp op;
    std::string_view spelling;
    int precedence;
};

// In the order of `BinaryOp` (checked below), so an operator's row is at its index.
inline constexpr std::array<BinaryOperator, 11> binary_operators = {{
    {BinaryOp::logical_or, "or", 1},
    {BinaryOp::logical_and, "and", 2},
    {BinaryOp::eq, "==", 3},
    {BinaryOp::ne, "!=", 3},
    {BinaryOp::lt, "<", 3},
    {BinaryOp::le, "<=", 3},
    {BinaryOp::gt, ">", 3},
    {BinaryOp::ge, ">=", 3},
    {BinaryOp::add, "+", 4},
    {BinaryOp::sub, "-", 4},
    {BinaryOp::mul, "*", 5},
}};

struct UnaryOperator {
    UnaryOp op;
    std::string_view spelling; // as printed: `not` is followed by a space, `-` is not
    std::string_view printed;
};

inline constexpr std::array<UnaryOperator, 2> unary_operators = {{
    {UnaryOp::logical_not, "not", "not "},
    {UnaryOp::negate, "-", "-"},
}};

inline constexpr int unary_precedence = 6;
inline constexpr int primary_precedence = 7; // names, literals, calls, parenthesised expressions

static_assert(
    [] {
        for (std::size_t i = 0; i < binary_operators.size(); ++i)
            if (static_cast<std::size_t>(binary_operators[i].op) != i) return false;
        for (std::size_t i = 0; i < unary_operators.size(); ++i)
            if (static_cast<std::size_t>(unary_operators[i].op) != i) return false;
        return true;
    }(),
    "the operator tables list the operators in the order of their enums");

constexpr const BinaryOperator& operator_row(BinaryOp op) {
    return binary_operators[static_cast<std::size_t>(op)];
}
constexpr const UnaryOperator& operator_row(UnaryOp op) {
    return unary_operators[static_cast<std::size_t>(op)];
}
constexpr std::string_view spelling(BinaryOp op) {
    return operator_row(op).spelling;
}
constexpr std::string_view spelling(UnaryOp op) {
    return operator_row(op).spelling;
}
constexpr int precedence(BinaryOp op) {
    return operator_row(op).precedence;
}

// The binary operator spelt `text`, if any.
constexpr std::optional<BinaryOp> binary_operator_spelt(std::string_view text) {
    for (const BinaryOperator& row : binary_operators)
        if (row.spelling == text) return row.op;
    return std::nullopt;
}
constexpr std::optional<UnaryOp> unary_operator_spelt(std::string_view text) {
    for (const UnaryOperator& row : unary_operators)
        if (row.spelling == text) return row.op;
    return std::nullopt;
}

} // namespace hatp::syntax
