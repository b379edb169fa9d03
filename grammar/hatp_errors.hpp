// Syntax error messages and construct names for the `.hatp` grammar.
//
// `error_info< Rule >` gives every rule that can fail at an error point (inside `must`/`if_must`)
// its stable code (from the registry, common/diagnostic_codes.hpp) and its message; the parser's
// control class refuses to compile when a rule that can raise has no entry. `context_info< Rule >`
// names the constructs that messages mention ("…, in action `move`"). Messages are lowercase,
// without a trailing period, with code in backticks.
#pragma once

#include "hatp_grammar.hpp"

#include "common/diagnostic_codes.hpp"

#include <array>
#include <string_view>

namespace hatp::grammar {

namespace code = diag::code;

struct error_entry {
    diag::Code code;
    const char* message;
};

template< typename Rule > inline constexpr error_entry error_info = { code::expected_declaration, nullptr };

// Wrappers carry the message of the rule they wrap.
template< typename Rule > inline constexpr error_entry error_info< p< Rule > > = error_info< Rule >;
template< typename Rule > inline constexpr error_entry error_info< comma_list< Rule > > = error_info< Rule >;

// clang-format off

// E0100: nothing here starts a declaration
template<> inline constexpr error_entry error_info< declaration > = { code::expected_declaration, "expected a declaration (`domain`, `place`, `type`, `object`, `enum`, `agent`, `attribute`, `action`, `task`, `trigger`, `communicate`, `cost`, `extern`, `problem` or `sweep`)" };

// E0101: a name is missing
template<> inline constexpr error_entry error_info< domain_name > = { code::expected_name, "expected the domain's name after `domain`" };
template<> inline constexpr error_entry error_info< place_name > = { code::expected_name, "expected a place name" };
template<> inline constexpr error_entry error_info< type_decl_name > = { code::expected_name, "expected the type's name after `type`" };
template<> inline constexpr error_entry error_info< object_name > = { code::expected_name, "expected an object name" };
template<> inline constexpr error_entry error_info< enum_name > = { code::expected_name, "expected the enumeration's name after `enum`" };
template<> inline constexpr error_entry error_info< enum_literal > = { code::expected_name, "expected an enumeration literal" };
template<> inline constexpr error_entry error_info< agent_name > = { code::expected_name, "expected the agent's name after `agent`" };
template<> inline constexpr error_entry error_info< attribute_name > = { code::expected_name, "expected the attribute's name after `attribute`" };
template<> inline constexpr error_entry error_info< action_name > = { code::expected_name, "expected the action's name after `action`" };
template<> inline constexpr error_entry error_info< task_name > = { code::expected_name, "expected the task's name after `task`" };
template<> inline constexpr error_entry error_info< method_name > = { code::expected_name, "expected the method's name after `method`" };
template<> inline constexpr error_entry error_info< trigger_name > = { code::expected_name, "expected the trigger's name after `trigger`" };
template<> inline constexpr error_entry error_info< extern_name > = { code::expected_name, "expected the function's name after `extern function`" };
template<> inline constexpr error_entry error_info< problem_name > = { code::expected_name, "expected the problem's name after `problem`" };
template<> inline constexpr error_entry error_info< sweep_name > = { code::expected_name, "expected the sweep's name after `sweep`" };
template<> inline constexpr error_entry error_info< agent_ref > = { code::expected_name, "expected an agent name" };
template<> inline constexpr error_entry error_info< attribute_ref > = { code::expected_name, "expected an attribute name" };
template<> inline constexpr error_entry error_info< problem_ref > = { code::expected_name, "expected the name of the base problem after `of`" };
template<> inline constexpr error_entry error_info< bound_variable > = { code::expected_name, "expected the variable's name after `exists` or `forall`" };
template<> inline constexpr error_entry error_info< param > = { code::expected_name, "expected a parameter `NAME : TYPE`" };
template<> inline constexpr error_entry error_info< agent_list > = { code::expected_name, "expected the agents' names after `by`" };
template<> inline constexpr error_entry error_info< lvalue > = { code::expected_name, "expected an attribute instance (`name` or `name(args)`)" };

// E0102: a statement or declaration is not terminated
template<> inline constexpr error_entry error_info< domain_end > = { code::expected_semicolon, "expected `;` after the domain name" };
template<> inline constexpr error_entry error_info< place_end > = { code::expected_semicolon, "expected `,` or `;` after the place name" };
template<> inline constexpr error_entry error_info< type_end > = { code::expected_semicolon, "expected `;` after the type name" };
template<> inline constexpr error_entry error_info< object_end > = { code::expected_semicolon, "expected `;` after the object type" };
template<> inline constexpr error_entry error_info< enum_end > = { code::expected_semicolon, "expected `;` after the enumeration's `}`" };
template<> inline constexpr error_entry error_info< agent_end > = { code::expected_semicolon, "expected `;` after the agent kind" };
template<> inline constexpr error_entry error_info< attribute_end > = { code::expected_semicolon, "expected `;` at the end of the attribute" };
template<> inline constexpr error_entry error_info< pre_end > = { code::expected_semicolon, "expected `;` after the precondition" };
template<> inline constexpr error_entry error_info< done_end > = { code::expected_semicolon, "expected `;` after the `done` condition" };
template<> inline constexpr error_entry error_info< cost_end > = { code::expected_semicolon, "expected `;` after the cost" };
template<> inline constexpr error_entry error_info< effect_end > = { code::expected_semicolon, "expected `;` after the effect" };
template<> inline constexpr error_entry error_info< assignment_end > = { code::expected_semicolon, "expected `;` after the assignment" };
template<> inline constexpr error_entry error_info< subtask_end > = { code::expected_semicolon, "expected `;` after the subtask" };
template<> inline constexpr error_entry error_info< communicate_cost_end > = { code::expected_semicolon, "expected `;` after the communication cost" };
template<> inline constexpr error_entry error_info< about_end > = { code::expected_semicolon, "expected `,` or `;` after the attribute name" };
template<> inline constexpr error_entry error_info< cost_decl_end > = { code::expected_semicolon, "expected `;` after the cost" };
template<> inline constexpr error_entry error_info< extern_end > = { code::expected_semicolon, "expected `;` after the result type" };
template<> inline constexpr error_entry error_info< first_end > = { code::expected_semicolon, "expected `;` after the agent's name" };
template<> inline constexpr error_entry error_info< goal_end > = { code::expected_semicolon, "expected `;` after the goal" };
template<> inline constexpr error_entry error_info< vary_end > = { code::expected_semicolon, "expected `,` or `;` after the value" };

// E0103: braces
template<> inline constexpr error_entry error_info< enum_open > = { code::expected_brace, "expected `{` and the literals of the enumeration" };
template<> inline constexpr error_entry error_info< enum_close > = { code::expected_brace, "expected `,` or `}` after the enumeration literal" };
template<> inline constexpr error_entry error_info< action_body > = { code::expected_brace, "expected `{` to open the action's body" };
template<> inline constexpr error_entry error_info< action_close > = { code::expected_brace, "expected `}` to close the action's body" };
template<> inline constexpr error_entry error_info< task_body > = { code::expected_brace, "expected `{` to open the task's body" };
template<> inline constexpr error_entry error_info< task_close > = { code::expected_brace, "expected `}` to close the task's body" };
template<> inline constexpr error_entry error_info< subtask_block > = { code::expected_brace, "expected `{` and a list of subtasks" };
template<> inline constexpr error_entry error_info< subtask_block_end > = { code::expected_brace, "expected `}` to close the list of subtasks" };
template<> inline constexpr error_entry error_info< effect_block_end > = { code::expected_brace, "expected `}` to close the effects" };
template<> inline constexpr error_entry error_info< if_block > = { code::expected_brace, "expected `{` and the effects of the `if`" };
template<> inline constexpr error_entry error_info< else_block > = { code::expected_brace, "expected `{` and the effects of the `else`" };
template<> inline constexpr error_entry error_info< effect_block > = { code::expected_brace, "expected `{` and the effects of the `forall`" };
template<> inline constexpr error_entry error_info< assignment_block > = { code::expected_brace, "expected `{` and a list of assignments" };
template<> inline constexpr error_entry error_info< assignment_block_end > = { code::expected_brace, "expected `}` to close the assignments" };
template<> inline constexpr error_entry error_info< communicate_close > = { code::expected_brace, "expected `}` to close the communication's clauses" };
template<> inline constexpr error_entry error_info< problem_body > = { code::expected_brace, "expected `{` to open the problem's body" };
template<> inline constexpr error_entry error_info< problem_close > = { code::expected_brace, "expected `}` to close the problem's body" };
template<> inline constexpr error_entry error_info< sweep_body > = { code::expected_brace, "expected `{` and the sweep's `vary` dimensions" };
template<> inline constexpr error_entry error_info< sweep_close > = { code::expected_brace, "expected `}` to close the sweep's body" };

// E0104: parentheses
template<> inline constexpr error_entry error_info< param_list > = { code::expected_parenthesis, "expected `(` and the parameters (write `()` when there are none)" };
template<> inline constexpr error_entry error_info< param_list_end > = { code::expected_parenthesis, "expected `,` or `)` after the parameter" };
template<> inline constexpr error_entry error_info< argument_list_end > = { code::expected_parenthesis, "expected `,` or `)` after the argument" };
template<> inline constexpr error_entry error_info< parenthesis_end > = { code::expected_parenthesis, "expected `)` to close the parenthesis" };
template<> inline constexpr error_entry error_info< quantifier_open > = { code::expected_parenthesis, "expected `(` and the quantified condition" };
template<> inline constexpr error_entry error_info< subtask_open > = { code::expected_parenthesis, "expected `(` after the subtask's name (write `name()` when there are no arguments)" };
template<> inline constexpr error_entry error_info< cost_open > = { code::expected_parenthesis, "expected `(` and the agent whose cost this is" };
template<> inline constexpr error_entry error_info< cost_close > = { code::expected_parenthesis, "expected `)` after the agent" };

// E0105: an expression is missing
template<> inline constexpr error_entry error_info< expr > = { code::expected_expression, "expected an expression" };
template<> inline constexpr error_entry error_info< unary > = { code::expected_expression, "expected an operand" };
template<> inline constexpr error_entry error_info< product > = { code::expected_expression, "expected an operand after the operator" };
template<> inline constexpr error_entry error_info< sum > = { code::expected_expression, "expected an operand after the comparison operator" };
template<> inline constexpr error_entry error_info< comparison > = { code::expected_expression, "expected an operand after `and`" };
template<> inline constexpr error_entry error_info< conjunction > = { code::expected_expression, "expected an operand after `or`" };
template<> inline constexpr error_entry error_info< pre_condition > = { code::expected_expression, "expected a condition after `pre`" };
template<> inline constexpr error_entry error_info< done_condition > = { code::expected_expression, "expected a condition after `done`" };
template<> inline constexpr error_entry error_info< if_condition > = { code::expected_expression, "expected a condition after `if`" };
template<> inline constexpr error_entry error_info< method_guard_condition > = { code::expected_expression, "expected a condition after `when`" };
template<> inline constexpr error_entry error_info< trigger_condition > = { code::expected_expression, "expected a condition after `when`" };
template<> inline constexpr error_entry error_info< effect_value > = { code::expected_expression, "expected the value to assign" };
template<> inline constexpr error_entry error_info< assignment_value > = { code::expected_expression, "expected the value to assign" };
template<> inline constexpr error_entry error_info< default_value > = { code::expected_expression, "expected the default value after `=`" };
template<> inline constexpr error_entry error_info< location > = { code::expected_expression, "expected the attribute's location after `at`" };
template<> inline constexpr error_entry error_info< vary_value > = { code::expected_expression, "expected a value to vary over" };
template<> inline constexpr error_entry error_info< goal_condition > = { code::expected_expression, "expected a condition after `goal`" };

// E0106: a type is missing
template<> inline constexpr error_entry error_info< type_name > = { code::expected_type, "expected a type (`bool`, `int`, `place`, `agent`, a user type or an enumeration)" };
template<> inline constexpr error_entry error_info< type_ref > = { code::expected_type, "expected a type (`bool`, `int`, `place`, `agent`, a user type, an enumeration, or a union `A | B`)" };
template<> inline constexpr error_entry error_info< object_type > = { code::expected_type, "expected the objects' type after `:`" };
template<> inline constexpr error_entry error_info< forall_type > = { code::expected_type, "expected the type to range over" };

// E0113: agent kind
template<> inline constexpr error_entry error_info< agent_kind > = { code::expected_agent_kind, "expected `controllable` or `uncontrollable` after the agent's name" };

// E0114: observability
template<> inline constexpr error_entry error_info< observability > = { code::expected_observability, "expected the observability: `observable at EXPR`, `observable position`, `inferable` or `hidden`" };
template<> inline constexpr error_entry error_info< observable_target > = { code::expected_observability, "expected `at EXPR` or `position` after `observable`" };

// E0115: a block holds something that does not belong there
template<> inline constexpr error_entry error_info< action_clause > = { code::unexpected_in_block, "expected an action clause (`pre`, `done`, `effect` or `cost`) or `}`" };
template<> inline constexpr error_entry error_info< task_item > = { code::unexpected_in_block, "expected `method`, `done` or `}` in the task's body" };
template<> inline constexpr error_entry error_info< effect > = { code::unexpected_in_block, "expected an effect (`NAME = EXPR;`, `NAME += EXPR;`, `NAME -= EXPR;`, `if` or `forall`)" };
template<> inline constexpr error_entry error_info< effect_body > = { code::unexpected_in_block, "expected an effect or `{` after `effect`" };
template<> inline constexpr error_entry error_info< assignment > = { code::unexpected_in_block, "expected an assignment `NAME = EXPR;` or `}`" };
template<> inline constexpr error_entry error_info< subtask_call > = { code::unexpected_in_block, "expected a subtask `NAME(ARGS);` or `}`" };
template<> inline constexpr error_entry error_info< communicate_clause > = { code::unexpected_in_block, "expected `cost INT;`, `about ATTRIBUTES;` or `}`" };
template<> inline constexpr error_entry error_info< problem_clause > = { code::unexpected_in_block, "expected `init`, `belief`, `agenda`, `first`, `goal` or `}` in the problem" };
template<> inline constexpr error_entry error_info< vary > = { code::unexpected_in_block, "expected `vary` or `}` in the sweep" };
template<> inline constexpr error_entry error_info< vary_dimension > = { code::unexpected_in_block, "expected what to vary after `vary`: an attribute instance, `belief AGENT ...` or `first : ...`" };

// E0116: top-level cost
template<> inline constexpr error_entry error_info< cost_kind > = { code::top_level_cost_kind, "expected `wait`, `idle` or `delay` after a top-level `cost` (costs of actions go inside the action)" };

// E0117: a required word or punctuation is missing
template<> inline constexpr error_entry error_info< colon > = { code::expected_word, "expected `:`" };
template<> inline constexpr error_entry error_info< object_colon > = { code::expected_word, "expected `,` or `:` and the objects' type" };
template<> inline constexpr error_entry error_info< attribute_colon > = { code::expected_word, "expected `:` and the attribute's value type" };
template<> inline constexpr error_entry error_info< extern_colon > = { code::expected_word, "expected `:` and the function's result type" };
template<> inline constexpr error_entry error_info< vary_colon > = { code::expected_word, "expected `:` and the values to vary over" };
template<> inline constexpr error_entry error_info< action_by > = { code::expected_word, "expected `by` and the agents that can perform the action" };
template<> inline constexpr error_entry error_info< task_by > = { code::expected_word, "expected `by` and the agents that have the task" };
template<> inline constexpr error_entry error_info< trigger_by > = { code::expected_word, "expected `by` and the agent the trigger belongs to" };
template<> inline constexpr error_entry error_info< trigger_when > = { code::expected_word, "expected `when` and the trigger's condition" };
template<> inline constexpr error_entry error_info< communicate_arrow > = { code::expected_word, "expected `->` and the agent being told" };
template<> inline constexpr error_entry error_info< extern_function > = { code::expected_word, "expected `function` after `extern`" };
template<> inline constexpr error_entry error_info< effect_operator > = { code::expected_word, "expected `=`, `+=` or `-=` after the attribute instance" };
template<> inline constexpr error_entry error_info< init_operator > = { code::expected_word, "expected `=` after the attribute instance" };
template<> inline constexpr error_entry error_info< sweep_of > = { code::expected_word, "expected `of` and the base problem" };

// E0118: an integer is missing
template<> inline constexpr error_entry error_info< cost_value > = { code::expected_integer, "expected the cost after `cost`: an integer or an `int` expression" };
template<> inline constexpr error_entry error_info< method_weight_value > = { code::expected_integer, "expected a positive integer weight after `weight`" };
template<> inline constexpr error_entry error_info< communicate_cost_value > = { code::expected_integer, "expected an integer cost after `cost`" };
template<> inline constexpr error_entry error_info< cost_decl_value > = { code::expected_integer, "expected an integer cost after `)`" };

// The keywords that fit where a rule failed, for "did you mean" on a misspelt one (a word found
// where the rule wanted one of these). Rules without an entry get no keyword suggestion.
template< typename Rule > inline constexpr std::array< std::string_view, 0 > keyword_info = {};
template< typename Rule > inline constexpr auto keyword_info< p< Rule > > = keyword_info< Rule >;
template<> inline constexpr auto keyword_info< declaration > = declaration_words;
template<> inline constexpr std::array< std::string_view, 4 > keyword_info< action_clause > = { "pre", "done", "effect", "cost" };
template<> inline constexpr std::array< std::string_view, 2 > keyword_info< task_item > = { "method", "done" };
template<> inline constexpr std::array< std::string_view, 5 > keyword_info< problem_clause > = { "init", "belief", "agenda", "first", "goal" };
template<> inline constexpr std::array< std::string_view, 2 > keyword_info< communicate_clause > = { "cost", "about" };
template<> inline constexpr std::array< std::string_view, 1 > keyword_info< vary > = { "vary" };
template<> inline constexpr std::array< std::string_view, 2 > keyword_info< agent_kind > = { "controllable", "uncontrollable" };
template<> inline constexpr std::array< std::string_view, 3 > keyword_info< observability > = { "observable", "inferable", "hidden" };
template<> inline constexpr std::array< std::string_view, 2 > keyword_info< observable_target > = { "at", "position" };
template<> inline constexpr std::array< std::string_view, 3 > keyword_info< cost_kind > = { "wait", "idle", "delay" };
template<> inline constexpr std::array< std::string_view, 1 > keyword_info< extern_function > = { "function" };
template<> inline constexpr std::array< std::string_view, 1 > keyword_info< sweep_of > = { "of" };
template<> inline constexpr std::array< std::string_view, 1 > keyword_info< action_by > = { "by" };
template<> inline constexpr std::array< std::string_view, 1 > keyword_info< task_by > = { "by" };
template<> inline constexpr std::array< std::string_view, 1 > keyword_info< trigger_by > = { "by" };
template<> inline constexpr std::array< std::string_view, 1 > keyword_info< trigger_when > = { "when" };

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
