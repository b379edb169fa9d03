// Syntax error messages and construct names for the `.hatp` grammar.
//
// `error_info< Rule >` gives every rule that can fail at an error point (inside `must`/`if_must`)
// its stable code and its message; the parser's control class refuses to compile when a rule
// that can raise has no entry. `context_info< Rule >` names the constructs that messages
// mention ("…, in action `move`"). Codes are documented in docs/diagnostics.md (E01xx); keep the
// two in step. Messages are lowercase, without a trailing period, with code in backticks.
#pragma once

#include "hatp_grammar.hpp"

namespace hatp::grammar {

struct error_entry {
    const char* code;
    const char* message;
};

// Codes of diagnostics that do not come from a grammar rule.
inline constexpr const char* code_misused_assign_in_condition = "E0107";
inline constexpr const char* code_misused_compare_in_assignment = "E0108";
inline constexpr const char* code_integer_out_of_range = "E0109";
inline constexpr const char* code_nesting_too_deep = "E0110";
inline constexpr const char* code_invalid_utf8 = "E0111";
inline constexpr const char* code_unterminated_comment = "E0112";
inline constexpr const char* code_too_many_errors = "E0119";

template< typename Rule > inline constexpr error_entry error_info = { nullptr, nullptr };

// Wrappers carry the message of the rule they wrap.
template< typename Rule > inline constexpr error_entry error_info< p< Rule > > = error_info< Rule >;
template< typename Rule > inline constexpr error_entry error_info< comma_list< Rule > > = error_info< Rule >;

// clang-format off

// E0100: nothing here starts a declaration
template<> inline constexpr error_entry error_info< declaration > = { "E0100", "expected a declaration (`domain`, `place`, `type`, `object`, `enum`, `agent`, `attribute`, `action`, `task`, `trigger`, `communicate`, `cost`, `extern`, `problem` or `sweep`)" };

// E0101: a name is missing
template<> inline constexpr error_entry error_info< domain_name > = { "E0101", "expected the domain's name after `domain`" };
template<> inline constexpr error_entry error_info< place_name > = { "E0101", "expected a place name" };
template<> inline constexpr error_entry error_info< type_decl_name > = { "E0101", "expected the type's name after `type`" };
template<> inline constexpr error_entry error_info< object_name > = { "E0101", "expected an object name" };
template<> inline constexpr error_entry error_info< enum_name > = { "E0101", "expected the enumeration's name after `enum`" };
template<> inline constexpr error_entry error_info< enum_literal > = { "E0101", "expected an enumeration literal" };
template<> inline constexpr error_entry error_info< agent_name > = { "E0101", "expected the agent's name after `agent`" };
template<> inline constexpr error_entry error_info< attribute_name > = { "E0101", "expected the attribute's name after `attribute`" };
template<> inline constexpr error_entry error_info< action_name > = { "E0101", "expected the action's name after `action`" };
template<> inline constexpr error_entry error_info< task_name > = { "E0101", "expected the task's name after `task`" };
template<> inline constexpr error_entry error_info< method_name > = { "E0101", "expected the method's name after `method`" };
template<> inline constexpr error_entry error_info< trigger_name > = { "E0101", "expected the trigger's name after `trigger`" };
template<> inline constexpr error_entry error_info< extern_name > = { "E0101", "expected the function's name after `extern function`" };
template<> inline constexpr error_entry error_info< problem_name > = { "E0101", "expected the problem's name after `problem`" };
template<> inline constexpr error_entry error_info< sweep_name > = { "E0101", "expected the sweep's name after `sweep`" };
template<> inline constexpr error_entry error_info< agent_ref > = { "E0101", "expected an agent name" };
template<> inline constexpr error_entry error_info< attribute_ref > = { "E0101", "expected an attribute name" };
template<> inline constexpr error_entry error_info< problem_ref > = { "E0101", "expected the name of the base problem" };
template<> inline constexpr error_entry error_info< bound_variable > = { "E0101", "expected a variable name" };
template<> inline constexpr error_entry error_info< param > = { "E0101", "expected a parameter `NAME : TYPE`" };
template<> inline constexpr error_entry error_info< agent_list > = { "E0101", "expected the agents' names after `by`" };
template<> inline constexpr error_entry error_info< lvalue > = { "E0101", "expected an attribute instance (`name` or `name(args)`)" };

// E0102: a statement or declaration is not terminated
template<> inline constexpr error_entry error_info< domain_end > = { "E0102", "expected `;` after the domain name" };
template<> inline constexpr error_entry error_info< place_end > = { "E0102", "expected `,` or `;` after the place name" };
template<> inline constexpr error_entry error_info< type_end > = { "E0102", "expected `;` after the type name" };
template<> inline constexpr error_entry error_info< object_end > = { "E0102", "expected `;` after the object type" };
template<> inline constexpr error_entry error_info< enum_end > = { "E0102", "expected `;` after the enumeration's `}`" };
template<> inline constexpr error_entry error_info< agent_end > = { "E0102", "expected `;` after the agent kind" };
template<> inline constexpr error_entry error_info< attribute_end > = { "E0102", "expected `;` at the end of the attribute" };
template<> inline constexpr error_entry error_info< pre_end > = { "E0102", "expected `;` after the precondition" };
template<> inline constexpr error_entry error_info< done_end > = { "E0102", "expected `;` after the `done` condition" };
template<> inline constexpr error_entry error_info< cost_end > = { "E0102", "expected `;` after the cost" };
template<> inline constexpr error_entry error_info< effect_end > = { "E0102", "expected `;` after the effect" };
template<> inline constexpr error_entry error_info< assignment_end > = { "E0102", "expected `;` after the assignment" };
template<> inline constexpr error_entry error_info< subtask_end > = { "E0102", "expected `;` after the subtask" };
template<> inline constexpr error_entry error_info< communicate_cost_end > = { "E0102", "expected `;` after the communication cost" };
template<> inline constexpr error_entry error_info< about_end > = { "E0102", "expected `,` or `;` after the attribute name" };
template<> inline constexpr error_entry error_info< cost_decl_end > = { "E0102", "expected `;` after the cost" };
template<> inline constexpr error_entry error_info< extern_end > = { "E0102", "expected `;` after the result type" };
template<> inline constexpr error_entry error_info< first_end > = { "E0102", "expected `;` after the agent's name" };
template<> inline constexpr error_entry error_info< goal_end > = { "E0102", "expected `;` after the goal" };
template<> inline constexpr error_entry error_info< vary_end > = { "E0102", "expected `,` or `;` after the value" };

// E0103: braces
template<> inline constexpr error_entry error_info< enum_open > = { "E0103", "expected `{` and the literals of the enumeration" };
template<> inline constexpr error_entry error_info< enum_close > = { "E0103", "expected `,` or `}` after the enumeration literal" };
template<> inline constexpr error_entry error_info< action_body > = { "E0103", "expected `{` to open the action's body" };
template<> inline constexpr error_entry error_info< action_close > = { "E0103", "expected `}` to close the action's body" };
template<> inline constexpr error_entry error_info< task_body > = { "E0103", "expected `{` to open the task's body" };
template<> inline constexpr error_entry error_info< task_close > = { "E0103", "expected `}` to close the task's body" };
template<> inline constexpr error_entry error_info< subtask_block > = { "E0103", "expected `{` and a list of subtasks" };
template<> inline constexpr error_entry error_info< subtask_block_end > = { "E0103", "expected `}` to close the list of subtasks" };
template<> inline constexpr error_entry error_info< effect_block_end > = { "E0103", "expected `}` to close the effects" };
template<> inline constexpr error_entry error_info< if_block > = { "E0103", "expected `{` and the effects of the `if`" };
template<> inline constexpr error_entry error_info< else_block > = { "E0103", "expected `{` and the effects of the `else`" };
template<> inline constexpr error_entry error_info< effect_block > = { "E0103", "expected `{` and the effects of the `forall`" };
template<> inline constexpr error_entry error_info< assignment_block > = { "E0103", "expected `{` and a list of assignments" };
template<> inline constexpr error_entry error_info< assignment_block_end > = { "E0103", "expected `}` to close the assignments" };
template<> inline constexpr error_entry error_info< communicate_close > = { "E0103", "expected `}` to close the communication's clauses" };
template<> inline constexpr error_entry error_info< problem_body > = { "E0103", "expected `{` to open the problem's body" };
template<> inline constexpr error_entry error_info< problem_close > = { "E0103", "expected `}` to close the problem's body" };
template<> inline constexpr error_entry error_info< sweep_body > = { "E0103", "expected `{` and the sweep's `vary` dimensions" };
template<> inline constexpr error_entry error_info< sweep_close > = { "E0103", "expected `}` to close the sweep's body" };

// E0104: parentheses
template<> inline constexpr error_entry error_info< param_list > = { "E0104", "expected `(` and the parameters (write `()` when there are none)" };
template<> inline constexpr error_entry error_info< param_list_end > = { "E0104", "expected `,` or `)` after the parameter" };
template<> inline constexpr error_entry error_info< argument_list_end > = { "E0104", "expected `,` or `)` after the argument" };
template<> inline constexpr error_entry error_info< parenthesis_end > = { "E0104", "expected `)` to close the parenthesis" };
template<> inline constexpr error_entry error_info< quantifier_open > = { "E0104", "expected `(` and the quantified condition" };
template<> inline constexpr error_entry error_info< subtask_open > = { "E0104", "expected `(` after the subtask's name (write `name()` when there are no arguments)" };
template<> inline constexpr error_entry error_info< cost_open > = { "E0104", "expected `(` and the agent" };
template<> inline constexpr error_entry error_info< cost_close > = { "E0104", "expected `)` after the agent" };

// E0105: an expression is missing
template<> inline constexpr error_entry error_info< expr > = { "E0105", "expected an expression" };
template<> inline constexpr error_entry error_info< unary > = { "E0105", "expected an operand" };
template<> inline constexpr error_entry error_info< product > = { "E0105", "expected an operand after the operator" };
template<> inline constexpr error_entry error_info< sum > = { "E0105", "expected an operand after the comparison" };
template<> inline constexpr error_entry error_info< comparison > = { "E0105", "expected an operand after `and`" };
template<> inline constexpr error_entry error_info< conjunction > = { "E0105", "expected an operand after `or`" };
template<> inline constexpr error_entry error_info< pre_condition > = { "E0105", "expected a condition after `pre`" };
template<> inline constexpr error_entry error_info< done_condition > = { "E0105", "expected a condition after `done`" };
template<> inline constexpr error_entry error_info< if_condition > = { "E0105", "expected a condition after `if`" };
template<> inline constexpr error_entry error_info< method_guard_condition > = { "E0105", "expected a condition after `when`" };
template<> inline constexpr error_entry error_info< trigger_condition > = { "E0105", "expected a condition after `when`" };
template<> inline constexpr error_entry error_info< effect_value > = { "E0105", "expected the value to assign" };
template<> inline constexpr error_entry error_info< assignment_value > = { "E0105", "expected the value to assign" };
template<> inline constexpr error_entry error_info< default_value > = { "E0105", "expected the default value after `=`" };
template<> inline constexpr error_entry error_info< location > = { "E0105", "expected the attribute's location after `at`" };
template<> inline constexpr error_entry error_info< vary_value > = { "E0105", "expected a value" };
template<> inline constexpr error_entry error_info< goal_condition > = { "E0105", "expected a condition after `goal`" };

// E0106: a type is missing
template<> inline constexpr error_entry error_info< type_name > = { "E0106", "expected a type (`bool`, `int`, `place`, `agent`, a user type or an enumeration)" };
template<> inline constexpr error_entry error_info< type_ref > = { "E0106", "expected a type (`bool`, `int`, `place`, `agent`, a user type, an enumeration, or a union `A | B`)" };
template<> inline constexpr error_entry error_info< object_type > = { "E0106", "expected the objects' type" };
template<> inline constexpr error_entry error_info< forall_type > = { "E0106", "expected the type to range over" };

// E0113: agent kind
template<> inline constexpr error_entry error_info< agent_kind > = { "E0113", "expected `controllable` or `uncontrollable` after the agent's name" };

// E0114: observability
template<> inline constexpr error_entry error_info< observability > = { "E0114", "expected the observability: `observable at EXPR`, `observable position`, `inferable` or `hidden`" };
template<> inline constexpr error_entry error_info< observable_target > = { "E0114", "expected `at EXPR` or `position` after `observable`" };

// E0115: a block holds something that does not belong there
template<> inline constexpr error_entry error_info< action_clause > = { "E0115", "expected an action clause (`pre`, `done`, `effect` or `cost`) or `}`" };
template<> inline constexpr error_entry error_info< task_item > = { "E0115", "expected `method`, `done` or `}` in the task's body" };
template<> inline constexpr error_entry error_info< effect > = { "E0115", "expected an effect (`NAME = EXPR;`, `NAME += EXPR;`, `NAME -= EXPR;`, `if` or `forall`)" };
template<> inline constexpr error_entry error_info< effect_body > = { "E0115", "expected an effect or `{` after `effect`" };
template<> inline constexpr error_entry error_info< assignment > = { "E0115", "expected an assignment `NAME = EXPR;` or `}`" };
template<> inline constexpr error_entry error_info< subtask_call > = { "E0115", "expected a subtask `NAME(ARGS);` or `}`" };
template<> inline constexpr error_entry error_info< communicate_clause > = { "E0115", "expected `cost INT;`, `about ATTRIBUTES;` or `}`" };
template<> inline constexpr error_entry error_info< problem_clause > = { "E0115", "expected `init`, `belief`, `agenda`, `first`, `goal` or `}` in the problem" };
template<> inline constexpr error_entry error_info< vary > = { "E0115", "expected `vary` or `}` in the sweep" };
template<> inline constexpr error_entry error_info< vary_dimension > = { "E0115", "expected what to vary after `vary`: an attribute instance, `belief AGENT ...` or `first : ...`" };

// E0116: top-level cost
template<> inline constexpr error_entry error_info< cost_kind > = { "E0116", "expected `wait`, `idle` or `delay` after a top-level `cost` (costs of actions go inside the action)" };

// E0117: a required word or punctuation is missing
template<> inline constexpr error_entry error_info< colon > = { "E0117", "expected `:`" };
template<> inline constexpr error_entry error_info< object_colon > = { "E0117", "expected `,` or `:` and the objects' type" };
template<> inline constexpr error_entry error_info< attribute_colon > = { "E0117", "expected `:` and the attribute's value type" };
template<> inline constexpr error_entry error_info< extern_colon > = { "E0117", "expected `:` and the function's result type" };
template<> inline constexpr error_entry error_info< vary_colon > = { "E0117", "expected `:` and the values to vary over" };
template<> inline constexpr error_entry error_info< action_by > = { "E0117", "expected `by` and the agents that can perform the action" };
template<> inline constexpr error_entry error_info< task_by > = { "E0117", "expected `by` and the agents that have the task" };
template<> inline constexpr error_entry error_info< trigger_by > = { "E0117", "expected `by` and the agent the trigger belongs to" };
template<> inline constexpr error_entry error_info< trigger_when > = { "E0117", "expected `when` and the trigger's condition" };
template<> inline constexpr error_entry error_info< communicate_arrow > = { "E0117", "expected `->` and the agent being told" };
template<> inline constexpr error_entry error_info< extern_function > = { "E0117", "expected `function` after `extern`" };
template<> inline constexpr error_entry error_info< effect_operator > = { "E0117", "expected `=`, `+=` or `-=` after the attribute instance" };
template<> inline constexpr error_entry error_info< init_operator > = { "E0117", "expected `=` after the attribute instance" };
template<> inline constexpr error_entry error_info< sweep_of > = { "E0117", "expected `of` and the base problem" };

// E0118: an integer is missing
template<> inline constexpr error_entry error_info< cost_value > = { "E0118", "expected the cost after `cost`: an integer or an `int` expression" };
template<> inline constexpr error_entry error_info< method_weight_value > = { "E0118", "expected a positive integer weight after `weight`" };
template<> inline constexpr error_entry error_info< communicate_cost_value > = { "E0118", "expected an integer cost after `cost`" };
template<> inline constexpr error_entry error_info< cost_decl_value > = { "E0118", "expected an integer cost after `)`" };

// Constructs named in messages: "in action `move`" once the name is known, else the fallback.
struct context_entry {
    const char* named;    // followed by the name in backticks
    const char* unnamed;  // used before the name has been read
};
template< typename Rule > inline constexpr context_entry context_info = { nullptr, nullptr };
template<> inline constexpr context_entry context_info< domain_decl > = { "domain", "the `domain` declaration" };
template<> inline constexpr context_entry context_info< place_decl > = { nullptr, "a `place` declaration" };  // names a list, not itself
template<> inline constexpr context_entry context_info< type_decl > = { "type", "a `type` declaration" };
template<> inline constexpr context_entry context_info< object_decl > = { nullptr, "an `object` declaration" };
template<> inline constexpr context_entry context_info< enum_decl > = { "enum", "an `enum` declaration" };
template<> inline constexpr context_entry context_info< agent_decl > = { "agent", "an `agent` declaration" };
template<> inline constexpr context_entry context_info< attribute_decl > = { "attribute", "an `attribute` declaration" };
template<> inline constexpr context_entry context_info< action_decl > = { "action", "an `action` declaration" };
template<> inline constexpr context_entry context_info< task_decl > = { "task", "a `task` declaration" };
template<> inline constexpr context_entry context_info< method_decl > = { "method", "a method" };
template<> inline constexpr context_entry context_info< trigger_decl > = { "trigger", "a `trigger` declaration" };
template<> inline constexpr context_entry context_info< communicate_decl > = { nullptr, "a `communicate` declaration" };
template<> inline constexpr context_entry context_info< cost_decl > = { nullptr, "a top-level `cost` declaration" };
template<> inline constexpr context_entry context_info< extern_decl > = { "function", "an `extern function` declaration" };
template<> inline constexpr context_entry context_info< problem_decl > = { "problem", "a `problem` declaration" };
template<> inline constexpr context_entry context_info< sweep_decl > = { "sweep", "a `sweep` declaration" };

// clang-format on

} // namespace hatp::grammar
