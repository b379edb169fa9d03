// The checker's private header: the state every stage of the checker shares (check.hpp is the
// public face; nothing outside src/semantics/check*.cpp includes this file).
//
// The checker runs in stages, one file each, all members of one `Checker` over shared symbol
// tables:
//   check_symbols.cpp       collect every declaration into the symbol tables (declarations may
//                           come in any order) and resolve type, parameter and agent names
//   check_expressions.cpp   type-check expressions, assignment targets, effects and subtask calls,
//                           emitting their IR
//   check_folding.cpp       constant folding and constant evaluation (problem values, the
//                           partial evaluation the lints use)
//   check_declarations.cpp  extern functions, attributes, actions, tasks and triggers: each
//                           checked once and lowered to IR; a declaration both agents share is
//                           lowered for the second by copying what checking it emitted
//   check_problems.cpp      communication, costs, problems and sweeps
//   check_lints.cpp         warnings, read from the IR and the symbol tables only (W0005, a
//                           `communicate human -> robot` the IR does not keep, is reported
//                           where that declaration is checked)
//   check.cpp               the order of the stages
// Errors never stop a stage: an expression that fails to type gets the empty "error type", which
// is compatible with everything, so one mistake yields one diagnostic.
#pragma once

#include "common/diagnostic_codes.hpp"
#include "common/plural.hpp"
#include "semantics/check.hpp"
#include "semantics/suggest.hpp"

#include <fmt/format.h>

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

namespace hatp::sema::detail {

namespace code = diag::code;
using syntax::BinaryOp;
using syntax::UnaryOp;

// Constant folding (check_folding.cpp): the value of an operator over constant operands;
// nullopt when the result overflows `ir::Value` (E0310).
std::optional<ir::Value> fold_unary(ir::Expr::Op op, ir::Value a);
std::optional<ir::Value> fold_binary(ir::Expr::Op op, ir::Value a, ir::Value b);

struct AttributeInfo {
    const syntax::AttributeDecl* decl = nullptr;
    ir::AttrId id = 0;
    std::int32_t symbol = -1;
    bool refused = false;  // too many instances (E0305, E0601): none built, uses not looked up
};

struct ActionInfo {
    const syntax::ActionDecl* decl = nullptr;
    std::int32_t index[2] = {-1, -1};  // ir::Action per agent role
    std::int32_t symbol = -1;
};

struct TaskInfo {
    const syntax::TaskDecl* decl = nullptr;
    std::int32_t symbol = -1;
};

struct FunctionInfo {
    const syntax::ExternDecl* decl = nullptr;
    std::int32_t index = 0;
    std::int32_t symbol = -1;
};

// A declaration shared by both agents (an action or a task `by robot, human`) is checked once;
// what checking it emitted into the IR pools is a stretch of each pool, marked here, and its
// lowering for the second agent copies that stretch (see Checker::copy_pools).
struct PoolMark {
    std::size_t exprs = 0;
    std::size_t children = 0;
    std::size_t effects = 0;
    std::size_t domains = 0;
};

// How far a copy of a stretch of the pools lies from the original: what to add to an expression
// or effect id of the original to get the copy's.
struct PoolShift {
    std::int32_t exprs = 0;
    std::int32_t effects = 0;
    ir::ExprId expr(ir::ExprId id) const { return id == ir::no_expr ? id : id + exprs; }
    std::int32_t effect(std::int32_t id) const { return id + effects; }
};

// A subtask call checked once for all the agents of the declaration it is in: the IR of its
// arguments, and per agent role the action or task it calls (none when that agent has none of
// that name, or the call is wrong; both diagnosed).
struct CheckedCall {
    struct Target {
        bool is_action = false;
        std::int32_t index = 0;  // into ir::Domain::actions or ir::Domain::tasks
    };
    std::vector<ir::ExprId> args;
    std::optional<Target> target[2];
};

// A variable visible in an expression: a parameter or a quantifier variable.
struct Variable {
    std::string name;
    std::int32_t slot = 0;
    ir::Type type;
    std::int32_t symbol = -1;
};

// What an expression may refer to where it is being compiled.
struct Scope {
    std::vector<Variable> variables;
    int self_role = -1;           // the acting agent's role, or -1 when `self` is not allowed
    const char* self_context = nullptr;  // for the message when `self` is not allowed
    std::int32_t next_slot = 0;
    std::int32_t max_slot = 0;
    // The quantifiers (`exists`, `forall`, effect `forall`) around the expression being compiled:
    // how many, and the product of their domains' sizes (saturated), which bounds how many times
    // the innermost body is evaluated in one evaluation (limits.hpp).
    int quantifier_depth = 0;
    std::uint64_t quantifier_product = 1;
};

struct Typed {
    ir::ExprId id = ir::no_expr;
    ir::Type type;  // empty: the error type (already diagnosed)
    bool is_constant = false;  // no reads, no variables, no self, no calls
    ir::Value constant_value = 0;
};

class Checker {
public:
    Checker(const syntax::Module& module, std::vector<Diagnostic>& diagnostics)
        : module_(module), diagnostics_(diagnostics) {}

    CompileResult run();

private:
    const syntax::Module& module_;
    std::vector<Diagnostic>& diagnostics_;
    std::shared_ptr<ir::Domain> ir_ = std::make_shared<ir::Domain>();
    SymbolIndex index_;
    bool errors_ = false;

    // Symbol tables (names are global and unique per kind; constants share one namespace).
    std::unordered_map<std::string, std::int32_t> constants_;   // -> ConstId
    std::vector<std::int32_t> constant_symbol_;                   // ConstId -> symbol
    std::unordered_map<std::string, ir::BaseTypeId> types_;
    std::vector<std::int32_t> type_symbol_;
    std::unordered_map<std::string, AttributeInfo> attributes_;
    std::unordered_map<std::string, ActionInfo> actions_;
    std::map<std::pair<std::string, int>, TaskInfo> tasks_;
    std::unordered_map<std::string, std::int32_t> task_symbol_by_name_;
    std::vector<TaskInfo> task_decls_;  // every task declaration in order, with its symbol
    std::unordered_map<std::string, FunctionInfo> functions_;
    std::unordered_map<std::string, std::int32_t> problems_;   // -> symbol
    std::vector<const syntax::ProblemDecl*> problem_decls_;
    std::unordered_map<std::string, std::int32_t> sweeps_;
    std::unordered_map<std::string, std::int32_t> triggers_;
    std::vector<bool> symbol_used_;
    std::map<std::pair<std::string, int>, std::int32_t> task_index_;  // (name, role) -> ir task
    std::vector<std::pair<std::string, int>> agents_;  // name, role (0 robot, 1 human, -1 extra)
    bool have_agents_ = false;
    std::set<std::string> owned_by_unknown_agent_;  // actions and tasks with an undeclared agent

    // ---- diagnostics -------------------------------------------------------------------
    Diagnostic& report(Severity severity, diag::Code code, std::string message, Span span) {
        if (severity == Severity::error) errors_ = true;
        Diagnostic d;
        d.severity = severity;
        d.code = std::string(code.text());
        d.message = std::move(message);
        d.span = span;
        diagnostics_.push_back(std::move(d));
        return diagnostics_.back();
    }
    Diagnostic& error(diag::Code code, std::string message, Span span) {
        return report(Severity::error, code, std::move(message), span);
    }
    void suggest(Diagnostic& d, std::string_view name, const std::vector<std::string>& candidates) {
        if (auto best = closest_of(name, candidates, suggestion_budget_)) add_suggestion(d, best->name);
    }
    // "did you mean": a help note whose replacement is the known name in place of the unknown
    // one (every caller's diagnostic points at the unknown name).
    void add_suggestion(Diagnostic& d, const std::string& name) {
        d.notes.push_back({fmt::format("did you mean `{}`?", name), std::nullopt, NoteKind::help, Replacement{d.span, name}});
    }
    // The candidate sets looked up for every unknown name of the bodies, built once (after the
    // declarations are collected, so they no longer change) and indexed (suggest.hpp).
    enum class NameSet : std::uint8_t { values, attributes, attributes_and_functions, actions_and_tasks };
    SuggestionIndex& names_index(NameSet set) {
        auto& slot = name_indexes_[static_cast<std::size_t>(set)];
        if (!slot) {
            std::vector<std::string> names;
            switch (set) {
            case NameSet::values:
                names = names_of_constants();
                for (auto& [n, _] : attributes_) names.push_back(n);
                break;
            case NameSet::attributes:
                for (auto& [n, _] : attributes_) names.push_back(n);
                break;
            case NameSet::attributes_and_functions:
                for (auto& [n, _] : attributes_) names.push_back(n);
                for (auto& [n, _] : functions_) names.push_back(n);
                break;
            case NameSet::actions_and_tasks:
                for (auto& [n, _] : actions_) names.push_back(n);
                for (auto& [n, _] : task_symbol_by_name_) names.push_back(n);
                break;
            }
            slot = std::make_unique<SuggestionIndex>(std::move(names));
        }
        return *slot;
    }
    void suggest_from(Diagnostic& d, std::string_view name, NameSet set) {
        if (auto best = names_index(set).closest(name, suggestion_budget_)) add_suggestion(d, best->name);
    }
    SuggestionBudget suggestion_budget_;
    std::unique_ptr<SuggestionIndex> name_indexes_[4];

    // ---- symbols -----------------------------------------------------------------------
    std::int32_t add_symbol(SymbolKind kind, const syntax::Name& name, Span decl_span, std::string detail,
                            std::string doc) {
        index_.symbols.push_back({kind, name.text, name.span, decl_span, std::move(detail), std::move(doc), Span{}});
        symbol_used_.push_back(false);
        return static_cast<std::int32_t>(index_.symbols.size() - 1);
    }
    void reference(Span span, std::int32_t symbol) {
        if (symbol < 0) return;
        index_.references.push_back({span, symbol});
        symbol_used_[static_cast<std::size_t>(symbol)] = true;
    }
    void duplicate(const syntax::Name& name, const char* what, std::int32_t first_symbol) {
        auto& d = error(code::duplicate_declaration, fmt::format("duplicate {} `{}`", what, name.text), name.span);
        if (first_symbol >= 0)
            d.notes.push_back({"first declared here", index_.symbols[static_cast<std::size_t>(first_symbol)].name_span});
    }

    std::string type_text(const ir::Type& t) const {
        std::string s = ir_->type_text(t);
        return s.empty() ? "?" : s;
    }
    // "a `place`", "an `int`": the type with its article, for messages.
    std::string a_type(const ir::Type& t) const {
        std::string text = type_text(t);
        bool vowel = !text.empty() && std::string_view("aeiou").find(text[0]) != std::string_view::npos;
        return fmt::format("{} `{}`", vowel ? "an" : "a", text);
    }
    // The message for argument `k` (from 0) of `name` whose type does not fit its parameter's.
    std::string argument_mismatch(std::size_t k, const std::string& name, const ir::Type& expected, const ir::Type& found) const {
        return fmt::format("argument {} of `{}` must be `{}`, found `{}`", k + 1, name, type_text(expected), type_text(found));
    }
    static ir::Type single(ir::BaseTypeId b) { return ir::Type{{b}}; }
    static bool overlaps(const ir::Type& a, const ir::Type& b) {
        if (a.bases.empty() || b.bases.empty()) return true;
        for (auto x : a.bases)
            if (b.contains(x)) return true;
        return false;
    }
    static bool subset(const ir::Type& a, const ir::Type& b) {
        for (auto x : a.bases)
            if (!b.contains(x)) return false;
        return true;
    }
    static bool comparable(const ir::Type& a, const ir::Type& b) {
        return a.bases.empty() || b.bases.empty() || subset(a, b) || subset(b, a);
    }
    bool value_in_type(const ir::Type& t, const ir::Type& value_type, ir::Value v) const {
        if (t.bases.empty()) return true;  // the error type (already reported) admits everything
        if (t.is_bool() || t.is_int()) return subset(value_type, t);
        if (value_type.is_bool() || value_type.is_int()) return false;
        if (v < 0 || static_cast<std::size_t>(v) >= ir_->constants.size()) return false;
        return t.contains(ir_->constants[static_cast<std::size_t>(v)].type);
    }

    // ---- pass 1 ------------------------------------------------------------------------
    void collect();
    void collect_constant(const syntax::Name& name, ir::BaseTypeId type, SymbolKind kind, Span decl_span,
                          const std::string& doc, const std::string& detail);
    std::optional<ir::BaseTypeId> resolve_base_type(const syntax::Name& name, bool allow_scalars);
    ir::Type resolve_type(const syntax::TypeRef& ref, bool allow_scalars);
    std::vector<ir::Param> resolve_params(const std::vector<syntax::Param>& params, const char* owner,
                                          Scope& scope, bool allow_scalars);
    int resolve_agent(const syntax::Name& name);
    std::vector<int> resolve_agents(const std::vector<syntax::Name>& names);

    // ---- expressions and effects -------------------------------------------------------
    ir::ExprId emit(ir::Expr e, const std::vector<ir::ExprId>& children, Span span);
    Typed compile_expr(const syntax::Expr& root, Scope& scope);
    Typed compile_expr_node(const syntax::Expr& e, Scope& scope, const std::vector<Typed>& kids);
    Typed expect_bool(const syntax::Expr& e, Scope& scope, const char* where);
    const AttributeInfo* target_attribute(const syntax::LValue& lv);
    std::optional<std::pair<ir::AttrId, std::vector<Typed>>> compile_lvalue(const syntax::LValue& lv, Scope& scope);
    std::int32_t compile_effect(const syntax::Effect& e, Scope& scope);
    std::vector<std::int32_t> compile_effects(const std::vector<syntax::Effect>& effects, Scope& scope);
    // A call checked for every role of `roles` (the first role's diagnostics first), lowered
    // for one role by `lower_call`; `compile_subtask` does both for a single role.
    CheckedCall check_call(const syntax::SubtaskCall& call, const std::vector<int>& roles, Scope& scope, const char* where);
    struct CallTarget {
        CheckedCall::Target target;
        const std::vector<ir::Param>* params = nullptr;
        std::int32_t symbol = -1;
    };
    std::optional<CallTarget> call_target(const std::string& name, int role);
    void report_missing_call_target(const syntax::SubtaskCall& call, int role, const char* where);
    static std::optional<ir::Subtask> lower_call(const CheckedCall& call, int role, const PoolShift& shift);
    std::optional<ir::Subtask> compile_subtask(const syntax::SubtaskCall& call, int role, Scope& scope, const char* where);
    PoolMark pool_mark() const {
        return {ir_->exprs.size(), ir_->expr_children.size(), ir_->effects.size(), ir_->domains.size()};
    }
    // Appends a copy of the pools' stretch [from, to) with every reference inside it moved along.
    PoolShift copy_pools(const PoolMark& from, const PoolMark& to);
    std::int32_t push_quantifier_domain(const syntax::Name& type_name, ir::Type& type_out);
    // Counts a quantifier over `domain` into the scope, reporting E0602/E0603 where the nesting
    // or the product of the domains first goes past its limit.
    void enter_quantifier(Scope& scope, std::int32_t domain, Span span);

    // ---- pass 2 and 3 --------------------------------------------------------------------
    void lower_functions();
    void lower_attributes();
    void lower_actions();
    void lower_action_declaration(ActionInfo& info, const std::vector<int>& roles, std::int64_t cost);
    void lower_tasks();
    void lower_task_declaration(const syntax::TaskDecl& task, const std::vector<int>& roles, Scope scope);
    void lower_triggers();
    void lower_problems();
    void lower_sweeps();
    std::optional<ir::InstanceId> constant_instance(const syntax::LValue& lv);
    std::optional<std::pair<ir::Value, ir::Type>> constant_value(const syntax::Expr& e);
    void warnings();
    ir::Type location_type(const ir::Attribute& attribute) const;
    void warn_unobservable_locations();
    void warn_recursion();
    std::optional<ir::Value> partial_eval(ir::ExprId id, const std::vector<ir::Value>& slots, ir::ConstId self) const;
    void warn_triggers();
    void warn_narration();
    // The modelling extensions (X3, X5, X6), in check_modelling.cpp.
    ir::ExprId lower_cost_expression(const syntax::Expr& cost, Scope& scope);
    std::int64_t method_weight(const syntax::MethodDecl& method);
    void lower_goal(const syntax::ProblemDecl& decl, ir::Problem& problem);

    std::string agent_name(int role) const {
        for (const auto& [name, r] : agents_)
            if (r == role) return name;
        return {};
    }
    std::vector<std::string> names_of_constants() const {
        std::vector<std::string> v;
        for (auto& [n, _] : constants_) v.push_back(n);
        return v;
    }
};

} // namespace hatp::sema::detail
