// The policy renderings of results planned under the 2023 rules (planning.md §9.3–§9.5), on a
// policy built by hand: the root's metrics and reported flags, DELAY steps, and at a robot
// choice the metrics of every alternative (they decide it); a policy without metrics (2022)
// shows none of it.
#include <hatp/hatp.hpp>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <string>

namespace {

hatp::Step step(hatp::AgentRole agent, hatp::StepKind kind, std::string name, std::int64_t cost) {
    hatp::Step s;
    s.agent = agent;
    s.kind = kind;
    s.name = std::move(name);
    s.cost = cost;
    return s;
}

// The robot has added salt out of the human's sight; acting now needs a communication (1, 0, 3,
// 0), delaying does not (0, 0, 4, 1) and dominates, so it is selected. Then a human choice
// whose mean has fractions.
hatp::Policy delayed_policy() {
    using hatp::AgentRole;
    using hatp::StepKind;
    hatp::Policy policy;
    policy.status = hatp::PlanStatus::solved;
    policy.cost = 3;
    policy.metrics = hatp::Metrics{0, 0, 4.5, 1};
    policy.delayed = true;
    policy.non_rel_div = true;

    hatp::PolicyNode root;
    root.choice = hatp::ChoiceKind::robot;
    root.children = {1, 2};
    root.selected_child = 1;
    root.solved = true;
    root.value = 3;
    root.choice_value = 3;  // no steps of its own
    root.metrics = hatp::Metrics{0, 0, 4.5, 1};

    hatp::PolicyNode act_now;
    act_now.steps.push_back(step(AgentRole::robot, StepKind::action, "add_salt", 1));
    hatp::Step told = step(AgentRole::robot, StepKind::communicate, "", 3);
    told.payload.push_back({"salt_in_pot", "true"});
    act_now.steps.push_back(told);
    act_now.steps.push_back(step(AgentRole::human, StepKind::action, "pour_pasta", 1));
    act_now.solved = true;
    act_now.value = 5;
    act_now.metrics = hatp::Metrics{1, 0, 3, 0};

    hatp::PolicyNode delay;
    delay.steps.push_back(step(AgentRole::robot, StepKind::delay, "", 0));
    delay.steps.push_back(step(AgentRole::human, StepKind::action, "move", 1));
    delay.steps.back().args = {"kitchen"};
    delay.choice = hatp::ChoiceKind::human;
    delay.children = {3, 4};
    delay.solved = true;
    delay.value = 3;
    delay.choice_value = 2;  // 3 less its own steps (DELAY 0, move 1)
    delay.metrics = hatp::Metrics{0, 0, 4.5, 1};

    hatp::PolicyNode short_end;
    short_end.steps.push_back(step(AgentRole::robot, StepKind::action, "add_salt", 1));
    short_end.steps.push_back(step(AgentRole::human, StepKind::action, "pour_pasta", 1));
    short_end.solved = true;
    short_end.value = 2;
    short_end.metrics = hatp::Metrics{0, 0, 4, 1};

    hatp::PolicyNode long_end = short_end;
    long_end.steps.push_back(step(AgentRole::robot, StepKind::idle, "", 0));
    long_end.value = 2;
    long_end.metrics = hatp::Metrics{0, 0, 5, 1};

    policy.nodes = {root, act_now, delay, short_end, long_end};
    policy.root = 0;
    return policy;
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

TEST_CASE("2023 tree: the root's figures, DELAY steps and each alternative's metrics", "[render][2023]") {
    const std::string tree = hatp::render_policy(delayed_policy(), hatp::PolicyFormat::tree);
    INFO(tree);
    CHECK(contains(tree, "solved, cost 3 (0 nodes, 0 states)\n"
                         "metrics (com, human_wait, length, delay): (0, 0, 4.5, 1)\n"
                         "com 0, human_wait 0, delayed 1, non_rel_div 1\n"
                         "initial divergences: none\n"));
    CHECK(contains(tree, "robot choice, value 3, metrics (0, 0, 4.5, 1), picks by metrics:\n"));
    CHECK(contains(tree, "  alternative 1, value 5, metrics (1, 0, 3, 0):\n"));
    CHECK(contains(tree, "  alternative 2 (selected), value 3, metrics (0, 0, 4.5, 1):\n"));
    CHECK(contains(tree, "R:DELAY  [cost 0]\n"));
    CHECK(contains(tree, "human choice, value 2, metrics (0, 0, 4.5, 1):\n"));
    CHECK(contains(tree, "alternative 2, value 2, metrics (0, 0, 5, 1):\n"));
}

TEST_CASE("2023 plans: the selected DELAY alternative's branches", "[render][2023]") {
    CHECK(hatp::render_policy(delayed_policy(), hatp::PolicyFormat::plans) ==
          "R:DELAY H:move(kitchen) R:add_salt() H:pour_pasta()\n"
          "R:DELAY H:move(kitchen) R:add_salt() H:pour_pasta() R:IDLE\n");
}

TEST_CASE("2023 json: metrics, com, human_wait, delayed, non_rel_div, and per-node metrics", "[render][2023]") {
    const auto json = nlohmann::json::parse(hatp::render_policy(delayed_policy(), hatp::PolicyFormat::json));
    CHECK(json["metrics"] == nlohmann::json::parse(R"({"com":0,"human_wait":0,"length":4.5,"delay":1})"));
    CHECK(json["com"] == false);
    CHECK(json["human_wait"] == false);
    CHECK(json["delayed"] == true);
    CHECK(json["non_rel_div"] == true);
    const auto& root = json["root"];
    CHECK(root["selected_child"] == 1);
    CHECK(root["children"][0]["metrics"]["com"] == 1);
    const auto& delay = root["children"][1];
    CHECK(delay["steps"][0]["kind"] == "delay");
    CHECK(delay["steps"][0]["step"] == "R:DELAY");
    CHECK(delay["metrics"]["length"] == 4.5);
    CHECK(delay["children"][1]["metrics"]["length"] == 5);
}

TEST_CASE("2023 dot: DELAY steps dashed, metrics on choices and on the edges to alternatives", "[render][2023]") {
    const std::string dot = hatp::render_policy(delayed_policy(), hatp::PolicyFormat::dot);
    INFO(dot);
    CHECK(contains(dot, "[label=\"R:DELAY\\ncost 0\", shape=box, style=\"dashed,filled\""));
    CHECK(contains(dot, "robot choice\\nvalue 3\\nmetrics (0, 0, 4.5, 1)\\npicks by metrics\""));
    // The edges give each alternative's value and metrics; the robot's pick is drawn bold, the other greyed.
    CHECK(contains(dot, "n0_end -> n1_0 [label=\"1: value 5\\nmetrics (1, 0, 3, 0)\", color=\"#bbbbbb\""));
    CHECK(contains(dot, "n0_end -> n2_0 [label=\"2: value 3\\nmetrics (0, 0, 4.5, 1)\\n(selected)\", penwidth=3"));
}

TEST_CASE("metrics print as the shortest text that reads back as the same double", "[render][2023]") {
    hatp::Policy policy = delayed_policy();
    policy.metrics = hatp::Metrics{1.0 / 3.0, 0.016927083333333332, 6.271809895833333, 1236067.5};
    const std::string tree = hatp::render_policy(policy, hatp::PolicyFormat::tree);
    CHECK(contains(tree, "(0.3333333333333333, 0.016927083333333332, 6.271809895833333, 1236067.5)"));
    const auto json = nlohmann::json::parse(hatp::render_policy(policy, hatp::PolicyFormat::json));
    CHECK(json["metrics"]["com"].get<double>() == 1.0 / 3.0);
    CHECK(json["metrics"]["delay"].get<double>() == 1236067.5);
}

TEST_CASE("a policy without metrics (the 2022 rules) shows none of the 2023 figures", "[render][2023]") {
    hatp::Policy policy = delayed_policy();
    policy.metrics.reset();
    for (auto& node : policy.nodes) node.metrics.reset();
    for (const auto format : {hatp::PolicyFormat::tree, hatp::PolicyFormat::json, hatp::PolicyFormat::dot}) {
        const std::string text = hatp::render_policy(policy, format);
        INFO(text);
        CHECK_FALSE(contains(text, "metrics"));
        CHECK_FALSE(contains(text, "non_rel_div"));
    }
}
