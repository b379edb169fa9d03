// A readable, indented rendering of the AST (`hatp dump --stage ast`), and the compact
// expression spelling shared with the sweep headers (expr_text.hpp).
//
// One line per node, two spaces of indentation per level, each declaration followed by its
// `line:column`, so a reader can match the tree against the file. Expressions are printed in
// source-like form with the tree's grouping made explicit by the operators' precedence
// (parentheses are added where the tree needs them and kept where the author wrote them).
#include "expr_text.hpp"
#include "operators.hpp"

#include <parser/ast.hpp>

#include <functional>
#include <string>
#include <type_traits>
#include <variant>

namespace hatp::syntax {

namespace {

// Binding strength, higher binds tighter (operators.hpp).
int precedence(const Expr& e) {
    if (e.parenthesised) return primary_precedence;
    switch (e.kind) {
    case Expr::Kind::binary: return syntax::precedence(e.binary_op);
    case Expr::Kind::unary: return unary_precedence;
    default: return primary_precedence;
    }
}

void append_expr(std::string& out, const Expr& e);

// An operand, parenthesised when the tree groups it against the precedence (`(a + b) * c`).
void append_operand(std::string& out, const Expr& operand, int min_precedence) {
    if (!operand.parenthesised && precedence(operand) < min_precedence) {
        out += '(';
        append_expr(out, operand);
        out += ')';
    } else {
        append_expr(out, operand);
    }
}

void append_args(std::string& out, const std::vector<Expr>& args) {
    out += '(';
    for (std::size_t i = 0; i < args.size(); ++i) {
        if (i) out += ',';
        append_expr(out, args[i]);
    }
    out += ')';
}

void append_expr(std::string& out, const Expr& e) {
    if (e.parenthesised) out += '(';
    switch (e.kind) {
    case Expr::Kind::boolean: out += e.bool_value ? "true" : "false"; break;
    case Expr::Kind::integer: out += std::to_string(e.int_value); break;
    case Expr::Kind::name: out += e.name.text; break;
    case Expr::Kind::self: out += "self"; break;
    case Expr::Kind::call:
        out += e.name.text;
        append_args(out, e.args);
        break;
    case Expr::Kind::unary:
        out += operator_row(e.unary_op).printed;
        if (!e.args.empty()) append_operand(out, e.args[0], unary_precedence);
        break;
    case Expr::Kind::binary: {
        const int p = syntax::precedence(e.binary_op);
        // Left-associative: a right operand of equal rank needs parentheses (a flat `and`/`or`
        // chain has n operands, each after the first a right operand).
        for (std::size_t k = 0; k < e.args.size() && e.args.size() >= 2; ++k) {
            if (k > 0) {
                out += ' ';
                out += spelling(e.binary_op);
                out += ' ';
            }
            append_operand(out, e.args[k], k == 0 ? p : p + 1);
        }
        break;
    }
    case Expr::Kind::exists:
    case Expr::Kind::forall:
        out += e.kind == Expr::Kind::exists ? "exists " : "forall ";
        out += e.name.text + " : " + e.type_name.text + " (";
        if (!e.args.empty()) append_expr(out, e.args[0]);
        out += ')';
        break;
    }
    if (e.parenthesised) out += ')';
}

class Dumper {
public:
    explicit Dumper(std::string_view text) : text_(text) {}

    std::string run(const Module& module) {
        out_ += "module\n";
        for (const Decl& d : module.decls) decl(d);
        return std::move(out_);
    }

private:
    std::string_view text_;
    std::string out_;
    int indent_ = 1;

    void line(const std::string& s) {
        out_.append(static_cast<std::size_t>(indent_) * 2, ' ');
        out_ += s;
        out_ += '\n';
    }
    std::string where(Span s) const {
        const LineColumn lc = line_column(text_, s.begin);
        return " @" + std::to_string(lc.line) + ":" + std::to_string(lc.column);
    }
    void nested(const std::function<void()>& body) {
        ++indent_;
        body();
        --indent_;
    }
    static std::string names(const std::vector<Name>& ns) {
        std::string s;
        for (std::size_t i = 0; i < ns.size(); ++i) s += (i ? ", " : "") + ns[i].text;
        return s;
    }
    static std::string params(const std::vector<Param>& ps) {
        std::string s = "(";
        for (std::size_t i = 0; i < ps.size(); ++i) s += (i ? ", " : "") + ps[i].name.text + ": " + type_text(ps[i].type);
        return s + ")";
    }
    void doc(const std::string& d) {
        if (d.empty()) return;
        std::size_t start = 0;
        while (start <= d.size()) {
            const std::size_t nl = d.find('\n', start);
            const std::string text = d.substr(start, nl == std::string::npos ? std::string::npos : nl - start);
            line(text.empty() ? "///" : "/// " + text);
            if (nl == std::string::npos) break;
            start = nl + 1;
        }
    }
    void subtasks(const char* label, const std::vector<SubtaskCall>& calls) {
        line(label);
        nested([&] {
            for (const auto& c : calls) {
                std::string s = c.name.text;
                std::string args;
                append_args(args, c.args);
                line(s + args);
            }
        });
    }
    void effects(const std::vector<Effect>& es) {
        for (const Effect& e : es) {
            switch (e.kind) {
            case Effect::Kind::assign: line(lvalue_text(e.target) + " = " + expr_text(e.value)); break;
            case Effect::Kind::add: line(lvalue_text(e.target) + " += " + expr_text(e.value)); break;
            case Effect::Kind::subtract: line(lvalue_text(e.target) + " -= " + expr_text(e.value)); break;
            case Effect::Kind::if_else:
                line("if " + expr_text(e.condition));
                nested([&] { effects(e.then_effects); });
                if (e.has_else) {
                    line("else");
                    nested([&] { effects(e.else_effects); });
                }
                break;
            case Effect::Kind::forall:
                line("forall " + e.variable.text + " : " + e.variable_type.text);
                nested([&] { effects(e.then_effects); });
                break;
            }
        }
    }
    void assignments(const std::vector<Assignment>& as) {
        nested([&] {
            for (const auto& a : as) line(lvalue_text(a.target) + " = " + expr_text(a.value));
        });
    }

    void decl(const Decl& d) {
        doc(d.doc);
        const std::string at = where(d.span);
        std::visit(
            [&](const auto& body) {
                using T = std::decay_t<decltype(body)>;
                if constexpr (std::is_same_v<T, DomainDecl>) {
                    line("domain " + body.name.text + at);
                } else if constexpr (std::is_same_v<T, PlaceDecl>) {
                    line("place " + names(body.names) + at);
                } else if constexpr (std::is_same_v<T, TypeDecl>) {
                    line("type " + body.name.text + at);
                } else if constexpr (std::is_same_v<T, ObjectDecl>) {
                    line("object " + names(body.names) + " : " + body.type.text + at);
                } else if constexpr (std::is_same_v<T, EnumDecl>) {
                    line("enum " + body.name.text + " { " + names(body.literals) + " }" + at);
                } else if constexpr (std::is_same_v<T, AgentDecl>) {
                    line("agent " + body.name.text + (body.controllable ? " controllable" : " uncontrollable") + at);
                } else if constexpr (std::is_same_v<T, AttributeDecl>) {
                    std::string s = "attribute " + body.name.text + (body.has_parens ? params(body.params) : "") +
                                    " : " + type_text(body.type);
                    switch (body.observability) {
                    case Observability::observable: s += " observable at " + expr_text(*body.location); break;
                    case Observability::position: s += " observable position"; break;
                    case Observability::inferable:
                        s += " inferable";
                        if (body.location) s += " at " + expr_text(*body.location);
                        break;
                    case Observability::hidden: s += " hidden"; break;
                    }
                    if (body.refutable) s += " refutable";
                    if (body.default_value) s += " = " + expr_text(*body.default_value);
                    line(s + at);
                } else if constexpr (std::is_same_v<T, ActionDecl>) {
                    line("action " + body.name.text + params(body.params) + " by " + names(body.agents) + at);
                    nested([&] {
                        for (const auto& e : body.pre) line("pre " + expr_text(e));
                        for (const auto& e : body.done) line("done " + expr_text(e));
                        for (const auto& es : body.effects) {
                            line("effect");
                            nested([&] { effects(es); });
                        }
                        for (std::size_t k = 0; k < body.cost.size(); ++k)
                            line("cost " + (k == 0 && body.cost_expression ? expr_text(*body.cost_expression)
                                                                           : std::to_string(body.cost[k].value)));
                    });
                } else if constexpr (std::is_same_v<T, TaskDecl>) {
                    line("task " + body.name.text + params(body.params) + " by " + names(body.agents) + at);
                    nested([&] {
                        for (const auto& e : body.done) line("done " + expr_text(e));
                        for (const auto& m : body.methods) {
                            doc(m.doc);
                            std::string s = "method " + m.name.text;
                            if (m.weight) s += " weight " + std::to_string(m.weight->value);
                            if (m.guard) s += " when " + expr_text(*m.guard);
                            subtasks(s.c_str(), m.body);
                        }
                    });
                } else if constexpr (std::is_same_v<T, TriggerDecl>) {
                    line("trigger " + body.name.text + " by " + body.agent.text + " when " + expr_text(body.condition) + at);
                    nested([&] { subtasks("do", body.body); });
                } else if constexpr (std::is_same_v<T, CommunicateDecl>) {
                    line("communicate " + body.from.text + " -> " + body.to.text + at);
                    nested([&] {
                        for (const auto& c : body.cost) line("cost " + std::to_string(c.value));
                        if (body.has_about) line("about " + names(body.about));
                    });
                } else if constexpr (std::is_same_v<T, CostDecl>) {
                    line(std::string("cost ") +
                         (body.kind == CostDecl::Kind::wait ? "wait" : body.kind == CostDecl::Kind::idle ? "idle" : "delay") + "(" +
                         body.agent.text + ") " + std::to_string(body.value.value) + at);
                } else if constexpr (std::is_same_v<T, ExternDecl>) {
                    line("extern function " + body.name.text + params(body.params) + " : " + type_text(body.result) + at);
                } else if constexpr (std::is_same_v<T, ProblemDecl>) {
                    line("problem " + body.name.text + at);
                    nested([&] {
                        for (const auto& b : body.inits) {
                            line("init");
                            assignments(b.assignments);
                        }
                        for (const auto& b : body.beliefs) {
                            line("belief " + b.agent.text);
                            assignments(b.assignments);
                        }
                        for (const auto& a : body.agendas) subtasks(("agenda " + a.agent.text).c_str(), a.subtasks);
                        for (const auto& f : body.firsts) line("first " + f.agent.text);
                        for (const auto& g : body.goals) line("goal " + expr_text(g));
                    });
                } else if constexpr (std::is_same_v<T, SweepDecl>) {
                    line("sweep " + body.name.text + " of " + body.base.text + at);
                    nested([&] {
                        for (const auto& v : body.dimensions) {
                            std::string s = "vary " + v.header + " :";
                            if (v.kind == Vary::Kind::first) {
                                s += " " + names(v.agents);
                            } else {
                                for (std::size_t i = 0; i < v.values.size(); ++i) s += (i ? ", " : " ") + expr_text(v.values[i]);
                            }
                            line(s);
                        }
                    });
                }
            },
            d.body);
    }
};

} // namespace

std::string expr_text(const Expr& expr) {
    std::string out;
    append_expr(out, expr);
    return out;
}

std::string lvalue_text(const LValue& lvalue) {
    std::string out = lvalue.attribute.text;
    if (lvalue.has_parens) append_args(out, lvalue.args);
    return out;
}

std::string type_text(const TypeRef& type) {
    std::string out;
    for (std::size_t i = 0; i < type.alternatives.size(); ++i) out += (i ? " | " : "") + type.alternatives[i].text;
    return out;
}

std::string dump(const Module& module, std::string_view text) { return Dumper(text).run(module); }

} // namespace hatp::syntax

namespace hatp {

std::string dump_ast(std::string_view text, std::vector<Diagnostic>& diagnostics) {
    const syntax::Module module = syntax::parse(text, diagnostics);
    return syntax::dump(module, text);
}

} // namespace hatp
