// Compact source-like renderings of AST fragments (private to src/parser/).
//
// Used for the normalised sweep headers (`at(robot)`: arguments joined by `,` without spaces)
// and by the AST dump, so both spell expressions the same way.
#pragma once

#include <parser/ast.hpp>

#include <string>

namespace hatp::syntax {

// `at(self) == p`, `not (a or b)`, `balls(b) + 1`; parentheses as written.
std::string expr_text(const Expr& expr);
// `at(robot)`, `pasta_at`
std::string lvalue_text(const LValue& lvalue);
// `place | agent`
std::string type_text(const TypeRef& type);

} // namespace hatp::syntax
