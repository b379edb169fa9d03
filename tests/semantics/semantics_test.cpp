// Unit tests of the checker and the IR it builds: diagnostics carry the right code and position,
// the IR numbers instances and compiles expressions as documented, and the examples check clean.
#include "api/domain_impl.hpp"  // white-box: the IR behind a loaded Domain
#include "semantics/check.hpp"
#include "semantics/ir.hpp"

#include <hatp/hatp.hpp>

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

const char* prelude = R"(domain d;
place kitchen, room;
agent robot controllable;
agent human uncontrollable;
attribute at(a: agent) : place observable position;
)";

std::string read(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

const hatp::ir::Domain& ir_of(const hatp::LoadResult& r) { return *hatp::impl_of(*r.domain).ir; }

} // namespace

TEST_CASE("a diagnostic names its code and points at the offending token", "[semantics]") {
    std::string text = std::string(prelude) + "attribute salt_in_pot : bool inferable at kitchen = false;\n"
                                             "action add_salt() by robot { effect salt_in_po = true; }\n";
    auto r = hatp::load_string(text);
    REQUIRE(r.has_errors());
    REQUIRE(r.diagnostics.size() >= 1);
    const auto& d = r.diagnostics.front();
    CHECK(d.code == "E0206");
    auto lc = hatp::line_column(text, d.span.begin);
    CHECK(lc.line == 7);
    CHECK(lc.column == 37);
    REQUIRE(!d.notes.empty());
    CHECK(d.notes[0].message == "did you mean `salt_in_pot`?");
}

TEST_CASE("a duplicate declaration has a note at the first one", "[semantics]") {
    std::string text = std::string(prelude) + "place garden;\nplace garden;\nproblem p { init { at(robot) = kitchen; at(human) = room; } }\n";
    auto r = hatp::load_string(text);
    REQUIRE(r.diagnostics.size() == 1);
    CHECK(r.diagnostics[0].code == "E0205");
    REQUIRE(r.diagnostics[0].notes.size() == 1);
    REQUIRE(r.diagnostics[0].notes[0].span.has_value());
    CHECK(hatp::line_column(text, r.diagnostics[0].notes[0].span->begin).line == 6);
}

TEST_CASE("instances are numbered by attribute, first parameter most significant", "[semantics][ir]") {
    std::string text = std::string(prelude) + R"(type box;
object b1, b2, b3 : box;
attribute stack(x: box, y: box) : bool hidden = false;
attribute count : int hidden = 0;
problem p { init { at(robot) = kitchen; at(human) = room; stack(b2, b3) = true; } }
)";
    auto r = hatp::load_string(text);
    INFO(hatp::render_diagnostics(r.diagnostics, "t", r.text, hatp::DiagnosticStyle::gnu));
    REQUIRE(r.domain);
    const auto& ir = ir_of(r);
    REQUIRE(ir.instances.size() == 2 + 9 + 1);
    CHECK(ir.instances[0].text == "at(robot)");
    CHECK(ir.instances[1].text == "at(human)");
    CHECK(ir.instances[2].text == "stack(b1,b1)");
    CHECK(ir.instances[3].text == "stack(b1,b2)");
    CHECK(ir.instances[7].text == "stack(b2,b3)");
    CHECK(ir.instances[11].text == "count");
    const auto& truth = ir.problems[0].truth;
    CHECK(truth[7] == 1);
    CHECK(truth[3] == 0);
    CHECK(ir.position_instance[hatp::ir::robot] == 0);
    CHECK(ir.position_instance[hatp::ir::human] == 1);
}

TEST_CASE("actions and tasks are grounded per agent", "[semantics][ir]") {
    std::string text = std::string(prelude) + R"(action move(p: place) by robot, human { done at(self) == p; effect at(self) = p; }
task go() by robot, human { method m { move(kitchen); } }
problem p { init { at(robot) = kitchen; at(human) = room; } agenda robot { go(); } agenda human { go(); } first human; }
)";
    auto r = hatp::load_string(text);
    REQUIRE(r.domain);
    const auto& ir = ir_of(r);
    REQUIRE(ir.actions.size() == 2);
    CHECK(ir.actions[0].agent == hatp::ir::robot);
    CHECK(ir.actions[1].agent == hatp::ir::human);
    REQUIRE(ir.tasks.size() == 2);
    CHECK(ir.tasks[0].methods[0].body[0].target == 0);
    CHECK(ir.tasks[1].methods[0].body[0].target == 1);
    CHECK(ir.problems[0].first == hatp::ir::human);
    REQUIRE(ir.problems[0].agenda[hatp::ir::human].size() == 1);
    CHECK(ir.problems[0].agenda[hatp::ir::human][0].target == 1);
}

TEST_CASE("attribute reads with constant arguments read a fixed slot", "[semantics][ir]") {
    std::string text = std::string(prelude) + R"(action wait_here() by robot { pre at(robot) == kitchen and at(self) == kitchen; }
task t() by robot { method m { wait_here(); } }
problem p { init { at(robot) = kitchen; at(human) = room; } agenda robot { t(); } }
)";
    auto r = hatp::load_string(text);
    REQUIRE(r.domain);
    const auto& ir = ir_of(r);
    const auto& pre = ir.exprs[static_cast<std::size_t>(ir.actions[0].pre)];
    REQUIRE(pre.op == hatp::ir::Expr::Op::logical_and);
    const auto& left = ir.exprs[static_cast<std::size_t>(ir.expr_children[static_cast<std::size_t>(pre.first_child)])];
    const auto& right = ir.exprs[static_cast<std::size_t>(ir.expr_children[static_cast<std::size_t>(pre.first_child + 1)])];
    const auto& at_robot = ir.exprs[static_cast<std::size_t>(ir.expr_children[static_cast<std::size_t>(left.first_child)])];
    const auto& at_self = ir.exprs[static_cast<std::size_t>(ir.expr_children[static_cast<std::size_t>(right.first_child)])];
    CHECK(at_robot.op == hatp::ir::Expr::Op::read);
    CHECK(at_robot.value == 0);
    CHECK(at_self.op == hatp::ir::Expr::Op::read_indexed);
}

TEST_CASE("constant expressions are folded and overflow is an error", "[semantics]") {
    std::string text = std::string(prelude) + R"(attribute n : int hidden = 2 * 3 + 1;
attribute m : int hidden = 9223372036854775807 * 2;
problem p { init { at(robot) = kitchen; at(human) = room; } }
)";
    auto r = hatp::load_string(text);
    bool overflow = false;
    for (auto& d : r.diagnostics) overflow |= d.code == "E0310";
    CHECK(overflow);
}

TEST_CASE("a problem's missing instances are all named", "[semantics]") {
    std::string text = std::string(prelude) + R"(attribute lit(p: place) : bool observable at p;
action light(p: place) by robot { effect lit(p) = true; }
task t() by robot { method m { light(kitchen); } }
problem p { init { at(robot) = kitchen; lit(room) = true; } agenda robot { t(); } }
)";
    auto r = hatp::load_string(text);
    REQUIRE(r.diagnostics.size() == 1);
    CHECK(r.diagnostics[0].code == "E0501");
    CHECK(r.diagnostics[0].message.find("`at(human)`") != std::string::npos);
    CHECK(r.diagnostics[0].message.find("`lit(kitchen)`") != std::string::npos);
    CHECK(r.diagnostics[0].message.find("`lit(room)`") == std::string::npos);
    CHECK(text.compare(r.diagnostics[0].span.begin, 4, "init") == 0);  // where the values go
}

TEST_CASE("sweeps record their dimensions in order", "[semantics][ir]") {
    std::string text = std::string(prelude) + R"(enum fire { off, on };
attribute stove : fire observable at kitchen = off;
action ignite() by robot { effect stove = on; }
task t() by robot { method m { ignite(); } }
problem base { init { at(robot) = kitchen; at(human) = room; } agenda robot { t(); } }
sweep s of base { vary at(robot) : kitchen, room; vary belief human stove : on, off; vary first : human, robot; }
)";
    auto r = hatp::load_string(text);
    INFO(hatp::render_diagnostics(r.diagnostics, "t", r.text, hatp::DiagnosticStyle::gnu));
    REQUIRE(r.domain);
    const auto& sweep = ir_of(r).sweeps.at(0);
    REQUIRE(sweep.dimensions.size() == 3);
    CHECK(sweep.problem_count() == 8);
    CHECK(sweep.dimensions[0].header == "at(robot)");
    CHECK(sweep.dimensions[1].header == "belief human stove");
    CHECK(sweep.dimensions[1].kind == hatp::ir::Dimension::Kind::belief);
    CHECK(sweep.dimensions[1].value_texts == std::vector<std::string>{"on", "off"});
    CHECK(sweep.dimensions[2].values == std::vector<hatp::ir::Value>{hatp::ir::human, hatp::ir::robot});
}

TEST_CASE("every example checks clean", "[semantics][examples]") {
    for (const auto& entry : std::filesystem::directory_iterator(HATP_SOURCE_DIR "/examples")) {
        if (entry.path().extension() != ".hatp") continue;
        auto r = hatp::load_file(entry.path().string());
        INFO(entry.path().string() << "\n" << hatp::render_diagnostics(r.diagnostics, entry.path().string(), r.text, hatp::DiagnosticStyle::gnu));
        CHECK(r.diagnostics.empty());
        CHECK(r.domain);
    }
}

TEST_CASE("the IR dump of a small domain matches its golden file", "[semantics][ir][golden]") {
    const std::string dir = HATP_SOURCE_DIR "/tests/semantics/golden/";
    auto r = hatp::load_file(dir + "small.hatp");
    INFO(hatp::render_diagnostics(r.diagnostics, "small.hatp", r.text, hatp::DiagnosticStyle::gnu));
    REQUIRE(r.domain);
    std::string dump = r.domain->dump_ir();
    if (std::getenv("HATP_UPDATE_GOLDEN")) {
        std::ofstream(dir + "small.ir", std::ios::binary) << dump;
    }
    CHECK(dump == read(dir + "small.ir"));
}

TEST_CASE("`cost delay(robot) N` sets the DELAY step's cost, default 0", "[semantics][ir]") {
    const std::string problem = "problem p { init { at(robot) = kitchen; at(human) = room; } }\n";
    auto plain = hatp::load_string(std::string(prelude) + problem);
    REQUIRE(plain.domain);
    CHECK(ir_of(plain).delay_cost == 0);
    CHECK(plain.domain->dump_ir().find("delay") == std::string::npos);  // dumps without it are as before

    auto set = hatp::load_string(std::string(prelude) + "cost delay(robot) 5;\n" + problem);
    INFO(hatp::render_diagnostics(set.diagnostics, "t", set.text, hatp::DiagnosticStyle::gnu));
    REQUIRE(set.domain);
    CHECK(ir_of(set).delay_cost == 5);
    CHECK(ir_of(set).wait_cost[hatp::ir::human] == 2);  // the other costs keep their defaults
    CHECK(set.domain->dump_ir().find("; delay robot 5\n") != std::string::npos);

    auto human = hatp::load_string(std::string(prelude) + "cost delay(human) 5;\n" + problem);
    REQUIRE(human.diagnostics.size() == 1);
    CHECK(human.diagnostics[0].code == "E0412");
    CHECK(human.diagnostics[0].message == "`cost delay` is for the controllable agent: `human` is uncontrollable and never delays");
    CHECK(human.diagnostics[0].span.begin == human.text.find("human) 5"));
}
