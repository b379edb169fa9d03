// End-to-end tests of the `hatp` program (tools.md, docs/exit-codes.md): the real binary run on
// small .hatp files written to a temporary directory, with stdout, stderr and the exit code
// checked separately. Test names avoid ';' (ctest splits names there) and a leading '-' (Catch
// would read an option).
#include "run_program.hpp"

#include <catch2/catch.hpp>
#include <hatp/hatp.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdlib>
#include <regex>
#include <sstream>

using hatp_test::run_hatp;
using hatp_test::RunOptions;
using hatp_test::TempDir;

namespace {

// A robot that has to go to the kitchen to light the stove; the human only watches.
// `easy` is solvable, `stuck` asks the robot to light the stove from the room (its precondition
// fails and there is no method to get there), and the sweep varies where the robot starts and
// who acts first (4 problems).
const char* const tiny_domain = R"(domain tiny;
place kitchen, room;
agent robot controllable;
agent human uncontrollable;
attribute at(a: agent) : place observable position;
attribute lit : bool observable at kitchen = false;

action move(p: place) by robot, human {
  done at(self) == p;
  effect at(self) = p;
}
action light() by robot {
  pre at(self) == kitchen;
  done lit;
  effect lit = true;
}
task light_up() by robot {
  method here when at(self) == kitchen { light(); }
  method go when at(self) != kitchen { move(kitchen); light(); }
}
task stroll() by human {
  method walk { move(room); }
}

problem easy {
  init { at(robot) = room; at(human) = kitchen; }
  agenda robot { light_up(); }
  agenda human { stroll(); }
}
problem stuck {
  init { at(robot) = room; at(human) = kitchen; }
  agenda robot { light(); }
}
sweep places of easy {
  vary at(robot) : kitchen, room;
  vary first : robot, human;
}
)";

// The same domain with only `easy`, so that `plan` has a default problem.
std::string single_problem_domain() {
    std::string text = tiny_domain;
    const auto stuck = text.find("problem stuck");
    const auto sweep = text.find("sweep places");
    return text.substr(0, stuck) + text.substr(sweep);
}

// Two semantic errors: an unknown name on line 6 (`kitchn`) and an unknown agent on line 7.
const char* const broken_domain = "domain broken;\nplace kitchen, room;\nagent robot controllable;\n"
                                  "agent human uncontrollable;\nattribute at(a: agent) : place observable position;\n"
                                  "attribute lit : bool observable at kitchn;\naction a() by robt { }\n";

// A syntax error: the comma between the places is missing (line 2, column 15).
const char* const syntax_error_domain = "domain typo;\nplace kitchen room;\n";

const std::regex gnu_line(R"(^[^:\n]+:\d+:\d+: (error|warning|note): .+( \[[EW]\d{4}\])?$)");

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

std::string joined(const std::vector<std::string>& args) {
    std::string text;
    for (const auto& arg : args) text += (text.empty() ? "" : " ") + arg;
    return text;
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

} // namespace

// ---------------------------------------------------------------------------------------------
// The program itself

TEST_CASE("hatp --version prints the library's version on stdout and exits 0") {
    const auto r = run_hatp({"--version"});
    CHECK(r.exit_code == 0);
    CHECK(r.out == std::string("hatp ") + hatp::version() + "\n");
    CHECK(r.err.empty());
}

TEST_CASE("hatp --help lists every subcommand, and SUBCOMMAND --help its options") {
    const auto r = run_hatp({"--help"});
    CHECK(r.exit_code == 0);
    for (const char* name : {"check", "plan", "sweep", "dump"}) CHECK(contains(r.out, name));
    CHECK(r.err.empty());

    const auto plan = run_hatp({"plan", "--help"});
    CHECK(plan.exit_code == 0);
    for (const char* option : {"--problem", "--beliefs", "--format", "--max-nodes", "--timeout"})
        CHECK(contains(plan.out, option));
}

TEST_CASE("usage errors exit 2 with a message on stderr and nothing on stdout") {
    TempDir dir;
    const std::string file = dir.write("tiny.hatp", tiny_domain);
    const std::vector<std::vector<std::string>> usages = {
        {},                                          // no subcommand
        {"frobnicate"},                              // unknown subcommand
        {"check"},                                   // no file
        {"check", "--format", "xml", file},          // unknown format
        {"plan", file, "--beliefs", "psychic"},      // unknown belief model
        {"plan", file, "--timeout", "-1"},           // negative timeout
        {"plan", file, "--max-nodes", "many"},       // not a number
        {"plan", file, "--max-nodes", "-1"},         // negative: not "no limit", not a huge limit
        {"sweep", file, "--jobs", "1025"},           // more workers than allowed (0 is one per core)
        {"dump", "--stage", "cst", file},            // unknown stage
        {"plan", file, "--problem", "easy", "--no-such-option"},
    };
    for (const auto& args : usages) {
        INFO("args: " << joined(args));
        const auto r = run_hatp(args);
        CHECK(r.exit_code == 2);
        CHECK(r.out.empty());
        CHECK_FALSE(r.err.empty());
    }
}

TEST_CASE("a missing file exits 2 with one line naming it") {
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"check", "/nonexistent/missing.hatp"},
          {"plan", "/nonexistent/missing.hatp"},
          {"sweep", "/nonexistent/missing.hatp"},
          {"dump", "--stage", "ast", "/nonexistent/missing.hatp"},
          {"dump", "--stage", "ir", "/nonexistent/missing.hatp"}}) {
        INFO(args.front());
        const auto r = run_hatp(args);
        CHECK(r.exit_code == 2);
        CHECK(r.out.empty());
        CHECK(lines_of(r.err).size() == 1);
        CHECK(contains(r.err, "/nonexistent/missing.hatp"));
    }
}

TEST_CASE("a directory given as a file exits 2 with one line naming it") {
    TempDir dir;
    for (const std::vector<std::string>& args : {std::vector<std::string>{"check", dir.path().string()},
                                                 {"plan", dir.path().string()},
                                                 {"dump", "--stage", "ast", dir.path().string()}}) {
        INFO(args.front());
        const auto r = run_hatp(args);
        CHECK(r.exit_code == 2);
        CHECK(r.out.empty());
        CHECK(lines_of(r.err).size() == 1);
        CHECK(contains(r.err, dir.path().string()));
    }
}

// ---------------------------------------------------------------------------------------------
// check

TEST_CASE("check: a clean file exits 0 without errors") {
    TempDir dir;
    const auto r = run_hatp({"check", dir.write("tiny.hatp", tiny_domain)});
    CHECK(r.exit_code == 0);
    CHECK(r.out.empty());
    CHECK_FALSE(contains(r.err, "error"));
}

TEST_CASE("check: errors exit 1, reported as gnu lines on stderr when it is not a terminal") {
    TempDir dir;
    const std::string file = dir.write("broken.hatp", broken_domain);
    const auto r = run_hatp({"check", file});
    CHECK(r.exit_code == 1);
    CHECK(r.out.empty());
    const auto lines = lines_of(r.err);
    REQUIRE(lines.size() >= 2);
    for (const auto& line : lines) {
        INFO(line);
        CHECK(std::regex_match(line, gnu_line));
        CHECK(line.rfind(file + ":", 0) == 0);
    }
    CHECK(contains(r.err, file + ":6:36: error: unknown name `kitchn` [E0201]"));
    CHECK(std::regex_search(r.err, std::regex(":7:\\d+: error: .*`robt`.*\\[E02\\d\\d\\]")));

    const std::string typo = dir.write("typo.hatp", syntax_error_domain);
    const auto syntax = run_hatp({"check", typo});
    CHECK(syntax.exit_code == 1);
    CHECK(std::regex_search(syntax.err, std::regex(R"(typo\.hatp:2:14: error: .* \[E01\d\d\])")));
}

TEST_CASE("check: warnings alone exit 0") {
    TempDir dir;
    // A task nobody's agenda or method mentions: a warning, not an error.
    std::string text = tiny_domain;
    text += "task unused_task() by human { method m { move(kitchen); } }\n";
    const auto r = run_hatp({"check", "--format", "gnu", dir.write("warn.hatp", text)});
    CHECK(r.exit_code == 0);
    CHECK(std::regex_search(r.err, std::regex(R"(warn\.hatp:\d+:\d+: warning: .*unused_task.* \[W\d{4}\])")));
    CHECK_FALSE(contains(r.err, ": error:"));
}

TEST_CASE("check: every file of the run is reported, and an unreadable one makes the exit code 2") {
    TempDir dir;
    const std::string good = dir.write("good.hatp", tiny_domain);
    const std::string bad = dir.write("bad.hatp", broken_domain);
    const std::string missing = (dir.path() / "missing.hatp").string();

    const auto two = run_hatp({"check", bad, good, bad});
    CHECK(two.exit_code == 1);

    const auto three = run_hatp({"check", bad, missing, good});
    CHECK(three.exit_code == 2);
    CHECK(contains(three.err, bad + ":6:"));
    CHECK(contains(three.err, "missing.hatp"));
}

TEST_CASE("check --format json: one array on stdout covering all files, 1-based positions") {
    TempDir dir;
    const std::string bad = dir.write("bad.hatp", broken_domain);
    const std::string good = dir.write("good.hatp", tiny_domain);
    const auto r = run_hatp({"check", "--format", "json", bad, good, bad});
    CHECK(r.exit_code == 1);
    CHECK(r.err.empty());
    const auto array = nlohmann::json::parse(r.out);
    REQUIRE(array.is_array());
    REQUIRE(array.size() >= 4);  // each of the two copies reports at least two errors
    for (const auto& d : array) {
        for (const char* key : {"file", "line", "column", "end_line", "end_column", "severity", "code", "message"})
            CHECK(d.contains(key));
        CHECK(d["file"] == bad);
        CHECK(d["line"].get<int>() >= 1);
        CHECK(d["column"].get<int>() >= 1);
        CHECK(d["end_line"].get<int>() >= d["line"].get<int>());
    }
    const auto unknown_name = std::find_if(array.begin(), array.end(), [](const auto& d) { return d["code"] == "E0201"; });
    REQUIRE(unknown_name != array.end());
    CHECK((*unknown_name)["line"] == 6);
    CHECK((*unknown_name)["column"] == 36);
    CHECK((*unknown_name)["end_line"] == 6);
    CHECK((*unknown_name)["end_column"] == 42);
    CHECK((*unknown_name)["severity"] == "error");

    const auto clean = run_hatp({"check", "--format", "json", good});
    CHECK(clean.exit_code == 0);
    CHECK(nlohmann::json::parse(clean.out) == nlohmann::json::array());
}

TEST_CASE("check --format human: code, location, source line and caret, and no colour off a terminal") {
    TempDir dir;
    const std::string file = dir.write("bad.hatp", broken_domain);
    const auto r = run_hatp({"check", "--format", "human", file});
    CHECK(r.exit_code == 1);
    CHECK(contains(r.err, "error[E0201]: unknown name `kitchn`\n --> " + file + ":6:36\n"));
    CHECK(contains(r.err, "6 | attribute lit : bool observable at kitchn;\n"
                          "  |                                    ^^^^^^\n"));
    CHECK_FALSE(contains(r.err, "\x1b["));
}

TEST_CASE("check on a terminal: human style by default, coloured unless NO_COLOR is set") {
    if (!hatp_test::pseudo_terminals_available()) {
        WARN("no pseudo-terminals here: terminal behaviour is not tested");
        return;
    }
    TempDir dir;
    const std::string file = dir.write("bad.hatp", broken_domain);
    RunOptions on_terminal;
    on_terminal.stderr_on_terminal = true;
    on_terminal.environment["NO_COLOR"] = std::nullopt;
    const auto coloured = run_hatp({"check", file}, on_terminal);
    CHECK(coloured.exit_code == 1);
    CHECK(contains(coloured.err, "-->"));
    CHECK(contains(coloured.err, "\x1b["));

    on_terminal.environment["NO_COLOR"] = "1";
    const auto plain = run_hatp({"check", file}, on_terminal);
    CHECK(plain.exit_code == 1);
    CHECK(contains(plain.err, "-->"));
    CHECK_FALSE(contains(plain.err, "\x1b["));

    // An explicit machine format stays plain on a terminal too.
    on_terminal.environment["NO_COLOR"] = std::nullopt;
    const auto gnu = run_hatp({"check", "--format", "gnu", file}, on_terminal);
    CHECK_FALSE(contains(gnu.err, "\x1b["));
    for (const auto& line : lines_of(gnu.err)) CHECK(std::regex_match(line, gnu_line));
}

// ---------------------------------------------------------------------------------------------
// plan

TEST_CASE("plan: a solved problem exits 0 with the policy on stdout") {
    TempDir dir;
    const std::string file = dir.write("tiny.hatp", tiny_domain);
    const auto tree = run_hatp({"plan", file, "--problem", "easy"});
    CHECK(tree.exit_code == 0);
    CHECK(contains(tree.out, "move(kitchen)"));
    CHECK(contains(tree.out, "light"));

    const auto plans = run_hatp({"plan", file, "--problem", "easy", "--format", "plans"});
    CHECK(plans.exit_code == 0);
    const auto branches = lines_of(plans.out);
    REQUIRE_FALSE(branches.empty());
    for (const auto& branch : branches) {
        INFO(branch);
        CHECK(contains(branch, "R:move(kitchen)"));
        CHECK(contains(branch, "R:light()"));
        CHECK_FALSE(contains(branch, "FAIL"));
    }

    const auto json = run_hatp({"plan", file, "--problem", "easy", "--format", "json"});
    CHECK(json.exit_code == 0);
    const auto policy = nlohmann::json::parse(json.out);
    CHECK(policy["status"] == "solved");
    CHECK(policy["failure"].is_null());
    CHECK(policy.contains("root"));
    CHECK(policy["plans"].size() == branches.size());

    const auto dot = run_hatp({"plan", file, "--problem", "easy", "--format", "dot"});
    CHECK(dot.exit_code == 0);
    CHECK(contains(dot.out, "digraph"));
}

TEST_CASE("plan: values print as the shortest text that reads back as the same double (X7, X8.2)") {
    // Two robot alternatives worth 2 + 1/3 and 1 + 4/3: a tie, the first wins.
    TempDir dir;
    const std::string file = dir.write("tie.hatp", R"(domain tie;
place p0;
agent robot controllable;
agent human uncontrollable;
attribute at(a: agent) : place observable position;
attribute x : bool observable at p0 = false;
action ra() by robot { effect x = true; cost 2; }
action rb() by robot { effect x = false; cost 1; }
action h0() by human { cost 0; }
action h1() by human { cost 1; }
action h3() by human { cost 3; }
task r() by robot { method m_a { ra(); } method m_b { rb(); } }
task h() by human {
  method a1 when x { h0(); } method a2 when x { h0(); } method a3 when x { h1(); }
  method b1 when not x { h0(); } method b2 when not x { h1(); } method b3 when not x { h3(); }
}
problem pr { init { at(robot) = p0; at(human) = p0; } agenda robot { r(); } agenda human { h(); } }
)");
    const auto json = run_hatp({"plan", file, "--format", "json"});
    CHECK(json.exit_code == 0);
    CHECK(contains(json.out, "\"cost\":2.3333333333333335"));
    CHECK(nlohmann::json::parse(json.out)["cost"].get<double>() == 7.0 / 3.0);
    const auto tree = run_hatp({"plan", file});
    CHECK(contains(tree.out, "cost 2.3333333333333335"));
    CHECK(contains(tree.out, "human choice, value 0.3333333333333333:"));  // 1/3 itself, not 7/3 - 2 in doubles
    const auto plans = run_hatp({"plan", file, "--format", "plans"});
    CHECK(lines_of(plans.out) == std::vector<std::string>{"R:ra() H:h0()", "R:ra() H:h0()", "R:ra() H:h1()"});
}

TEST_CASE("plan: the default problem is the only one, and several without --problem exit 2 naming them") {
    TempDir dir;
    const auto single = run_hatp({"plan", dir.write("one.hatp", single_problem_domain()), "--format", "plans"});
    CHECK(single.exit_code == 0);
    CHECK(contains(single.out, "R:light()"));

    const auto several = run_hatp({"plan", dir.write("tiny.hatp", tiny_domain)});
    CHECK(several.exit_code == 2);
    CHECK(several.out.empty());
    CHECK(contains(several.err, "easy"));
    CHECK(contains(several.err, "stuck"));
    CHECK(contains(several.err, "--problem"));
}

TEST_CASE("plan: an unknown problem exits 2 listing the problems") {
    TempDir dir;
    const auto r = run_hatp({"plan", dir.write("tiny.hatp", tiny_domain), "--problem", "hard"});
    CHECK(r.exit_code == 2);
    CHECK(r.out.empty());
    CHECK(lines_of(r.err).size() == 1);
    CHECK(contains(r.err, "hard"));
    CHECK(contains(r.err, "easy"));
    CHECK(contains(r.err, "stuck"));
}

TEST_CASE("plan, sweep and repl: a misspelt problem or sweep name gets a \"did you mean\"") {
    TempDir dir;
    const std::string file = dir.write("tiny.hatp", tiny_domain);
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"plan", file, "esay"}, {"plan", file, "--problem", "esay"}, {"repl", file, "--problem", "esay"}}) {
        const auto r = run_hatp(args);
        INFO(args.front() << ": " << r.err);
        CHECK(r.exit_code == 2);
        CHECK(lines_of(r.err).size() == 1);
        CHECK(contains(r.err, "no problem `esay`"));
        CHECK(contains(r.err, "did you mean `easy`?"));
        CHECK(contains(r.err, "`stuck`"));  // the choices are still listed
    }
    for (const std::vector<std::string>& args : {std::vector<std::string>{"sweep", file, "--sweep", "plcaes"},
                                                 {"plan", file, "--sweep", "plcaes", "--row", "0"}}) {
        const auto r = run_hatp(args);
        INFO(args.front() << ": " << r.err);
        CHECK(r.exit_code == 2);
        CHECK(contains(r.err, "did you mean `places`?"));
    }
    // nothing close: the choices alone
    const auto far = run_hatp({"plan", file, "--problem", "hard"});
    CHECK_FALSE(contains(far.err, "did you mean"));
}

TEST_CASE("plan --format tree: counts of one are singular (1 node, 1 state)") {
    TempDir dir;
    const auto r = run_hatp({"plan", dir.write("one.hatp", single_problem_domain()), "--format", "tree"});
    REQUIRE(r.exit_code == 0);
    const std::string first = lines_of(r.out).at(0);
    INFO(first);
    CHECK_FALSE(contains(first, "1 nodes"));
    CHECK_FALSE(contains(first, "1 states"));
}

TEST_CASE("plan: an unsolved problem exits 3 and names the failure") {
    TempDir dir;
    const std::string file = dir.write("tiny.hatp", tiny_domain);
    const auto r = run_hatp({"plan", file, "--problem", "stuck", "--format", "plans"});
    CHECK(r.exit_code == 3);
    CHECK(contains(r.out, "FAIL:"));
    CHECK(contains(r.err, "stuck"));

    const auto json = run_hatp({"plan", file, "--problem", "stuck", "--format", "json"});
    CHECK(json.exit_code == 3);
    const auto policy = nlohmann::json::parse(json.out);
    CHECK(policy["status"] == "unsolved");
    CHECK(policy["failure"].contains("kind"));
}

TEST_CASE("plan: a problem whose goal does not hold at the end exits 3 with GOAL") {
    const std::string file = std::string(HATP_SOURCE_DIR) + "/tests/planner/modelling/goal_unreachable.hatp";
    const auto r = run_hatp({"plan", file, "--format", "plans"});
    CHECK(r.exit_code == 3);
    CHECK(r.out == "R:chat() FAIL:GOAL\n");
    CHECK(contains(r.err, "problem `dry` is not solved: GOAL: the agendas are done but the goal `watered` does not hold"));
    const auto json = run_hatp({"plan", file, "--format", "json"});
    CHECK(json.exit_code == 3);
    const auto policy = nlohmann::json::parse(json.out);
    CHECK(policy["status"] == "unsolved");
    CHECK(policy["failure"]["kind"] == "GOAL");
    const auto tree = run_hatp({"plan", file});
    CHECK(tree.exit_code == 3);
    CHECK(contains(tree.out, "FAIL:GOAL — the agendas are done but the goal `watered` does not hold"));
}

TEST_CASE("plan: reaching --max-nodes exits 4") {
    TempDir dir;
    const auto r = run_hatp({"plan", dir.write("tiny.hatp", tiny_domain), "--problem", "easy", "--max-nodes", "1",
                             "--format", "json"});
    CHECK(r.exit_code == 4);
    CHECK(nlohmann::json::parse(r.out)["status"] == "limit");
}

TEST_CASE("plan: a file with errors exits 1 and plans nothing") {
    TempDir dir;
    const auto r = run_hatp({"plan", dir.write("bad.hatp", broken_domain)});
    CHECK(r.exit_code == 1);
    CHECK(r.out.empty());
    CHECK(contains(r.err, ": error: "));
}

TEST_CASE("plan --beliefs omniscient plans the same solvable problem") {
    TempDir dir;
    const auto r = run_hatp({"plan", dir.write("tiny.hatp", tiny_domain), "--problem", "easy", "--beliefs",
                             "omniscient", "--format", "plans"});
    CHECK(r.exit_code == 0);
    CHECK(contains(r.out, "R:light()"));
}

TEST_CASE("plan --format svg: an SVG when Graphviz is installed, else exit 2 saying what is missing") {
    TempDir dir;
    const std::string file = dir.write("tiny.hatp", tiny_domain);

    RunOptions without_graphviz;
    without_graphviz.environment["PATH"] = dir.path().string();  // no `dot` in there
    const auto missing = run_hatp({"plan", file, "--problem", "easy", "--format", "svg"}, without_graphviz);
    CHECK(missing.exit_code == 2);
    CHECK(missing.out.empty());
    CHECK(contains(missing.err, "Graphviz"));

    if (std::system("command -v dot >/dev/null 2>&1") == 0) {
        const auto svg = run_hatp({"plan", file, "--problem", "easy", "--format", "svg"});
        CHECK(svg.exit_code == 0);
        CHECK(contains(svg.out, "<svg"));
        CHECK(contains(svg.out, "</svg>"));
    } else {
        WARN("Graphviz's dot is not installed: the SVG rendering itself is not tested");
    }
}

// ---------------------------------------------------------------------------------------------
// sweep

TEST_CASE("sweep --format tsv: a header and one row per problem, and --jobs does not change results") {
    TempDir dir;
    const std::string file = dir.write("tiny.hatp", tiny_domain);
    const auto serial = run_hatp({"sweep", file, "--format", "tsv"});
    CHECK(serial.exit_code == 0);
    CHECK(serial.err.empty());  // no progress bar off a terminal
    const auto rows = lines_of(serial.out);
    REQUIRE(rows.size() == 5);
    CHECK(rows[0].rfind("n\t", 0) == 0);
    CHECK(contains(rows[0], "at(robot)"));
    CHECK(contains(rows[0], "first"));
    CHECK(rows[1].rfind("0\t", 0) == 0);

    const auto parallel = run_hatp({"sweep", file, "--format", "tsv", "--jobs", "2"});
    CHECK(parallel.exit_code == 0);
    CHECK(parallel.out == serial.out);
}

TEST_CASE("sweep: table and json formats, one belief model") {
    TempDir dir;
    const std::string file = dir.write("tiny.hatp", tiny_domain);
    const auto table = run_hatp({"sweep", file});
    CHECK(table.exit_code == 0);
    CHECK(contains(table.out, "observed"));
    CHECK(contains(table.out, "omniscient"));

    const auto json = run_hatp({"sweep", file, "--format", "json", "--beliefs", "observed"});
    CHECK(json.exit_code == 0);
    const auto parsed = nlohmann::json::parse(json.out);
    CHECK(parsed.is_object());
    CHECK_FALSE(contains(json.out, "omniscient"));
}

TEST_CASE("sweep: a problem stopped at a limit makes the sweep exit 4, figures still printed (X8.5)") {
    TempDir dir;
    const std::string file = dir.write("tiny.hatp", tiny_domain);
    const auto limited = run_hatp({"sweep", file, "--format", "tsv", "--max-nodes", "1"});
    CHECK(limited.exit_code == 4);
    CHECK(contains(limited.out, "LIMIT"));
    CHECK(lines_of(limited.out).size() == 5);
    CHECK(contains(limited.err, "limit"));
    CHECK(run_hatp({"sweep", file, "--format", "tsv", "--max-nodes", "1000"}).exit_code == 0);
}

TEST_CASE("sweep: an unknown sweep exits 2 naming the sweeps") {
    TempDir dir;
    const auto r = run_hatp({"sweep", dir.write("tiny.hatp", tiny_domain), "--sweep", "nope"});
    CHECK(r.exit_code == 2);
    CHECK(r.out.empty());
    CHECK(contains(r.err, "nope"));
    CHECK(contains(r.err, "places"));
}

TEST_CASE("sweep on a terminal draws progress on stderr only") {
    if (!hatp_test::pseudo_terminals_available()) {
        WARN("no pseudo-terminals here: terminal behaviour is not tested");
        return;
    }
    TempDir dir;
    RunOptions on_terminal;
    on_terminal.stderr_on_terminal = true;
    const auto r = run_hatp({"sweep", dir.write("tiny.hatp", tiny_domain), "--format", "tsv"}, on_terminal);
    CHECK(r.exit_code == 0);
    CHECK(contains(r.err, "4/4"));
    CHECK(lines_of(r.out).size() == 5);
    CHECK_FALSE(contains(r.out, "4/4"));
}

// ---------------------------------------------------------------------------------------------
// dump

TEST_CASE("dump --stage ast|ir prints the stage on stdout") {
    TempDir dir;
    const std::string file = dir.write("tiny.hatp", tiny_domain);
    const auto ast = run_hatp({"dump", "--stage", "ast", file});
    CHECK(ast.exit_code == 0);
    CHECK(contains(ast.out, "light_up"));
    CHECK(ast.err.empty());

    const auto ir = run_hatp({"dump", "--stage", "ir", file});
    CHECK(ir.exit_code == 0);
    CHECK(contains(ir.out, "light_up"));

    const auto broken = run_hatp({"dump", "--stage", "ir", dir.write("bad.hatp", broken_domain)});
    CHECK(broken.exit_code == 1);
    CHECK(broken.out.empty());
}
