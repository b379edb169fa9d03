// The compact intermediate representation the planner runs on.
//
// Built once by `sema::compile` from a checked AST and immutable afterwards; every planner run
// shares it through `std::shared_ptr<const ir::Domain>`. Everything is dense and numbered:
//   - every constant (place, object, enum literal, agent) has a global `ConstId`, so a value of any
//     constant type, union or not, is one integer;
//   - every attribute instance (attribute × parameter constants) has an `InstanceId`; a state is a
//     flat `std::vector<Value>` indexed by instance;
//   - expressions are nodes in one pool, referring to instances, parameters and constants by
//     number: evaluation does no name lookups and no string compares.
// Names live in side tables and are used only for printing.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace hatp::ir {

using Value = std::int64_t;  // bool: 0/1; int: itself; constants: their ConstId
using ConstId = std::int32_t;
using InstanceId = std::int32_t;
using AttrId = std::int32_t;
using ExprId = std::int32_t;  // index into Domain::exprs
using BaseTypeId = std::int32_t;

inline constexpr ExprId no_expr = -1;

// Base types: 0 bool, 1 int, 2 place, 3 agent, then user types and enums in declaration order.
inline constexpr BaseTypeId type_bool = 0;
inline constexpr BaseTypeId type_int = 1;
inline constexpr BaseTypeId type_place = 2;
inline constexpr BaseTypeId type_agent = 3;

// A value type: a set of base types (a union has several). `bool` and `int` never mix with
// constant types.
struct Type {
    std::vector<BaseTypeId> bases;  // sorted, unique
    bool contains(BaseTypeId b) const;
    bool is_bool() const { return bases.size() == 1 && bases[0] == type_bool; }
    bool is_int() const { return bases.size() == 1 && bases[0] == type_int; }
};

struct BaseType {
    std::string name;
    std::vector<ConstId> constants;  // its constants in declaration order (empty for bool/int)
};

struct Constant {
    std::string name;
    BaseTypeId type = type_place;
};

// Agent roles: the controllable agent (robot) is 0, the uncontrollable one (human) is 1.
inline constexpr int robot = 0;
inline constexpr int human = 1;

// A parameter of an attribute, action, task or extern function. `domain` lists the constants it
// ranges over, in declaration order (empty for bool/int parameters, which attributes may not have).
struct Param {
    std::string name;
    Type type;
    std::vector<ConstId> domain;
};

enum class Observability : std::uint8_t { observable, position, inferable, hidden };

struct Attribute {
    std::string name;
    std::vector<Param> params;
    Type type;
    Observability observability = Observability::hidden;
    // X4: `refutable` (observable or position attributes only): situation assessment also
    // corrects a belief that places the instance where the human stands while it is not there.
    bool refutable = false;
    InstanceId first_instance = 0;  // instances are first_instance + mixed-radix index of args
    std::int32_t instance_count = 1;
    // For each parameter: ConstId -> position in that parameter's domain, or -1 (size = #consts).
    std::vector<std::vector<std::int32_t>> domain_position;
    // `at EXPR` as written, for any observability (the planner reads `Instance::location`, set
    // for observable attributes only); no_expr without one. For the lints.
    ExprId location = no_expr;
};

struct Instance {
    AttrId attribute = 0;
    std::vector<ConstId> args;  // the parameter constants
    std::string text;           // `balls(box1)`, `stove`
    // `observable at EXPR`: the location, evaluated in the truth with the attribute's parameters
    // bound to `args` (slots 0..n-1). For the position attribute: no_expr (its value is where it is).
    ExprId location = no_expr;
};

// Expression nodes. Children are in `Domain::expr_children[first_child .. first_child+child_count)`.
// Variables (parameters of the enclosing action/task/trigger, then quantifier variables) are
// numbered slots of one binding array; `self` is the acting agent's ConstId.
struct Expr {
    enum class Op : std::uint8_t {
        constant,      // value
        variable,      // slot
        self,
        read,          // instance `value` (an attribute read with constant or no arguments)
        read_indexed,  // attribute `value`, children = argument expressions
        call,          // extern function `value`, children = arguments
        logical_not,
        negate,
        add, sub, mul,
        eq, ne, lt, le, gt, ge,
        logical_and, logical_or,   // short-circuit, left to right, two or more children (a flat chain)
        exists, forall,            // slot = variable, value = BaseTypeId... see `quantifier_domain`
    };
    Op op = Op::constant;
    Value value = 0;
    std::int32_t slot = 0;
    std::int32_t first_child = 0;
    std::int32_t child_count = 0;
    std::int32_t quantifier_domain = 0;  // exists/forall: index into Domain::domains
    BaseTypeId constant_type = type_int;  // constant: the value's base type (for printing only)
    std::uint32_t source_begin = 0;      // for run-time error messages
    std::uint32_t source_end = 0;
};

// Effects of an action, a tree with children in `Domain::effect_children`.
struct Effect {
    enum class Kind : std::uint8_t { assign, add, subtract, if_else, forall };
    Kind kind = Kind::assign;
    AttrId attribute = 0;       // assign/add/subtract: the target attribute
    std::vector<ExprId> args;   // ... and its argument expressions
    ExprId value = no_expr;     // assign/add/subtract: right-hand side
    ExprId condition = no_expr; // if_else
    std::vector<std::int32_t> then_effects;  // indices into Domain::effects
    std::vector<std::int32_t> else_effects;
    std::int32_t slot = 0;               // forall: the variable's slot
    std::int32_t quantifier_domain = 0;  // forall: index into Domain::domains
};

// A call in a method body, trigger or agenda: an action or a task of the same agent.
struct Subtask {
    bool is_action = false;
    std::int32_t target = 0;      // index into Domain::actions or Domain::tasks
    std::vector<ExprId> args;     // evaluated when the method is applied
};

// An operator as one agent has it (an action `by robot, human` becomes two `Action`s).
struct Action {
    std::string name;
    int agent = robot;
    std::vector<Param> params;
    std::int32_t slot_count = 0;  // params + quantifier variables
    ExprId pre = no_expr;         // no_expr: true
    ExprId done = no_expr;        // no_expr: never done
    std::vector<std::int32_t> effects;  // top-level effects, indices into Domain::effects
    std::int64_t cost = 1;        // a constant cost (when cost_expr is no_expr)
    // X6: `cost EXPR;` that is not a constant: evaluated in the actor's state before the action,
    // parameters bound; a negative value at run time is an ERROR.
    ExprId cost_expr = no_expr;
};

struct Method {
    std::string name;
    std::int64_t weight = 1;  // X5: `weight N` (>= 1), the human's relative preference
    ExprId guard = no_expr;  // no_expr: always applicable
    std::vector<Subtask> body;
};

// A task as one agent has it (keyed by name and agent).
struct Task {
    std::string name;
    int agent = robot;
    std::vector<Param> params;
    std::int32_t slot_count = 0;
    ExprId done = no_expr;
    std::vector<Method> methods;
    std::uint32_t source_begin = 0;  // the task's name as written, for the lints' warnings
    std::uint32_t source_end = 0;
};

struct Trigger {
    std::string name;
    int agent = robot;
    std::int32_t slot_count = 0;
    ExprId condition = no_expr;
    std::vector<Subtask> body;  // arguments evaluated with no parameters bound
    std::uint32_t source_begin = 0;  // the trigger's name as written, for the lints' warnings
    std::uint32_t source_end = 0;
};

struct Channel {
    bool exists = false;               // a `communicate robot -> human` declaration was given
    std::int64_t cost = 3;
    std::vector<bool> about_instance;  // per instance: may be communicated
};

struct ExternFunction {
    std::string name;
    std::vector<Param> params;
    Type result;
};

// A ground task or action call (constant arguments), as in an initial agenda.
struct GroundCall {
    bool is_action = false;
    std::int32_t target = 0;
    std::vector<Value> args;
};

struct Problem {
    std::string name;
    std::vector<Value> truth;  // one value per instance
    // Overrides of the human's initial belief (everything else starts equal to the truth).
    std::vector<std::pair<InstanceId, Value>> human_belief;
    std::vector<GroundCall> agenda[2];
    int first = robot;
    // X3: `goal EXPR;`, evaluated in the truth when both agendas are empty (no_expr: true).
    ExprId goal = no_expr;
    std::string goal_text;  // as written, for messages
};

struct Dimension {
    enum class Kind : std::uint8_t { truth, belief, first };
    Kind kind = Kind::truth;
    InstanceId instance = 0;     // truth / belief (belief: always the human's)
    std::vector<Value> values;   // truth / belief: the values; first: agent roles (0/1)
    std::string header;          // `at(robot)`, `belief human pasta_at`, `first`
    std::vector<std::string> value_texts;
};

struct Sweep {
    std::string name;
    std::int32_t base_problem = 0;
    std::vector<Dimension> dimensions;  // first is the most significant digit
    std::uint64_t problem_count() const;
};

struct Domain {
    std::string name;
    std::vector<BaseType> base_types;
    std::vector<Constant> constants;
    ConstId agent_constant[2] = {0, 0};  // the robot's and the human's ConstId
    std::vector<Attribute> attributes;
    std::vector<Instance> instances;
    AttrId position_attribute = 0;
    InstanceId position_instance[2] = {0, 0};  // at(robot), at(human)

    std::vector<Expr> exprs;
    std::vector<ExprId> expr_children;
    std::vector<Effect> effects;
    std::vector<std::vector<ConstId>> domains;  // quantifier domains

    std::vector<Action> actions;
    std::vector<Task> tasks;
    std::vector<Trigger> triggers;  // in declaration order (X2: each fires on its condition's rising edge)
    std::vector<ExternFunction> functions;
    Channel channel;  // robot -> human
    std::int64_t wait_cost[2] = {0, 2};
    std::int64_t idle_cost[2] = {0, 0};
    std::int64_t delay_cost = 0;  // the controllable agent's DELAY step (planning.md §9.4, `cost delay(robot) N;`)

    std::vector<Problem> problems;
    std::vector<Sweep> sweeps;

    // Printing helpers.
    std::string value_text(const Type& type, Value v) const;   // `true`, `3`, `kitchen`
    std::string type_text(const Type& type) const;              // `place | agent` (empty: ``)
    std::string value_text(InstanceId instance, Value v) const;
    int role_of_constant(ConstId c) const;  // 0/1 for the two agents, -1 otherwise
    const Type& instance_type(InstanceId i) const { return attributes[instances[i].attribute].type; }
};

// Readable dump (for `hatp dump --stage ir`).
std::string dump(const Domain& domain);

} // namespace hatp::ir
