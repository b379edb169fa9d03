// The modelling rules of extensions.md X1–X6, one annotated domain per case in
// tests/planner/modelling/. Each file states its expected results in its header:
//
//   // expect PROBLEM MODEL [2023]: COST | BRANCH / BRANCH ...
//   // fails PROBLEM MODEL [2023]: KIND [at STEP]: MESSAGE
//
// MODEL is `observed` or `omniscient`; `2023` plans with the 2023 rules. A problem with a
// `fails` line must be unsolved with exactly that failure; one without must be solved. The
// branches are those `hatp plan --format plans` prints, joined by " / ".
#include "planner_support.hpp"

#include "planner/render.hpp"

#include <hatp/hatp.hpp>

#include <catch2/catch.hpp>

#include <filesystem>
#include <map>
#include <tuple>
#include <string>
#include <vector>

namespace {

struct Key {
    std::string problem;
    hatp::BeliefModel model = hatp::BeliefModel::observed;
    bool v2023 = false;
    bool operator<(const Key& o) const {
        return std::tie(problem, model, v2023) < std::tie(o.problem, o.model, o.v2023);
    }
};

// `PROBLEM MODEL [2023]` before the colon.
Key parse_key(const std::string& text) {
    std::vector<std::string> words;
    std::size_t at = 0;
    while (at < text.size()) {
        const std::size_t end = text.find(' ', at);
        const std::string word = text.substr(at, end == std::string::npos ? std::string::npos : end - at);
        if (!word.empty()) words.push_back(word);
        if (end == std::string::npos) break;
        at = end + 1;
    }
    REQUIRE(words.size() >= 2);
    Key key;
    key.problem = words[0];
    REQUIRE((words[1] == "observed" || words[1] == "omniscient"));
    key.model = words[1] == "observed" ? hatp::BeliefModel::observed : hatp::BeliefModel::omniscient;
    key.v2023 = words.size() > 2 && words[2] == "2023";
    return key;
}

std::string failure_text(const hatp::Failure& failure) {
    std::string text = hatp::to_string(failure.kind);
    if (!failure.step.empty()) text += " at " + failure.step;
    if (!failure.message.empty()) text += ": " + failure.message;
    return text;
}

std::string model_text(const Key& key) {
    return key.problem + " " + hatp::to_string(key.model) + (key.v2023 ? " 2023" : "");
}

} // namespace

TEST_CASE("modelling rules X1-X6: every annotated case plans as its header says") {
    const std::filesystem::path dir = std::string(HATP_SOURCE_DIR) + "/tests/planner/modelling";
    std::size_t files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        if (entry.path().extension() != ".hatp") continue;
        ++files;
        const std::string text = planner_test::read_file(entry.path().string());
        INFO("case " << entry.path().filename().string());
        std::map<Key, std::string> expected, fails;
        std::size_t line_start = 0;
        while (line_start < text.size()) {
            std::size_t line_end = text.find('\n', line_start);
            if (line_end == std::string::npos) line_end = text.size();
            const std::string line = text.substr(line_start, line_end - line_start);
            line_start = line_end + 1;
            for (const std::string prefix : {"// expect ", "// fails "}) {
                if (line.rfind(prefix, 0) != 0) continue;
                const std::size_t colon = line.find(':', prefix.size());
                REQUIRE(colon != std::string::npos);
                const Key key = parse_key(line.substr(prefix.size(), colon - prefix.size()));
                (prefix == "// expect " ? expected : fails)[key] = line.substr(colon + 2);
            }
        }
        REQUIRE_FALSE(expected.empty());
        const auto domain = planner_test::load(text);
        for (const auto& [key, want] : expected) {
            INFO("problem " << model_text(key));
            hatp::PlanOptions options;
            options.beliefs = key.model;
            options.semantics = key.v2023 ? hatp::Semantics::v2023 : hatp::Semantics::v2022;
            const hatp::Policy policy = domain->plan(key.problem, options);
            // The cost as every output prints it (X7), then the branches.
            const std::string cost = hatp::render::number(policy.cost);
            CHECK(cost + " | " + planner_test::joined(policy) == want);
            const auto failing = fails.find(key);
            if (failing == fails.end()) {
                CHECK(policy.status == hatp::PlanStatus::solved);
            } else {
                CHECK(policy.status == hatp::PlanStatus::unsolved);
                REQUIRE(policy.failure);
                CHECK(failure_text(*policy.failure) == failing->second);
            }
        }
        for (const auto& [key, _] : fails) {
            INFO("a `fails` line without its `expect` line: " << model_text(key));
            CHECK(expected.count(key) == 1);
        }
    }
    CHECK(files >= 10);
}

TEST_CASE("X5: the weights of a human choice's alternatives are shown in the tree, JSON and DOT, and only then") {
    const auto domain = planner_test::load(
        planner_test::read_file(std::string(HATP_SOURCE_DIR) + "/tests/planner/modelling/weights.hatp"));
    const hatp::Policy weighted = domain->plan("weighted");
    const std::string tree = hatp::render_policy(weighted, hatp::PolicyFormat::tree);
    CHECK(tree.find("alternative 1, value 1, weight 5, by drink.enjoy:") != std::string::npos);
    CHECK(tree.find("alternative 2, value 5, weight 1, by drink.grumble:") != std::string::npos);
    CHECK(tree.find("human choice, value 1.6666666666666667:") != std::string::npos);
    const std::string json = hatp::render_policy(weighted, hatp::PolicyFormat::json);
    CHECK(json.find("\"weight\":5") != std::string::npos);
    const std::string dot = hatp::render_policy(weighted, hatp::PolicyFormat::dot);
    CHECK(dot.find("[label=\"1: value 1\\nweight 5\\nby drink.enjoy\"") != std::string::npos);
    CHECK(dot.find("[label=\"2: value 5\\nweight 1\\nby drink.grumble\"") != std::string::npos);
    // Without weights, nothing changes in the outputs.
    const hatp::Policy plain = domain->plan("plain");
    for (auto format : {hatp::PolicyFormat::tree, hatp::PolicyFormat::json, hatp::PolicyFormat::dot})
        CHECK(hatp::render_policy(plain, format).find("weight") == std::string::npos);
}
