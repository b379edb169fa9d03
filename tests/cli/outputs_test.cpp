// The outputs a paper or a robot relies on, through the real program: golden outputs of every
// `plan` format on the example problems, the pictures laid out by Graphviz, `sweep --merge` of
// shards equal to the unsharded output, and the command-line ways of naming and changing a
// problem (`plan FILE PROBLEM`, `--sweep S --row N`, `--init`, `--belief`).
//
// HATP_UPDATE_GOLDEN=1 rewrites the golden files (tests/cli/golden/) from the program's output.
#include "run_program.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using hatp_test::run_hatp;
using hatp_test::RunOptions;
using hatp_test::TempDir;

namespace {

const std::string source_dir = HATP_SOURCE_DIR;

std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

void write_text(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

struct ExampleProblem {
    std::string file;     // under examples/
    std::string problem;
    std::vector<std::string> rules;  // extra options
};

const std::vector<ExampleProblem>& example_problems() {
    static const std::vector<ExampleProblem> all = {
        {"cooking", "scenario_a", {}},   {"cooking", "scenario_b", {}},  {"cooking", "scenario_c", {}},
        {"cooking", "base", {}},         {"box", "base", {}},            {"box", "miscount", {}},
        {"cooking_2023", "base", {"--semantics", "2023"}},               {"box_2023", "base", {"--semantics", "2023"}},
        {"salt_delay", "away", {"--semantics", "2023", "--delay"}},
    };
    return all;
}

std::vector<std::string> plan_args(const ExampleProblem& example, const std::string& format) {
    std::vector<std::string> args = {"plan", "examples/" + example.file + ".hatp", example.problem, "--format", format,
                                     "--no-stats"};
    args.insert(args.end(), example.rules.begin(), example.rules.end());
    return args;
}

bool graphviz_available() { return std::system("dot -V >/dev/null 2>&1") == 0; }

} // namespace

TEST_CASE("outputs: every plan format of the example problems equals its golden file") {
    const bool update = std::getenv("HATP_UPDATE_GOLDEN") != nullptr;
    for (const ExampleProblem& example : example_problems()) {
        for (const std::string format : {"tree", "plans", "json", "dot"}) {
            DYNAMIC_SECTION(example.file << " " << example.problem << " " << format) {
                const auto run = run_hatp(plan_args(example, format));
                INFO(run.err);
                CHECK((run.exit_code == 0 || run.exit_code == 3));
                const std::string golden =
                    source_dir + "/tests/cli/golden/" + example.file + "_" + example.problem + "." + format;
                if (update) write_text(golden, run.out);
                CHECK(run.out == read_text(golden));
            }
        }
    }
}

TEST_CASE("outputs: --no-stats makes two runs identical, and leaves timing out of the JSON") {
    const ExampleProblem example{"cooking", "scenario_b", {}};
    const auto first = run_hatp(plan_args(example, "json"));
    const auto second = run_hatp(plan_args(example, "json"));
    CHECK(first.out == second.out);
    CHECK_FALSE(nlohmann::json::parse(first.out).contains("stats"));
    const auto with_stats = run_hatp({"plan", "examples/cooking.hatp", "scenario_b", "--format", "json"});
    CHECK(nlohmann::json::parse(with_stats.out).at("stats").contains("millis"));
}

TEST_CASE("outputs: the DOT pictures of the example problems are laid out by Graphviz") {
    REQUIRE(graphviz_available());  // scripts/setup.sh installs graphviz
    TempDir tmp;
    for (const ExampleProblem& example : example_problems()) {
        for (const bool selected_only : {false, true}) {
            DYNAMIC_SECTION(example.file << " " << example.problem << (selected_only ? " --selected-only" : "")) {
                std::vector<std::string> args = plan_args(example, "dot");
                if (selected_only) args.push_back("--selected-only");
                const auto dot_text = run_hatp(args);
                const std::string dot_file = (tmp.path() / "policy.dot").string();
                const std::string svg_file = (tmp.path() / "policy.svg").string();
                write_text(dot_file, dot_text.out);
                CHECK(std::system(("dot -Tsvg " + dot_file + " -o " + svg_file + " 2>/dev/null").c_str()) == 0);
                const std::string laid_out = read_text(svg_file);
                CHECK(laid_out.find("</svg>") != std::string::npos);
                CHECK(laid_out.find("legend") != std::string::npos);

                args[4] = "svg";
                const auto svg = run_hatp(args);
                CHECK((svg.exit_code == 0 || svg.exit_code == 3));
                CHECK(svg.out.find("<svg") != std::string::npos);
                CHECK(svg.out.find("</svg>") != std::string::npos);
            }
        }
    }
}

TEST_CASE("outputs: the picture shows the robot's way, values, methods and where divergences arise") {
    const auto robot_choice = run_hatp({"plan", "examples/cooking_2023.hatp", "--format", "dot"});
    CHECK(robot_choice.out.find("label=\"domain cooking_2023, problem base, observed beliefs, 2022 rules\\nsolved, cost 5\"") !=
          std::string::npos);
    CHECK(robot_choice.out.find("1: value 5\\nby cook.salt_first > come_add_salt.here\\n(selected)") != std::string::npos);
    CHECK(robot_choice.out.find("fillcolor=\"#eeeeee\"") != std::string::npos);  // the alternative not taken, greyed
    const auto selected = run_hatp({"plan", "examples/cooking_2023.hatp", "--format", "dot", "--selected-only"});
    // Only the legend's sample is grey.
    const std::string grey = "fillcolor=\"#eeeeee\", fontcolor";
    CHECK(selected.out.find(grey) == selected.out.rfind(grey));
    CHECK(selected.out.find(grey) < selected.out.find("legend_robot ->"));
    CHECK(selected.out.find("cook.fire_first") == std::string::npos);

    const auto divergence = run_hatp({"plan", "examples/cooking.hatp", "scenario_b", "--format", "dot"});
    CHECK(divergence.out.find("human now believes salt_in_pot = false (truth true)") != std::string::npos);
    CHECK(divergence.out.find("R:COM(salt_in_pot=true)\\ncost 3\\nremoves the divergence of salt_in_pot") != std::string::npos);
}

TEST_CASE("outputs: a picture too large to lay out is refused with a suggestion") {
    const auto refused = run_hatp({"plan", "examples/cooking_2023.hatp", "--format", "svg", "--max-vertices", "10"});
    CHECK(refused.exit_code == 2);
    CHECK(refused.out.empty());
    CHECK(refused.err.find("--selected-only draws the robot's policy alone") != std::string::npos);
    const auto selected = run_hatp({"plan", "examples/cooking_2023.hatp", "--format", "dot", "--max-vertices", "10",
                                    "--selected-only"});
    CHECK(selected.exit_code == 0);
}

TEST_CASE("outputs: the tree, the JSON and the REPL name the methods of each alternative") {
    const auto tree = run_hatp({"plan", "examples/cooking_2023.hatp", "--semantics", "2023"});
    CHECK(tree.out.find("robot choice, value 5, metrics (0, 0, 5, 0), picks by metrics:") != std::string::npos);
    CHECK(tree.out.find("alternative 2, value 5, metrics (0, 0, 5.5, 0), by cook.fire_first > come_turn_on_stove.here:") !=
          std::string::npos);
    const auto json = nlohmann::json::parse(run_hatp({"plan", "examples/cooking_2023.hatp", "--format", "json"}).out);
    const auto& root = json.at("root");
    CHECK(root.at("selected_by") == "value");
    CHECK(root.at("choice_value") == 5);
    CHECK(root.at("children").at(1).at("methods") == nlohmann::json::array({"cook.fire_first", "come_turn_on_stove.here"}));
    RunOptions input;
    input.stdin_text = "options\n";
    const auto repl = run_hatp({"repl", "examples/cooking_2023.hatp"}, input);
    CHECK(repl.out.find("* 1  R:add_salt()  (value 5, solved, by cook.salt_first > come_add_salt.here)") != std::string::npos);
}

TEST_CASE("outputs: failures say why, with source lines and columns") {
    TempDir tmp;
    const std::string domain = "domain why;\nplace here, there;\nagent robot controllable;\nagent human uncontrollable;\n"
                               "attribute at(a: agent) : place observable position;\n";
    SECTION("IDL names what each agent waits for") {
        const auto run = run_hatp({"plan", "tests/repl/choices.hatp", "stuck"});
        CHECK(run.exit_code == 3);
        CHECK(run.err.find("both agents are inactive: the robot has nothing left to do; the human waits for "
                           "`count(box2)`, whose precondition is false in its belief") != std::string::npos);
    }
    SECTION("UNRESOLVED says the domain has no communicate") {
        const std::string file = (tmp.path() / "silent.hatp").string();
        write_text(file, domain +
                             "attribute lamp : bool inferable at here = false;\n"
                             "action see() by human { effect at(self) = there; }\n"
                             "task look() by human { method lit when lamp { see(); } }\n"
                             "problem p {\n  init { at(robot) = here; at(human) = here; lamp = true; }\n"
                             "  belief human { lamp = false; }\n  agenda human { look(); }\n  first human;\n}\n");
        const auto run = run_hatp({"plan", file});
        INFO(run.err);
        CHECK(run.exit_code == 3);
        CHECK(run.err.find("UNRESOLVED") != std::string::npos);
        CHECK(run.err.find("the domain has no `communicate` declaration") != std::string::npos);
    }
    SECTION("UNRESOLVED names the attribute the `about` list excludes") {
        const std::string file = (tmp.path() / "excluded.hatp").string();
        write_text(file, domain +
                             "attribute lamp : bool inferable at here = false;\n"
                             "attribute door : bool inferable at here = false;\n"
                             "action see() by human { effect at(self) = there; }\n"
                             "task look() by human { method lit when lamp { see(); } }\n"
                             "communicate robot -> human { about door; }\n"
                             "problem p {\n  init { at(robot) = here; at(human) = here; lamp = true; }\n"
                             "  belief human { lamp = false; }\n  agenda human { look(); }\n  first human;\n}\n");
        const auto run = run_hatp({"plan", file});
        INFO(run.err);
        CHECK(run.exit_code == 3);
        CHECK(run.err.find("the `communicate` declaration's `about` list excludes `lamp`") != std::string::npos);
    }
    SECTION("ERROR names the source line and column, not a byte offset") {
        const std::string file = (tmp.path() / "extern.hatp").string();
        write_text(file, domain +
                             "extern function ready() : bool;\n"
                             "action go() by robot {\n  pre ready();\n  effect at(self) = there;\n}\n"
                             "problem p {\n  init { at(robot) = here; at(human) = here; }\n  agenda robot { go(); }\n}\n");
        const auto run = run_hatp({"plan", file, "--format", "json", "--no-stats"});
        INFO(run.err);
        CHECK(run.exit_code == 3);
        const auto failure = nlohmann::json::parse(run.out).at("failure");
        CHECK(failure.at("kind") == "ERROR");
        CHECK(failure.at("step") == "R:go()");
        CHECK(failure.at("message").get<std::string>().find("(at line 8, column 7)") != std::string::npos);
        CHECK(run.err.find("byte") == std::string::npos);
    }
}

TEST_CASE("outputs: plan FILE PROBLEM, --sweep S --row N, --init and --belief") {
    const auto positional = run_hatp({"plan", "examples/cooking.hatp", "scenario_b", "--format", "plans"});
    const auto option = run_hatp({"plan", "examples/cooking.hatp", "--problem", "scenario_b", "--format", "plans"});
    CHECK(positional.exit_code == 0);
    CHECK(positional.out == option.out);
    CHECK(run_hatp({"plan", "examples/cooking.hatp", "scenario_b", "--problem", "base"}).exit_code == 2);

    // Row n of the sweep plans exactly what the sweep's row n says.
    const auto tsv = run_hatp({"sweep", "examples/cooking.hatp", "--format", "tsv", "--beliefs", "observed"});
    std::istringstream lines(tsv.out);
    std::string header, line;
    std::getline(lines, header);
    for (int n = 0; n <= 77 && std::getline(lines, line); ++n) {
        if (n % 11 != 0) continue;
        const std::string expected = line.substr(line.rfind('\t') + 1);
        const auto row = run_hatp({"plan", "examples/cooking.hatp", "--sweep", "paper", "--row", std::to_string(n), "--format",
                                   "plans"});
        std::string plans = row.out;
        for (std::size_t at; (at = plans.find('\n')) != std::string::npos && at + 1 < plans.size();) plans.replace(at, 1, " / ");
        if (!plans.empty() && plans.back() == '\n') plans.pop_back();
        CHECK(plans == expected);
    }
    const auto beyond = run_hatp({"plan", "examples/cooking.hatp", "--sweep", "paper", "--row", "512"});
    CHECK(beyond.exit_code == 2);
    CHECK(beyond.err.find("numbered 0 to 511") != std::string::npos);

    // --init / --belief change the problem as writing it would.
    const auto overridden = run_hatp({"plan", "examples/cooking.hatp", "base", "--format", "plans", "--init",
                                      "salt_in_pot=true", "--belief", "salt_in_pot = false"});
    CHECK(overridden.exit_code == 0);
    CHECK(overridden.out.find("R:COM(salt_in_pot=true)") != std::string::npos);
    const auto bad = run_hatp({"plan", "examples/cooking.hatp", "base", "--init", "stove=banana"});
    CHECK(bad.exit_code == 2);
    CHECK(bad.err.find("banana") != std::string::npos);
    CHECK(run_hatp({"plan", "examples/cooking.hatp", "base", "--init", "stove"}).exit_code == 2);
}

TEST_CASE("outputs: sweep --merge of the shards' outputs is exactly the unsharded output") {
    TempDir tmp;
    struct Case {
        std::string file;
        std::vector<std::string> extra;
    };
    for (const Case& c : {Case{"examples/cooking.hatp", {}}, Case{"examples/box.hatp", {"--sweep", "full"}},
                          Case{"examples/cooking_2023.hatp", {"--semantics", "2023"}}}) {
        for (const std::string format : {"tsv", "json"}) {
            DYNAMIC_SECTION(c.file << " " << format) {
                std::vector<std::string> base = {"sweep", c.file, "--format", format, "--no-stats"};
                base.insert(base.end(), c.extra.begin(), c.extra.end());
                const auto whole = run_hatp(base);
                REQUIRE(whole.exit_code == 0);
                std::vector<std::string> merge = {"sweep", "--merge", "--no-stats"};
                for (int k = 0; k < 3; ++k) {
                    std::vector<std::string> shard = base;
                    shard.insert(shard.end(), {"--shard", std::to_string(k) + "/3", "--jobs", "2"});
                    const auto part = run_hatp(shard);
                    REQUIRE(part.exit_code == 0);
                    const std::string path = (tmp.path() / ("shard" + std::to_string(k) + "." + format)).string();
                    write_text(path, part.out);
                    merge.push_back(path);
                }
                // Given in any order.
                std::swap(merge[3], merge[5]);
                const auto merged = run_hatp(merge);
                INFO(merged.err);
                CHECK(merged.exit_code == 0);
                CHECK(merged.out == whole.out);
                if (format == "json") {
                    std::vector<std::string> table = merge;
                    table.insert(table.end(), {"--format", "table"});
                    std::vector<std::string> whole_table = {"sweep", c.file};
                    whole_table.insert(whole_table.end(), c.extra.begin(), c.extra.end());
                    CHECK(run_hatp(table).out == run_hatp(whole_table).out);
                }
            }
        }
    }
    SECTION("overlapping shards are refused") {
        const std::string path = (tmp.path() / "one.tsv").string();
        write_text(path, run_hatp({"sweep", "examples/cooking.hatp", "--format", "tsv", "--shard", "0/2"}).out);
        const auto merged = run_hatp({"sweep", "--merge", path, path});
        CHECK(merged.exit_code == 2);
        CHECK(merged.err.find("overlap") != std::string::npos);
    }
}

TEST_CASE("outputs: sweep rows carry cost, counts and the failure, and tables go side by side") {
    const auto json = nlohmann::json::parse(
        run_hatp({"sweep", "examples/cooking.hatp", "--format", "json", "--no-stats"}).out);
    const auto& row = json.at("rows").at(1);
    CHECK(row.at("values").at("salt_in_pot") == false);
    CHECK(row.at("observed").at("cost") == 6);
    CHECK(row.at("observed").at("human_waits") == 1);
    bool failure_seen = false;
    for (const auto& r : json.at("rows"))
        if (!r.at("omniscient").at("failure").is_null()) {
            failure_seen = true;
            CHECK(r.at("omniscient").at("failure").at("kind") == r.at("omniscient").at("result"));
            CHECK_FALSE(r.at("omniscient").at("failure").at("step").get<std::string>().empty());
        }
    CHECK(failure_seen);

    const auto markdown = run_hatp({"sweep", "examples/cooking.hatp", "examples/box.hatp", "--sweep", "paper", "--format",
                                    "markdown", "--decimals", "1"});
    CHECK(markdown.exit_code == 0);
    CHECK(markdown.out.find("| | cooking paper omniscient | cooking paper observed | box paper omniscient | box paper observed |") !=
          std::string::npos);
    CHECK(markdown.out.find("| S | 18.5 | 100.0 | 25.0 | 100.0 |") != std::string::npos);
    const auto latex = run_hatp({"sweep", "examples/cooking.hatp", "examples/box.hatp", "--sweep", "paper", "--format", "latex"});
    CHECK(latex.out.find("\\multicolumn{2}{c}{cooking paper} & \\multicolumn{2}{c}{box paper}") != std::string::npos);
    CHECK(run_hatp({"sweep", "examples/cooking.hatp", "examples/box.hatp"}).exit_code == 2);

    const auto by = run_hatp({"sweep", "examples/cooking.hatp", "--by", "first"});
    CHECK(by.out.find("\nby first\n  first = robot (256 problems)\n") != std::string::npos);
    CHECK(run_hatp({"sweep", "examples/cooking.hatp", "--by", "nope"}).exit_code == 2);
    CHECK(run_hatp({"sweep", "examples/cooking.hatp", "--jobs", "0", "--format", "tsv"}).out ==
          run_hatp({"sweep", "examples/cooking.hatp", "--format", "tsv"}).out);
}
