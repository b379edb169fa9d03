// End-to-end tests of `--semantics 2022|2023` and `--delay` on `plan`, `sweep` and `repl`
// (docs/cli.md): the combinations that cannot run are usage errors (exit 2, one line on stderr,
// nothing on stdout) before the file is even read, and `--semantics 2022` is the default to the
// byte.
#include "run_program.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

using hatp_test::run_hatp;
using hatp_test::RunOptions;
using hatp_test::TempDir;

namespace {

// The robot lights the stove in the kitchen while the human walks away; a sweep over where the
// robot starts and who acts first (4 problems).
const char* const stove_domain = R"(domain stove;
place kitchen, room;
agent robot controllable;
agent human uncontrollable;
attribute at(a: agent) : place observable position;
attribute lit : bool observable at kitchen = false;
communicate robot -> human;
cost delay(robot) 1;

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
sweep places of easy {
  vary at(robot) : kitchen, room;
  vary first : robot, human;
}
)";

std::string joined(const std::vector<std::string>& args) {
    std::string text;
    for (const auto& arg : args) text += (text.empty() ? "" : " ") + arg;
    return text;
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// The sweep JSON without its timing, which differs from run to run.
nlohmann::json without_millis(const std::string& text) {
    auto parsed = nlohmann::json::parse(text);
    parsed.erase("stats");
    return parsed;
}

} // namespace

TEST_CASE("rules: every planning subcommand lists --semantics and --delay in its help") {
    for (const char* command : {"plan", "sweep", "repl"}) {
        INFO(command);
        const auto help = run_hatp({command, "--help"});
        CHECK(help.exit_code == 0);
        CHECK(contains(help.out, "--semantics"));
        CHECK(contains(help.out, "--delay"));
    }
}

TEST_CASE("rules: --delay without --semantics 2023 is a usage error naming what it needs") {
    TempDir dir;
    const std::string file = dir.write("stove.hatp", stove_domain);
    const std::vector<std::vector<std::string>> usages = {
        {"plan", file, "--delay"},
        {"plan", file, "--delay", "--semantics", "2022"},
        {"sweep", file, "--delay"},
        {"repl", file, "--delay"},
        // Checked before the file is read: the message is about the options, not a missing file.
        {"plan", (dir.path() / "missing.hatp").string(), "--delay"},
    };
    for (const auto& args : usages) {
        INFO("args: " << joined(args));
        const auto r = run_hatp(args, RunOptions{"quit\n", {}, false, 120});
        CHECK(r.exit_code == 2);
        CHECK(r.out.empty());
        CHECK(r.err == "hatp: --delay needs --semantics 2023 (the 2022 rules never delay)\n");
    }
}

TEST_CASE("rules: the 2023 rules with only the omniscient model is a usage error") {
    TempDir dir;
    const std::string file = dir.write("stove.hatp", stove_domain);
    const std::vector<std::vector<std::string>> usages = {
        {"plan", file, "--semantics", "2023", "--beliefs", "omniscient"},
        {"plan", file, "--semantics", "2023", "--delay", "--beliefs", "omniscient"},
        {"sweep", file, "--semantics", "2023", "--beliefs", "omniscient"},
        {"repl", file, "--semantics", "2023", "--beliefs", "omniscient"},
    };
    for (const auto& args : usages) {
        INFO("args: " << joined(args));
        const auto r = run_hatp(args, RunOptions{"quit\n", {}, false, 120});
        CHECK(r.exit_code == 2);
        CHECK(r.out.empty());
        CHECK(r.err ==
              "hatp: --semantics 2023 applies to the observed belief model only, not to --beliefs omniscient\n");
    }
}

TEST_CASE("rules: an unknown --semantics is a usage error listing the two") {
    TempDir dir;
    const std::string file = dir.write("stove.hatp", stove_domain);
    for (const char* command : {"plan", "sweep", "repl"}) {
        INFO(command);
        const auto r = run_hatp({command, file, "--semantics", "2021"});
        CHECK(r.exit_code == 2);
        CHECK(r.out.empty());
        CHECK(contains(r.err, "2022"));
        CHECK(contains(r.err, "2023"));
    }
}

TEST_CASE("rules: --semantics 2022 is the default, output for output") {
    TempDir dir;
    const std::string file = dir.write("stove.hatp", stove_domain);
    for (const char* format : {"tree", "plans", "dot"}) {
        INFO(format);
        const auto plain = run_hatp({"plan", file, "--format", format});
        const auto explicit_2022 = run_hatp({"plan", file, "--format", format, "--semantics", "2022"});
        CHECK(plain.exit_code == 0);
        CHECK(explicit_2022.exit_code == 0);
        CHECK(explicit_2022.out == plain.out);
    }
    const auto json = run_hatp({"plan", file, "--format", "json"});
    const auto json_2022 = run_hatp({"plan", file, "--format", "json", "--semantics", "2022"});
    auto policy = nlohmann::json::parse(json.out);
    auto policy_2022 = nlohmann::json::parse(json_2022.out);
    policy["stats"].erase("millis");
    policy_2022["stats"].erase("millis");
    CHECK(policy_2022 == policy);
    CHECK_FALSE(policy.contains("metrics"));  // the 2023 figures appear only under 2023

    for (const char* format : {"tsv", "table"}) {
        INFO(format);
        const auto plain = run_hatp({"sweep", file, "--format", format});
        const auto explicit_2022 = run_hatp({"sweep", file, "--format", format, "--semantics", "2022"});
        CHECK(plain.exit_code == 0);
        CHECK(explicit_2022.out == plain.out);
        CHECK_FALSE(contains(plain.out, "delayed"));
        CHECK_FALSE(contains(plain.out, "Delayed"));
    }
    const auto sweep_json = run_hatp({"sweep", file, "--format", "json"});
    const auto sweep_json_2022 = run_hatp({"sweep", file, "--format", "json", "--semantics", "2022"});
    CHECK(without_millis(sweep_json_2022.out) == without_millis(sweep_json.out));

    const auto repl = run_hatp({"repl", file}, RunOptions{"options\nrun\n", {}, false, 120});
    const auto repl_2022 = run_hatp({"repl", file, "--semantics", "2022"}, RunOptions{"options\nrun\n", {}, false, 120});
    CHECK(repl.exit_code == 0);
    CHECK(repl_2022.out == repl.out);
}

TEST_CASE("rules: --semantics 2023, with and without --delay, runs plan, sweep and repl") {
    TempDir dir;
    const std::string file = dir.write("stove.hatp", stove_domain);
    for (const std::vector<std::string>& rules :
         {std::vector<std::string>{"--semantics", "2023"}, std::vector<std::string>{"--semantics", "2023", "--delay"}}) {
        INFO(joined(rules));
        std::vector<std::string> plan = {"plan", file, "--format", "plans"};
        plan.insert(plan.end(), rules.begin(), rules.end());
        const auto planned = run_hatp(plan);
        CHECK(planned.exit_code == 0);
        CHECK(contains(planned.out, "R:light()"));

        // `--beliefs both` is allowed: the 2023 rules apply to the observed column.
        std::vector<std::string> sweep = {"sweep", file, "--format", "tsv"};
        sweep.insert(sweep.end(), rules.begin(), rules.end());
        const auto swept = run_hatp(sweep);
        CHECK(swept.exit_code == 0);
        CHECK(contains(swept.out, "omniscient"));
        CHECK(contains(swept.out, "observed"));

        std::vector<std::string> repl = {"repl", file};
        repl.insert(repl.end(), rules.begin(), rules.end());
        const auto session = run_hatp(repl, RunOptions{"run\n", {}, false, 120});
        CHECK(session.exit_code == 0);
        CHECK(contains(session.out, "R:light()"));
    }
}

// ---------------------------------------------------------------------------------------------
// The 2023 outputs, on examples/salt_delay.hatp: the robot salts the water out of the human's
// sight; acting now needs a communication, delaying until the human is back does not.

namespace {

const std::string salt_delay = std::string(HATP_SOURCE_DIR) + "/examples/salt_delay.hatp";

std::vector<std::string> tsv_header(const std::string& tsv) {
    std::vector<std::string> cells;
    const std::string line = tsv.substr(0, tsv.find('\n'));
    std::size_t begin = 0;
    for (std::size_t tab; (tab = line.find('\t', begin)) != std::string::npos; begin = tab + 1)
        cells.push_back(line.substr(begin, tab - begin));
    cells.push_back(line.substr(begin));
    return cells;
}

} // namespace

TEST_CASE("rules: under 2023 with --delay the robot delays instead of communicating") {
    const auto plans = run_hatp({"plan", salt_delay, "--semantics", "2023", "--delay", "--format", "plans"});
    CHECK(plans.exit_code == 0);
    CHECK(plans.out == "H:grab_pasta() R:DELAY H:move(kitchen) R:add_salt() H:pour_pasta()\n");

    const auto acting_now = run_hatp({"plan", salt_delay, "--semantics", "2023", "--format", "plans"});
    CHECK(acting_now.out == "H:grab_pasta() R:add_salt() H:move(kitchen) R:IDLE R:COM(salt_in_pot=true) H:pour_pasta()\n");

    const auto tree = run_hatp({"plan", salt_delay, "--semantics", "2023", "--delay"});
    INFO(tree.out);
    CHECK(contains(tree.out, "metrics (com, human_wait, length, delay): (0, 0, 5, 1)\n"
                             "com 0, human_wait 0, delayed 1, non_rel_div 0\n"));
    CHECK(contains(tree.out, "  alternative 1, value 6, metrics (1, 0, 5, 0):\n"));
    CHECK(contains(tree.out, "  alternative 2 (selected), value 4, metrics (0, 0, 5, 1):\n    R:DELAY  [cost 1]\n"));

    const auto dot = run_hatp({"plan", salt_delay, "--semantics", "2023", "--delay", "--format", "dot"});
    CHECK(contains(dot.out, "label=\"R:DELAY\\ncost 1\", shape=box, style=\"dashed,filled\""));
    CHECK(contains(dot.out, "[label=\"2: value 4\\nmetrics (0, 0, 5, 1)\\n(selected)\", penwidth=3"));
}

TEST_CASE("rules: plan --format json adds metrics, com, human_wait, delayed and non_rel_div under 2023") {
    const auto delayed = run_hatp({"plan", salt_delay, "--semantics", "2023", "--delay", "--format", "json"});
    CHECK(delayed.exit_code == 0);
    const auto policy = nlohmann::json::parse(delayed.out);
    CHECK(policy["metrics"] == nlohmann::json::parse(R"({"com":0,"human_wait":0,"length":5,"delay":1})"));
    CHECK(policy["com"] == false);
    CHECK(policy["human_wait"] == false);
    CHECK(policy["delayed"] == true);
    CHECK(policy["non_rel_div"] == false);
    CHECK(policy["root"]["choice"] == "robot");
    CHECK(policy["root"]["selected_child"] == 1);
    CHECK(policy["root"]["children"][0]["metrics"]["com"] == 1);
    CHECK(policy["root"]["children"][1]["steps"][0]["kind"] == "delay");

    const auto communicating = nlohmann::json::parse(
        run_hatp({"plan", salt_delay, "--semantics", "2023", "--format", "json"}).out);
    CHECK(communicating["com"] == true);
    CHECK(communicating["delayed"] == false);
    CHECK(communicating["metrics"]["com"] == 1);
}

TEST_CASE("rules: sweep under 2023 adds the observed model's 2023 columns and figures only") {
    const auto tsv = run_hatp({"sweep", salt_delay, "--semantics", "2023", "--delay", "--format", "tsv"});
    CHECK(tsv.exit_code == 0);
    CHECK(tsv_header(tsv.out) ==
          std::vector<std::string>{"n", "at(human)", "first", "omniscient", "omniscient_com", "omniscient_human_wait",
                                   "omniscient_cost", "omniscient_communications", "omniscient_human_waits",
                                   "omniscient_failure", "omniscient_plans", "observed", "observed_com",
                                   "observed_human_wait", "observed_delayed", "observed_non_rel_div", "observed_metrics",
                                   "observed_cost", "observed_communications", "observed_human_waits", "observed_failure",
                                   "observed_plans"});
    CHECK(contains(tsv.out, "\tS\t0\t0\t1\t0\t(0, 0, 5, 1)\t5\t0\t0\t-\tH:grab_pasta() R:DELAY H:move(kitchen) R:add_salt() H:pour_pasta()\n"));

    const auto table = run_hatp({"sweep", salt_delay, "--semantics", "2023", "--delay"});
    INFO(table.out);
    CHECK(contains(table.out, "\nomniscient\n  S    "));  // the 2022 layout
    CHECK(contains(table.out, "\nobserved (2023 rules)\n  S                4/4  100.00 %\n"));
    CHECK(contains(table.out, "  Delayed          3/4   75.00 %  (of the solved)\n"));
    CHECK(contains(table.out, "  mean metrics of the solved: com 0, human_wait 0, length 6.5, delay 1.25\n"));
}
