// CST to AST: turns the flat node array of parse.cpp into the typed tree of ast.hpp.
//
// The grammar fixes the order of each node's children, so lowering reads them by position.
// Things PEGTL cannot judge are checked here: integers must fit in 64 bits (E0109), and left-
// associative operator chains must not build a tree deeper than the later stages can walk
// recursively (E0110). `///` doc comments are attached here, by looking at the lines directly
// above each declaration and method.
#include "cst.hpp"

#include "expr_text.hpp"
#include "operators.hpp"

#include <parser/ast.hpp>

#include "common/diagnostic_codes.hpp"

#include <fmt/format.h>

#include <cctype>
#include <charconv>
#include <limits>
#include <string>
#include <utility>

namespace hatp::syntax::cst {
namespace {

// Deepest expression tree lowering builds; a longer operator chain is cut with E0110. The
// grammar already bounds nesting (100 levels), so this only bites on absurdly long flat chains.
constexpr int max_expression_depth = 512;

class Lowerer {
public:
    Lowerer(const Cst& cst, std::string_view text, std::vector<Diagnostic>& diagnostics)
        : cst_(cst), text_(text), diagnostics_(diagnostics) {}

    Module run() {
        Module module;
        for (std::uint32_t root : cst_.roots()) {
            if (auto decl = declaration(root)) module.decls.push_back(std::move(*decl));
        }
        return module;
    }

private:
    const Cst& cst_;
    std::string_view text_;
    std::vector<Diagnostic>& diagnostics_;
    bool chain_cut_ = false;  // the expression being lowered already had a chain cut (E0110)

    const CstNode& node(std::uint32_t i) const { return cst_.nodes[i]; }
    NodeKind kind(std::uint32_t i) const { return cst_.nodes[i].kind; }
    Span span(std::uint32_t i) const { return {node(i).begin, node(i).end}; }
    std::string_view text(std::uint32_t i) const { return text_.substr(node(i).begin, node(i).end - node(i).begin); }
    std::vector<std::uint32_t> children(std::uint32_t i) const {
        std::vector<std::uint32_t> out;
        cst_.children(i, out);
        return out;
    }
    Name name(std::uint32_t i) const { return {std::string(text(i)), span(i)}; }

    void error(diag::Code code, std::string message, Span at) {
        Diagnostic d;
        d.code = std::string(code.text());
        d.message = std::move(message);
        d.span = at;
        diagnostics_.push_back(std::move(d));
    }

    // --- leaves -------------------------------------------------------------------------------

    std::int64_t integer_value(std::uint32_t i) {
        const std::string_view t = text(i);
        std::int64_t value = 0;
        const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
        if (ec != std::errc() || ptr != t.data() + t.size()) {
            error(diag::code::integer_out_of_range,
                  fmt::format("integer `{}` is outside the 64-bit range (-9223372036854775808 to 9223372036854775807)", t),
                  span(i));
            return 0;
        }
        return value;
    }
    IntLiteral int_literal(std::uint32_t i) { return {integer_value(i), span(i)}; }

    TypeRef type_ref(std::uint32_t i) {
        TypeRef t;
        t.span = span(i);
        for (auto c : children(i)) t.alternatives.push_back(name(c));
        return t;
    }
    std::vector<Param> params(std::uint32_t param_list) {
        std::vector<Param> out;
        for (auto p : children(param_list)) {
            auto pc = children(p);
            out.push_back({name(pc[0]), type_ref(pc[1]), span(p)});
        }
        return out;
    }
    std::vector<Name> names(std::uint32_t i) {
        std::vector<Name> out;
        for (auto c : children(i)) out.push_back(name(c));
        return out;
    }

    // --- expressions --------------------------------------------------------------------------

    static BinaryOp binary_op(std::string_view op) {
        if (op == "=") return BinaryOp::eq;  // the error production, reported
        return binary_operator_spelt(op).value_or(BinaryOp::mul);  // the grammar admits no other
    }

    std::vector<Expr> arguments(std::uint32_t argument_list, int& depth) {
        std::vector<Expr> out;
        for (auto c : children(argument_list)) {
            int d = 0;
            out.push_back(expr(c, d));
            depth = std::max(depth, d + 1);
        }
        return out;
    }

    // `depth` receives the height of the built tree.
    Expr expr(std::uint32_t i, int& depth) {
        Expr e;
        e.span = span(i);
        depth = 1;
        switch (kind(i)) {
        case NodeKind::integer:
            e.kind = Expr::Kind::integer;
            e.int_value = integer_value(i);
            break;
        case NodeKind::boolean:
            e.kind = Expr::Kind::boolean;
            e.bool_value = text(i) == "true";
            break;
        case NodeKind::self:
            e.kind = Expr::Kind::self;
            break;
        case NodeKind::call: {
            auto c = children(i);
            e.name = name(c[0]);
            if (c.size() > 1) {
                e.kind = Expr::Kind::call;
                e.args = arguments(c[1], depth);
            } else {
                e.kind = Expr::Kind::name;
            }
            break;
        }
        case NodeKind::parenthesised: {
            auto c = children(i);
            e = expr(c[0], depth);
            ++depth;
            e.span = span(i);
            e.parenthesised = true;
            break;
        }
        case NodeKind::quantifier: {
            auto c = children(i);
            e.kind = text(i).substr(0, 6) == "exists" ? Expr::Kind::exists : Expr::Kind::forall;
            e.name = name(c[0]);
            e.type_name = name(c[1]);
            int d = 0;
            e.args.push_back(expr(c[2], d));
            depth = d + 1;
            break;
        }
        case NodeKind::negated: {
            auto c = children(i);
            e.kind = Expr::Kind::unary;
            e.unary_op = unary_operator_spelt(text(c[0])).value_or(UnaryOp::logical_not);
            int d = 0;
            e.args.push_back(expr(c[1], d));
            depth = d + 1;
            break;
        }
        case NodeKind::conjunction:
        case NodeKind::disjunction: {
            // A flat chain `a and b and …` is one n-ary node, evaluated left to right: a long
            // chain is not nesting, so no length limit applies to it.
            auto c = children(i);
            if (c.size() == 1) {
                e = expr(c[0], depth);
                break;
            }
            e.kind = Expr::Kind::binary;
            e.binary_op = binary_op(text(c[1]));
            int deepest = 0;
            for (std::size_t k = 0; k < c.size(); k += 2) {
                int d = 0;
                e.args.push_back(expr(c[k], d));
                deepest = std::max(deepest, d);
            }
            e.span = {e.args.front().span.begin, e.args.back().span.end};
            depth = deepest + 1;
            break;
        }
        case NodeKind::product:
        case NodeKind::sum:
        case NodeKind::comparison: {
            // operand {op operand}, folded to the left
            auto c = children(i);
            int d = 0;
            e = expr(c[0], d);
            depth = d;
            for (std::size_t k = 1; k + 1 < c.size(); k += 2) {
                int rd = 0;
                Expr right = expr(c[k + 1], rd);
                if (std::max(depth, rd) + 1 > max_expression_depth) {
                    if (chain_cut_) break;  // reported once per expression
                    chain_cut_ = true;
                    error(diag::code::nesting_too_deep,
                          fmt::format("expression too long: its operator chain is deeper than {} levels; split it up",
                                      max_expression_depth),
                          span(c[k]));
                    break;
                }
                Expr combined;
                combined.kind = Expr::Kind::binary;
                combined.binary_op = binary_op(text(c[k]));
                combined.span = {e.span.begin, right.span.end};
                combined.args.push_back(std::move(e));
                combined.args.push_back(std::move(right));
                e = std::move(combined);
                depth = std::max(depth, rd) + 1;
            }
            break;
        }
        default:
            break;  // unreachable: the grammar puts only expression nodes here
        }
        return e;
    }
    Expr expr(std::uint32_t i) {
        chain_cut_ = false;
        int depth = 0;
        return expr(i, depth);
    }

    // --- statements ---------------------------------------------------------------------------

    LValue lvalue(std::uint32_t i) {
        LValue lv;
        lv.span = span(i);
        auto c = children(i);
        lv.attribute = name(c[0]);
        if (c.size() > 1) {
            lv.has_parens = true;
            int depth = 0;
            lv.args = arguments(c[1], depth);
        }
        return lv;
    }

    std::vector<Effect> effects(std::uint32_t block) {
        std::vector<Effect> out;
        for (auto c : children(block)) out.push_back(effect(c));
        return out;
    }

    Effect effect(std::uint32_t i) {
        Effect e;
        e.span = span(i);
        auto c = children(i);
        switch (kind(i)) {
        case NodeKind::assignment_effect: {
            e.target = lvalue(c[0]);
            const auto op = text(c[1]);
            e.kind = op == "+=" ? Effect::Kind::add : op == "-=" ? Effect::Kind::subtract : Effect::Kind::assign;
            e.value = expr(c[2]);
            break;
        }
        case NodeKind::conditional_effect:
            e.kind = Effect::Kind::if_else;
            e.condition = expr(c[0]);
            e.then_effects = effects(c[1]);
            if (c.size() > 2) {
                e.has_else = true;
                e.else_effects = effects(c[2]);
            }
            break;
        case NodeKind::forall_effect:
            e.kind = Effect::Kind::forall;
            e.variable = name(c[0]);
            e.variable_type = name(c[1]);
            e.then_effects = effects(c[2]);
            break;
        default:
            break;
        }
        return e;
    }

    SubtaskCall subtask(std::uint32_t i) {
        SubtaskCall s;
        s.span = span(i);
        auto c = children(i);
        s.name = name(c[0]);
        for (std::size_t k = 1; k < c.size(); ++k) s.args.push_back(expr(c[k]));
        return s;
    }
    std::vector<SubtaskCall> subtasks(std::uint32_t block) {
        std::vector<SubtaskCall> out;
        for (auto c : children(block)) out.push_back(subtask(c));
        return out;
    }
    std::vector<Assignment> assignments(std::uint32_t block) {
        std::vector<Assignment> out;
        for (auto a : children(block)) {
            auto c = children(a);
            out.push_back({lvalue(c[0]), expr(c[2]), span(a)});
        }
        return out;
    }

    // --- doc comments -------------------------------------------------------------------------

    // The `///` lines directly above the line where `begin` is (which must start that line).
    std::string doc_above(std::uint32_t begin) const {
        std::size_t line_start = begin;
        while (line_start > 0 && (text_[line_start - 1] == ' ' || text_[line_start - 1] == '\t')) --line_start;
        if (line_start > 0 && text_[line_start - 1] != '\n') return {};  // something precedes it on its line
        std::vector<std::string_view> lines;
        while (line_start > 0) {
            std::size_t end = line_start - 1;  // the '\n' ending the previous line
            if (end > 0 && text_[end - 1] == '\r') --end;
            std::size_t start = end;
            while (start > 0 && text_[start - 1] != '\n') --start;
            std::string_view line = text_.substr(start, end - start);
            std::size_t k = 0;
            while (k < line.size() && (line[k] == ' ' || line[k] == '\t')) ++k;
            line.remove_prefix(k);
            if (start == 0 && line.substr(0, 3) == "\xEF\xBB\xBF") line.remove_prefix(3);  // a byte order mark
            if (line.substr(0, 3) != "///" || line.substr(0, 4) == "////") break;
            line.remove_prefix(3);
            if (!line.empty() && line[0] == ' ') line.remove_prefix(1);
            lines.push_back(line);
            line_start = start;
        }
        std::string doc;
        for (auto it = lines.rbegin(); it != lines.rend(); ++it) {
            if (!doc.empty()) doc += '\n';
            doc += *it;
        }
        return doc;
    }

    // --- declarations -------------------------------------------------------------------------

    std::optional<Decl> declaration(std::uint32_t i) {
        Decl decl;
        decl.span = span(i);
        std::uint32_t keyword_end = node(i).begin;
        while (keyword_end < node(i).end && (std::isalnum(static_cast<unsigned char>(text_[keyword_end])) || text_[keyword_end] == '_')) ++keyword_end;
        decl.keyword_span = {node(i).begin, keyword_end};
        decl.doc = doc_above(node(i).begin);
        auto c = children(i);
        switch (kind(i)) {
        case NodeKind::domain_decl:
            decl.body = DomainDecl{name(c[0])};
            break;
        case NodeKind::place_decl: {
            PlaceDecl d;
            for (auto n : c) d.names.push_back(name(n));
            decl.body = std::move(d);
            break;
        }
        case NodeKind::type_decl:
            decl.body = TypeDecl{name(c[0])};
            break;
        case NodeKind::object_decl: {
            ObjectDecl d;
            for (std::size_t k = 0; k + 1 < c.size(); ++k) d.names.push_back(name(c[k]));
            d.type = name(c.back());
            decl.body = std::move(d);
            break;
        }
        case NodeKind::enum_decl: {
            EnumDecl d;
            d.name = name(c[0]);
            for (std::size_t k = 1; k < c.size(); ++k) d.literals.push_back(name(c[k]));
            decl.body = std::move(d);
            break;
        }
        case NodeKind::agent_decl: {
            AgentDecl d;
            d.name = name(c[0]);
            d.controllable = text(c[1]) == "controllable";
            d.kind_span = span(c[1]);
            decl.body = std::move(d);
            break;
        }
        case NodeKind::attribute_decl:
            decl.body = attribute(c);
            break;
        case NodeKind::action_decl:
            decl.body = action(c);
            break;
        case NodeKind::task_decl:
            decl.body = task(c);
            break;
        case NodeKind::trigger_decl: {
            TriggerDecl d;
            d.name = name(c[0]);
            d.agent = name(c[1]);
            d.condition = expr(c[2]);
            d.body = subtasks(c[3]);
            decl.body = std::move(d);
            break;
        }
        case NodeKind::communicate_decl: {
            CommunicateDecl d;
            d.from = name(c[0]);
            d.to = name(c[1]);
            for (std::size_t k = 2; k < c.size(); ++k) {
                if (kind(c[k]) == NodeKind::communicate_cost) {
                    d.cost.push_back(int_literal(children(c[k])[0]));
                } else {
                    d.has_about = true;
                    for (auto n : children(c[k])) d.about.push_back(name(n));
                }
            }
            decl.body = std::move(d);
            break;
        }
        case NodeKind::cost_decl: {
            CostDecl d;
            const auto kind = text(c[0]);
            d.kind = kind == "wait" ? CostDecl::Kind::wait : kind == "idle" ? CostDecl::Kind::idle : CostDecl::Kind::delay;
            d.agent = name(c[1]);
            d.value = int_literal(c[2]);
            decl.body = std::move(d);
            break;
        }
        case NodeKind::extern_decl: {
            ExternDecl d;
            d.name = name(c[0]);
            d.params = params(c[1]);
            d.result = type_ref(c[2]);
            decl.body = std::move(d);
            break;
        }
        case NodeKind::problem_decl:
            decl.body = problem(c);
            break;
        case NodeKind::sweep_decl:
            decl.body = sweep(c);
            break;
        default:
            return std::nullopt;  // debris of a parse stopped by too many errors
        }
        return decl;
    }

    AttributeDecl attribute(const std::vector<std::uint32_t>& c) {
        AttributeDecl d;
        d.name = name(c[0]);
        std::size_t k = 1;
        if (kind(c[k]) == NodeKind::param_list) {
            d.has_parens = true;
            d.params = params(c[k++]);
        }
        d.type = type_ref(c[k++]);
        const std::uint32_t obs = c[k++];
        d.observability_span = span(obs);
        auto oc = children(obs);
        switch (kind(obs)) {
        case NodeKind::observable_clause:
            if (kind(oc[0]) == NodeKind::word && text(oc[0]) == "position") {
                d.observability = Observability::position;
            } else {
                d.observability = Observability::observable;
                d.location = expr(oc[0]);
            }
            if (oc.size() > 1) {  // `refutable`
                d.refutable = true;
                d.refutable_span = span(oc[1]);
            }
            break;
        case NodeKind::inferable_clause:
            d.observability = Observability::inferable;
            if (!oc.empty()) d.location = expr(oc[0]);
            break;
        default:
            d.observability = Observability::hidden;
            break;
        }
        if (k < c.size()) d.default_value = expr(c[k]);
        return d;
    }

    ActionDecl action(const std::vector<std::uint32_t>& c) {
        ActionDecl d;
        d.name = name(c[0]);
        d.params = params(c[1]);
        d.agents = names(c[2]);
        for (auto clause : children(c[3])) {
            auto cc = children(clause);
            switch (kind(clause)) {
            case NodeKind::pre_clause:
                d.pre.push_back(expr(cc[0]));
                break;
            case NodeKind::done_clause:
                d.done.push_back(expr(cc[0]));
                break;
            case NodeKind::effect_clause:
                if (kind(cc[0]) == NodeKind::effect_block) {
                    d.effects.push_back(effects(cc[0]));
                } else {
                    d.effects.push_back({effect(cc[0])});
                }
                d.effect_spans.push_back(span(clause));
                break;
            case NodeKind::cost_clause:
                if (kind(cc[0]) == NodeKind::integer) {
                    d.cost.push_back(int_literal(cc[0]));
                } else {
                    d.cost.push_back({0, span(cc[0])});
                    if (d.cost.size() == 1) d.cost_expression = expr(cc[0]);
                }
                break;
            default:
                break;
            }
        }
        return d;
    }

    TaskDecl task(const std::vector<std::uint32_t>& c) {
        TaskDecl d;
        d.name = name(c[0]);
        d.params = params(c[1]);
        d.agents = names(c[2]);
        for (auto item : children(c[3])) {
            auto ic = children(item);
            if (kind(item) == NodeKind::done_clause) {
                d.done.push_back(expr(ic[0]));
                continue;
            }
            MethodDecl m;
            m.span = span(item);
            m.doc = doc_above(node(item).begin);
            m.name = name(ic[0]);
            std::size_t next = 1;
            if (kind(ic[next]) == NodeKind::method_weight) m.weight = int_literal(children(ic[next++])[0]);
            if (next + 1 < ic.size()) m.guard = expr(ic[next]);
            m.body = subtasks(ic.back());
            d.methods.push_back(std::move(m));
        }
        return d;
    }

    ProblemDecl problem(const std::vector<std::uint32_t>& c) {
        ProblemDecl d;
        d.name = name(c[0]);
        for (std::size_t k = 1; k < c.size(); ++k) {
            auto cc = children(c[k]);
            switch (kind(c[k])) {
            case NodeKind::init_block:
                d.inits.push_back({assignments(cc[0]), span(c[k])});
                break;
            case NodeKind::belief_block:
                d.beliefs.push_back({name(cc[0]), assignments(cc[1]), span(c[k])});
                break;
            case NodeKind::agenda_block:
                d.agendas.push_back({name(cc[0]), subtasks(cc[1]), span(c[k])});
                break;
            case NodeKind::first_clause:
                d.firsts.push_back({name(cc[0]), span(c[k])});
                break;
            case NodeKind::goal_clause:
                d.goals.push_back(expr(cc[0]));
                break;
            default:
                break;
            }
        }
        return d;
    }

    SweepDecl sweep(const std::vector<std::uint32_t>& c) {
        SweepDecl d;
        d.name = name(c[0]);
        d.base = name(c[1]);
        for (std::size_t k = 2; k < c.size(); ++k) {
            Vary v;
            v.span = span(c[k]);
            const std::uint32_t dim = children(c[k])[0];
            auto dc = children(dim);
            switch (kind(dim)) {
            case NodeKind::vary_first:
                v.kind = Vary::Kind::first;
                v.agents = names(dim);
                v.header = "first";
                break;
            case NodeKind::vary_belief:
                v.kind = Vary::Kind::belief;
                v.agent = name(dc[0]);
                v.target = lvalue(dc[1]);
                for (std::size_t j = 2; j < dc.size(); ++j) v.values.push_back(expr(dc[j]));
                v.header = "belief " + v.agent.text + " " + lvalue_text(v.target);
                break;
            default:
                v.kind = Vary::Kind::truth;
                v.target = lvalue(dc[0]);
                for (std::size_t j = 1; j < dc.size(); ++j) v.values.push_back(expr(dc[j]));
                v.header = lvalue_text(v.target);
                break;
            }
            d.dimensions.push_back(std::move(v));
        }
        return d;
    }
};

} // namespace

Module lower(const Cst& cst, std::string_view text, std::vector<Diagnostic>& diagnostics) {
    return Lowerer(cst, text, diagnostics).run();
}

} // namespace hatp::syntax::cst
