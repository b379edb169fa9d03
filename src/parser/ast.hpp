// The abstract syntax tree of one `.hatp` file.
//
// The parser (src/parser/parse.cpp) produces a `syntax::Module` from source text; the checker
// (src/semantics/) reads it and never changes it. Every node carries a `Span` (byte offsets into
// the file's text) so that later stages can point diagnostics at the exact source. Nodes are plain
// values: no pointers into the source, no PEGTL types, so the module outlives the parse.
#pragma once

#include <hatp/hatp.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace hatp::syntax {

// An identifier (or a keyword standing for a type, such as `place`) as written, with its span.
struct Name {
    std::string text;
    Span span;
};

enum class UnaryOp : std::uint8_t { logical_not, negate };
enum class BinaryOp : std::uint8_t { logical_or, logical_and, eq, ne, lt, le, gt, ge, add, sub, mul };

struct Expr {
    enum class Kind : std::uint8_t {
        boolean,   // `true` / `false`: bool_value
        integer,   // int_value
        name,      // a constant, parameter, quantifier variable or nullary attribute: name
        self,      // `self`
        call,      // `name(args)`: an attribute instance read or an extern function call
        unary,     // unary_op args[0]
        binary,    // args[0] binary_op args[1]; `and`/`or`: a flat chain args[0] op args[1] op … (n >= 2)
        exists,    // `exists name : type_name ( args[0] )`
        forall,    // `forall name : type_name ( args[0] )`
    };
    Kind kind = Kind::boolean;
    Span span;
    bool bool_value = false;
    std::int64_t int_value = 0;
    Name name;
    Name type_name;
    UnaryOp unary_op = UnaryOp::logical_not;
    BinaryOp binary_op = BinaryOp::logical_or;
    bool parenthesised = false;  // written as `( e )`; kept for faithful dumps
    std::vector<Expr> args;
};

// `bool`, `int`, `place`, `agent`, a user type or enum, or a union `A | B | ...`.
struct TypeRef {
    std::vector<Name> alternatives;
    Span span;
};

struct Param {
    Name name;
    TypeRef type;
    Span span;
};

// `name` or `name(args)`: an attribute instance being written (or varied).
struct LValue {
    Name attribute;
    bool has_parens = false;
    std::vector<Expr> args;
    Span span;
};

struct Effect {
    enum class Kind : std::uint8_t {
        assign,     // target = value
        add,        // target += value
        subtract,   // target -= value
        if_else,    // if condition { then_effects } [else { else_effects }]
        forall,     // forall variable : variable_type { then_effects }
    };
    Kind kind = Kind::assign;
    Span span;
    LValue target;
    Expr value;
    Expr condition;
    std::vector<Effect> then_effects;
    bool has_else = false;
    std::vector<Effect> else_effects;
    Name variable;
    Name variable_type;
};

// `NAME(args);` inside a method body, a trigger or an agenda.
struct SubtaskCall {
    Name name;
    std::vector<Expr> args;
    Span span;
};

struct Assignment {
    LValue target;
    Expr value;
    Span span;
};

struct IntLiteral {
    std::int64_t value = 0;
    Span span;
};

struct DomainDecl {
    Name name;
};
struct PlaceDecl {
    std::vector<Name> names;
};
struct TypeDecl {
    Name name;
};
struct ObjectDecl {
    std::vector<Name> names;
    Name type;
};
struct EnumDecl {
    Name name;
    std::vector<Name> literals;
};
struct AgentDecl {
    Name name;
    bool controllable = false;
    Span kind_span;  // the `controllable` / `uncontrollable` keyword
};

enum class Observability : std::uint8_t { observable, position, inferable, hidden };

struct AttributeDecl {
    Name name;
    bool has_parens = false;
    std::vector<Param> params;
    TypeRef type;
    Observability observability = Observability::hidden;
    Span observability_span;
    std::optional<Expr> location;  // `observable at EXPR` / `inferable at EXPR`
    bool refutable = false;        // X4: `observable … refutable`
    Span refutable_span;
    std::optional<Expr> default_value;
};

struct ActionDecl {
    Name name;
    std::vector<Param> params;
    std::vector<Name> agents;
    // Each clause at most once: the parser keeps every occurrence so the checker can point at
    // the second one.
    std::vector<Expr> pre;
    std::vector<Expr> done;
    std::vector<std::vector<Effect>> effects;  // one entry per `effect` clause
    std::vector<Span> effect_spans;
    // One entry per `cost` clause: an integer literal's value, or 0 with the expression's span
    // when the clause is an expression (X6), which is then in `cost_expression` (first clause only).
    std::vector<IntLiteral> cost;
    std::optional<Expr> cost_expression;
};

struct MethodDecl {
    Name name;
    std::optional<IntLiteral> weight;  // X5: `weight N`
    std::optional<Expr> guard;
    std::vector<SubtaskCall> body;
    Span span;
    std::string doc;
};

struct TaskDecl {
    Name name;
    std::vector<Param> params;
    std::vector<Name> agents;
    std::vector<Expr> done;  // at most one is legal
    std::vector<MethodDecl> methods;
};

struct TriggerDecl {
    Name name;
    Name agent;
    Expr condition;
    std::vector<SubtaskCall> body;
};

struct CommunicateDecl {
    Name from;
    Name to;
    std::vector<IntLiteral> cost;  // at most one is legal
    bool has_about = false;
    std::vector<Name> about;
};

struct CostDecl {
    enum class Kind : std::uint8_t { wait, idle, delay };  // delay: the 2023 rules' DELAY step
    Kind kind = Kind::wait;
    Name agent;
    IntLiteral value;
};

struct ExternDecl {
    Name name;
    std::vector<Param> params;
    TypeRef result;
};

struct InitBlock {
    std::vector<Assignment> assignments;
    Span span;
};
struct BeliefBlock {
    Name agent;
    std::vector<Assignment> assignments;
    Span span;
};
struct AgendaBlock {
    Name agent;
    std::vector<SubtaskCall> subtasks;
    Span span;
};
struct FirstClause {
    Name agent;
    Span span;
};

struct ProblemDecl {
    Name name;
    // Each clause may legally appear once (belief/agenda once per agent); all occurrences are
    // kept, in source order, for the checker to diagnose.
    std::vector<InitBlock> inits;
    std::vector<BeliefBlock> beliefs;
    std::vector<AgendaBlock> agendas;
    std::vector<FirstClause> firsts;
    std::vector<Expr> goals;  // X3: `goal EXPR;` (at most one is legal)
};

struct Vary {
    enum class Kind : std::uint8_t { truth, belief, first };
    Kind kind = Kind::truth;
    Name agent;             // belief: whose belief
    LValue target;          // truth / belief
    std::vector<Expr> values;     // truth / belief
    std::vector<Name> agents;     // first
    std::string header;     // the dimension as written, normalised: `at(robot)`, `belief human pasta_at`, `first`
    Span span;
};

struct SweepDecl {
    Name name;
    Name base;
    std::vector<Vary> dimensions;
};

using DeclBody = std::variant<DomainDecl, PlaceDecl, TypeDecl, ObjectDecl, EnumDecl, AgentDecl,
                              AttributeDecl, ActionDecl, TaskDecl, TriggerDecl, CommunicateDecl,
                              CostDecl, ExternDecl, ProblemDecl, SweepDecl>;

struct Decl {
    DeclBody body;
    Span span;         // the whole declaration
    Span keyword_span; // its leading keyword
    std::string doc;   // the `///` comment lines directly above, without the slashes, joined by '\n'
};

// Text the parser skipped to recover from a syntax error: a whole top-level declaration, or a
// statement inside a block. Its words tell which names the broken text might have declared or
// used, so that later stages can tell a consequence of the syntax error from a new mistake.
struct SkippedText {
    Span span;
    bool declaration = false;        // a top-level declaration (else a statement in a block)
    std::vector<std::string> words;  // its identifiers and keywords, in order (comments left out)
};

// A syntax error where one of a few keywords was expected and a word was found (`actoin`,
// `uncontrolable`): later stages may suggest the closest keyword.
struct ExpectedKeyword {
    Span found;                           // the word, as the diagnostic's span
    std::vector<std::string_view> words;  // the keywords that fit there (static strings)
};

struct Module {
    std::vector<Decl> decls;
    std::vector<SkippedText> skipped;  // in source order
    std::vector<ExpectedKeyword> expected_keywords;
};

// Text to AST. Syntax diagnostics (codes E01xx) are appended to `diagnostics`; the module holds
// every declaration that parsed, so the checker can still report what it finds in them.
Module parse(std::string_view text, std::vector<Diagnostic>& diagnostics);

// A readable, indented rendering of the tree (for `hatp dump --stage ast`).
std::string dump(const Module& module, std::string_view text);

} // namespace hatp::syntax
