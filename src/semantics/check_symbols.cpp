// Stage 1 of the checker (see checker.hpp): every declaration collected into the symbol tables,
// so that declarations may come in any order, and the resolution of type, parameter and agent
// names.
#include "semantics/checker.hpp"

#include "common/keywords.hpp"

#include "parser/expr_text.hpp"

#include "semantics/limits.hpp"

#include <fmt/ranges.h>

#include <algorithm>

namespace hatp::sema::detail {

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
            error(code::parameter_type_not_allowed, fmt::format("a parameter cannot be of type `{}`: parameters range over `place`, `agent`, user types and enums", name.text),
                  name.span);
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
    std::vector<std::string> candidates(lexicon::builtin_types.begin(), lexicon::builtin_types.end());
    for (auto& [n, _] : types_) candidates.push_back(n);
    auto& d = error(code::unknown_type, fmt::format("unknown type `{}`", name.text), name.span);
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
        error(code::type_mismatch, "`bool` and `int` cannot be part of a union type", ref.span);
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
            error(code::type_mismatch, "a parameter has one type, not a union", p.type.span);
        } else {
            param.type = resolve_type(p.type, allow_scalars);
        }
        if (param.type.bases.size() == 1 && param.type.bases[0] >= ir::type_place)
            param.domain = ir_->base_types[static_cast<std::size_t>(param.type.bases[0])].constants;
        for (const auto& v : scope.variables)
            if (v.name == p.name.text) {
                auto& d = error(code::duplicate_declaration, fmt::format("duplicate parameter `{}` in {}", p.name.text, owner), p.name.span);
                if (v.symbol >= 0) d.notes.push_back({"first declared here", index_.symbols[static_cast<std::size_t>(v.symbol)].name_span});
            }
        std::int32_t sym = add_symbol(SymbolKind::parameter, p.name, p.span, fmt::format("{} : {}", p.name.text, type_text(param.type)), {});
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
    auto& d = error(code::unknown_agent, fmt::format("unknown agent `{}`", name.text), name.span);
    suggest(d, name.text, candidates);
    return -1;
}

std::vector<int> Checker::resolve_agents(const std::vector<syntax::Name>& names) {
    std::vector<int> roles;
    for (const auto& n : names) {
        int r = resolve_agent(n);
        if (r < 0) continue;
        if (std::find(roles.begin(), roles.end(), r) != roles.end()) {
            error(code::duplicate_declaration, fmt::format("agent `{}` is listed twice", n.text), n.span);
            continue;
        }
        roles.push_back(r);
    }
    return roles;
}

void Checker::collect() {
    ir_->base_types.clear();
    for (std::string_view builtin : lexicon::builtin_types) ir_->base_types.push_back({std::string(builtin), {}});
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
            type_symbol_.push_back(add_symbol(SymbolKind::type, t->name, decl.span, fmt::format("type {}", t->name.text), decl.doc));
        } else if (auto* e = std::get_if<syntax::EnumDecl>(&decl.body)) {
            if (types_.count(e->name.text)) {
                duplicate(e->name, "type", type_symbol_[static_cast<std::size_t>(types_[e->name.text])]);
                continue;
            }
            auto id = static_cast<ir::BaseTypeId>(ir_->base_types.size());
            ir_->base_types.push_back({e->name.text, {}});
            types_[e->name.text] = id;
            std::vector<std::string> literals;
            for (const auto& literal : e->literals) literals.push_back(literal.text);
            type_symbol_.push_back(add_symbol(SymbolKind::enum_type, e->name, decl.span,
                                              fmt::format("enum {} {{ {}{}}}", e->name.text, fmt::join(literals, ", "), literals.empty() ? "" : " "),
                                              decl.doc));
        }
    }

    for (const auto& decl : module_.decls) {
        bool is_domain = std::holds_alternative<syntax::DomainDecl>(decl.body);
        if (is_domain) {
            const auto& d = std::get<syntax::DomainDecl>(decl.body);
            if (seen_domain) {
                error(code::domain_not_first, "the domain is already named; `domain` appears once per file", decl.keyword_span);
            } else {
                seen_domain = true;
                ir_->name = d.name.text;
                add_symbol(SymbolKind::domain, d.name, decl.span, fmt::format("domain {}", d.name.text), decl.doc);
                if (!first_decl) error(code::domain_not_first, fmt::format("`domain {};` must be the first declaration", d.name.text), decl.keyword_span);
            }
        }
        first_decl = false;
        std::visit(
            [&](const auto& body) {
                using T = std::decay_t<decltype(body)>;
                if constexpr (std::is_same_v<T, syntax::PlaceDecl>) {
                    for (const auto& n : body.names) collect_constant(n, ir::type_place, SymbolKind::place, decl.span, decl.doc, fmt::format("place {}", n.text));
                } else if constexpr (std::is_same_v<T, syntax::ObjectDecl>) {
                    auto it = types_.find(body.type.text);
                    if (it == types_.end() || ir_->base_types[static_cast<std::size_t>(it->second)].name != body.type.text) {
                        std::vector<std::string> candidates;
                        for (auto& [n, _] : types_) candidates.push_back(n);
                        auto& d = error(code::unknown_type, fmt::format("unknown type `{}`", body.type.text), body.type.span);
                        suggest(d, body.type.text, candidates);
                        return;
                    }
                    reference(body.type.span, type_symbol_[static_cast<std::size_t>(it->second)]);
                    for (const auto& n : body.names) collect_constant(n, it->second, SymbolKind::object, decl.span, decl.doc,
                                         fmt::format("object {} : {}", n.text, body.type.text));
                } else if constexpr (std::is_same_v<T, syntax::EnumDecl>) {
                    auto it = types_.find(body.name.text);
                    if (it == types_.end()) return;
                    for (const auto& n : body.literals) collect_constant(n, it->second, SymbolKind::enum_literal, decl.span, decl.doc,
                                         fmt::format("{} : {}", n.text, body.name.text));
                } else if constexpr (std::is_same_v<T, syntax::AgentDecl>) {
                    std::string detail = fmt::format("agent {} {}", body.name.text, body.controllable ? "controllable" : "uncontrollable");
                    if (constants_.count(body.name.text)) {
                        duplicate(body.name, "constant", constant_symbol_[static_cast<std::size_t>(constants_[body.name.text])]);
                        return;
                    }
                    int role = -1;
                    if (body.controllable) {
                        if (controllable) {
                            auto& d = error(code::not_one_controllable_agent,
                                            fmt::format("a second controllable agent `{}`: this version plans for exactly one robot", body.name.text),
                                            body.name.span);
                            d.notes.push_back({"the controllable agent is declared here", controllable->span});
                        } else {
                            controllable = &decl;
                            role = ir::robot;
                        }
                    } else {
                        if (uncontrollable) {
                            auto& d = error(code::not_one_uncontrollable_agent,
                                            fmt::format("a second uncontrollable agent `{}`: this version models exactly one human", body.name.text),
                                            body.name.span);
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
        error(code::domain_not_first, "missing `domain NAME;` declaration at the top of the file", at);
    }
    if (!controllable) error(code::not_one_controllable_agent, "no controllable agent: declare the robot with `agent NAME controllable;`", Span{});
    if (!uncontrollable) error(code::not_one_uncontrollable_agent, "no uncontrollable agent: declare the human with `agent NAME uncontrollable;`", Span{});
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
                    info.symbol = add_symbol(SymbolKind::action, body.name, decl.span, "", decl.doc);
                    actions_[body.name.text] = info;
                } else if constexpr (std::is_same_v<T, syntax::TaskDecl>) {
                    // Keyed by (name, agent); resolved in lower_tasks once agents are known.
                    std::int32_t sym = add_symbol(SymbolKind::task, body.name, decl.span, "", decl.doc);
                    task_symbol_by_name_.emplace(body.name.text, sym);
                    task_decls_.push_back(TaskInfo{&body, sym});
                    for (const auto& agent : body.agents) {
                        int role = -1;
                        for (auto& a : agents_)
                            if (a.first == agent.text) role = a.second;
                        if (role < 0) continue;  // diagnosed when the task is lowered
                        auto key = std::make_pair(body.name.text, role);
                        if (auto it = tasks_.find(key); it != tasks_.end()) {
                            auto& d = error(code::duplicate_declaration, fmt::format("duplicate task `{}` for agent `{}`", body.name.text, agent.text),
                                            body.name.span);
                            d.notes.push_back({"first declared here", index_.symbols[static_cast<std::size_t>(it->second.symbol)].name_span});
                            continue;
                        }
                        tasks_[key] = TaskInfo{&body, sym};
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
                    std::int32_t sym = add_symbol(SymbolKind::problem, body.name, decl.span,
                                                  body.goals.empty() ? fmt::format("problem {}", body.name.text)
                                                                     : fmt::format("problem {}, goal {}", body.name.text, syntax::expr_text(body.goals[0])),
                                                  decl.doc);
                    symbol_used_[static_cast<std::size_t>(sym)] = true;
                    problems_[body.name.text] = sym;
                    problem_decls_.push_back(&body);
                } else if constexpr (std::is_same_v<T, syntax::SweepDecl>) {
                    if (auto it = sweeps_.find(body.name.text); it != sweeps_.end()) {
                        duplicate(body.name, "sweep", it->second);
                        return;
                    }
                    std::int32_t sym = add_symbol(SymbolKind::sweep, body.name, decl.span, fmt::format("sweep {} of {}", body.name.text, body.base.text), decl.doc);
                    symbol_used_[static_cast<std::size_t>(sym)] = true;
                    sweeps_[body.name.text] = sym;
                } else if constexpr (std::is_same_v<T, syntax::TriggerDecl>) {
                    if (auto it = triggers_.find(body.name.text); it != triggers_.end()) {
                        duplicate(body.name, "trigger", it->second);
                        return;
                    }
                    std::int32_t sym = add_symbol(SymbolKind::trigger, body.name, decl.span, fmt::format("trigger {}", body.name.text), decl.doc);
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

    // Actions and tasks with an agent that is not declared (`by humna`): that agent is reported
    // once, where it is written (when the declaration is checked); calls to them are not
    // reported again as belonging to another agent (the agent list is what is wrong, not the call).
    for (const auto& decl : module_.decls) {
        const std::vector<syntax::Name>* agents = nullptr;
        const syntax::Name* name = nullptr;
        if (const auto* a = std::get_if<syntax::ActionDecl>(&decl.body)) agents = &a->agents, name = &a->name;
        if (const auto* t = std::get_if<syntax::TaskDecl>(&decl.body)) agents = &t->agents, name = &t->name;
        if (!agents) continue;
        for (const auto& agent : *agents)
            if (std::none_of(agents_.begin(), agents_.end(), [&](const auto& known) { return known.first == agent.text; }))
                owned_by_unknown_agent_.insert(name->text);
    }
}

} // namespace hatp::sema::detail
