// The checker and IR lowering (see check.hpp).
//
// One pass collects every declaration into symbol tables (so declarations may come in any
// order), a second checks and lowers bodies, a third checks problems and sweeps, and a last one
// looks for warnings (unused declarations, recursion without an action, unobservable locations).
// Errors never stop the pass: an expression that fails to type gets the empty "error type", which
// is compatible with everything, so one mistake yields one diagnostic.
#include "semantics/check.hpp"

#include "parser/expr_text.hpp"

#include "semantics/components.hpp"
#include "semantics/limits.hpp"
#include "semantics/suggest.hpp"

#include <algorithm>
#include <limits>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <unordered_map>

namespace hatp::sema {

const char* to_string(SymbolKind kind) {
    switch (kind) {
    case SymbolKind::domain: return "domain";
    case SymbolKind::place: return "place";
    case SymbolKind::type: return "type";
    case SymbolKind::object: return "object";
    case SymbolKind::enum_type: return "enum";
    case SymbolKind::enum_literal: return "enum literal";
    case SymbolKind::agent: return "agent";
    case SymbolKind::attribute: return "attribute";
    case SymbolKind::action: return "action";
    case SymbolKind::task: return "task";
    case SymbolKind::method: return "method";
    case SymbolKind::trigger: return "trigger";
    case SymbolKind::function: return "extern function";
    case SymbolKind::problem: return "problem";
    case SymbolKind::sweep: return "sweep";
    case SymbolKind::parameter: return "parameter";
    }
    return "symbol";
}

namespace {

using syntax::BinaryOp;
using syntax::UnaryOp;

bool checked_add(ir::Value a, ir::Value b, ir::Value& out) { return !__builtin_add_overflow(a, b, &out); }
bool checked_sub(ir::Value a, ir::Value b, ir::Value& out) { return !__builtin_sub_overflow(a, b, &out); }
bool checked_mul(ir::Value a, ir::Value b, ir::Value& out) { return !__builtin_mul_overflow(a, b, &out); }

struct AttributeInfo {
    const syntax::AttributeDecl* decl = nullptr;
    ir::AttrId id = 0;
    std::int32_t symbol = -1;
    bool refused = false;  // too many instances (E0305, E0601): none built, uses not looked up
};

struct ActionInfo {
    const syntax::ActionDecl* decl = nullptr;
    const syntax::Decl* outer = nullptr;
    std::int32_t index[2] = {-1, -1};  // ir::Action per agent role
    std::int32_t symbol = -1;
    bool used = false;
};

struct TaskInfo {
    const syntax::TaskDecl* decl = nullptr;
    const syntax::Decl* outer = nullptr;
    std::int32_t symbol = -1;
};

struct FunctionInfo {
    const syntax::ExternDecl* decl = nullptr;
    std::int32_t index = 0;
    std::int32_t symbol = -1;
    bool used = false;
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
    std::unordered_map<std::string, FunctionInfo> functions_;
    std::unordered_map<std::string, std::int32_t> problems_;   // -> symbol
    std::vector<const syntax::ProblemDecl*> problem_decls_;
    std::unordered_map<std::string, std::int32_t> sweeps_;
    std::unordered_map<std::string, std::int32_t> triggers_;
    std::vector<bool> symbol_used_;
    std::map<std::pair<std::string, int>, std::int32_t> task_index_;  // (name, role) -> ir task
    int agent_role_of_const_[2] = {-1, -1};
    std::vector<std::pair<std::string, int>> agents_;  // name, role (0 robot, 1 human, -1 extra)
    bool have_agents_ = false;

    // ---- diagnostics -------------------------------------------------------------------
    Diagnostic& report(Severity severity, std::string code, std::string message, Span span) {
        if (severity == Severity::error) errors_ = true;
        Diagnostic d;
        d.severity = severity;
        d.code = std::move(code);
        d.message = std::move(message);
        d.span = span;
        diagnostics_.push_back(std::move(d));
        return diagnostics_.back();
    }
    Diagnostic& error(std::string code, std::string message, Span span) {
        return report(Severity::error, std::move(code), std::move(message), span);
    }
    void suggest(Diagnostic& d, std::string_view name, const std::vector<std::string>& candidates) {
        if (auto best = closest_of(name, candidates, suggestion_budget_)) add_suggestion(d, best->name);
    }
    void add_suggestion(Diagnostic& d, const std::string& name) {
        d.notes.push_back({"did you mean `" + name + "`?", std::nullopt});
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
        auto& d = error("E0205", std::string("duplicate ") + what + " `" + name.text + "`", name.span);
        if (first_symbol >= 0)
            d.notes.push_back({"first declared here", index_.symbols[static_cast<std::size_t>(first_symbol)].name_span});
    }

    std::string type_text(const ir::Type& t) const {
        std::string s;
        for (std::size_t k = 0; k < t.bases.size(); ++k)
            s += (k ? " | " : "") + ir_->base_types[static_cast<std::size_t>(t.bases[k])].name;
        return s.empty() ? "?" : s;
    }
    // "a `place`", "an `int`": the type with its article, for messages.
    std::string a_type(const ir::Type& t) const {
        std::string text = type_text(t);
        bool vowel = !text.empty() && std::string_view("aeiou").find(text[0]) != std::string_view::npos;
        return std::string(vowel ? "an `" : "a `") + text + "`";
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
    std::optional<ir::Subtask> compile_subtask(const syntax::SubtaskCall& call, int role, Scope& scope, const char* where);
    std::int32_t push_quantifier_domain(const syntax::Name& type_name, std::int32_t& symbol_out, ir::Type& type_out);
    // Counts a quantifier over `domain` into the scope, reporting E0602/E0603 where the nesting
    // or the product of the domains first goes past its limit.
    void enter_quantifier(Scope& scope, std::int32_t domain, Span span);

    // ---- pass 2 and 3 --------------------------------------------------------------------
    void lower_attributes();
    void lower_actions();
    void lower_tasks();
    void lower_triggers();
    void lower_problems();
    void lower_sweeps();
    std::optional<ir::InstanceId> constant_instance(const syntax::LValue& lv);
    std::optional<std::pair<ir::Value, ir::Type>> constant_value(const syntax::Expr& e);
    void warnings();
    void warn_recursion();
    std::optional<ir::Value> partial_eval(ir::ExprId id, const std::vector<ir::Value>& slots, ir::ConstId self) const;
    void warn_triggers();
    // The modelling extensions (X3, X5, X6): small and self-contained.
    ir::ExprId lower_cost_expression(const syntax::Expr& cost, Scope& scope);
    std::int64_t method_weight(const syntax::MethodDecl& method, bool report_errors);
    void lower_goal(const syntax::ProblemDecl& decl, ir::Problem& problem);
    void warn_narration();

    std::vector<std::string> names_of_constants() const {
        std::vector<std::string> v;
        for (auto& [n, _] : constants_) v.push_back(n);
        return v;
    }
};

// ---------------------------------------------------------------------------------------------
// Pass 1: declarations

void Checker::collect_constant(const syntax::Name& name, ir::BaseTypeId type, SymbolKind kind, Span decl_span,
                               const std::string& doc, const std::string& detail) {
    if (auto it = constants_.find(name.text); it != constants_.end()) {
        duplicate(name, "constant", constant_symbol_[static_cast<std::size_t>(it->second)]);
        return;
    }
    auto id = static_cast<ir::ConstId>(ir_->constants.size());
    ir_->constants.push_back({name.text, type});
    ir_->base_types[static_cast<std::size_t>(type)].constants.push_back(id);
    constants_[name.text] = id;
    constant_symbol_.push_back(add_symbol(kind, name, decl_span, detail, doc));
}

std::optional<ir::BaseTypeId> Checker::resolve_base_type(const syntax::Name& name, bool allow_scalars) {
    if (name.text == "bool" || name.text == "int") {
        if (!allow_scalars) {
            error("E0305", "a parameter cannot be of type `" + name.text + "`: parameters range over `place`, `agent`, user types and enums", name.span);
            return std::nullopt;
        }
        return name.text == "bool" ? ir::type_bool : ir::type_int;
    }
    if (name.text == "place") return ir::type_place;
    if (name.text == "agent") return ir::type_agent;
    if (auto it = types_.find(name.text); it != types_.end()) {
        reference(name.span, type_symbol_[static_cast<std::size_t>(it->second)]);
        return it->second;
    }
    std::vector<std::string> candidates = {"bool", "int", "place", "agent"};
    for (auto& [n, _] : types_) candidates.push_back(n);
    auto& d = error("E0202", "unknown type `" + name.text + "`", name.span);
    suggest(d, name.text, candidates);
    return std::nullopt;
}

ir::Type Checker::resolve_type(const syntax::TypeRef& ref, bool allow_scalars) {
    ir::Type t;
    bool failed = false;
    for (const auto& alt : ref.alternatives) {
        auto b = resolve_base_type(alt, allow_scalars);
        if (!b) {
            failed = true;
            continue;
        }
        t.bases.push_back(*b);
    }
    std::sort(t.bases.begin(), t.bases.end());
    t.bases.erase(std::unique(t.bases.begin(), t.bases.end()), t.bases.end());
    if (!failed && t.bases.size() > 1 && (t.contains(ir::type_bool) || t.contains(ir::type_int))) {
        error("E0301", "`bool` and `int` cannot be part of a union type", ref.span);
        return {};
    }
    return failed ? ir::Type{} : t;
}

std::vector<ir::Param> Checker::resolve_params(const std::vector<syntax::Param>& params, const char* owner,
                                               Scope& scope, bool allow_scalars) {
    std::vector<ir::Param> out;
    for (const auto& p : params) {
        ir::Param param;
        param.name = p.name.text;
        if (p.type.alternatives.size() != 1 && !allow_scalars) {
            error("E0301", "a parameter has one type, not a union", p.type.span);
        } else {
            param.type = resolve_type(p.type, allow_scalars);
        }
        if (param.type.bases.size() == 1 && param.type.bases[0] >= ir::type_place)
            param.domain = ir_->base_types[static_cast<std::size_t>(param.type.bases[0])].constants;
        for (const auto& v : scope.variables)
            if (v.name == p.name.text) {
                auto& d = error("E0205", std::string("duplicate parameter `") + p.name.text + "` in " + owner, p.name.span);
                if (v.symbol >= 0) d.notes.push_back({"first declared here", index_.symbols[static_cast<std::size_t>(v.symbol)].name_span});
            }
        std::int32_t sym = add_symbol(SymbolKind::parameter, p.name, p.span, p.name.text + " : " + type_text(param.type), {});
        symbol_used_[static_cast<std::size_t>(sym)] = true;  // unused parameters are not worth a warning
        scope.variables.push_back({p.name.text, scope.next_slot++, param.type, sym});
        scope.max_slot = std::max(scope.max_slot, scope.next_slot);
        out.push_back(std::move(param));
    }
    return out;
}

int Checker::resolve_agent(const syntax::Name& name) {
    for (std::size_t k = 0; k < agents_.size(); ++k) {
        if (agents_[k].first == name.text) {
            reference(name.span, constant_symbol_[static_cast<std::size_t>(constants_[name.text])]);
            return agents_[k].second;
        }
    }
    std::vector<std::string> candidates;
    for (auto& a : agents_) candidates.push_back(a.first);
    auto& d = error("E0203", "unknown agent `" + name.text + "`", name.span);
    suggest(d, name.text, candidates);
    return -1;
}

std::vector<int> Checker::resolve_agents(const std::vector<syntax::Name>& names) {
    std::vector<int> roles;
    for (const auto& n : names) {
        int r = resolve_agent(n);
        if (r < 0) continue;
        if (std::find(roles.begin(), roles.end(), r) != roles.end()) {
            error("E0205", "agent `" + n.text + "` is listed twice", n.span);
            continue;
        }
        roles.push_back(r);
    }
    return roles;
}

void Checker::collect() {
    ir_->base_types = {{"bool", {}}, {"int", {}}, {"place", {}}, {"agent", {}}};
    type_symbol_ = {-1, -1, -1, -1};
    bool seen_domain = false;
    bool first_decl = true;
    const syntax::Decl* controllable = nullptr;
    const syntax::Decl* uncontrollable = nullptr;

    // Types first (constants need them), in declaration order.
    for (const auto& decl : module_.decls) {
        if (auto* t = std::get_if<syntax::TypeDecl>(&decl.body)) {
            if (types_.count(t->name.text) || t->name.text == "place" || t->name.text == "agent") {
                duplicate(t->name, "type", types_.count(t->name.text) ? type_symbol_[static_cast<std::size_t>(types_[t->name.text])] : -1);
                continue;
            }
            auto id = static_cast<ir::BaseTypeId>(ir_->base_types.size());
            ir_->base_types.push_back({t->name.text, {}});
            types_[t->name.text] = id;
            type_symbol_.push_back(add_symbol(SymbolKind::type, t->name, decl.span, "type " + t->name.text, decl.doc));
        } else if (auto* e = std::get_if<syntax::EnumDecl>(&decl.body)) {
            if (types_.count(e->name.text)) {
                duplicate(e->name, "type", type_symbol_[static_cast<std::size_t>(types_[e->name.text])]);
                continue;
            }
            auto id = static_cast<ir::BaseTypeId>(ir_->base_types.size());
            ir_->base_types.push_back({e->name.text, {}});
            types_[e->name.text] = id;
            std::string detail = "enum " + e->name.text + " {";
            for (std::size_t k = 0; k < e->literals.size(); ++k) detail += (k ? ", " : " ") + e->literals[k].text;
            type_symbol_.push_back(add_symbol(SymbolKind::enum_type, e->name, decl.span, detail + " }", decl.doc));
        }
    }

    for (const auto& decl : module_.decls) {
        bool is_domain = std::holds_alternative<syntax::DomainDecl>(decl.body);
        if (is_domain) {
            const auto& d = std::get<syntax::DomainDecl>(decl.body);
            if (seen_domain) {
                error("E0411", "the domain is already named; `domain` appears once per file", decl.keyword_span);
            } else {
                seen_domain = true;
                ir_->name = d.name.text;
                add_symbol(SymbolKind::domain, d.name, decl.span, "domain " + d.name.text, decl.doc);
                if (!first_decl) error("E0411", "`domain " + d.name.text + ";` must be the first declaration", decl.keyword_span);
            }
        }
        first_decl = false;
        std::visit(
            [&](const auto& body) {
                using T = std::decay_t<decltype(body)>;
                if constexpr (std::is_same_v<T, syntax::PlaceDecl>) {
                    for (const auto& n : body.names) collect_constant(n, ir::type_place, SymbolKind::place, decl.span, decl.doc, "place " + n.text);
                } else if constexpr (std::is_same_v<T, syntax::ObjectDecl>) {
                    auto it = types_.find(body.type.text);
                    if (it == types_.end() || ir_->base_types[static_cast<std::size_t>(it->second)].name != body.type.text) {
                        std::vector<std::string> candidates;
                        for (auto& [n, _] : types_) candidates.push_back(n);
                        auto& d = error("E0202", "unknown type `" + body.type.text + "`", body.type.span);
                        suggest(d, body.type.text, candidates);
                        return;
                    }
                    reference(body.type.span, type_symbol_[static_cast<std::size_t>(it->second)]);
                    for (const auto& n : body.names) collect_constant(n, it->second, SymbolKind::object, decl.span, decl.doc, "object " + n.text + " : " + body.type.text);
                } else if constexpr (std::is_same_v<T, syntax::EnumDecl>) {
                    auto it = types_.find(body.name.text);
                    if (it == types_.end()) return;
                    for (const auto& n : body.literals) collect_constant(n, it->second, SymbolKind::enum_literal, decl.span, decl.doc, n.text + " : " + body.name.text);
                } else if constexpr (std::is_same_v<T, syntax::AgentDecl>) {
                    std::string detail = "agent " + body.name.text + (body.controllable ? " controllable" : " uncontrollable");
                    if (constants_.count(body.name.text)) {
                        duplicate(body.name, "constant", constant_symbol_[static_cast<std::size_t>(constants_[body.name.text])]);
                        return;
                    }
                    int role = -1;
                    if (body.controllable) {
                        if (controllable) {
                            auto& d = error("E0401", "a second controllable agent `" + body.name.text + "`: this version plans for exactly one robot", body.name.span);
                            d.notes.push_back({"the controllable agent is declared here", controllable->span});
                        } else {
                            controllable = &decl;
                            role = ir::robot;
                        }
                    } else {
                        if (uncontrollable) {
                            auto& d = error("E0402", "a second uncontrollable agent `" + body.name.text + "`: this version models exactly one human", body.name.span);
                            d.notes.push_back({"the uncontrollable agent is declared here", uncontrollable->span});
                        } else {
                            uncontrollable = &decl;
                            role = ir::human;
                        }
                    }
                    collect_constant(body.name, ir::type_agent, SymbolKind::agent, decl.span, decl.doc, detail);
                    agents_.push_back({body.name.text, role});
                    if (role >= 0) ir_->agent_constant[role] = constants_[body.name.text];
                }
            },
            decl.body);
    }
    if (!seen_domain) {
        Span at{};
        error("E0411", "missing `domain NAME;` declaration at the top of the file", at);
    }
    if (!controllable) error("E0401", "no controllable agent: declare the robot with `agent NAME controllable;`", Span{});
    if (!uncontrollable) error("E0402", "no uncontrollable agent: declare the human with `agent NAME uncontrollable;`", Span{});
    have_agents_ = controllable && uncontrollable;

    // Remaining named declarations.
    for (const auto& decl : module_.decls) {
        std::visit(
            [&](const auto& body) {
                using T = std::decay_t<decltype(body)>;
                if constexpr (std::is_same_v<T, syntax::AttributeDecl>) {
                    if (auto it = attributes_.find(body.name.text); it != attributes_.end()) {
                        duplicate(body.name, "attribute", it->second.symbol);
                        return;
                    }
                    AttributeInfo info;
                    info.decl = &body;
                    info.symbol = add_symbol(SymbolKind::attribute, body.name, decl.span, "", decl.doc);
                    attributes_[body.name.text] = info;
                } else if constexpr (std::is_same_v<T, syntax::ActionDecl>) {
                    if (auto it = actions_.find(body.name.text); it != actions_.end()) {
                        duplicate(body.name, "action", it->second.symbol);
                        return;
                    }
                    ActionInfo info;
                    info.decl = &body;
                    info.outer = &decl;
                    info.symbol = add_symbol(SymbolKind::action, body.name, decl.span, "", decl.doc);
                    actions_[body.name.text] = info;
                } else if constexpr (std::is_same_v<T, syntax::TaskDecl>) {
                    // Keyed by (name, agent); resolved in lower_tasks once agents are known.
                    std::int32_t sym = add_symbol(SymbolKind::task, body.name, decl.span, "", decl.doc);
                    task_symbol_by_name_.emplace(body.name.text, sym);
                    for (const auto& agent : body.agents) {
                        int role = -1;
                        for (auto& a : agents_)
                            if (a.first == agent.text) role = a.second;
                        if (role < 0) continue;  // diagnosed when the task is lowered
                        auto key = std::make_pair(body.name.text, role);
                        if (auto it = tasks_.find(key); it != tasks_.end()) {
                            auto& d = error("E0205", "duplicate task `" + body.name.text + "` for agent `" + agent.text + "`", body.name.span);
                            d.notes.push_back({"first declared here", index_.symbols[static_cast<std::size_t>(it->second.symbol)].name_span});
                            continue;
                        }
                        tasks_[key] = TaskInfo{&body, &decl, sym};
                    }
                } else if constexpr (std::is_same_v<T, syntax::ExternDecl>) {
                    if (auto it = functions_.find(body.name.text); it != functions_.end()) {
                        duplicate(body.name, "extern function", it->second.symbol);
                        return;
                    }
                    FunctionInfo info;
                    info.decl = &body;
                    info.index = static_cast<std::int32_t>(functions_.size());
                    info.symbol = add_symbol(SymbolKind::function, body.name, decl.span, "", decl.doc);
                    functions_[body.name.text] = info;
                } else if constexpr (std::is_same_v<T, syntax::ProblemDecl>) {
                    if (auto it = problems_.find(body.name.text); it != problems_.end()) {
                        duplicate(body.name, "problem", it->second);
                        return;
                    }
                    std::int32_t sym = add_symbol(SymbolKind::problem, body.name, decl.span, "problem " + body.name.text, decl.doc);
                    symbol_used_[static_cast<std::size_t>(sym)] = true;
                    problems_[body.name.text] = sym;
                    problem_decls_.push_back(&body);
                } else if constexpr (std::is_same_v<T, syntax::SweepDecl>) {
                    if (auto it = sweeps_.find(body.name.text); it != sweeps_.end()) {
                        duplicate(body.name, "sweep", it->second);
                        return;
                    }
                    std::int32_t sym = add_symbol(SymbolKind::sweep, body.name, decl.span, "sweep " + body.name.text + " of " + body.base.text, decl.doc);
                    symbol_used_[static_cast<std::size_t>(sym)] = true;
                    sweeps_[body.name.text] = sym;
                } else if constexpr (std::is_same_v<T, syntax::TriggerDecl>) {
                    if (auto it = triggers_.find(body.name.text); it != triggers_.end()) {
                        duplicate(body.name, "trigger", it->second);
                        return;
                    }
                    std::int32_t sym = add_symbol(SymbolKind::trigger, body.name, decl.span, "trigger " + body.name.text, decl.doc);
                    symbol_used_[static_cast<std::size_t>(sym)] = true;
                    triggers_[body.name.text] = sym;
                }
            },
            decl.body);
    }
    // Extern functions are numbered in declaration order.
    std::vector<FunctionInfo*> ordered;
    for (auto& [_, f] : functions_) ordered.push_back(&f);
    std::sort(ordered.begin(), ordered.end(), [](auto* a, auto* b) { return a->decl->name.span.begin < b->decl->name.span.begin; });
    for (std::size_t k = 0; k < ordered.size(); ++k) ordered[k]->index = static_cast<std::int32_t>(k);
    for (auto* f : ordered) {
        ir::ExternFunction fn;
        fn.name = f->decl->name.text;
        Scope scope;
        fn.params = resolve_params(f->decl->params, "extern function", scope, true);
        fn.result = resolve_type(f->decl->result, true);
        std::string detail = "extern function " + fn.name + "(";
        for (std::size_t k = 0; k < fn.params.size(); ++k) detail += (k ? ", " : "") + fn.params[k].name + ": " + type_text(fn.params[k].type);
        index_.symbols[static_cast<std::size_t>(f->symbol)].detail = detail + ") : " + type_text(fn.result);
        ir_->functions.push_back(std::move(fn));
    }
}

// ---------------------------------------------------------------------------------------------
// Expressions

ir::ExprId Checker::emit(ir::Expr e, const std::vector<ir::ExprId>& children, Span span) {
    e.first_child = static_cast<std::int32_t>(ir_->expr_children.size());
    e.child_count = static_cast<std::int32_t>(children.size());
    e.source_begin = span.begin;
    e.source_end = span.end;
    ir_->expr_children.insert(ir_->expr_children.end(), children.begin(), children.end());
    ir_->exprs.push_back(e);
    return static_cast<ir::ExprId>(ir_->exprs.size() - 1);
}

std::int32_t Checker::push_quantifier_domain(const syntax::Name& type_name, std::int32_t& symbol_out, ir::Type& type_out) {
    symbol_out = -1;
    // X8.6: any finite type, `bool` included (false, then true); `int` is not finite.
    if (type_name.text == "bool") {
        type_out = single(ir::type_bool);
        ir_->domains.push_back({0, 1});
        return static_cast<std::int32_t>(ir_->domains.size() - 1);
    }
    auto b = resolve_base_type(type_name, false);
    if (!b) {
        type_out = {};
        ir_->domains.push_back({});
    } else {
        type_out = single(*b);
        ir_->domains.push_back(ir_->base_types[static_cast<std::size_t>(*b)].constants);
    }
    return static_cast<std::int32_t>(ir_->domains.size() - 1);
}

void Checker::enter_quantifier(Scope& scope, std::int32_t domain, Span span) {
    ++scope.quantifier_depth;
    if (scope.quantifier_depth == limits::max_quantifier_nesting + 1)
        error("E0602", "quantifiers nested " + std::to_string(scope.quantifier_depth) + " deep; at most " +
                           std::to_string(limits::max_quantifier_nesting) + " are supported",
              span);
    const std::uint64_t before = scope.quantifier_product;
    const std::uint64_t size = ir_->domains[static_cast<std::size_t>(domain)].size();
    scope.quantifier_product = limits::saturating_product(before, size);
    if (before <= limits::max_quantifier_product && scope.quantifier_product > limits::max_quantifier_product)
        error("E0603", "nested quantifiers range over " + limits::count_text(scope.quantifier_product) +
                           " combinations; at most " + std::to_string(limits::max_quantifier_product) +
                           " are supported in one expression or effect",
              span);
}

// Compiles an expression tree bottom-up with an explicit stack (the parser bounds nesting, but
// the checker does not rely on it).
Typed Checker::compile_expr(const syntax::Expr& root, Scope& scope) {
    struct Frame {
        const syntax::Expr* e;
        std::size_t next_child = 0;
        std::vector<Typed> kids;
        bool scoped = false;  // a quantifier variable was pushed for this frame
        std::uint64_t saved_product = 1;  // the scope's quantifier product outside this quantifier
    };
    std::vector<Frame> stack;
    stack.push_back({&root, 0, {}, false});
    Typed result;
    while (!stack.empty()) {
        Frame& f = stack.back();
        bool is_quantifier = f.e->kind == syntax::Expr::Kind::exists || f.e->kind == syntax::Expr::Kind::forall;
        if (is_quantifier && !f.scoped) {
            f.scoped = true;
            Variable v;
            v.name = f.e->name.text;
            v.slot = scope.next_slot++;
            scope.max_slot = std::max(scope.max_slot, scope.next_slot);
            std::int32_t dummy;
            std::int32_t dom = push_quantifier_domain(f.e->type_name, dummy, v.type);
            f.saved_product = scope.quantifier_product;
            enter_quantifier(scope, dom, f.e->span);
            v.symbol = add_symbol(SymbolKind::parameter, f.e->name, f.e->span, v.name + " : " + type_text(v.type), {});
            symbol_used_[static_cast<std::size_t>(v.symbol)] = true;
            scope.variables.push_back(v);
            // Remember the domain in an extra pseudo-kid consumed by compile_expr_node.
            Typed marker;
            marker.constant_value = dom;
            marker.id = v.slot;
            f.kids.push_back(marker);
        }
        std::size_t offset = is_quantifier ? 1 : 0;
        if (f.next_child < f.e->args.size()) {
            const syntax::Expr* child = &f.e->args[f.next_child++];
            (void)offset;
            stack.push_back({child, 0, {}, false});
            continue;
        }
        Typed t = compile_expr_node(*f.e, scope, f.kids);
        if (f.scoped) {
            scope.variables.pop_back();
            --scope.next_slot;
            --scope.quantifier_depth;
            scope.quantifier_product = f.saved_product;
        }
        stack.pop_back();
        if (stack.empty()) result = t;
        else stack.back().kids.push_back(t);
    }
    return result;
}

Typed Checker::compile_expr_node(const syntax::Expr& e, Scope& scope, const std::vector<Typed>& kids) {
    using K = syntax::Expr::Kind;
    using Op = ir::Expr::Op;
    Typed out;
    auto child_ids = [&](std::size_t from = 0) {
        std::vector<ir::ExprId> ids;
        for (std::size_t k = from; k < kids.size(); ++k) ids.push_back(kids[k].id);
        return ids;
    };
    auto constant = [&](ir::Value v, ir::Type t) {
        ir::Expr node;
        node.op = Op::constant;
        node.value = v;
        node.constant_type = t.bases.empty() ? ir::type_int : t.bases[0];
        out.id = emit(node, {}, e.span);
        out.type = std::move(t);
        out.is_constant = true;
        out.constant_value = v;
        return out;
    };
    auto error_result = [&]() {
        ir::Expr node;
        node.op = Op::constant;
        out.id = emit(node, {}, e.span);
        out.type = {};
        return out;
    };
    switch (e.kind) {
    case K::boolean: return constant(e.bool_value ? 1 : 0, single(ir::type_bool));
    case K::integer: return constant(e.int_value, single(ir::type_int));
    case K::self: {
        if (scope.self_role < 0) {
            error("E0208", std::string("`self` is only meaningful inside an action, a task or a trigger") +
                               (scope.self_context ? std::string(", not in ") + scope.self_context : std::string()),
                  e.span);
            return error_result();
        }
        ir::Expr node;
        node.op = Op::self;
        out.id = emit(node, {}, e.span);
        out.type = single(ir::type_agent);
        return out;
    }
    case K::name: {
        for (auto it = scope.variables.rbegin(); it != scope.variables.rend(); ++it) {
            if (it->name == e.name.text) {
                reference(e.name.span, it->symbol);
                ir::Expr node;
                node.op = Op::variable;
                node.slot = it->slot;
                out.id = emit(node, {}, e.span);
                out.type = it->type;
                return out;
            }
        }
        if (auto c = constants_.find(e.name.text); c != constants_.end()) {
            reference(e.name.span, constant_symbol_[static_cast<std::size_t>(c->second)]);
            return constant(c->second, single(ir_->constants[static_cast<std::size_t>(c->second)].type));
        }
        if (auto a = attributes_.find(e.name.text); a != attributes_.end()) {
            reference(e.name.span, a->second.symbol);
            const ir::Attribute& attr = ir_->attributes[static_cast<std::size_t>(a->second.id)];
            if (!attr.params.empty()) {
                error("E0302", "attribute `" + e.name.text + "` takes " + std::to_string(attr.params.size()) +
                                   " argument" + (attr.params.size() == 1 ? "" : "s") + ", written here without any",
                      e.span);
                return error_result();
            }
            if (a->second.refused) return error_result();  // too large, already reported
            ir::Expr node;
            node.op = Op::read;
            node.value = attr.first_instance;
            out.id = emit(node, {}, e.span);
            out.type = attr.type;
            return out;
        }
        auto& d = error("E0201", "unknown name `" + e.name.text + "`", e.name.span);
        std::vector<std::string> variables;
        for (auto& v : scope.variables) variables.push_back(v.name);
        auto best = names_index(NameSet::values).closest(e.name.text, suggestion_budget_);
        if (auto variable = closest_of(e.name.text, variables, suggestion_budget_);
            variable && (!best || variable->distance < best->distance))
            best = variable;
        if (best) add_suggestion(d, best->name);
        return error_result();
    }
    case K::call: {
        if (auto a = attributes_.find(e.name.text); a != attributes_.end()) {
            reference(e.name.span, a->second.symbol);
            const ir::Attribute& attr = ir_->attributes[static_cast<std::size_t>(a->second.id)];
            if (attr.params.size() != kids.size()) {
                error("E0302", "attribute `" + e.name.text + "` takes " + std::to_string(attr.params.size()) + " argument" +
                                   (attr.params.size() == 1 ? "" : "s") + ", " + std::to_string(kids.size()) + " given",
                      e.span);
                return error_result();
            }
            if (a->second.refused) return error_result();  // too large, already reported
            bool all_constant = true;
            ir::InstanceId instance = attr.first_instance;
            std::int32_t stride = attr.instance_count;
            for (std::size_t k = 0; k < kids.size(); ++k) {
                if (!overlaps(kids[k].type, attr.params[k].type)) {
                    error("E0301", "argument " + std::to_string(k + 1) + " of `" + e.name.text + "` must be `" +
                                       type_text(attr.params[k].type) + "`, found `" + type_text(kids[k].type) + "`",
                          e.args[k].span);
                    return error_result();
                }
                stride /= std::max<std::int32_t>(1, static_cast<std::int32_t>(attr.params[k].domain.size()));
                if (!kids[k].is_constant) {
                    all_constant = false;
                    continue;
                }
                auto v = kids[k].constant_value;
                std::int32_t pos = (v >= 0 && static_cast<std::size_t>(v) < attr.domain_position[k].size())
                                       ? attr.domain_position[k][static_cast<std::size_t>(v)] : -1;
                if (pos < 0) {
                    error("E0301", "argument " + std::to_string(k + 1) + " of `" + e.name.text + "` must be `" +
                                       type_text(attr.params[k].type) + "`", e.args[k].span);
                    return error_result();
                }
                instance += pos * stride;
            }
            ir::Expr node;
            if (all_constant) {
                node.op = Op::read;
                node.value = instance;
                out.id = emit(node, {}, e.span);
            } else {
                node.op = Op::read_indexed;
                node.value = a->second.id;
                out.id = emit(node, child_ids(), e.span);
            }
            out.type = attr.type;
            return out;
        }
        if (auto f = functions_.find(e.name.text); f != functions_.end()) {
            reference(e.name.span, f->second.symbol);
            f->second.used = true;
            const ir::ExternFunction& fn = ir_->functions[static_cast<std::size_t>(f->second.index)];
            if (fn.params.size() != kids.size()) {
                error("E0302", "function `" + e.name.text + "` takes " + std::to_string(fn.params.size()) + " argument" +
                                   (fn.params.size() == 1 ? "" : "s") + ", " + std::to_string(kids.size()) + " given",
                      e.span);
                return error_result();
            }
            for (std::size_t k = 0; k < kids.size(); ++k) {
                if (!overlaps(kids[k].type, fn.params[k].type)) {
                    error("E0301", "argument " + std::to_string(k + 1) + " of `" + e.name.text + "` must be `" +
                                       type_text(fn.params[k].type) + "`, found `" + type_text(kids[k].type) + "`",
                          e.args[k].span);
                    return error_result();
                }
            }
            ir::Expr node;
            node.op = Op::call;
            node.value = f->second.index;
            out.id = emit(node, child_ids(), e.span);
            out.type = fn.result;
            return out;
        }
        if (constants_.count(e.name.text) || std::any_of(scope.variables.begin(), scope.variables.end(), [&](auto& v) { return v.name == e.name.text; })) {
            error("E0308", "`" + e.name.text + "` is a value, not an attribute or a function: it takes no arguments", e.name.span);
            return error_result();
        }
        auto& d = error("E0206", "unknown attribute or function `" + e.name.text + "`", e.name.span);
        suggest_from(d, e.name.text, NameSet::attributes_and_functions);
        return error_result();
    }
    case K::unary: {
        const Typed& a = kids[0];
        ir::Expr node;
        if (e.unary_op == UnaryOp::logical_not) {
            if (!a.type.bases.empty() && !a.type.is_bool())
                error("E0301", "`not` needs a `bool`, found `" + type_text(a.type) + "`", e.args[0].span);
            node.op = Op::logical_not;
            out.type = single(ir::type_bool);
            if (a.is_constant) return constant(a.constant_value ? 0 : 1, single(ir::type_bool));
        } else {
            if (!a.type.bases.empty() && !a.type.is_int())
                error("E0301", "`-` needs an `int`, found `" + type_text(a.type) + "`", e.args[0].span);
            node.op = Op::negate;
            out.type = single(ir::type_int);
            ir::Value v;
            if (a.is_constant && a.type.is_int()) {
                if (!checked_sub(0, a.constant_value, v)) {
                    error("E0310", "integer overflow in a constant expression", e.span);
                    return error_result();
                }
                return constant(v, single(ir::type_int));
            }
        }
        out.id = emit(node, child_ids(), e.span);
        return out;
    }
    case K::binary: {
        const Typed& a = kids[0];
        const Typed& b = kids[1];
        ir::Expr node;
        auto need = [&](const Typed& t, std::size_t k, bool want_int, const char* op) {
            bool ok = t.type.bases.empty() || (want_int ? t.type.is_int() : t.type.is_bool());
            if (!ok)
                error("E0301", std::string("`") + op + "` needs " + (want_int ? "`int`" : "`bool`") + " operands, found `" +
                                   type_text(t.type) + "`", e.args[k].span);
            return ok;
        };
        static const char* op_names[] = {"or", "and", "==", "!=", "<", "<=", ">", ">=", "+", "-", "*"};
        const char* op = op_names[static_cast<int>(e.binary_op)];
        bool both_constant = a.is_constant && b.is_constant;
        switch (e.binary_op) {
        case BinaryOp::logical_or:
        case BinaryOp::logical_and: {
            bool ok = need(a, 0, false, op) & need(b, 1, false, op);
            node.op = e.binary_op == BinaryOp::logical_or ? Op::logical_or : Op::logical_and;
            out.type = single(ir::type_bool);
            if (ok && both_constant)
                return constant(e.binary_op == BinaryOp::logical_or ? (a.constant_value || b.constant_value)
                                                                    : (a.constant_value && b.constant_value),
                                single(ir::type_bool));
            break;
        }
        case BinaryOp::eq:
        case BinaryOp::ne: {
            if (!comparable(a.type, b.type)) {
                error("E0303", "cannot compare `" + type_text(a.type) + "` with `" + type_text(b.type) + "`", e.span);
            }
            node.op = e.binary_op == BinaryOp::eq ? Op::eq : Op::ne;
            out.type = single(ir::type_bool);
            if (both_constant && comparable(a.type, b.type))
                return constant((a.constant_value == b.constant_value) == (e.binary_op == BinaryOp::eq), single(ir::type_bool));
            break;
        }
        case BinaryOp::lt:
        case BinaryOp::le:
        case BinaryOp::gt:
        case BinaryOp::ge: {
            bool ok = need(a, 0, true, op) & need(b, 1, true, op);
            node.op = e.binary_op == BinaryOp::lt ? Op::lt : e.binary_op == BinaryOp::le ? Op::le : e.binary_op == BinaryOp::gt ? Op::gt : Op::ge;
            out.type = single(ir::type_bool);
            if (ok && both_constant) {
                ir::Value x = a.constant_value, y = b.constant_value;
                bool r = node.op == Op::lt ? x < y : node.op == Op::le ? x <= y : node.op == Op::gt ? x > y : x >= y;
                return constant(r, single(ir::type_bool));
            }
            break;
        }
        case BinaryOp::add:
        case BinaryOp::sub:
        case BinaryOp::mul: {
            bool ok = need(a, 0, true, op) & need(b, 1, true, op);
            node.op = e.binary_op == BinaryOp::add ? Op::add : e.binary_op == BinaryOp::sub ? Op::sub : Op::mul;
            out.type = single(ir::type_int);
            if (ok && both_constant) {
                ir::Value r;
                bool fine = node.op == Op::add ? checked_add(a.constant_value, b.constant_value, r)
                          : node.op == Op::sub ? checked_sub(a.constant_value, b.constant_value, r)
                                               : checked_mul(a.constant_value, b.constant_value, r);
                if (!fine) {
                    error("E0310", "integer overflow in a constant expression", e.span);
                    return error_result();
                }
                return constant(r, single(ir::type_int));
            }
            break;
        }
        }
        out.id = emit(node, child_ids(), e.span);
        return out;
    }
    case K::exists:
    case K::forall: {
        // kids[0] is the marker pushed by compile_expr: its id is the slot, its value the domain.
        const Typed& body = kids[1];
        if (!body.type.bases.empty() && !body.type.is_bool())
            error("E0301", std::string("the body of `") + (e.kind == K::exists ? "exists" : "forall") +
                               "` must be a `bool`, found `" + type_text(body.type) + "`", e.args[0].span);
        ir::Expr node;
        node.op = e.kind == K::exists ? Op::exists : Op::forall;
        node.slot = kids[0].id;
        node.quantifier_domain = static_cast<std::int32_t>(kids[0].constant_value);
        out.id = emit(node, {body.id}, e.span);
        out.type = single(ir::type_bool);
        return out;
    }
    }
    return error_result();
}

Typed Checker::expect_bool(const syntax::Expr& e, Scope& scope, const char* where) {
    Typed t = compile_expr(e, scope);
    if (!t.type.bases.empty() && !t.type.is_bool())
        error("E0301", std::string(where) + " must be a `bool`, found `" + type_text(t.type) + "`", e.span);
    return t;
}

// The attribute an assignment target or a sweep dimension names, with its argument count
// checked; nullptr (diagnosed) when unknown or mis-applied.
const AttributeInfo* Checker::target_attribute(const syntax::LValue& lv) {
    auto a = attributes_.find(lv.attribute.text);
    if (a == attributes_.end()) {
        auto& d = error("E0206", "unknown attribute `" + lv.attribute.text + "`", lv.attribute.span);
        suggest_from(d, lv.attribute.text, NameSet::attributes);
        return nullptr;
    }
    reference(lv.attribute.span, a->second.symbol);
    const ir::Attribute& attr = ir_->attributes[static_cast<std::size_t>(a->second.id)];
    if (attr.params.size() != lv.args.size()) {
        error("E0302", "attribute `" + lv.attribute.text + "` takes " + std::to_string(attr.params.size()) + " argument" +
                           (attr.params.size() == 1 ? "" : "s") + ", " + std::to_string(lv.args.size()) + " given",
              lv.span);
        return nullptr;
    }
    return &a->second;
}

std::optional<std::pair<ir::AttrId, std::vector<Typed>>> Checker::compile_lvalue(const syntax::LValue& lv, Scope& scope) {
    const AttributeInfo* info = target_attribute(lv);
    if (!info) return std::nullopt;
    const ir::Attribute& attr = ir_->attributes[static_cast<std::size_t>(info->id)];
    std::vector<Typed> args;
    bool ok = true;
    for (std::size_t k = 0; k < lv.args.size(); ++k) {
        Typed t = compile_expr(lv.args[k], scope);
        if (!overlaps(t.type, attr.params[k].type)) {
            error("E0301", "argument " + std::to_string(k + 1) + " of `" + lv.attribute.text + "` must be `" +
                               type_text(attr.params[k].type) + "`, found `" + type_text(t.type) + "`", lv.args[k].span);
            ok = false;
        }
        args.push_back(t);
    }
    if (!ok) return std::nullopt;
    return std::make_pair(info->id, std::move(args));
}

std::vector<std::int32_t> Checker::compile_effects(const std::vector<syntax::Effect>& effects, Scope& scope) {
    std::vector<std::int32_t> out;
    for (const auto& e : effects) {
        std::int32_t id = compile_effect(e, scope);
        if (id >= 0) out.push_back(id);
    }
    return out;
}

std::int32_t Checker::compile_effect(const syntax::Effect& e, Scope& scope) {
    using K = syntax::Effect::Kind;
    ir::Effect effect;
    switch (e.kind) {
    case K::assign:
    case K::add:
    case K::subtract: {
        auto target = compile_lvalue(e.target, scope);
        Typed value = compile_expr(e.value, scope);
        if (!target) return -1;
        const ir::Attribute& attr = ir_->attributes[static_cast<std::size_t>(target->first)];
        if (e.kind != K::assign) {
            if (!attr.type.is_int()) {
                error("E0306", std::string("`") + (e.kind == K::add ? "+=" : "-=") + "` needs an `int` attribute; `" +
                                   attr.name + "` is `" + type_text(attr.type) + "`", e.target.span);
                return -1;
            }
            if (!value.type.bases.empty() && !value.type.is_int()) {
                error("E0301", "the amount must be an `int`, found `" + type_text(value.type) + "`", e.value.span);
                return -1;
            }
        } else if (!overlaps(value.type, attr.type)) {
            error("E0301", "cannot assign " + a_type(value.type) + " to `" + attr.name + "`, which is `" +
                               type_text(attr.type) + "`", e.value.span);
            return -1;
        }
        effect.kind = e.kind == K::assign ? ir::Effect::Kind::assign : e.kind == K::add ? ir::Effect::Kind::add : ir::Effect::Kind::subtract;
        effect.attribute = target->first;
        for (auto& t : target->second) effect.args.push_back(t.id);
        effect.value = value.id;
        break;
    }
    case K::if_else: {
        Typed cond = expect_bool(e.condition, scope, "the condition of `if`");
        effect.kind = ir::Effect::Kind::if_else;
        effect.condition = cond.id;
        effect.then_effects = compile_effects(e.then_effects, scope);
        effect.else_effects = compile_effects(e.else_effects, scope);
        break;
    }
    case K::forall: {
        effect.kind = ir::Effect::Kind::forall;
        Variable v;
        v.name = e.variable.text;
        v.slot = scope.next_slot++;
        scope.max_slot = std::max(scope.max_slot, scope.next_slot);
        std::int32_t dummy;
        effect.quantifier_domain = push_quantifier_domain(e.variable_type, dummy, v.type);
        const std::uint64_t saved_product = scope.quantifier_product;
        enter_quantifier(scope, effect.quantifier_domain, e.span);
        effect.slot = v.slot;
        v.symbol = add_symbol(SymbolKind::parameter, e.variable, e.span, v.name + " : " + type_text(v.type), {});
        symbol_used_[static_cast<std::size_t>(v.symbol)] = true;
        scope.variables.push_back(v);
        effect.then_effects = compile_effects(e.then_effects, scope);
        scope.variables.pop_back();
        --scope.next_slot;
        --scope.quantifier_depth;
        scope.quantifier_product = saved_product;
        break;
    }
    }
    ir_->effects.push_back(std::move(effect));
    return static_cast<std::int32_t>(ir_->effects.size() - 1);
}

std::optional<ir::Subtask> Checker::compile_subtask(const syntax::SubtaskCall& call, int role, Scope& scope, const char* where) {
    const std::vector<ir::Param>* params = nullptr;
    ir::Subtask st;
    const char* role_word = role == ir::robot ? "robot" : "human";
    std::string agent_name;
    for (auto& a : agents_)
        if (a.second == role) agent_name = a.first;
    if (auto t = task_index_.find({call.name.text, role}); t != task_index_.end()) {
        st.is_action = false;
        st.target = t->second;
        params = &ir_->tasks[static_cast<std::size_t>(t->second)].params;
        reference(call.name.span, tasks_[{call.name.text, role}].symbol);
    } else if (auto a = actions_.find(call.name.text); a != actions_.end() && a->second.index[role] >= 0) {
        st.is_action = true;
        st.target = a->second.index[role];
        params = &ir_->actions[static_cast<std::size_t>(st.target)].params;
        reference(call.name.span, a->second.symbol);
        a->second.used = true;
    } else if (a != actions_.end() || task_symbol_by_name_.count(call.name.text)) {
        auto& d = error("E0403", "agent `" + agent_name + "` has no action or task `" + call.name.text + "`", call.name.span);
        d.notes.push_back({std::string("`") + call.name.text + "` is declared for another agent; " + where +
                               " belongs to the " + role_word, std::nullopt});
        for (auto& arg : call.args) compile_expr(arg, scope);
        return std::nullopt;
    } else {
        auto& d = error("E0204", "unknown action or task `" + call.name.text + "`", call.name.span);
        suggest_from(d, call.name.text, NameSet::actions_and_tasks);
        for (auto& arg : call.args) compile_expr(arg, scope);
        return std::nullopt;
    }
    if (params->size() != call.args.size()) {
        error("E0302", "`" + call.name.text + "` takes " + std::to_string(params->size()) + " argument" +
                           (params->size() == 1 ? "" : "s") + ", " + std::to_string(call.args.size()) + " given",
              call.span);
        return std::nullopt;
    }
    bool ok = true;
    for (std::size_t k = 0; k < call.args.size(); ++k) {
        Typed t = compile_expr(call.args[k], scope);
        if (!overlaps(t.type, (*params)[k].type)) {
            error("E0301", "argument " + std::to_string(k + 1) + " of `" + call.name.text + "` must be `" +
                               type_text((*params)[k].type) + "`, found `" + type_text(t.type) + "`", call.args[k].span);
            ok = false;
        }
        st.args.push_back(t.id);
    }
    if (!ok) return std::nullopt;
    return st;
}

// ---------------------------------------------------------------------------------------------
// Pass 2: attributes, actions, tasks, triggers

void Checker::lower_attributes() {
    std::vector<AttributeInfo*> ordered;
    for (auto& [_, a] : attributes_) ordered.push_back(&a);
    std::sort(ordered.begin(), ordered.end(), [](auto* a, auto* b) { return a->decl->name.span.begin < b->decl->name.span.begin; });
    const syntax::AttributeDecl* position = nullptr;
    // The sizes first: every attribute's instance count (saturated: 16 parameters over 16
    // constants do not wrap around) and their total, so that a domain past the total limit is
    // refused before a single instance is built (E0601, reported once, where the total crosses).
    std::vector<ir::Attribute> resolved;
    std::vector<std::uint64_t> counts;
    std::uint64_t total = 0;
    bool too_many_in_all = false;
    for (auto* info : ordered) {
        const auto& decl = *info->decl;
        ir::Attribute attr;
        attr.name = decl.name.text;
        Scope scope;
        attr.params = resolve_params(decl.params, "attribute", scope, false);
        attr.type = resolve_type(decl.type, true);
        attr.observability = static_cast<ir::Observability>(decl.observability);
        attr.refutable = decl.refutable;  // X4 (the grammar allows it after `observable` only)
        std::uint64_t product = 1;
        for (auto& p : attr.params) product = limits::saturating_product(product, p.domain.size());  // 0 when a type failed
        if (product > limits::max_instances) {
            // Say where the number comes from: one factor per parameter, its type's size.
            std::string factors;
            for (auto& p : attr.params) factors += (factors.empty() ? "" : " × ") + std::to_string(p.domain.size());
            error("E0305", "attribute `" + attr.name + "` would have " + factors +
                               (product == std::numeric_limits<std::uint64_t>::max() ? " instances (more than 18446744073709551615)"
                                                                                    : " = " + std::to_string(product) + " instances") +
                               "; at most " + std::to_string(limits::max_instances) + " are supported",
                  decl.name.span);
            product = 0;
            info->refused = true;
        } else if (!too_many_in_all && total + product > limits::max_instances) {
            error("E0601", "attribute `" + attr.name + "` brings the domain to " + std::to_string(total + product) +
                               " attribute instances; at most " + std::to_string(limits::max_instances) +
                               " are supported in all",
                  decl.name.span);
            too_many_in_all = true;
        }
        total += product;
        resolved.push_back(std::move(attr));
        counts.push_back(product);
    }
    // Types and instances, so that locations and defaults may read any attribute.
    for (std::size_t a = 0; a < ordered.size(); ++a) {
        AttributeInfo* info = ordered[a];
        const auto& decl = *info->decl;
        ir::Attribute attr = std::move(resolved[a]);
        attr.first_instance = static_cast<ir::InstanceId>(ir_->instances.size());
        if (too_many_in_all) info->refused = true;
        const std::int64_t count = info->refused ? 0 : static_cast<std::int64_t>(counts[a]);
        attr.instance_count = static_cast<std::int32_t>(count);
        // Each parameter's table from constant id to position in its domain, as long as its
        // largest id needs (ids beyond it are outside the type); none for a refused attribute.
        for (auto& p : attr.params) {
            std::vector<std::int32_t> pos;
            if (!info->refused) {
                std::size_t size = 0;
                for (const auto c : p.domain) size = std::max(size, static_cast<std::size_t>(c) + 1);
                pos.assign(size, -1);
                for (std::size_t k = 0; k < p.domain.size(); ++k) pos[static_cast<std::size_t>(p.domain[k])] = static_cast<std::int32_t>(k);
            }
            attr.domain_position.push_back(std::move(pos));
        }
        info->id = static_cast<ir::AttrId>(ir_->attributes.size());
        // Instances: first parameter most significant.
        for (std::int64_t n = 0; n < count; ++n) {
            ir::Instance inst;
            inst.attribute = info->id;
            std::int64_t rest = n;
            inst.args.resize(attr.params.size());
            for (std::size_t k = attr.params.size(); k-- > 0;) {
                auto size = static_cast<std::int64_t>(attr.params[k].domain.size());
                inst.args[k] = attr.params[k].domain[static_cast<std::size_t>(rest % size)];
                rest /= size;
            }
            inst.text = attr.name;
            if (!inst.args.empty()) {
                inst.text += "(";
                for (std::size_t k = 0; k < inst.args.size(); ++k) inst.text += (k ? "," : "") + ir_->constants[static_cast<std::size_t>(inst.args[k])].name;
                inst.text += ")";
            }
            ir_->instances.push_back(std::move(inst));
        }
        std::string detail = "attribute " + attr.name;
        if (decl.has_parens) {
            detail += "(";
            for (std::size_t k = 0; k < attr.params.size(); ++k) detail += (k ? ", " : "") + attr.params[k].name + ": " + type_text(attr.params[k].type);
            detail += ")";
        }
        static const char* obs[] = {"observable", "observable position", "inferable", "hidden"};
        detail += " : " + type_text(attr.type) + " " + obs[static_cast<int>(decl.observability)];
        if (decl.refutable) detail += " refutable";
        index_.symbols[static_cast<std::size_t>(info->symbol)].detail = detail;
        if (decl.location) index_.symbols[static_cast<std::size_t>(info->symbol)].location_span = decl.location->span;
        if (decl.observability == syntax::Observability::position) {
            if (position) {
                auto& d = error("E0406", "a second position attribute `" + attr.name + "`: exactly one attribute is `observable position`", decl.observability_span);
                d.notes.push_back({"the position attribute is declared here", position->name.span});
            } else {
                position = &decl;
                ir_->position_attribute = info->id;
                bool right = attr.params.size() == 1 && attr.params[0].type.bases == std::vector<ir::BaseTypeId>{ir::type_agent} &&
                             attr.type.bases == std::vector<ir::BaseTypeId>{ir::type_place};
                if (!right) error("E0407", "the position attribute must have the signature `(a: agent) : place`", decl.name.span);
            }
        }
        ir_->attributes.push_back(std::move(attr));
    }
    if (!position) error("E0405", "no position attribute: declare one as `attribute at(a: agent) : place observable position;`", Span{});
    else if (have_agents_ && !errors_) {
        const ir::Attribute& pos = ir_->attributes[static_cast<std::size_t>(ir_->position_attribute)];
        for (int r = 0; r < 2; ++r)
            ir_->position_instance[r] = pos.first_instance + pos.domain_position[0][static_cast<std::size_t>(ir_->agent_constant[r])];
    }
    // Locations and defaults.
    for (auto* info : ordered) {
        const auto& decl = *info->decl;
        const ir::Attribute& attr = ir_->attributes[static_cast<std::size_t>(info->id)];
        if (decl.location) {
            Scope scope;
            scope.self_context = "an attribute's location";
            for (std::size_t k = 0; k < decl.params.size(); ++k)
                scope.variables.push_back({decl.params[k].name.text, static_cast<std::int32_t>(k), attr.params[k].type, -1});
            scope.next_slot = scope.max_slot = static_cast<std::int32_t>(decl.params.size());
            Typed loc = compile_expr(*decl.location, scope);
            if (!loc.type.bases.empty() && !loc.type.contains(ir::type_place) && !loc.type.contains(ir::type_agent)) {
                // X8.7: an `inferable at` location is checked like an observable one.
                const bool inferable = decl.observability == syntax::Observability::inferable;
                if (decl.observability == syntax::Observability::observable || inferable)
                    report(Severity::warning, "W0002", "the location of " + std::string(inferable ? "inferable" : "observable") +
                               " attribute `" + attr.name + "` is " + a_type(loc.type) +
                               ", which can never be an agent's position" +
                               (inferable ? "" : ": no one will ever see it"),
                           decl.location->span);
                else
                    error("E0301", "a location must be a `place` or an `agent`, found `" + type_text(loc.type) + "`", decl.location->span);
            }
            if (decl.observability == syntax::Observability::observable)
                for (std::int32_t n = 0; n < attr.instance_count; ++n)
                    ir_->instances[static_cast<std::size_t>(attr.first_instance + n)].location = loc.id;
        }
    }
}

void Checker::lower_actions() {
    std::vector<ActionInfo*> ordered;
    for (auto& [_, a] : actions_) ordered.push_back(&a);
    std::sort(ordered.begin(), ordered.end(), [](auto* a, auto* b) { return a->decl->name.span.begin < b->decl->name.span.begin; });
    for (auto* info : ordered) {
        const auto& decl = *info->decl;
        std::vector<int> roles = resolve_agents(decl.agents);
        auto twice = [&](std::size_t n, const char* clause, Span second) {
            if (n > 1) error("E0408", std::string("`") + clause + "` is given twice in action `" + decl.name.text + "`", second);
        };
        if (decl.pre.size() > 1) twice(decl.pre.size(), "pre", decl.pre[1].span);
        if (decl.done.size() > 1) twice(decl.done.size(), "done", decl.done[1].span);
        if (decl.cost.size() > 1) twice(decl.cost.size(), "cost", decl.cost[1].span);
        if (decl.effects.size() > 1) twice(decl.effects.size(), "effect", decl.effect_spans[1]);
        std::int64_t cost = decl.cost.empty() ? 1 : decl.cost[0].value;
        if (cost < 0) {
            error("E0307", "a cost must be 0 or more, found " + std::to_string(cost), decl.cost[0].span);
            cost = 0;
        }
        std::string detail = "action " + decl.name.text + "(";
        for (std::size_t k = 0; k < decl.params.size(); ++k) detail += (k ? ", " : "") + decl.params[k].name.text + ": " +
                                                                     (decl.params[k].type.alternatives.empty() ? "?" : decl.params[k].type.alternatives[0].text);
        detail += ") by";
        for (std::size_t k = 0; k < decl.agents.size(); ++k) detail += (k ? ", " : " ") + decl.agents[k].text;
        index_.symbols[static_cast<std::size_t>(info->symbol)].detail = detail;
        bool first_role = true;
        for (int role : roles) {
            // Diagnostics are reported once: the second agent's copy compiles silently.
            std::size_t diag_mark = diagnostics_.size();
            bool errors_before = errors_;
            ir::Action action;
            action.name = decl.name.text;
            action.agent = role;
            action.cost = cost;
            Scope scope;
            scope.self_role = role;
            action.params = resolve_params(decl.params, "action", scope, false);
            if (!decl.pre.empty()) action.pre = expect_bool(decl.pre[0], scope, "a precondition").id;
            if (!decl.done.empty()) action.done = expect_bool(decl.done[0], scope, "a `done` condition").id;
            for (const auto& block : decl.effects) {
                auto ids = compile_effects(block, scope);
                action.effects.insert(action.effects.end(), ids.begin(), ids.end());
            }
            if (decl.cost_expression) action.cost_expr = lower_cost_expression(*decl.cost_expression, scope);
            action.slot_count = scope.max_slot;
            info->index[role] = static_cast<std::int32_t>(ir_->actions.size());
            ir_->actions.push_back(std::move(action));
            if (!first_role) {
                diagnostics_.resize(diag_mark);
                errors_ = errors_before || errors_;
            }
            first_role = false;
        }
    }
}

void Checker::lower_tasks() {
    // Number every (task, agent) first so that bodies can refer to tasks declared later.
    std::vector<std::pair<const std::pair<std::string, int>*, TaskInfo*>> ordered;
    for (auto& [key, info] : tasks_) ordered.push_back({&key, &info});
    std::sort(ordered.begin(), ordered.end(), [](auto& a, auto& b) {
        if (a.second->decl->name.span.begin != b.second->decl->name.span.begin)
            return a.second->decl->name.span.begin < b.second->decl->name.span.begin;
        return a.first->second < b.first->second;
    });
    for (auto& [key, info] : ordered) {
        task_index_[*key] = static_cast<std::int32_t>(ir_->tasks.size());
        ir::Task t;
        t.name = key->first;
        t.agent = key->second;
        ir_->tasks.push_back(std::move(t));
    }
    // Parameters first (a body may call a task declared further down).
    for (auto& [key, info] : ordered) {
        Scope scope;
        ir::Task& t = ir_->tasks[static_cast<std::size_t>(task_index_[*key])];
        std::size_t mark = diagnostics_.size();
        t.params = resolve_params(info->decl->params, "task", scope, false);
        if (key->second == ir::human && tasks_.count({key->first, ir::robot}) &&
            tasks_[{key->first, ir::robot}].decl == info->decl)
            diagnostics_.resize(mark);
    }
    std::set<const syntax::TaskDecl*> diagnosed;
    for (const auto& decl : module_.decls) {
        const auto* task = std::get_if<syntax::TaskDecl>(&decl.body);
        if (!task) continue;
        std::vector<int> roles = resolve_agents(task->agents);
        std::string detail = "task " + task->name.text + "(";
        for (std::size_t k = 0; k < task->params.size(); ++k) detail += (k ? ", " : "") + task->params[k].name.text + ": " +
                                                                     (task->params[k].type.alternatives.empty() ? "?" : task->params[k].type.alternatives[0].text);
        detail += ") by";
        for (std::size_t k = 0; k < task->agents.size(); ++k) detail += (k ? ", " : " ") + task->agents[k].text;
        detail += ", methods:";
        for (auto& m : task->methods) detail += " " + m.name.text;
        auto sym = task_symbol_by_name_.find(task->name.text);
        for (auto& s : index_.symbols)
            if (s.kind == SymbolKind::task && s.name_span.begin == task->name.span.begin) s.detail = detail;
        (void)sym;
        if (task->methods.empty())
            error("E0404", "task `" + task->name.text + "` has no method: give it at least one `method NAME { ... }` (an empty body `{ }` means nothing to do)", task->name.span);
        if (task->done.size() > 1) error("E0408", "`done` is given twice in task `" + task->name.text + "`", task->done[1].span);
        std::set<std::string> method_names;
        for (auto& m : task->methods) {
            if (!method_names.insert(m.name.text).second)
                error("E0205", "duplicate method `" + m.name.text + "` in task `" + task->name.text + "`", m.name.span);
            add_symbol(SymbolKind::method, m.name, m.span, "method " + m.name.text + " of task " + task->name.text, m.doc);
            symbol_used_.back() = true;
        }
        bool first_role = true;
        for (int role : roles) {
            auto it = task_index_.find({task->name.text, role});
            if (it == task_index_.end() || tasks_[{task->name.text, role}].decl != task) continue;
            std::size_t mark = diagnostics_.size();
            bool errors_before = errors_;
            ir::Task& t = ir_->tasks[static_cast<std::size_t>(it->second)];
            Scope scope;
            scope.self_role = role;
            for (std::size_t k = 0; k < t.params.size(); ++k)
                scope.variables.push_back({t.params[k].name, static_cast<std::int32_t>(k), t.params[k].type, -1});
            scope.next_slot = scope.max_slot = static_cast<std::int32_t>(t.params.size());
            // Parameters were given symbols by resolve_params; reuse them for references.
            for (auto& v : scope.variables)
                for (std::size_t s = index_.symbols.size(); s-- > 0;)
                    if (index_.symbols[s].kind == SymbolKind::parameter && index_.symbols[s].name == v.name &&
                        index_.symbols[s].name_span.begin >= task->name.span.begin && index_.symbols[s].name_span.end <= decl.span.end) {
                        v.symbol = static_cast<std::int32_t>(s);
                        break;
                    }
            if (!task->done.empty()) {
                Typed d = expect_bool(task->done[0], scope, "a `done` condition");
                ir_->tasks[static_cast<std::size_t>(it->second)].done = d.id;
            }
            std::vector<ir::Method> methods;
            for (const auto& m : task->methods) {
                ir::Method method;
                method.name = m.name.text;
                method.weight = method_weight(m, first_role);
                if (m.guard) method.guard = expect_bool(*m.guard, scope, "a method guard").id;
                for (const auto& call : m.body)
                    if (auto st = compile_subtask(call, role, scope, "this method")) method.body.push_back(std::move(*st));
                methods.push_back(std::move(method));
            }
            ir::Task& target = ir_->tasks[static_cast<std::size_t>(it->second)];
            target.methods = std::move(methods);
            target.slot_count = scope.max_slot;
            if (!first_role) {
                diagnostics_.resize(mark);
                errors_ = errors_before || errors_;
            }
            first_role = false;
        }
        diagnosed.insert(task);
    }
}

void Checker::lower_triggers() {
    for (const auto& decl : module_.decls) {
        const auto* trig = std::get_if<syntax::TriggerDecl>(&decl.body);
        if (!trig) continue;
        int role = resolve_agent(trig->agent);
        Scope scope;
        scope.self_role = role < 0 ? ir::robot : role;
        ir::Trigger t;
        t.name = trig->name.text;
        t.agent = role < 0 ? ir::robot : role;
        t.condition = expect_bool(trig->condition, scope, "a trigger condition").id;
        for (const auto& call : trig->body)
            if (role >= 0)
                if (auto st = compile_subtask(call, role, scope, "this trigger")) t.body.push_back(std::move(*st));
        t.slot_count = scope.max_slot;
        ir_->triggers.push_back(std::move(t));
    }
}

// ---------------------------------------------------------------------------------------------
// Pass 3: communication, costs, problems, sweeps

std::optional<std::pair<ir::Value, ir::Type>> Checker::constant_value(const syntax::Expr& e) {
    Scope scope;
    scope.self_context = "a problem";
    std::size_t marks = ir_->exprs.size();
    std::size_t child_marks = ir_->expr_children.size();
    bool errors_before = errors_;
    errors_ = false;
    Typed t = compile_expr(e, scope);
    bool failed = errors_;
    errors_ = errors_before || errors_;
    ir_->exprs.resize(marks);  // a problem's values are data, not code: drop the nodes
    ir_->expr_children.resize(child_marks);
    if (failed || t.type.bases.empty()) return std::nullopt;
    if (!t.is_constant) {
        error("E0503", "a problem's values must be constants (no attribute reads or functions)", e.span);
        return std::nullopt;
    }
    return std::make_pair(t.constant_value, t.type);
}

std::optional<ir::InstanceId> Checker::constant_instance(const syntax::LValue& lv) {
    const AttributeInfo* info = target_attribute(lv);
    if (!info) return std::nullopt;
    const ir::Attribute& attr = ir_->attributes[static_cast<std::size_t>(info->id)];
    if (info->refused) return std::nullopt;  // too large, already reported
    ir::InstanceId instance = attr.first_instance;
    std::int32_t stride = attr.instance_count;
    for (std::size_t k = 0; k < lv.args.size(); ++k) {
        auto v = constant_value(lv.args[k]);
        if (!v) return std::nullopt;
        stride /= std::max<std::int32_t>(1, static_cast<std::int32_t>(attr.params[k].domain.size()));
        std::int32_t pos = (v->first >= 0 && static_cast<std::size_t>(v->first) < attr.domain_position[k].size() && !v->second.is_bool() && !v->second.is_int())
                               ? attr.domain_position[k][static_cast<std::size_t>(v->first)] : -1;
        if (pos < 0) {
            error("E0301", "argument " + std::to_string(k + 1) + " of `" + lv.attribute.text + "` must be `" +
                               type_text(attr.params[k].type) + "`", lv.args[k].span);
            return std::nullopt;
        }
        instance += pos * stride;
    }
    return instance;
}

void Checker::lower_problems() {
    // Communication channel and costs.
    ir_->channel.about_instance.assign(ir_->instances.size(), false);
    const syntax::Decl* channel_decl = nullptr;
    for (const auto& decl : module_.decls) {
        if (const auto* c = std::get_if<syntax::CommunicateDecl>(&decl.body)) {
            int from = resolve_agent(c->from);
            int to = resolve_agent(c->to);
            // X8.4: the human-to-robot direction is accepted and checked, but the planner has no
            // use for it (the robot knows the truth); it is not the channel.
            const bool to_robot = from == ir::human && to == ir::robot;
            ir::Channel unused_channel;
            unused_channel.about_instance.assign(ir_->instances.size(), false);
            ir::Channel& channel = to_robot ? unused_channel : ir_->channel;
            if (to_robot) {
                report(Severity::warning, "W0005", "the planner only uses the robot-to-human channel: `communicate human -> robot` has no effect", decl.span);
            } else {
                if (channel_decl) {
                    auto& d = error("E0410", "a second `communicate` declaration: one channel, from the robot to the human, is supported", decl.keyword_span);
                    d.notes.push_back({"the channel is declared here", channel_decl->span});
                    continue;
                }
                channel_decl = &decl;
                if (from >= 0 && to >= 0 && !(from == ir::robot && to == ir::human))
                    error("E0409", "communication goes from the controllable agent to the uncontrollable one (`communicate ROBOT -> HUMAN`)", decl.span);
                channel.exists = true;
            }
            if (c->cost.size() > 1) error("E0408", "`cost` is given twice in `communicate`", c->cost[1].span);
            if (!c->cost.empty()) {
                if (c->cost[0].value < 0) error("E0307", "a cost must be 0 or more, found " + std::to_string(c->cost[0].value), c->cost[0].span);
                else channel.cost = c->cost[0].value;
            }
            if (!c->has_about) {
                channel.about_instance.assign(ir_->instances.size(), true);
            } else {
                for (const auto& name : c->about) {
                    auto a = attributes_.find(name.text);
                    if (a == attributes_.end()) {
                        auto& d = error("E0206", "`communicate … about` an unknown attribute `" + name.text + "`", name.span);
                        suggest_from(d, name.text, NameSet::attributes);
                        continue;
                    }
                    reference(name.span, a->second.symbol);
                    const ir::Attribute& attr = ir_->attributes[static_cast<std::size_t>(a->second.id)];
                    for (std::int32_t n = 0; n < attr.instance_count; ++n)
                        channel.about_instance[static_cast<std::size_t>(attr.first_instance + n)] = true;
                }
            }
        } else if (const auto* c = std::get_if<syntax::CostDecl>(&decl.body)) {
            int role = resolve_agent(c->agent);
            if (role < 0) continue;
            if (c->value.value < 0) {
                error("E0307", "a cost must be 0 or more, found " + std::to_string(c->value.value), c->value.span);
                continue;
            }
            if (c->kind == syntax::CostDecl::Kind::delay) {
                // Only the controllable agent delays (planning.md §9.4): a human DELAY cost would be dead text.
                if (role != ir::robot) {
                    error("E0412", "`cost delay` is for the controllable agent: `" + c->agent.text +
                                       "` is uncontrollable and never delays",
                          c->agent.span);
                    continue;
                }
                ir_->delay_cost = c->value.value;
                continue;
            }
            (c->kind == syntax::CostDecl::Kind::wait ? ir_->wait_cost : ir_->idle_cost)[role] = c->value.value;
        }
    }

    for (const auto* p : problem_decls_) {
        ir::Problem problem;
        problem.name = p->name.text;
        const std::size_t n = ir_->instances.size();
        std::vector<bool> set(n, false);
        std::vector<Span> set_at(n);
        problem.truth.assign(n, 0);
        // Defaults.
        std::vector<bool> has_default(n, false);
        for (auto& [_, info] : attributes_) {
            if (!info.decl->default_value) continue;
            const ir::Attribute& attr = ir_->attributes[static_cast<std::size_t>(info.id)];
            // An invalid default is reported once; its instances count as given so the mistake
            // is not reported again as missing values.
            for (std::int32_t k = 0; k < attr.instance_count; ++k) has_default[static_cast<std::size_t>(attr.first_instance + k)] = true;
            auto v = constant_value(*info.decl->default_value);
            if (!v) continue;
            if (!value_in_type(attr.type, v->second, v->first)) {
                if (p == problem_decls_.front())
                    error("E0304", "the default of `" + attr.name + "` is not " + a_type(attr.type) + "", info.decl->default_value->span);
                continue;
            }
            for (std::int32_t k = 0; k < attr.instance_count; ++k) {
                problem.truth[static_cast<std::size_t>(attr.first_instance + k)] = v->first;
                has_default[static_cast<std::size_t>(attr.first_instance + k)] = true;
            }
        }
        auto assign = [&](const syntax::Assignment& as, std::vector<ir::Value>& values, std::vector<bool>& seen,
                          std::vector<Span>& seen_at, const char* where) -> std::optional<ir::InstanceId> {
            auto inst = constant_instance(as.target);
            auto v = constant_value(as.value);
            if (inst && !v) seen[static_cast<std::size_t>(*inst)] = true;  // diagnosed: not also "missing"
            if (!inst || !v) return std::nullopt;
            const ir::Type& type = ir_->instance_type(*inst);
            if (!value_in_type(type, v->second, v->first)) {
                error("E0304", "`" + ir_->instances[static_cast<std::size_t>(*inst)].text + "` is " + a_type(type) +
                                   "; this value is " + a_type(v->second), as.value.span);
                seen[static_cast<std::size_t>(*inst)] = true;
                return std::nullopt;
            }
            auto i = static_cast<std::size_t>(*inst);
            if (seen[i]) {
                auto& d = error("E0502", "`" + ir_->instances[i].text + "` is set twice in " + where, as.target.span);
                d.notes.push_back({"first set here", seen_at[i]});
                return std::nullopt;
            }
            seen[i] = true;
            seen_at[i] = as.target.span;
            values[i] = v->first;
            return inst;
        };
        auto clause_twice = [&](const char* what, Span second, Span first) {
            auto& d = error("E0504", std::string("`") + what + "` is given twice in problem `" + p->name.text + "`", second);
            d.notes.push_back({"first given here", first});
        };
        for (std::size_t k = 0; k < p->inits.size(); ++k) {
            if (k > 0) {
                clause_twice("init", p->inits[k].span, p->inits[0].span);
                continue;
            }
            for (const auto& as : p->inits[k].assignments) assign(as, problem.truth, set, set_at, "`init`");
        }
        std::vector<std::string> missing;
        for (std::size_t i = 0; i < n; ++i)
            if (!set[i] && !has_default[i] && !ir_->instance_type(static_cast<ir::InstanceId>(i)).bases.empty()) missing.push_back("`" + ir_->instances[i].text + "`");
        if (!missing.empty()) {
            std::string list;
            for (std::size_t k = 0; k < missing.size() && k < 8; ++k) list += (k ? ", " : "") + missing[k];
            if (missing.size() > 8) list += " and " + std::to_string(missing.size() - 8) + " more";
            auto& d = error("E0501", "problem `" + p->name.text + "` leaves " + list + " without a value", p->name.span);
            d.notes.push_back({"set them in `init { … }` or give their attributes a default (`= VALUE`)", std::nullopt});
        }
        std::vector<bool> belief_seen[2];
        for (std::size_t k = 0; k < p->beliefs.size(); ++k) {
            const auto& b = p->beliefs[k];
            int role = resolve_agent(b.agent);
            if (role < 0) continue;
            if (role == ir::robot) {
                error("E0505", "the controllable agent's belief is the ground truth: `belief` is only for the uncontrollable agent", b.agent.span);
                continue;
            }
            bool again = false;
            for (std::size_t j = 0; j < k; ++j)
                if (p->beliefs[j].agent.text == b.agent.text) {
                    clause_twice("belief", b.span, p->beliefs[j].span);
                    again = true;
                    break;
                }
            if (again) continue;
            std::vector<ir::Value> values(n, 0);
            std::vector<bool> seen(n, false);
            std::vector<Span> seen_at(n);
            for (const auto& as : b.assignments)
                if (auto inst = assign(as, values, seen, seen_at, "this `belief`"))
                    problem.human_belief.push_back({*inst, values[static_cast<std::size_t>(*inst)]});
        }
        for (std::size_t k = 0; k < p->agendas.size(); ++k) {
            const auto& a = p->agendas[k];
            int role = resolve_agent(a.agent);
            if (role < 0) continue;
            bool again = false;
            for (std::size_t j = 0; j < k; ++j)
                if (p->agendas[j].agent.text == a.agent.text) {
                    clause_twice("agenda", a.span, p->agendas[j].span);
                    again = true;
                    break;
                }
            if (again) continue;
            Scope scope;
            scope.self_context = "a problem";
            for (const auto& call : a.subtasks) {
                auto st = compile_subtask(call, role, scope, "this agenda");
                if (!st) continue;
                ir::GroundCall g;
                g.is_action = st->is_action;
                g.target = st->target;
                bool ok = true;
                for (std::size_t j = 0; j < st->args.size(); ++j) {
                    const ir::Expr& arg = ir_->exprs[static_cast<std::size_t>(st->args[j])];
                    if (arg.op != ir::Expr::Op::constant) {
                        error("E0503", "an agenda's arguments must be constants (no attribute reads or functions)", call.args[j].span);
                        ok = false;
                        continue;
                    }
                    g.args.push_back(arg.value);
                }
                if (ok) problem.agenda[role].push_back(std::move(g));
            }
        }
        for (std::size_t k = 0; k < p->firsts.size(); ++k) {
            if (k > 0) {
                clause_twice("first", p->firsts[k].span, p->firsts[0].span);
                continue;
            }
            int role = resolve_agent(p->firsts[k].agent);
            if (role >= 0) problem.first = role;
        }
        lower_goal(*p, problem);
        ir_->problems.push_back(std::move(problem));
    }
}

void Checker::lower_sweeps() {
    for (const auto& decl : module_.decls) {
        const auto* s = std::get_if<syntax::SweepDecl>(&decl.body);
        if (!s) continue;
        ir::Sweep sweep;
        sweep.name = s->name.text;
        auto base = problems_.find(s->base.text);
        if (base == problems_.end()) {
            std::vector<std::string> candidates;
            for (auto& [n, _] : problems_) candidates.push_back(n);
            auto& d = error("E0207", "unknown problem `" + s->base.text + "`", s->base.span);
            suggest(d, s->base.text, candidates);
            continue;
        }
        reference(s->base.span, base->second);
        for (std::size_t k = 0; k < problem_decls_.size(); ++k)
            if (problem_decls_[k]->name.text == s->base.text) sweep.base_problem = static_cast<std::int32_t>(k);
        if (s->dimensions.empty()) error("E0511", "sweep `" + s->name.text + "` has no `vary` dimension", s->name.span);
        std::map<std::pair<int, ir::InstanceId>, Span> seen;
        double total = 1;
        for (const auto& v : s->dimensions) {
            ir::Dimension dim;
            dim.header = v.header;
            dim.kind = static_cast<ir::Dimension::Kind>(v.kind);
            if (v.kind == syntax::Vary::Kind::first) {
                for (const auto& a : v.agents) {
                    int role = resolve_agent(a);
                    if (role < 0) continue;
                    dim.values.push_back(role);
                    dim.value_texts.push_back(a.text);
                }
            } else {
                if (v.kind == syntax::Vary::Kind::belief) {
                    int role = resolve_agent(v.agent);
                    if (role == ir::robot) {
                        error("E0505", "the controllable agent's belief is the ground truth: vary the uncontrollable agent's belief", v.agent.span);
                        continue;
                    }
                }
                auto inst = constant_instance(v.target);
                if (!inst) continue;
                dim.instance = *inst;
                const ir::Type& type = ir_->instance_type(*inst);
                for (const auto& e : v.values) {
                    auto val = constant_value(e);
                    if (!val) continue;
                    if (!value_in_type(type, val->second, val->first)) {
                        error("E0506", "sweep value outside the type of `" + ir_->instances[static_cast<std::size_t>(*inst)].text +
                                           "`, which is `" + type_text(type) + "`", e.span);
                        continue;
                    }
                    dim.values.push_back(val->first);
                    dim.value_texts.push_back(ir_->value_text(type, val->first));
                }
            }
            auto key = std::make_pair(static_cast<int>(dim.kind), dim.kind == ir::Dimension::Kind::first ? -1 : dim.instance);
            if (auto it = seen.find(key); it != seen.end()) {
                auto& d = error("E0507", "sweep `" + s->name.text + "` varies `" + dim.header + "` twice", v.span);
                d.notes.push_back({"first varied here", it->second});
                continue;
            }
            seen[key] = v.span;
            if (dim.values.empty()) continue;
            total *= static_cast<double>(dim.values.size());
            sweep.dimensions.push_back(std::move(dim));
        }
        if (total > 1e9) error("E0511", "sweep `" + s->name.text + "` has more than 10^9 problems", s->name.span);
        ir_->sweeps.push_back(std::move(sweep));
    }
}

// ---------------------------------------------------------------------------------------------
// Warnings

void Checker::warnings() {
    warn_recursion();
    warn_triggers();
    warn_narration();

    // Unused declarations: attributes, actions, tasks, types, enums and extern functions that
    // nothing refers to.
    // Only in a file without errors: a declaration whose uses failed to check is not unused.
    for (std::size_t s = 0; s < index_.symbols.size() && !errors_; ++s) {
        const Symbol& sym = index_.symbols[s];
        bool candidate = sym.kind == SymbolKind::attribute || sym.kind == SymbolKind::action || sym.kind == SymbolKind::task ||
                         sym.kind == SymbolKind::type || sym.kind == SymbolKind::enum_type || sym.kind == SymbolKind::function;
        if (!candidate || symbol_used_[s]) continue;
        // Attributes are used by reading or writing; the position attribute is used by the planner.
        if (sym.kind == SymbolKind::attribute && attributes_.count(sym.name) &&
            attributes_[sym.name].decl->observability == syntax::Observability::position)
            continue;
        report(Severity::warning, "W0001", std::string(to_string(sym.kind)) + " `" + sym.name + "` is never used", sym.name_span);
    }
}

// Evaluates an expression knowing only the bound variables and `self`: attribute reads and
// function calls are unknown (nullopt), and `and`/`or` short-circuit on what is known.
std::optional<ir::Value> Checker::partial_eval(ir::ExprId id, const std::vector<ir::Value>& slots, ir::ConstId self) const {
    const ir::Expr& e = ir_->exprs[static_cast<std::size_t>(id)];
    auto child = [&](int k) { return ir_->expr_children[static_cast<std::size_t>(e.first_child + k)]; };
    using Op = ir::Expr::Op;
    switch (e.op) {
    case Op::constant: return e.value;
    case Op::variable:
        if (static_cast<std::size_t>(e.slot) < slots.size()) return slots[static_cast<std::size_t>(e.slot)];
        return std::nullopt;
    case Op::self: return self;
    case Op::logical_not: {
        auto a = partial_eval(child(0), slots, self);
        if (!a) return std::nullopt;
        return *a ? 0 : 1;
    }
    case Op::logical_and:
    case Op::logical_or: {
        auto a = partial_eval(child(0), slots, self);
        auto b = partial_eval(child(1), slots, self);
        bool is_and = e.op == Op::logical_and;
        if ((a && *a == (is_and ? 0 : 1)) || (b && *b == (is_and ? 0 : 1))) return is_and ? 0 : 1;
        if (a && b) return is_and ? 1 : 0;
        return std::nullopt;
    }
    case Op::eq:
    case Op::ne: {
        auto a = partial_eval(child(0), slots, self);
        auto b = partial_eval(child(1), slots, self);
        if (!a || !b) return std::nullopt;
        return (*a == *b) == (e.op == Op::eq) ? 1 : 0;
    }
    default: return std::nullopt;
    }
}

// A task that can expand into itself before any action is reached. The graph's nodes are ground
// task calls (task + argument values, arguments taken from the caller when they are its
// parameters, all values of the parameter's type when unknown), so recursion over distinct
// constants (`prepare(box1)` → `prepare(box2)` → …) is not reported.
void Checker::warn_recursion() {
    const auto& tasks = ir_->tasks;
    auto may_vanish = [&](const ir::Task& t) {
        return t.done != ir::no_expr || std::any_of(t.methods.begin(), t.methods.end(), [](auto& m) { return m.body.empty(); });
    };
    // First without arguments: t -> u when a method of t can reach u before any action. A ground
    // cycle (task and arguments) lies inside one strongly connected component of this graph, so
    // only the tasks of cyclic components are explored with their arguments, and only along
    // calls that stay in the component.
    std::vector<std::vector<std::int32_t>> calls(tasks.size());
    for (std::size_t t = 0; t < tasks.size(); ++t)
        for (const auto& m : tasks[t].methods)
            for (const auto& st : m.body) {
                if (st.is_action) break;
                calls[t].push_back(st.target);
                if (!may_vanish(tasks[static_cast<std::size_t>(st.target)])) break;
            }
    const Components components = strongly_connected_components(calls);
    auto component_of = [&](std::int32_t task) { return components.of[static_cast<std::size_t>(task)]; };

    // A ground node is a task with argument values, interned as [task, args…].
    using Ground = std::vector<ir::Value>;
    struct GroundHash {
        std::size_t operator()(const Ground& g) const {
            std::size_t h = 1469598103934665603ull;
            for (const ir::Value v : g) h = (h ^ static_cast<std::size_t>(v)) * 1099511628211ull;
            return h;
        }
    };
    std::unordered_map<Ground, std::int32_t, GroundHash> ids;
    std::vector<Ground> nodes;
    constexpr std::size_t max_nodes = 100000;
    constexpr std::size_t max_tuples = 256;
    // Argument tuples generated in all: past this the lint stops (it may then miss a warning,
    // never invent one), so that a small file of wide tasks cannot take minutes.
    constexpr std::size_t max_work = 500'000;
    std::size_t work = 0;
    auto intern = [&](Ground g) -> std::int32_t {
        auto [it, fresh] = ids.emplace(g, static_cast<std::int32_t>(nodes.size()));
        if (fresh) nodes.push_back(std::move(g));
        return it->second;
    };
    // Every combination of the options (at most max_tuples), each prefixed with the task.
    auto tuples = [&](std::int32_t task, const std::vector<std::vector<ir::Value>>& options) {
        std::vector<Ground> out{{task}};
        for (const auto& opts : options) {
            std::vector<Ground> next;
            for (const auto& prefix : out) {
                for (auto v : opts) {
                    if (next.size() >= max_tuples) break;
                    auto t = prefix;
                    t.push_back(v);
                    next.push_back(std::move(t));
                }
                if (next.size() >= max_tuples) break;
            }
            out = std::move(next);
        }
        work += out.size();
        return out;
    };
    auto successors = [&](std::int32_t node) {
        std::vector<std::int32_t> out;
        const Ground ground = nodes[static_cast<std::size_t>(node)];
        const std::int32_t task = static_cast<std::int32_t>(ground[0]);
        const std::vector<ir::Value> args(ground.begin() + 1, ground.end());
        const ir::Task& caller = tasks[static_cast<std::size_t>(task)];
        for (const auto& m : caller.methods) {
            if (m.guard != ir::no_expr) {
                auto holds = partial_eval(m.guard, args, ir_->agent_constant[caller.agent]);
                if (holds && *holds == 0) continue;  // this method never applies to these arguments
            }
            for (const auto& st : m.body) {
                if (st.is_action) break;
                const ir::Task& callee = tasks[static_cast<std::size_t>(st.target)];
                if (component_of(st.target) == component_of(task) && work <= max_work) {
                    std::vector<std::vector<ir::Value>> options;
                    for (std::size_t k = 0; k < st.args.size(); ++k) {
                        const ir::Expr& e = ir_->exprs[static_cast<std::size_t>(st.args[k])];
                        if (e.op == ir::Expr::Op::constant) options.push_back({e.value});
                        else if (e.op == ir::Expr::Op::variable && static_cast<std::size_t>(e.slot) < args.size())
                            options.push_back({args[static_cast<std::size_t>(e.slot)]});
                        else {
                            const auto& dom = k < callee.params.size() ? callee.params[k].domain : std::vector<ir::ConstId>{};
                            options.push_back(dom.empty() ? std::vector<ir::Value>{0} : std::vector<ir::Value>(dom.begin(), dom.end()));
                        }
                    }
                    for (auto& t : tuples(st.target, options))
                        if (nodes.size() < max_nodes) out.push_back(intern(std::move(t)));
                }
                if (!may_vanish(callee)) break;
            }
        }
        return out;
    };
    std::vector<std::int32_t> roots;
    for (std::size_t t = 0; t < tasks.size() && work <= max_work; ++t) {
        if (!components.cyclic[static_cast<std::size_t>(component_of(static_cast<std::int32_t>(t)))]) continue;
        std::vector<std::vector<ir::Value>> options;
        for (const auto& p : tasks[t].params)
            options.push_back(p.domain.empty() ? std::vector<ir::Value>{0} : std::vector<ir::Value>(p.domain.begin(), p.domain.end()));
        for (auto& tuple : tuples(static_cast<std::int32_t>(t), options)) roots.push_back(intern(std::move(tuple)));
    }
    std::vector<std::uint8_t> colour;  // 0 new, 1 on the path, 2 done
    std::set<std::int32_t> reported;
    for (auto root : roots) {
        colour.resize(nodes.size(), 0);
        if (colour[static_cast<std::size_t>(root)]) continue;
        struct Frame {
            std::int32_t node;
            std::vector<std::int32_t> next;
            std::size_t pos = 0;
        };
        std::vector<Frame> stack;
        colour[static_cast<std::size_t>(root)] = 1;
        stack.push_back({root, successors(root)});
        while (!stack.empty()) {
            Frame& f = stack.back();
            if (f.pos >= f.next.size()) {
                colour[static_cast<std::size_t>(f.node)] = 2;
                stack.pop_back();
                continue;
            }
            std::int32_t n = f.next[f.pos++];
            colour.resize(nodes.size(), 0);
            if (colour[static_cast<std::size_t>(n)] == 1) {
                const auto task = static_cast<std::int32_t>(nodes[static_cast<std::size_t>(n)][0]);
                if (reported.insert(task).second) {
                    const ir::Task& t = tasks[static_cast<std::size_t>(task)];
                    auto it = tasks_.find({t.name, t.agent});
                    if (it != tasks_.end())
                        report(Severity::warning, "W0003", "task `" + t.name + "` can expand into itself before any action is reached: refinement may not terminate",
                               it->second.decl->name.span);
                }
                continue;
            }
            if (colour[static_cast<std::size_t>(n)] == 2) continue;
            colour[static_cast<std::size_t>(n)] = 1;
            auto next = successors(n);
            stack.push_back({n, std::move(next)});
        }
    }
}

// W0008: the trap of a robot that has to narrate its own moves. A robot action's precondition
// is checked in the human's belief too (planning.md §4, §5): when it reads something the human
// cannot see by situation assessment (`inferable` or `hidden`), that a robot action changes,
// the human's belief of it goes stale whenever the robot changes it unseen — `hidden` always
// (X1), `inferable` when the robot does it away from the human or just before leaving it
// (co-presence is judged after each action) — and the robot must then tell the human before it
// acts. Only a change made by *another* robot action counts (an action that reads what it
// writes itself is usually done once). Reported once per robot action, at the first such read.
void Checker::warn_narration() {
    const std::size_t count = ir_->attributes.size();
    // Per attribute: the robot actions that write it (up to two are enough to know).
    std::vector<std::vector<std::size_t>> robot_writers(count);
    for (std::size_t index = 0; index < ir_->actions.size(); ++index) {
        const auto& action = ir_->actions[index];
        if (action.agent != ir::robot) continue;
        std::vector<std::int32_t> effects(action.effects.begin(), action.effects.end());
        while (!effects.empty()) {
            const ir::Effect& e = ir_->effects[static_cast<std::size_t>(effects.back())];
            effects.pop_back();
            effects.insert(effects.end(), e.then_effects.begin(), e.then_effects.end());
            effects.insert(effects.end(), e.else_effects.begin(), e.else_effects.end());
            if (e.kind == ir::Effect::Kind::if_else || e.kind == ir::Effect::Kind::forall) continue;
            auto& writers = robot_writers[static_cast<std::size_t>(e.attribute)];
            if (writers.size() < 2 && std::find(writers.begin(), writers.end(), index) == writers.end())
                writers.push_back(index);
        }
    }
    const bool robot_moves = !robot_writers[static_cast<std::size_t>(ir_->position_attribute)].empty();
    for (std::size_t index = 0; index < ir_->actions.size(); ++index) {
        const auto& action = ir_->actions[index];
        if (action.agent != ir::robot || action.pre == ir::no_expr) continue;
        std::vector<ir::ExprId> work{action.pre};
        while (!work.empty()) {
            const ir::Expr& e = ir_->exprs[static_cast<std::size_t>(work.back())];
            work.pop_back();
            ir::AttrId read = -1;
            if (e.op == ir::Expr::Op::read) read = ir_->instances[static_cast<std::size_t>(e.value)].attribute;
            if (e.op == ir::Expr::Op::read_indexed) read = static_cast<ir::AttrId>(e.value);
            const auto changed_elsewhere = [&](ir::AttrId a) {
                const auto& writers = robot_writers[static_cast<std::size_t>(a)];
                return std::any_of(writers.begin(), writers.end(), [&](std::size_t w) { return w != index; });
            };
            if (read >= 0 && changed_elsewhere(read)) {
                const ir::Attribute& attribute = ir_->attributes[static_cast<std::size_t>(read)];
                const bool hidden = attribute.observability == ir::Observability::hidden;
                const bool inferable = attribute.observability == ir::Observability::inferable;
                if (hidden || (inferable && robot_moves)) {
                    const std::string& name = attribute.name;
                    std::string message =
                        "robot action `" + action.name + "` needs `" + name + "` in its precondition, which the human " +
                        (hidden ? "never learns by watching (it is `hidden`)"
                                : "cannot see (it is `inferable`): it learns it only by watching the robot change it, "
                                  "and it does not see what the robot does away from it or just before leaving "
                                  "(co-presence is judged after each action)") +
                        "; after the robot changes `" + name + "` unseen, it will have to tell the human (a " +
                        "communication, or UNRESOLVED without a channel) before each `" + action.name + "`";
                    auto& d = report(Severity::warning, "W0008", std::move(message), Span{e.source_begin, e.source_end});
                    d.notes.push_back({hidden ? "to avoid it: if the human can see `" + name +
                                                    "`, make it `observable at …`; otherwise keep it out of the robot's preconditions"
                                              : "to avoid it: make `" + name +
                                                    "` `observable at …` where it can be seen, or keep it out of the robot's preconditions",
                                       std::nullopt});
                    break;
                }
            }
            for (std::int32_t c = 0; c < e.child_count; ++c)
                work.push_back(ir_->expr_children[static_cast<std::size_t>(e.first_child + c)]);
        }
    }
}

// X6: `cost EXPR;` that is not an integer literal, an `int` in the action's scope.
ir::ExprId Checker::lower_cost_expression(const syntax::Expr& cost, Scope& scope) {
    Typed t = compile_expr(cost, scope);
    if (!t.type.bases.empty() && !t.type.is_int())
        error("E0301", "a cost must be an `int`, found `" + type_text(t.type) + "`", cost.span);
    return t.id;
}

// X5: `weight N`, at least 1 (default 1).
std::int64_t Checker::method_weight(const syntax::MethodDecl& method, bool report_errors) {
    if (!method.weight) return 1;
    if (method.weight->value < 1) {
        if (report_errors)
            error("E0313", "a method's weight must be 1 or more, found " + std::to_string(method.weight->value),
                  method.weight->span);
        return 1;
    }
    return method.weight->value;
}

// X3: `goal EXPR;`, a `bool` read in the ground truth (no `self`), at most once.
void Checker::lower_goal(const syntax::ProblemDecl& decl, ir::Problem& problem) {
    if (decl.goals.empty()) return;
    for (std::size_t k = 1; k < decl.goals.size(); ++k) {
        auto& d = error("E0504", "`goal` is given twice in problem `" + decl.name.text + "`", decl.goals[k].span);
        d.notes.push_back({"first given here", decl.goals[0].span});
    }
    Scope scope;
    scope.self_context = "a goal";
    problem.goal = expect_bool(decl.goals[0], scope, "a goal").id;
    problem.goal_text = syntax::expr_text(decl.goals[0]);
}

// X2: a trigger fires once each time its condition becomes true, so the trap is a condition
// that, once true, can never become false again: it then fires at most once, however often the
// situation would seem to call for it again. Seen statically when no action of either agent
// writes an attribute the condition reads, or when the condition is a bare `bool` attribute
// (or its negation) that every action only ever sets to the value making the condition true.
void Checker::warn_triggers() {
    // Per attribute: written at all, and the constant values written (-1: a non-constant value,
    // a `+=`/`-=`, or several different values).
    std::vector<bool> written(ir_->attributes.size(), false);
    std::vector<ir::Value> only_value(ir_->attributes.size(), -2);  // -2: none yet
    for (const auto& action : ir_->actions) {
        std::vector<std::int32_t> effects(action.effects.begin(), action.effects.end());
        while (!effects.empty()) {
            const ir::Effect& e = ir_->effects[static_cast<std::size_t>(effects.back())];
            effects.pop_back();
            if (e.kind == ir::Effect::Kind::if_else || e.kind == ir::Effect::Kind::forall) {
                effects.insert(effects.end(), e.then_effects.begin(), e.then_effects.end());
                effects.insert(effects.end(), e.else_effects.begin(), e.else_effects.end());
                continue;
            }
            const auto a = static_cast<std::size_t>(e.attribute);
            written[a] = true;
            const ir::Expr* value = e.value == ir::no_expr ? nullptr : &ir_->exprs[static_cast<std::size_t>(e.value)];
            const ir::Value v = e.kind == ir::Effect::Kind::assign && value && value->op == ir::Expr::Op::constant ? value->value : -1;
            only_value[a] = only_value[a] == -2 || only_value[a] == v ? v : -1;
        }
    }
    std::size_t k = 0;
    for (const auto& decl : module_.decls) {
        const auto* trig = std::get_if<syntax::TriggerDecl>(&decl.body);
        if (!trig) continue;
        const ir::Trigger& t = ir_->triggers[k++];
        if (t.condition == ir::no_expr) continue;
        std::set<ir::AttrId> read;
        std::vector<ir::ExprId> work{t.condition};
        while (!work.empty()) {
            ir::ExprId id = work.back();
            work.pop_back();
            if (id == ir::no_expr) continue;
            const ir::Expr& e = ir_->exprs[static_cast<std::size_t>(id)];
            if (e.op == ir::Expr::Op::read) read.insert(ir_->instances[static_cast<std::size_t>(e.value)].attribute);
            if (e.op == ir::Expr::Op::read_indexed) read.insert(static_cast<ir::AttrId>(e.value));
            for (std::int32_t c = 0; c < e.child_count; ++c) work.push_back(ir_->expr_children[static_cast<std::size_t>(e.first_child + c)]);
        }
        if (read.empty()) continue;  // a constant condition: nothing to say beyond the obvious
        std::string why;
        const bool none_written = std::none_of(read.begin(), read.end(), [&](ir::AttrId a) { return written[static_cast<std::size_t>(a)]; });
        if (none_written) {
            why = "no action changes what it reads";
        } else {
            // `a` or `not a` for a bool attribute only ever set to the value that makes it true.
            const ir::Expr* cond = &ir_->exprs[static_cast<std::size_t>(t.condition)];
            bool wanted = true;
            if (cond->op == ir::Expr::Op::logical_not) {
                wanted = false;
                cond = &ir_->exprs[static_cast<std::size_t>(ir_->expr_children[static_cast<std::size_t>(cond->first_child)])];
            }
            if (cond->op == ir::Expr::Op::read) {
                const auto a = static_cast<std::size_t>(ir_->instances[static_cast<std::size_t>(cond->value)].attribute);
                if (ir_->attributes[a].type.is_bool() && only_value[a] == (wanted ? 1 : 0))
                    why = std::string("every action sets `") + ir_->attributes[a].name + "` to " + (wanted ? "true" : "false") + " only";
            }
        }
        if (!why.empty())
            report(Severity::warning, "W0004", "the condition of trigger `" + trig->name.text +
                       "` can never become false again once true (" + why + "): it fires at most once",
                   trig->name.span);
    }
}

CompileResult Checker::run() {
    collect();
    lower_attributes();
    lower_actions();
    lower_tasks();
    lower_triggers();
    lower_problems();
    lower_sweeps();
    warnings();
    CompileResult result;
    result.symbols = std::move(index_);
    if (!errors_) result.domain = ir_;
    return result;
}

} // namespace

CompileResult compile(const syntax::Module& module, std::vector<Diagnostic>& diagnostics) {
    Checker checker(module, diagnostics);
    return checker.run();
}

} // namespace hatp::sema
