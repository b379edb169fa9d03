// The reproducers of the reliability issue, through the real program: each ends with its
// diagnostic and a documented exit code (docs/exit-codes.md), never with exit 70 or a signal.
#include "run_program.hpp"

#include <catch2/catch.hpp>

#include <string>

using hatp_test::run_hatp;
using hatp_test::TempDir;

namespace {

const std::string header =
    "domain d;\nplace kitchen, room;\nagent robot controllable;\nagent human uncontrollable;\n"
    "attribute at(a: agent) : place observable position;\n";

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

TEST_CASE("check: 16 parameters over 16 constants is E0305, not bad_alloc") {
    TempDir dir;
    std::string text = header + "type k;\nobject ";
    for (int c = 0; c < 16; ++c) text += (c ? ", c" : "c") + std::to_string(c);
    text += " : k;\nattribute huge(";
    for (int p = 0; p < 16; ++p) text += (p ? ", p" : "p") + std::to_string(p) + ": k";
    text += ") : bool hidden;\naction probe() by robot { pre huge(";
    for (int p = 0; p < 16; ++p) text += p ? ", c0" : "c0";
    text += "); }\nproblem p { init { at(robot) = kitchen; at(human) = room; } agenda robot { probe(); } }\n";
    const auto r = run_hatp({"check", dir.write("huge.hatp", text)});
    CHECK(r.exit_code == 1);
    CHECK(contains(r.err, "[E0305]"));
    CHECK_FALSE(contains(r.err, "internal error"));
}

TEST_CASE("plan: nine nested quantifiers over 10 places is E0603 before any planning") {
    TempDir dir;
    std::string nest = "at(robot) == v8";
    for (int v = 8; v >= 0; --v) nest = "exists v" + std::to_string(v) + ": place (" + nest + ")";
    const std::string text = "domain d;\nplace p0, p1, p2, p3, p4, p5, p6, p7, p8, p9;\nagent robot controllable;\n"
                             "agent human uncontrollable;\nattribute at(a: agent) : place observable position;\n"
                             "action search() by robot { pre " + nest + "; }\n"
                             "problem p { init { at(robot) = p0; at(human) = p1; } agenda robot { search(); } }\n";
    const auto r = run_hatp({"plan", dir.write("nested.hatp", text), "--timeout", "1", "--max-nodes", "100"});
    CHECK(r.exit_code == 1);
    CHECK(contains(r.err, "[E0603]"));
}

TEST_CASE("plan: a precondition of 10^6 evaluations stops at --max-nodes, exit 4") {
    TempDir dir;
    std::string nest = "lit(v5) and v0 == v1";
    for (int v = 5; v >= 0; --v) nest = "exists v" + std::to_string(v) + ": place (" + nest + ")";
    const std::string text = "domain d;\nplace p0, p1, p2, p3, p4, p5, p6, p7, p8, p9;\nagent robot controllable;\n"
                             "agent human uncontrollable;\nattribute at(a: agent) : place observable position;\n"
                             "attribute lit(p: place) : bool hidden = false;\n"
                             "action search() by robot { pre not " + nest + "; }\n"
                             "problem p { init { at(robot) = p0; at(human) = p1; } agenda robot { search(); } }\n";
    const auto r = run_hatp({"plan", dir.write("heavy.hatp", text), "--max-nodes", "2"});
    CHECK(r.exit_code == 4);
    CHECK(contains(r.err, "node limit of 2 reached"));
}

TEST_CASE("sweep: 16 two-parameter attributes over 1,000 objects is E0601, nothing built") {
    TempDir dir;
    std::string text = header + "type thing;\nobject ";
    for (int o = 0; o < 1000; ++o) text += (o ? ", o" : "o") + std::to_string(o);
    text += " : thing;\n";
    for (int a = 0; a < 16; ++a) text += "attribute r" + std::to_string(a) + "(x: thing, y: thing) : bool hidden = false;\n";
    text += "problem p { init { at(robot) = kitchen; at(human) = room; } }\n";
    const auto r = run_hatp({"check", dir.write("wide.hatp", text)});
    CHECK(r.exit_code == 1);
    CHECK(contains(r.err, "[E0601]"));
}
