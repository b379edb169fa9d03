// syntax::parse on well-formed text: the shape of each declaration kind, operator precedence,
// spans (byte offsets), doc comments, the normalised sweep headers, and the AST dump.
#include <catch2/catch.hpp>

#include <parser/ast.hpp>

#include <fstream>
#include <sstream>
#include <string>

using namespace hatp;
using namespace hatp::syntax;

namespace {

// Parses text that must be free of syntax errors.
Module parse_clean(const std::string& text) {
    std::vector<Diagnostic> diagnostics;
    Module m = parse(text, diagnostics);
    for (const auto& d : diagnostics) INFO(d.code << " " << d.message);
    REQUIRE(diagnostics.empty());
    return m;
}

template <typename T>
const T& only(const Module& m) {
    REQUIRE(m.decls.size() == 1);
    REQUIRE(std::holds_alternative<T>(m.decls[0].body));
    return std::get<T>(m.decls[0].body);
}

std::string_view spanned(const std::string& text, Span s) { return std::string_view(text).substr(s.begin, s.end - s.begin); }

// The precondition of `action a() by r { pre EXPR; }`.
Expr pre_of(const std::string& expr) {
    const Module m = parse_clean("action a() by r { pre " + expr + "; }");
    const auto& a = only<ActionDecl>(m);
    REQUIRE(a.pre.size() == 1);
    return a.pre[0];
}

std::string read_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

} // namespace

TEST_CASE("small declarations", "[ast]") {
    const std::string text =
        "domain cooking;\nplace kitchen, room;\ntype box;\nobject b1, b2 : box;\nenum fire { off, on };\n"
        "agent robot controllable;\nagent human uncontrollable;\n";
    const Module m = parse_clean(text);
    REQUIRE(m.decls.size() == 7);
    CHECK(std::get<DomainDecl>(m.decls[0].body).name.text == "cooking");
    const auto& places = std::get<PlaceDecl>(m.decls[1].body);
    REQUIRE(places.names.size() == 2);
    CHECK(places.names[1].text == "room");
    CHECK(std::get<TypeDecl>(m.decls[2].body).name.text == "box");
    const auto& objects = std::get<ObjectDecl>(m.decls[3].body);
    CHECK(objects.names.size() == 2);
    CHECK(objects.type.text == "box");
    const auto& e = std::get<EnumDecl>(m.decls[4].body);
    CHECK(e.name.text == "fire");
    REQUIRE(e.literals.size() == 2);
    CHECK(e.literals[0].text == "off");
    const auto& robot = std::get<AgentDecl>(m.decls[5].body);
    CHECK(robot.controllable);
    CHECK(spanned(text, robot.kind_span) == "controllable");
    CHECK_FALSE(std::get<AgentDecl>(m.decls[6].body).controllable);
}

TEST_CASE("attributes and their observability", "[ast]") {
    const Module m = parse_clean(
        "attribute at(a: agent) : place observable position;\n"
        "attribute pasta_at : place | agent observable at pasta_at;\n"
        "attribute salt : bool inferable at kitchen = false;\n"
        "attribute balls(b: box) : int hidden = 0;\n"
        "attribute seen : bool inferable;\n");
    REQUIRE(m.decls.size() == 5);
    const auto& at = std::get<AttributeDecl>(m.decls[0].body);
    CHECK(at.has_parens);
    REQUIRE(at.params.size() == 1);
    CHECK(at.params[0].name.text == "a");
    CHECK(at.params[0].type.alternatives[0].text == "agent");
    CHECK(at.observability == Observability::position);
    CHECK_FALSE(at.location);
    const auto& pasta = std::get<AttributeDecl>(m.decls[1].body);
    CHECK_FALSE(pasta.has_parens);
    REQUIRE(pasta.type.alternatives.size() == 2);
    CHECK(pasta.type.alternatives[1].text == "agent");
    CHECK(pasta.observability == Observability::observable);
    REQUIRE(pasta.location);
    CHECK(pasta.location->kind == Expr::Kind::name);
    CHECK(pasta.location->name.text == "pasta_at");
    const auto& salt = std::get<AttributeDecl>(m.decls[2].body);
    CHECK(salt.observability == Observability::inferable);
    REQUIRE(salt.location);
    REQUIRE(salt.default_value);
    CHECK(salt.default_value->kind == Expr::Kind::boolean);
    CHECK_FALSE(salt.default_value->bool_value);
    const auto& balls = std::get<AttributeDecl>(m.decls[3].body);
    CHECK(balls.observability == Observability::hidden);
    REQUIRE(balls.default_value);
    CHECK(balls.default_value->int_value == 0);
    const auto& seen = std::get<AttributeDecl>(m.decls[4].body);
    CHECK(seen.observability == Observability::inferable);
    CHECK_FALSE(seen.location);
}

TEST_CASE("actions keep every clause, effects in order", "[ast]") {
    const Module m = parse_clean(
        "action pour(b: box, p: place) by robot, human {\n"
        "  pre at(self) == p;\n"
        "  done x;\n"
        "  effect { x = 1; n(b) += 2; m -= 3; if c { y = true; } else { y = false; } forall t : box { n(t) = 0; } }\n"
        "  effect z = self;\n"
        "  cost 4;\n"
        "  cost 5;\n"
        "}\n");
    const auto& a = only<ActionDecl>(m);
    CHECK(a.name.text == "pour");
    REQUIRE(a.params.size() == 2);
    CHECK(a.params[1].type.alternatives[0].text == "place");
    REQUIRE(a.agents.size() == 2);
    CHECK(a.agents[1].text == "human");
    CHECK(a.pre.size() == 1);
    CHECK(a.done.size() == 1);
    REQUIRE(a.effects.size() == 2);
    CHECK(a.effect_spans.size() == 2);
    const auto& block = a.effects[0];
    REQUIRE(block.size() == 5);
    CHECK(block[0].kind == Effect::Kind::assign);
    CHECK(block[1].kind == Effect::Kind::add);
    CHECK(block[1].target.has_parens);
    CHECK(block[1].target.args[0].name.text == "b");
    CHECK(block[2].kind == Effect::Kind::subtract);
    CHECK(block[3].kind == Effect::Kind::if_else);
    CHECK(block[3].has_else);
    CHECK(block[3].then_effects.size() == 1);
    CHECK(block[3].else_effects.size() == 1);
    CHECK(block[4].kind == Effect::Kind::forall);
    CHECK(block[4].variable.text == "t");
    CHECK(block[4].variable_type.text == "box");
    REQUIRE(a.effects[1].size() == 1);
    CHECK(a.effects[1][0].value.kind == Expr::Kind::self);
    REQUIRE(a.cost.size() == 2);  // the checker reports the second one
    CHECK(a.cost[0].value == 4);
}

TEST_CASE("tasks, methods and triggers", "[ast]") {
    const Module m = parse_clean(
        "task get_pasta(p: place) by human {\n"
        "  done pasta_at == self;\n"
        "  method here when at(self) == pasta_at { grab_pasta(); }\n"
        "  method walk { move(pasta_at); grab_pasta(); }\n"
        "  method nothing { }\n"
        "}\n"
        "trigger notice by human when stove == on and not salt { add_salt(); }\n");
    REQUIRE(m.decls.size() == 2);
    const auto& t = std::get<TaskDecl>(m.decls[0].body);
    CHECK(t.name.text == "get_pasta");
    CHECK(t.done.size() == 1);
    REQUIRE(t.methods.size() == 3);
    CHECK(t.methods[0].guard);
    CHECK_FALSE(t.methods[1].guard);
    REQUIRE(t.methods[1].body.size() == 2);
    CHECK(t.methods[1].body[0].name.text == "move");
    CHECK(t.methods[1].body[0].args.size() == 1);
    CHECK(t.methods[1].body[1].args.empty());
    CHECK(t.methods[2].body.empty());
    const auto& tr = std::get<TriggerDecl>(m.decls[1].body);
    CHECK(tr.agent.text == "human");
    CHECK(tr.condition.binary_op == BinaryOp::logical_and);
    REQUIRE(tr.body.size() == 1);
}

TEST_CASE("communication, costs and extern functions", "[ast]") {
    const Module m = parse_clean(
        "communicate robot -> human { cost 2; about stove, salt; }\n"
        "communicate human -> robot;\n"
        "cost wait(human) 3;\n"
        "cost idle(robot) 0;\n"
        "extern function dist(a: place, b: place) : int;\n"
        "cost delay(robot) 4;\n");
    REQUIRE(m.decls.size() == 6);
    const auto& c = std::get<CommunicateDecl>(m.decls[0].body);
    CHECK(c.from.text == "robot");
    CHECK(c.to.text == "human");
    REQUIRE(c.cost.size() == 1);
    CHECK(c.cost[0].value == 2);
    CHECK(c.has_about);
    CHECK(c.about.size() == 2);
    const auto& plain = std::get<CommunicateDecl>(m.decls[1].body);
    CHECK(plain.cost.empty());
    CHECK_FALSE(plain.has_about);
    const auto& wait = std::get<CostDecl>(m.decls[2].body);
    CHECK(wait.kind == CostDecl::Kind::wait);
    CHECK(wait.agent.text == "human");
    CHECK(wait.value.value == 3);
    CHECK(std::get<CostDecl>(m.decls[3].body).kind == CostDecl::Kind::idle);
    const auto& delay = std::get<CostDecl>(m.decls[5].body);
    CHECK(delay.kind == CostDecl::Kind::delay);
    CHECK(delay.agent.text == "robot");
    CHECK(delay.value.value == 4);
    const auto& f = std::get<ExternDecl>(m.decls[4].body);
    CHECK(f.params.size() == 2);
    CHECK(f.result.alternatives[0].text == "int");
}

TEST_CASE("problems keep every clause", "[ast]") {
    const Module m = parse_clean(
        "problem b {\n"
        "  init { at(robot) = kitchen; pasta_at = room; }\n"
        "  belief human { pasta_at = kitchen; }\n"
        "  agenda robot { cook(); }\n"
        "  agenda human { cook(); wash(plate, 2); }\n"
        "  first human;\n"
        "}\n");
    const auto& p = only<ProblemDecl>(m);
    REQUIRE(p.inits.size() == 1);
    REQUIRE(p.inits[0].assignments.size() == 2);
    CHECK(p.inits[0].assignments[0].target.attribute.text == "at");
    CHECK(p.inits[0].assignments[0].value.name.text == "kitchen");
    REQUIRE(p.beliefs.size() == 1);
    CHECK(p.beliefs[0].agent.text == "human");
    REQUIRE(p.agendas.size() == 2);
    CHECK(p.agendas[1].subtasks.size() == 2);
    CHECK(p.agendas[1].subtasks[1].args[1].int_value == 2);
    REQUIRE(p.firsts.size() == 1);
    CHECK(p.firsts[0].agent.text == "human");
}

TEST_CASE("sweeps and their normalised headers", "[ast]") {
    const Module m = parse_clean(
        "sweep table of base {\n"
        "  vary at( robot ) : kitchen, room;\n"
        "  vary pasta_at : kitchen, room;\n"
        "  vary belief human pasta_at : kitchen, room;\n"
        "  vary balls(box1, b2) : 0, 1;\n"
        "  vary first : robot, human;\n"
        "}\n");
    const auto& s = only<SweepDecl>(m);
    CHECK(s.base.text == "base");
    REQUIRE(s.dimensions.size() == 5);
    CHECK(s.dimensions[0].header == "at(robot)");
    CHECK(s.dimensions[0].kind == Vary::Kind::truth);
    CHECK(s.dimensions[0].values.size() == 2);
    CHECK(s.dimensions[1].header == "pasta_at");
    CHECK(s.dimensions[2].header == "belief human pasta_at");
    CHECK(s.dimensions[2].kind == Vary::Kind::belief);
    CHECK(s.dimensions[2].agent.text == "human");
    CHECK(s.dimensions[3].header == "balls(box1,b2)");
    CHECK(s.dimensions[4].header == "first");
    CHECK(s.dimensions[4].kind == Vary::Kind::first);
    CHECK(s.dimensions[4].agents.size() == 2);
}

TEST_CASE("precedence: or < and < comparisons < + - < * < unary", "[ast]") {
    SECTION("or binds loosest") {
        const Expr e = pre_of("a or b and c");
        REQUIRE(e.kind == Expr::Kind::binary);
        CHECK(e.binary_op == BinaryOp::logical_or);
        CHECK(e.args[1].binary_op == BinaryOp::logical_and);
    }
    SECTION("comparisons bind tighter than and") {
        const Expr e = pre_of("x == 1 and y != 2");
        CHECK(e.binary_op == BinaryOp::logical_and);
        CHECK(e.args[0].binary_op == BinaryOp::eq);
        CHECK(e.args[1].binary_op == BinaryOp::ne);
    }
    SECTION("additions bind tighter than comparisons, products tighter than additions") {
        const Expr e = pre_of("a + b * c <= d - e");
        CHECK(e.binary_op == BinaryOp::le);
        CHECK(e.args[0].binary_op == BinaryOp::add);
        CHECK(e.args[0].args[1].binary_op == BinaryOp::mul);
        CHECK(e.args[1].binary_op == BinaryOp::sub);
    }
    SECTION("an `and` or `or` chain is one flat node with its operands in order") {
        const Expr e = pre_of("a and b and not c and d");
        CHECK(e.binary_op == BinaryOp::logical_and);
        REQUIRE(e.args.size() == 4);
        CHECK(e.args[0].name.text == "a");
        CHECK(e.args[2].kind == Expr::Kind::unary);
        CHECK(e.args[3].name.text == "d");
        const Expr grouped = pre_of("(a or b) or c");
        REQUIRE(grouped.args.size() == 2);
        CHECK(grouped.args[0].parenthesised);
        CHECK(grouped.args[0].args.size() == 2);
    }
    SECTION("binary operators associate to the left") {
        const Expr e = pre_of("a - b - c");
        CHECK(e.binary_op == BinaryOp::sub);
        CHECK(e.args[0].binary_op == BinaryOp::sub);
        CHECK(e.args[1].name.text == "c");
    }
    SECTION("unary operators bind tightest") {
        const Expr e = pre_of("not a and b");
        CHECK(e.binary_op == BinaryOp::logical_and);
        CHECK(e.args[0].kind == Expr::Kind::unary);
        CHECK(e.args[0].unary_op == UnaryOp::logical_not);
        const Expr n = pre_of("-a * b");
        CHECK(n.binary_op == BinaryOp::mul);
        CHECK(n.args[0].unary_op == UnaryOp::negate);
    }
    SECTION("parentheses group and are remembered") {
        const Expr e = pre_of("(a or b) and c");
        CHECK(e.binary_op == BinaryOp::logical_and);
        CHECK(e.args[0].binary_op == BinaryOp::logical_or);
        CHECK(e.args[0].parenthesised);
    }
    SECTION("a minus sign before digits is part of the literal") {
        const Expr e = pre_of("x == -9223372036854775808");
        CHECK(e.args[1].kind == Expr::Kind::integer);
        CHECK(e.args[1].int_value == std::numeric_limits<std::int64_t>::min());
        CHECK(pre_of("x-1").binary_op == BinaryOp::sub);
    }
    SECTION("quantifiers and calls") {
        const Expr e = pre_of("exists b : box (balls(b) > 0) and f(1, x)");
        CHECK(e.args[0].kind == Expr::Kind::exists);
        CHECK(e.args[0].name.text == "b");
        CHECK(e.args[0].type_name.text == "box");
        CHECK(e.args[0].args[0].binary_op == BinaryOp::gt);
        CHECK(e.args[1].kind == Expr::Kind::call);
        CHECK(e.args[1].args.size() == 2);
        CHECK(pre_of("forall b : box (x)").kind == Expr::Kind::forall);
    }
}

TEST_CASE("spans are byte offsets of the source", "[ast][spans]") {
    const std::string text = "domain d;\n  action move(p: place) by robot {\n  done at(self) == p;\n}\n";
    const Module m = parse_clean(text);
    REQUIRE(m.decls.size() == 2);
    CHECK(spanned(text, m.decls[0].span) == "domain d;");
    CHECK(spanned(text, m.decls[0].keyword_span) == "domain");
    const Decl& action = m.decls[1];
    CHECK(spanned(text, action.keyword_span) == "action");
    CHECK(spanned(text, action.span).substr(0, 11) == "action move");
    CHECK(spanned(text, action.span).back() == '}');
    const auto& a = std::get<ActionDecl>(action.body);
    CHECK(spanned(text, a.name.span) == "move");
    CHECK(spanned(text, a.params[0].span) == "p: place");
    CHECK(spanned(text, a.params[0].type.span) == "place");
    CHECK(spanned(text, a.agents[0].span) == "robot");
    const Expr& done = a.done[0];
    CHECK(spanned(text, done.span) == "at(self) == p");
    CHECK(spanned(text, done.args[0].span) == "at(self)");
    CHECK(spanned(text, done.args[0].args[0].span) == "self");
    CHECK(spanned(text, done.args[1].span) == "p");
}

TEST_CASE("spans of statements", "[ast][spans]") {
    const std::string text =
        "action a() by r { effect { x(b) += 1; } }\n"
        "task t() by r { method m when ok { a(1); } }\n"
        "problem p { init { y = 2; } first r; }\n"
        "sweep s of p { vary y : 1, 2; }\n";
    const Module m = parse_clean(text);
    const auto& a = std::get<ActionDecl>(m.decls[0].body);
    CHECK(spanned(text, a.effect_spans[0]) == "effect { x(b) += 1; }");
    CHECK(spanned(text, a.effects[0][0].span) == "x(b) += 1;");
    CHECK(spanned(text, a.effects[0][0].target.span) == "x(b)");
    const auto& t = std::get<TaskDecl>(m.decls[1].body);
    CHECK(spanned(text, t.methods[0].span) == "method m when ok { a(1); }");
    CHECK(spanned(text, t.methods[0].body[0].span) == "a(1);");
    const auto& p = std::get<ProblemDecl>(m.decls[2].body);
    CHECK(spanned(text, p.inits[0].span) == "init { y = 2; }");
    CHECK(spanned(text, p.inits[0].assignments[0].span) == "y = 2;");
    CHECK(spanned(text, p.firsts[0].span) == "first r;");
    const auto& s = std::get<SweepDecl>(m.decls[3].body);
    CHECK(spanned(text, s.dimensions[0].span) == "vary y : 1, 2;");
}

TEST_CASE("doc comments attach to the declaration directly below", "[ast][doc]") {
    const std::string text =
        "/// The domain.\n"
        "domain d;\n"
        "\n"
        "/// Not attached: a blank line follows.\n"
        "\n"
        "place a;\n"
        "// an ordinary comment\n"
        "type t;\n"
        "///First line.\n"
        "///   Indented second line.\n"
        "task go() by r {\n"
        "  /// The only method.\n"
        "  method m { }\n"
        "  method n { }\n"
        "}\n"
        "//// four slashes are an ordinary comment\n"
        "agent r controllable;\r\n"
        "/// With CRLF.\r\n"
        "agent h uncontrollable;\r\n";
    const Module m = parse_clean(text);
    REQUIRE(m.decls.size() == 6);
    CHECK(m.decls[0].doc == "The domain.");
    CHECK(m.decls[1].doc.empty());
    CHECK(m.decls[2].doc.empty());
    CHECK(m.decls[3].doc == "First line.\n  Indented second line.");
    const auto& t = std::get<TaskDecl>(m.decls[3].body);
    CHECK(t.methods[0].doc == "The only method.");
    CHECK(t.methods[1].doc.empty());
    CHECK(m.decls[4].doc.empty());
    CHECK(m.decls[5].doc == "With CRLF.");
}

TEST_CASE("the reference domains parse without syntax errors", "[ast]") {
    for (const char* name : {"cooking.hatp", "box.hatp"}) {
        INFO(name);
        const std::string text = read_file(std::string(HATP_SOURCE_DIR) + "/examples/" + name);
        REQUIRE_FALSE(text.empty());
        const Module m = parse_clean(text);
        CHECK(m.decls.size() > 10);
    }
}

TEST_CASE("the AST dump shows every declaration with its position", "[ast][dump]") {
    const std::string text =
        "/// Doc.\n"
        "domain d;\n"
        "attribute at(a: agent) : place observable position;\n"
        "action move(p: place) by r { pre (a or b) and c * (d + e) == 1; effect at(self) = p; }\n"
        "sweep s of base { vary belief h at(h) : k, r; }\n";
    std::vector<Diagnostic> diagnostics;
    const std::string out = hatp::dump_ast(text, diagnostics);
    CHECK(diagnostics.empty());
    CHECK(out ==
          "module\n"
          "  /// Doc.\n"
          "  domain d @2:1\n"
          "  attribute at(a: agent) : place observable position @3:1\n"
          "  action move(p: place) by r @4:1\n"
          "    pre (a or b) and c * (d + e) == 1\n"
          "    effect\n"
          "      at(self) = p\n"
          "  sweep s of base @5:1\n"
          "    vary belief h at(h) : k, r\n");
}

TEST_CASE("the dump adds the parentheses the tree needs", "[ast][dump]") {
    // `a - (b - c)` written without parentheses cannot be produced by the parser, so build it.
    Expr b, c, inner, a, outer;
    b.kind = c.kind = a.kind = Expr::Kind::name;
    a.name.text = "a";
    b.name.text = "b";
    c.name.text = "c";
    inner.kind = outer.kind = Expr::Kind::binary;
    inner.binary_op = outer.binary_op = BinaryOp::sub;
    inner.args = {b, c};
    outer.args = {a, inner};
    Module m;
    ActionDecl action;
    action.name.text = "x";
    action.pre.push_back(outer);
    m.decls.push_back({action, {}, {}, {}});
    CHECK(dump(m, "").find("pre a - (b - c)") != std::string::npos);
}
