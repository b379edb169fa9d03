// IR helpers used by printers, and the readable IR dump (`hatp dump --stage ir`).
#include "semantics/ir.hpp"

#include "semantics/operators.hpp"

#include "common/keywords.hpp"
#include "common/plural.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <sstream>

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
    return "<" + std::to_string(v) + ">";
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
            case Expr::Op::variable: text("$" + std::to_string(e.slot)); break;
            case Expr::Op::self: text("self"); break;
            case Expr::Op::read: text(d_.instances[static_cast<std::size_t>(e.value)].text); break;
            case Expr::Op::read_indexed:
            case Expr::Op::call: {
                text((e.op == Expr::Op::call ? d_.functions[static_cast<std::size_t>(e.value)].name
                                             : d_.attributes[static_cast<std::size_t>(e.value)].name) + "(");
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
                text(std::string(e.op == Expr::Op::exists ? "exists" : "forall") + " $" + std::to_string(e.slot) +
                     " in #" + std::to_string(e.quantifier_domain) + " (");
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
    std::ostringstream out;
    ExprPrinter ep(d);
    out << "domain " << d.name << "\n";
    out << "base types:\n";
    for (std::size_t b = 0; b < d.base_types.size(); ++b) {
        out << "  #" << b << " " << d.base_types[b].name;
        if (!d.base_types[b].constants.empty()) {
            out << " {";
            for (std::size_t k = 0; k < d.base_types[b].constants.size(); ++k)
                out << (k ? ", " : " ") << d.constants[static_cast<std::size_t>(d.base_types[b].constants[k])].name << "=" << d.base_types[b].constants[k];
            out << " }";
        }
        out << "\n";
    }
    out << "agents: robot=" << d.constants[static_cast<std::size_t>(d.agent_constant[robot])].name
        << " human=" << d.constants[static_cast<std::size_t>(d.agent_constant[human])].name << "\n";
    auto type_text = [&](const Type& t) { return d.type_text(t); };
    out << "instances (" << d.instances.size() << "):\n";
    for (std::size_t i = 0; i < d.instances.size(); ++i) {
        const Instance& inst = d.instances[i];
        const Attribute& a = d.attributes[static_cast<std::size_t>(inst.attribute)];
        out << "  [" << i << "] " << inst.text << " : " << type_text(a.type) << " " << observability_text(a.observability);
        if (inst.location != no_expr) out << " at " << ep.print(inst.location);
        if (a.refutable) out << " refutable";
        out << (d.channel.exists && d.channel.about_instance[i] ? "" : " (not communicable)") << "\n";
    }
    out << "position attribute: " << d.attributes[static_cast<std::size_t>(d.position_attribute)].name << "\n";
    auto print_body = [&](const std::vector<Subtask>& body) {
        std::string s;
        for (std::size_t k = 0; k < body.size(); ++k) {
            const Subtask& st = body[k];
            s += (k ? "; " : "");
            s += st.is_action ? "action " + d.actions[static_cast<std::size_t>(st.target)].name
                              : "task " + d.tasks[static_cast<std::size_t>(st.target)].name;
            s += "(";
            for (std::size_t j = 0; j < st.args.size(); ++j) s += (j ? ", " : "") + ep.print(st.args[j]);
            s += ")";
        }
        return "{ " + s + (body.empty() ? "}" : " }");
    };
    const char* role_name[2] = {"robot", "human"};
    std::vector<std::string> effect_lines;
    auto print_effects = [&](auto&& self, const std::vector<std::int32_t>& list, int indent) -> void {
        for (auto idx : list) {
            const Effect& e = d.effects[static_cast<std::size_t>(idx)];
            std::string pad(static_cast<std::size_t>(indent), ' ');
            switch (e.kind) {
            case Effect::Kind::assign:
            case Effect::Kind::add:
            case Effect::Kind::subtract: {
                std::string s = pad + d.attributes[static_cast<std::size_t>(e.attribute)].name;
                if (!e.args.empty()) {
                    s += "(";
                    for (std::size_t j = 0; j < e.args.size(); ++j) s += (j ? ", " : "") + ep.print(e.args[j]);
                    s += ")";
                }
                s += e.kind == Effect::Kind::assign ? " = " : e.kind == Effect::Kind::add ? " += " : " -= ";
                effect_lines.push_back(s + ep.print(e.value));
                break;
            }
            case Effect::Kind::if_else:
                effect_lines.push_back(pad + "if " + ep.print(e.condition));
                self(self, e.then_effects, indent + 2);
                if (!e.else_effects.empty()) {
                    effect_lines.push_back(pad + "else");
                    self(self, e.else_effects, indent + 2);
                }
                break;
            case Effect::Kind::forall:
                effect_lines.push_back(pad + "forall $" + std::to_string(e.slot) + " in #" + std::to_string(e.quantifier_domain));
                self(self, e.then_effects, indent + 2);
                break;
            }
        }
    };
    auto print_params = [&](const std::vector<Param>& params) {
        std::string s = "(";
        for (std::size_t k = 0; k < params.size(); ++k)
            s += (k ? ", " : "") + std::string("$") + std::to_string(k) + " " + params[k].name + ": " + type_text(params[k].type);
        return s + ")";
    };
    out << "actions:\n";
    for (std::size_t i = 0; i < d.actions.size(); ++i) {
        const Action& a = d.actions[i];
        out << "  [" << i << "] " << role_name[a.agent] << " " << a.name << print_params(a.params) << " cost "
            << (a.cost_expr != no_expr ? ep.print(a.cost_expr) : std::to_string(a.cost)) << "\n";
        out << "      pre " << ep.print(a.pre) << "\n";
        if (a.done != no_expr) out << "      done " << ep.print(a.done) << "\n";
        effect_lines.clear();
        print_effects(print_effects, a.effects, 8);
        for (auto& l : effect_lines) out << l << "\n";
    }
    out << "tasks:\n";
    for (std::size_t i = 0; i < d.tasks.size(); ++i) {
        const Task& t = d.tasks[i];
        out << "  [" << i << "] " << role_name[t.agent] << " " << t.name << print_params(t.params) << "\n";
        if (t.done != no_expr) out << "      done " << ep.print(t.done) << "\n";
        for (const Method& m : t.methods)
            out << "      method " << m.name << (m.weight != 1 ? " weight " + std::to_string(m.weight) : std::string()) << " when " << ep.print(m.guard) << " " << print_body(m.body) << "\n";
    }
    if (!d.triggers.empty()) out << "triggers:\n";
    for (const Trigger& t : d.triggers)
        out << "  " << role_name[t.agent] << " " << t.name << " when " << ep.print(t.condition) << " " << print_body(t.body) << "\n";
    for (std::size_t q = 0; q < d.domains.size(); ++q) {
        out << "quantifier domain #" << q << ":";
        for (auto c : d.domains[q]) out << " " << d.constants[static_cast<std::size_t>(c)].name;
        out << "\n";
    }
    for (const ExternFunction& f : d.functions) out << "extern function " << f.name << print_params(f.params) << " : " << type_text(f.result) << "\n";
    out << "communication: " << (d.channel.exists ? "robot -> human, cost " + std::to_string(d.channel.cost) : std::string("none")) << "\n";
    out << "costs: wait robot " << d.wait_cost[robot] << ", human " << d.wait_cost[human] << "; idle robot "
        << d.idle_cost[robot] << ", human " << d.idle_cost[human];
    if (d.delay_cost != 0) out << "; delay robot " << d.delay_cost;  // shown only when set, so older dumps stay as they were
    out << "\n";
    for (const Problem& p : d.problems) {
        out << "problem " << p.name << " (first " << role_name[p.first] << ")\n    truth:";
        for (std::size_t i = 0; i < p.truth.size(); ++i) out << " " << d.instances[i].text << "=" << d.value_text(static_cast<InstanceId>(i), p.truth[i]);
        out << "\n    human belief overrides:";
        for (auto& [i, v] : p.human_belief) out << " " << d.instances[static_cast<std::size_t>(i)].text << "=" << d.value_text(i, v);
        for (int r = 0; r < 2; ++r) {
            out << "\n    agenda " << role_name[r] << ":";
            for (const GroundCall& c : p.agenda[r]) {
                out << " " << (c.is_action ? d.actions[static_cast<std::size_t>(c.target)].name : d.tasks[static_cast<std::size_t>(c.target)].name) << "(";
                const auto& params = c.is_action ? d.actions[static_cast<std::size_t>(c.target)].params : d.tasks[static_cast<std::size_t>(c.target)].params;
                for (std::size_t j = 0; j < c.args.size(); ++j) out << (j ? "," : "") << d.value_text(params[j].type, c.args[j]);
                out << ")";
            }
        }
        if (p.goal != no_expr) out << "\n    goal " << ep.print(p.goal);
        out << "\n";
    }
    for (const Sweep& s : d.sweeps) {
        out << "sweep " << s.name << " of " << d.problems[static_cast<std::size_t>(s.base_problem)].name << " (" << counted(s.problem_count(), "problem") << ")\n";
        for (const Dimension& dim : s.dimensions) {
            out << "    " << dim.header << ":";
            for (auto& t : dim.value_texts) out << " " << t;
            out << "\n";
        }
    }
    return out.str();
}

} // namespace hatp::ir
