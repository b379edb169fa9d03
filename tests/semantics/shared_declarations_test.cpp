// Declarations shared by both agents (`by robot, human`) are checked once and lowered per agent:
// each mistake is reported once, a call that only one agent cannot make is reported for that
// agent whichever comes first, the parameters have one symbol each, and the second agent's IR
// is a faithful copy of the first's (same shape, its own nodes).
#include "api/domain_impl.hpp"  // white-box: the IR behind a loaded Domain
#include "semantics/ir.hpp"

#include <hatp/hatp.hpp>

#include <catch2/catch.hpp>

#include <string>

namespace {

const std::string prelude = R"(domain d;
place kitchen, room;
agent robot controllable;
agent human uncontrollable;
attribute at(a: agent) : place observable position;
)";
const std::string problem = "problem p { init { at(robot) = kitchen; at(human) = room; } }\n";

std::size_t count_code(const std::vector<hatp::Diagnostic>& diagnostics, const std::string& code) {
    std::size_t n = 0;
    for (const auto& d : diagnostics) n += d.code == code;
    return n;
}

const hatp::ir::Domain& ir_of(const hatp::LoadResult& r) { return *hatp::impl_of(*r.domain).ir; }

// The expression tree at `id`, as text of ops and values (ids left out).
std::string shape(const hatp::ir::Domain& ir, hatp::ir::ExprId id) {
    if (id == hatp::ir::no_expr) return "-";
    const auto& e = ir.exprs[static_cast<std::size_t>(id)];
    std::string s = "(" + std::to_string(static_cast<int>(e.op)) + ":" + std::to_string(e.value) + ":" + std::to_string(e.slot);
    if (e.op == hatp::ir::Expr::Op::exists || e.op == hatp::ir::Expr::Op::forall)
        s += ":" + std::to_string(ir.domains[static_cast<std::size_t>(e.quantifier_domain)].size());
    for (std::int32_t k = 0; k < e.child_count; ++k)
        s += " " + shape(ir, ir.expr_children[static_cast<std::size_t>(e.first_child + k)]);
    return s + ")";
}

} // namespace

TEST_CASE("a call the second agent of a shared task cannot make is reported, for that agent", "[semantics][shared]") {
    for (const std::string agents : {"robot, human", "human, robot"}) {
        const std::string text = prelude + "action go(x: place) by robot { effect at(self) = x; }\n"
                                           "task t(x: place) by " + agents + " { method m { go(x); } }\n" + problem;
        INFO(agents);
        const auto r = hatp::load_string(text);
        REQUIRE(r.has_errors());
        REQUIRE(count_code(r.diagnostics, "E0403") == 1);
        for (const auto& d : r.diagnostics)
            if (d.code == "E0403") CHECK(d.message == "agent `human` has no action or task `go`");
    }
}

TEST_CASE("a mistake in a shared declaration is reported once", "[semantics][shared]") {
    const std::string text = prelude + "attribute full : bool hidden = false;\n"
                                       "action fill(x: place) by robot, human { pre fulll and at(self) == x; effect full = 3; }\n"
                                       "task t(x: place) by robot, human { method m when x == 1 { fill(x, x); } }\n" + problem;
    const auto r = hatp::load_string(text);
    CHECK(count_code(r.diagnostics, "E0201") == 1);  // `fulll`
    CHECK(count_code(r.diagnostics, "E0301") == 1);  // `full = 3`
    CHECK(count_code(r.diagnostics, "E0303") == 1);  // `x == 1`
    CHECK(count_code(r.diagnostics, "E0302") == 1);  // `fill(x, x)`
    CHECK(r.diagnostics.size() == 4);
}

TEST_CASE("a shared call whose target has other parameters for the second agent is checked against both", "[semantics][shared]") {
    const std::string text = prelude + "task u(x: place) by robot { method m { } }\n"
                                       "task u(x: agent) by human { method m { } }\n"
                                       "task t() by robot, human { method m { u(kitchen); } }\n" + problem;
    const auto r = hatp::load_string(text);
    REQUIRE(count_code(r.diagnostics, "E0301") == 1);
    for (const auto& d : r.diagnostics)
        if (d.code == "E0301") CHECK(d.message == "argument 1 of `u` must be `agent`, found `place`");
}

TEST_CASE("a shared call whose target takes other arguments for the second agent names that agent", "[semantics][shared]") {
    const std::string text = prelude + "task u(x: place) by robot { method m { } }\n"
                                       "task u(x: place, y: place) by human { method m { } }\n"
                                       "task t() by robot, human { method m { u(kitchen); } }\n" + problem;
    const auto r = hatp::load_string(text);
    REQUIRE(count_code(r.diagnostics, "E0302") == 1);
    for (const auto& d : r.diagnostics)
        if (d.code == "E0302") CHECK(d.message == "`u` of agent `human` takes 2 arguments, 1 given");
}

TEST_CASE("a shared declaration's parameters have one symbol, which every use refers to", "[semantics][shared]") {
    const std::string text = prelude + "action move(p: place) by robot, human { pre at(self) != p; effect at(self) = p; }\n"
                                       "task go(q: place) by robot, human { method m when q != kitchen { move(q); } }\n"
                                       "problem p { init { at(robot) = kitchen; at(human) = room; } agenda robot { go(room); } }\n";
    const hatp::Analysis analysis = hatp::analyze(text);
    REQUIRE(analysis.diagnostics.empty());
    for (const std::string name : {"p", "q"}) {
        INFO(name);
        std::size_t symbols = 0;
        std::uint32_t index = 0;
        for (std::uint32_t s = 0; s < analysis.symbols.size(); ++s)
            if (analysis.symbols[s].kind == "parameter" && analysis.symbols[s].name == name) ++symbols, index = s;
        REQUIRE(symbols == 1);
        std::size_t uses = 0;
        for (const auto& ref : analysis.references) uses += ref.symbol == index;
        CHECK(uses == 2);
    }
}

TEST_CASE("the second agent's copy of a shared declaration has the same shape and its own nodes", "[semantics][shared][ir]") {
    const std::string text = prelude + R"(type box;
object b1, b2 : box;
attribute full(b: box) : bool hidden = false;
attribute count : int hidden = 0;
action fill(b: box) by robot, human {
  pre not full(b) and exists c: box (c != b and not full(c));
  effect { full(b) = true; forall c: box { if (full(c)) { count += 1; } else { count -= 1; } } }
  cost count + 1;
}
task prepare(b: box) by robot, human {
  done full(b);
  method one when forall c: box (c == b or full(c)) { fill(b); }
  method other { fill(b2); prepare(b); }
}
)" + problem;
    const auto r = hatp::load_string(text);
    INFO(hatp::render_diagnostics(r.diagnostics, "t", r.text, hatp::DiagnosticStyle::gnu));
    REQUIRE(r.domain);
    const auto& ir = ir_of(r);
    REQUIRE(ir.actions.size() == 2);
    const auto& robot = ir.actions[0];
    const auto& human = ir.actions[1];
    CHECK(robot.agent == hatp::ir::robot);
    CHECK(human.agent == hatp::ir::human);
    CHECK(human.pre != robot.pre);
    CHECK(shape(ir, human.pre) == shape(ir, robot.pre));
    CHECK(shape(ir, human.cost_expr) == shape(ir, robot.cost_expr));
    REQUIRE(human.effects.size() == robot.effects.size());
    for (std::size_t k = 0; k < robot.effects.size(); ++k) CHECK(human.effects[k] != robot.effects[k]);
    REQUIRE(ir.tasks.size() == 2);
    for (std::size_t m = 0; m < 2; ++m) {
        const auto& rm = ir.tasks[0].methods[m];
        const auto& hm = ir.tasks[1].methods[m];
        CHECK(shape(ir, hm.guard) == shape(ir, rm.guard));
        REQUIRE(hm.body.size() == rm.body.size());
        for (std::size_t k = 0; k < rm.body.size(); ++k) {
            CHECK(hm.body[k].is_action == rm.body[k].is_action);
            REQUIRE(hm.body[k].args.size() == rm.body[k].args.size());
            for (std::size_t a = 0; a < rm.body[k].args.size(); ++a) {
                CHECK(hm.body[k].args[a] != rm.body[k].args[a]);
                CHECK(shape(ir, hm.body[k].args[a]) == shape(ir, rm.body[k].args[a]));
            }
        }
    }
    // Each agent's calls go to its own action and task.
    CHECK(ir.tasks[0].methods[0].body[0].target == 0);
    CHECK(ir.tasks[1].methods[0].body[0].target == 1);
    CHECK(ir.tasks[0].methods[1].body[1].target == 0);
    CHECK(ir.tasks[1].methods[1].body[1].target == 1);
    CHECK(shape(ir, ir.tasks[1].done) == shape(ir, ir.tasks[0].done));
}
