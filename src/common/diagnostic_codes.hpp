// The registry of diagnostic codes: every code any stage can report, in one table.
//
// A `Diagnostic`'s code (hatp.hpp) is a stable string such as "E0201", documented in
// docs/diagnostics.md. This table is the only place a code is spelt out: the grammar's error
// table, the parser, the checker and the API name codes through it (`code::unknown_name`), and
// the documentation test compares it, entry by entry, with the headings of docs/diagnostics.md.
// Each entry says
//   - the code and its short name (the C++ identifier the stages use);
//   - its title, the words after the code in the documentation's heading;
//   - the stage that reports it;
//   - whether it can be a consequence of a declaration that failed to parse (an unknown name,
//     a missing agent): after a syntax error, such diagnostics are kept only when the broken
//     text cannot have declared what they miss (api/domain.cpp).
// A new code is one line here and one section in docs/diagnostics.md; codes are never reused.
#pragma once

#include <cstddef>
#include <cstdint>
#include <iterator>
#include <string_view>

namespace hatp::diag {

enum class Stage : std::uint8_t { syntax, names, types, agents, problems, limits, warnings };

// clang-format off
// X(code, short name, title, stage, can follow a missing declaration)
#define HATP_DIAGNOSTIC_CODES(X) \
    X(E0100, expected_declaration, "expected a declaration", syntax, false) \
    X(E0101, expected_name, "expected a name", syntax, false) \
    X(E0102, expected_semicolon, "expected `;`", syntax, false) \
    X(E0103, expected_brace, "expected `{` or `}`", syntax, false) \
    X(E0104, expected_parenthesis, "expected `(` or `)`", syntax, false) \
    X(E0105, expected_expression, "expected an expression", syntax, false) \
    X(E0106, expected_type, "expected a type", syntax, false) \
    X(E0107, assign_in_condition, "`=` in a condition", syntax, false) \
    X(E0108, compare_in_assignment, "`==` in an assignment", syntax, false) \
    X(E0109, integer_out_of_range, "integer out of range", syntax, false) \
    X(E0110, nesting_too_deep, "nesting too deep", syntax, false) \
    X(E0111, invalid_utf8, "invalid UTF-8", syntax, false) \
    X(E0112, unterminated_comment, "unterminated block comment", syntax, false) \
    X(E0113, expected_agent_kind, "expected `controllable` or `uncontrollable`", syntax, false) \
    X(E0114, expected_observability, "expected the observability", syntax, false) \
    X(E0115, unexpected_in_block, "unexpected statement in a block", syntax, false) \
    X(E0116, top_level_cost_kind, "top-level `cost` without `wait`, `idle` or `delay`", syntax, false) \
    X(E0117, expected_word, "expected a word or punctuation", syntax, false) \
    X(E0118, expected_integer, "expected an integer", syntax, false) \
    X(E0119, too_many_syntax_errors, "too many syntax errors", syntax, false) \
    X(E0201, unknown_name, "unknown name", names, true) \
    X(E0202, unknown_type, "unknown type", names, true) \
    X(E0203, unknown_agent, "unknown agent", names, true) \
    X(E0204, unknown_action_or_task, "unknown action or task", names, true) \
    X(E0205, duplicate_declaration, "duplicate declaration", names, false) \
    X(E0206, unknown_attribute, "unknown attribute", names, true) \
    X(E0207, unknown_problem, "unknown problem", names, true) \
    X(E0208, self_outside, "`self` outside an action, a task or a trigger", names, false) \
    X(E0301, type_mismatch, "type mismatch", types, false) \
    X(E0302, wrong_argument_count, "wrong number of arguments", types, false) \
    X(E0303, not_comparable, "values that cannot be compared", types, false) \
    X(E0304, value_outside_type, "value outside the attribute's type", types, false) \
    X(E0305, parameter_type_not_allowed, "parameter type not allowed", types, false) \
    X(E0306, increment_on_non_int, "`+=`/`-=` on a non-`int` attribute", types, false) \
    X(E0307, negative_cost, "negative cost", types, false) \
    X(E0308, value_as_function, "a value used as a function", types, false) \
    X(E0310, constant_overflow, "overflow in a constant expression", types, false) \
    X(E0313, method_weight_below_one, "a method weight below 1", types, false) \
    X(E0401, not_one_controllable_agent, "not exactly one controllable agent", agents, true) \
    X(E0402, not_one_uncontrollable_agent, "not exactly one uncontrollable agent", agents, true) \
    X(E0403, subtask_of_other_agent, "a subtask the agent does not have", agents, true) \
    X(E0404, task_without_method, "task without a method", agents, true) \
    X(E0405, no_position_attribute, "no position attribute", agents, true) \
    X(E0406, second_position_attribute, "a second position attribute", agents, false) \
    X(E0407, position_signature, "wrong position signature", agents, false) \
    X(E0408, clause_twice, "a clause given twice", agents, false) \
    X(E0409, communicate_with_itself, "communication between an agent and itself", agents, false) \
    X(E0410, second_communicate, "a second `communicate`", agents, false) \
    X(E0411, domain_not_first, "`domain` missing, repeated or not first", agents, true) \
    X(E0412, delay_for_uncontrollable, "`cost delay` for the uncontrollable agent", agents, false) \
    X(E0501, instances_without_value, "instances left without a value", problems, true) \
    X(E0502, instance_set_twice, "an instance set twice", problems, false) \
    X(E0503, not_constant, "not a constant", problems, false) \
    X(E0504, problem_clause_twice, "a clause given twice in a problem", problems, false) \
    X(E0505, controllable_belief, "belief of the controllable agent", problems, false) \
    X(E0506, sweep_value_outside_type, "sweep value outside the type", problems, false) \
    X(E0507, sweep_dimension_twice, "the same dimension twice in a sweep", problems, false) \
    X(E0511, sweep_size, "a sweep with no dimension, or too many problems", problems, true) \
    X(E0601, too_many_instances, "too many attribute instances in all", limits, false) \
    X(E0602, quantifiers_too_deep, "quantifiers nested too deep", limits, false) \
    X(E0603, quantifiers_too_large, "nested quantifiers over too many combinations", limits, false) \
    X(E0604, out_of_memory, "out of memory while checking", limits, false) \
    X(W0001, unused_declaration, "unused declaration", warnings, true) \
    X(W0002, unobservable_location, "an observable attribute nobody can see", warnings, true) \
    X(W0003, recursion_without_action, "a task that can expand into itself before any action", warnings, true) \
    X(W0004, trigger_forever, "a trigger whose condition, once true, can never become false again", warnings, true) \
    X(W0005, unused_channel, "a channel the planner does not use", warnings, true) \
    X(W0008, robot_must_narrate, "a robot action the robot will have to narrate", warnings, true)
// clang-format on

struct CodeInfo {
    std::string_view code;   // "E0201"
    std::string_view name;   // "unknown_name"
    std::string_view title;  // "unknown name", as in the documentation's heading
    Stage stage;
    bool can_follow_missing_declaration;
};

#define HATP_DIAGNOSTIC_ENTRY(code, name, title, stage, follows) {#code, #name, title, Stage::stage, follows},
inline constexpr CodeInfo registry[] = {HATP_DIAGNOSTIC_CODES(HATP_DIAGNOSTIC_ENTRY)};
#undef HATP_DIAGNOSTIC_ENTRY

// A code as the stages name it: a position in the registry. Implicit from a string literal only
// when the literal is a registered code (checked while compiling), so `"E0201"` and
// `code::unknown_name` mean the same and an unregistered code does not build.
class Code {
public:
    consteval Code(const char* text) : index_(find(text)) {}
    constexpr const CodeInfo& info() const { return registry[index_]; }
    constexpr std::string_view text() const { return info().code; }
    constexpr bool operator==(const Code& other) const = default;

    static constexpr Code at(std::size_t index) { return Code(index, 0); }

private:
    constexpr Code(std::size_t index, int) : index_(index) {}
    static consteval std::size_t find(const char* text) {
        for (std::size_t k = 0; k < std::size(registry); ++k)
            if (registry[k].code == std::string_view(text)) return k;
        throw "diagnostic code not in the registry (src/common/diagnostic_codes.hpp)";
    }
    std::size_t index_;
};

namespace code {
#define HATP_DIAGNOSTIC_CONSTANT(code, name, title, stage, follows) inline constexpr Code name = #code;
HATP_DIAGNOSTIC_CODES(HATP_DIAGNOSTIC_CONSTANT)
#undef HATP_DIAGNOSTIC_CONSTANT
} // namespace code

// The registry entry of a code as written in a `Diagnostic`; nullptr when it is not a code.
constexpr const CodeInfo* find_code(std::string_view text) {
    for (const CodeInfo& info : registry)
        if (info.code == text) return &info;
    return nullptr;
}

} // namespace hatp::diag
