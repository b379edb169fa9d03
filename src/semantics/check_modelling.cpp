// The checks and lowering of the modelling clauses (extensions X3, X5, X6): a problem's `goal`,
// a method's `weight` and an action's `cost EXPR`. Small functions called from the declaration
// and problem stages.
#include "semantics/checker.hpp"

#include "parser/expr_text.hpp"

namespace hatp::sema::detail {

// X6: `cost EXPR;` that is not an integer literal, an `int` in the action's scope.
ir::ExprId Checker::lower_cost_expression(const syntax::Expr& cost, Scope& scope) {
    Typed t = compile_expr(cost, scope);
    if (!t.type.bases.empty() && !t.type.is_int())
        error(code::type_mismatch, fmt::format("a cost must be an `int`, found `{}`", type_text(t.type)), cost.span);
    return t.id;
}

// X5: `weight N`, at least 1 (default 1).
std::int64_t Checker::method_weight(const syntax::MethodDecl& method) {
    if (!method.weight) return 1;
    if (method.weight->value < 1) {
        error(code::method_weight_below_one, fmt::format("a method's weight must be 1 or more, found {}", method.weight->value),
              method.weight->span);
        return 1;
    }
    return method.weight->value;
}

// X3: `goal EXPR;`, a `bool` read in the ground truth (no `self`), at most once.
void Checker::lower_goal(const syntax::ProblemDecl& decl, ir::Problem& problem) {
    if (decl.goals.empty()) return;
    for (std::size_t k = 1; k < decl.goals.size(); ++k) {
        auto& d = error(code::problem_clause_twice, fmt::format("`goal` is given twice in problem `{}`", decl.name.text), decl.goals[k].span);
        d.notes.push_back({"first given here", decl.goals[0].span});
    }
    Scope scope;
    scope.self_context = "a goal";
    problem.goal = expect_bool(decl.goals[0], scope, "a goal").id;
    problem.goal_text = syntax::expr_text(decl.goals[0]);
}

} // namespace hatp::sema::detail
