// IR helpers used by printers, and the readable IR dump (`hatp dump --stage ir`).
#include "semantics/ir.hpp"

#include "semantics/operators.hpp"

#include "common/keywords.hpp"
#include "common/plural.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <iterator>

namespace hatp::ir {

static_assert(lexicon::builtin_types[type_bool] == "bool" && lexicon::builtin_types[type_int] == "int" &&
                  lexicon::builtin_types[type_place] == "place" && lexicon::builtin_types[type_agent] == "agent",
              "the IR's built-in type ids index the table of built-in types");

bool Type::contains(BaseTypeId b) const { return std::binary_search(bases.begin(), bases.end(), b); }

std::uint64_t Sweep::problem_count() const {
    std::uint64_t n = 1;
    for (const auto& d : dimensions) n *= d.values.size();
    return n;
}

std::string Domain::value_text(const Type& type, Value v) const {
    if (type.is_bool()) return v ? "true" : "false";
    if (type.is_int()) return std::to_string(v);
    if (v >= 0 && static_cast<std::size_t>(v) < constants.size()) return constants[static_cast<std::size_t>(v)].name;
    return fmt::format("<{}>", v);
}

std::string Domain::type_text(const Type& type) const {
    std::string text;
    for (const BaseTypeId base : type.bases) {
        if (!text.empty()) text += " | ";
        text += base_types[static_cast<std::size_t>(base)].name;
    }
    return text;
}

std::string Domain::value_text(InstanceId instance, Value v) const {
    return value_text(instance_type(instance), v);
}

int Domain::role_of_constant(ConstId c) const {
    if (c == agent_constant[robot]) return robot;
    if (c == agent_constant[human]) return human;
    return -1;
}

namespace {

// `+`, `not`: the spelling of an operator (semantics/operators.hpp), `?` for other nodes.
std::string_view op_text(Expr::Op op) { return spelling(op).value_or("?"); }

const char* observability_text(Observability o) {
    switch (o) {
    case Observability::observable: return "observable";
    case Observability::position: return "position";
    case Observability::inferable: return "inferable";
    case Observability::hidden: return "hidden";
    }
    return "?";
}

// Prints expressions in a fully parenthesised prefix-free form with slots named `$n`. Uses an
// explicit work stack so that deeply nested expressions cannot exhaust the stack.
class ExprPrinter {
public:
    explicit ExprPrinter(const Domain& d) : d_(d) {}

    std::string print(ExprId root) const {
        if (root == no_expr) return "true";
        std::string out;
        struct Item {
            ExprId id;
            int stage;
        };
        std::vector<Item> stack{{root, 0}};
        while (!stack.empty()) {
            Item item = stack.back();
            stack.pop_back();
            if (item.id < 0) {  // a literal piece of text, encoded as a negative index
                out += pieces_[static_cast<std::size_t>(-item.id - 2)];
                continue;
            }
            const Expr& e = d_.exprs[static_cast<std::size_t>(item.id)];
            auto child = [&](int k) { return d_.expr_children[static_cast<std::size_t>(e.first_child + k)]; };
            std::vector<Item> seq;  // pushed in reverse at the end
            auto text = [&](std::string s) {
                pieces_.push_back(std::move(s));
                seq.push_back({static_cast<ExprId>(-static_cast<ExprId>(pieces_.size()) - 1), 0});
            };
            switch (e.op) {
            case Expr::Op::constant: text(d_.value_text(Type{{e.constant_type}}, e.value)); break;
            case Expr::Op::variable: text(fmt::format("${}", e.slot)); break;
            case Expr::Op::self: text("self"); break;
            case Expr::Op::read: text(d_.instances[static_cast<std::size_t>(e.value)].text); break;
            case Expr::Op::read_indexed:
            case Expr::Op::call: {
                text(fmt::format("{}(", e.op == Expr::Op::call ? d_.functions[static_cast<std::size_t>(e.value)].name
                                                               : d_.attributes[static_cast<std::size_t>(e.value)].name));
                for (int k = 0; k < e.child_count; ++k) {
                    if (k) text(", ");
                    seq.push_back({child(k), 0});
                }
                text(")");
                break;
            }
            case Expr::Op::logical_not:
            case Expr::Op::negate:
                text(fmt::format("({}{}", op_text(e.op), e.op == Expr::Op::logical_not ? " " : ""));
                seq.push_back({child(0), 0});
                text(")");
                break;
            case Expr::Op::exists:
            case Expr::Op::forall:
                text(fmt::format("{} ${} in #{} (", e.op == Expr::Op::exists ? "exists" : "forall", e.slot, e.quantifier_domain));
                seq.push_back({child(0), 0});
                text(")");
                break;
            default:  // binary; `and`/`or` have n children
                text("(");
                for (int k = 0; k < e.child_count; ++k) {
                    if (k) text(fmt::format(" {} ", op_text(e.op)));
                    seq.push_back({child(k), 0});
                }
                text(")");
                break;
            }
            for (auto it = seq.rbegin(); it != seq.rend(); ++it) stack.push_back(*it);
        }
        return out;
    }

private:
    const Domain& d_;
    mutable std::vector<std::string> pieces_;
};

} // namespace

std::string dump(const Domain& d) {
    std::string text;
    auto out = std::back_inserter(text);
    ExprPrinter ep(d);
    fmt::format_to(out, "domain {}\nbase types:\n", d.name);
    for (std::size_t b = 0; b < d.base_types.size(); ++b) {
        fmt::format_to(out, "  #{} {}", b, d.base_types[b].name);
        std::vector<std::string> constants;
        for (const ConstId c : d.base_types[b].constants) constants.push_back(fmt::format("{}={}", d.constants[static_cast<std::size_t>(c)].name, c));
        if (!constants.empty()) fmt::format_to(out, " {{ {} }}", fmt::join(constants, ", "));
        text += "\n";
    }
    fmt::format_to(out, "agents: robot={} human={}\n", d.constants[static_cast<std::size_t>(d.agent_constant[robot])].name,
                   d.constants[static_cast<std::size_t>(d.agent_constant[human])].name);
    auto type_text = [&](const Type& t) { return d.type_text(t); };
    fmt::format_to(out, "instances ({}):\n", d.instances.size());
    for (std::size_t i = 0; i < d.instances.size(); ++i) {
        const Instance& inst = d.instances[i];
        const Attribute& a = d.attributes[static_cast<std::size_t>(inst.attribute)];
        fmt::format_to(out, "  [{}] {} : {} {}{}{}{}\n", i, inst.text, type_text(a.type), observability_text(a.observability),
                       inst.location != no_expr ? fmt::format(" at {}", ep.print(inst.location)) : std::string(),
                       a.refutable ? " refutable" : "", d.channel.exists && d.channel.about_instance[i] ? "" : " (not communicable)");
    }
    fmt::format_to(out, "position attribute: {}\n", d.attributes[static_cast<std::size_t>(d.position_attribute)].name);
    auto print_args = [&](const std::vector<ExprId>& args) {
        std::vector<std::string> printed;
        for (const ExprId arg : args) printed.push_back(ep.print(arg));
        return fmt::format("{}", fmt::join(printed, ", "));
    };
    auto print_body = [&](const std::vector<Subtask>& body) {
        std::vector<std::string> calls;
        for (const Subtask& st : body)
            calls.push_back(fmt::format("{} {}({})", st.is_action ? "action" : "task",
                                        st.is_action ? d.actions[static_cast<std::size_t>(st.target)].name : d.tasks[static_cast<std::size_t>(st.target)].name,
                                        print_args(st.args)));
        return body.empty() ? std::string("{ }") : fmt::format("{{ {} }}", fmt::join(calls, "; "));
    };
    const char* role_name[2] = {"robot", "human"};
    std::vector<std::string> effect_lines;
    auto print_effects = [&](auto&& self, const std::vector<std::int32_t>& list, int indent) -> void {
        for (auto idx : list) {
            const Effect& e = d.effects[static_cast<std::size_t>(idx)];
            const std::string pad(static_cast<std::size_t>(indent), ' ');
            switch (e.kind) {
            case Effect::Kind::assign:
            case Effect::Kind::add:
            case Effect::Kind::subtract:
                effect_lines.push_back(fmt::format("{}{}{} {} {}", pad, d.attributes[static_cast<std::size_t>(e.attribute)].name,
                                                   e.args.empty() ? std::string() : fmt::format("({})", print_args(e.args)),
                                                   e.kind == Effect::Kind::assign ? "=" : e.kind == Effect::Kind::add ? "+=" : "-=",
                                                   ep.print(e.value)));
                break;
            case Effect::Kind::if_else:
                effect_lines.push_back(fmt::format("{}if {}", pad, ep.print(e.condition)));
                self(self, e.then_effects, indent + 2);
                if (!e.else_effects.empty()) {
                    effect_lines.push_back(fmt::format("{}else", pad));
                    self(self, e.else_effects, indent + 2);
                }
                break;
            case Effect::Kind::forall:
                effect_lines.push_back(fmt::format("{}forall ${} in #{}", pad, e.slot, e.quantifier_domain));
                self(self, e.then_effects, indent + 2);
                break;
            }
        }
    };
    auto print_params = [&](const std::vector<Param>& params) {
        std::vector<std::string> printed;
        for (std::size_t k = 0; k < params.size(); ++k) printed.push_back(fmt::format("${} {}: {}", k, params[k].name, type_text(params[k].type)));
        return fmt::format("({})", fmt::join(printed, ", "));
    };
    text += "actions:\n";
    for (std::size_t i = 0; i < d.actions.size(); ++i) {
        const Action& a = d.actions[i];
        fmt::format_to(out, "  [{}] {} {}{} cost {}\n      pre {}\n", i, role_name[a.agent], a.name, print_params(a.params),
                       a.cost_expr != no_expr ? ep.print(a.cost_expr) : std::to_string(a.cost), ep.print(a.pre));
        if (a.done != no_expr) fmt::format_to(out, "      done {}\n", ep.print(a.done));
        effect_lines.clear();
        print_effects(print_effects, a.effects, 8);
        for (auto& l : effect_lines) fmt::format_to(out, "{}\n", l);
    }
    text += "tasks:\n";
    for (std::size_t i = 0; i < d.tasks.size(); ++i) {
        const Task& t = d.tasks[i];
        fmt::format_to(out, "  [{}] {} {}{}\n", i, role_name[t.agent], t.name, print_params(t.params));
        if (t.done != no_expr) fmt::format_to(out, "      done {}\n", ep.print(t.done));
        for (const Method& m : t.methods)
            fmt::format_to(out, "      method {}{} when {} {}\n", m.name, m.weight != 1 ? fmt::format(" weight {}", m.weight) : std::string(),
                           ep.print(m.guard), print_body(m.body));
    }
    if (!d.triggers.empty()) text += "triggers:\n";
    for (const Trigger& t : d.triggers)
        fmt::format_to(out, "  {} {} when {} {}\n", role_name[t.agent], t.name, ep.print(t.condition), print_body(t.body));
    for (std::size_t q = 0; q < d.domains.size(); ++q) {
        fmt::format_to(out, "quantifier domain #{}:", q);
        for (auto c : d.domains[q]) fmt::format_to(out, " {}", d.constants[static_cast<std::size_t>(c)].name);
        text += "\n";
    }
    for (const ExternFunction& f : d.functions)
        fmt::format_to(out, "extern function {}{} : {}\n", f.name, print_params(f.params), type_text(f.result));
    fmt::format_to(out, "communication: {}\n", d.channel.exists ? fmt::format("robot -> human, cost {}", d.channel.cost) : std::string("none"));
    fmt::format_to(out, "costs: wait robot {}, human {}; idle robot {}, human {}", d.wait_cost[robot], d.wait_cost[human], d.idle_cost[robot],
                   d.idle_cost[human]);
    if (d.delay_cost != 0) fmt::format_to(out, "; delay robot {}", d.delay_cost);  // shown only when set, so older dumps stay as they were
    text += "\n";
    for (const Problem& p : d.problems) {
        fmt::format_to(out, "problem {} (first {})\n    truth:", p.name, role_name[p.first]);
        for (std::size_t i = 0; i < p.truth.size(); ++i)
            fmt::format_to(out, " {}={}", d.instances[i].text, d.value_text(static_cast<InstanceId>(i), p.truth[i]));
        text += "\n    human belief overrides:";
        for (auto& [i, v] : p.human_belief) fmt::format_to(out, " {}={}", d.instances[static_cast<std::size_t>(i)].text, d.value_text(i, v));
        for (int r = 0; r < 2; ++r) {
            fmt::format_to(out, "\n    agenda {}:", role_name[r]);
            for (const GroundCall& c : p.agenda[r]) {
                const auto& params = c.is_action ? d.actions[static_cast<std::size_t>(c.target)].params : d.tasks[static_cast<std::size_t>(c.target)].params;
                std::vector<std::string> args;
                for (std::size_t j = 0; j < c.args.size(); ++j) args.push_back(d.value_text(params[j].type, c.args[j]));
                fmt::format_to(out, " {}({})",
                               c.is_action ? d.actions[static_cast<std::size_t>(c.target)].name : d.tasks[static_cast<std::size_t>(c.target)].name,
                               fmt::join(args, ","));
            }
        }
        if (p.goal != no_expr) fmt::format_to(out, "\n    goal {}", ep.print(p.goal));
        text += "\n";
    }
    for (const Sweep& s : d.sweeps) {
        fmt::format_to(out, "sweep {} of {} ({})\n", s.name, d.problems[static_cast<std::size_t>(s.base_problem)].name,
                       counted(s.problem_count(), "problem"));
        for (const Dimension& dim : s.dimensions) fmt::format_to(out, "    {}:{}{}\n", dim.header, dim.value_texts.empty() ? "" : " ", fmt::join(dim.value_texts, " "));
    }
    return text;
}

} // namespace hatp::ir
