// The three Cooking Pasta scenarios of examples/cooking.hatp, step by step, in both belief
// models, against the reference implementation's rows 72, 73 and 9 of the oracle
// (../shared/oracle/cooking.tsv), with the reference's names translated to the example's
// (`pot_fire` → `stove`, `salt_added` → `salt_in_pot`, `turn_on_pot_fire` → `turn_on_stove`).
#include "planner_support.hpp"

using namespace planner_test;
using hatp::BeliefModel;

namespace {

std::string cooking() { return read_file(std::string(HATP_SOURCE_DIR) + "/examples/cooking.hatp"); }

std::vector<std::string> texts(const hatp::Policy& policy) {
    std::vector<std::string> out;
    const auto& node = policy.nodes[policy.root];
    for (const auto& step : node.steps) out.push_back(step.text());
    return out;
}

} // namespace

TEST_CASE("scenario_a (oracle row 72): the same plan in both models, no communication") {
    const std::string expected =
        "R:add_salt() H:move(room) R:turn_on_stove() H:grab_pasta() R:IDLE H:move(kitchen) R:IDLE H:pour_pasta()";
    for (auto model : {BeliefModel::omniscient, BeliefModel::observed}) {
        const auto policy = plan(cooking(), "scenario_a", model);
        INFO(hatp::to_string(model));
        CHECK(policy.status == hatp::PlanStatus::solved);
        CHECK(joined(policy) == expected);
        CHECK(policy.cost == 6);  // six actions of cost 1, two robot IDLEs of cost 0
        CHECK(policy.nodes.size() == 1);  // no choice anywhere: one run of steps
    }
}

TEST_CASE("scenario_b (oracle row 73): the human misses the salt and is told just before pouring") {
    const auto omniscient = plan(cooking(), "scenario_b", BeliefModel::omniscient);
    CHECK(omniscient.status == hatp::PlanStatus::solved);
    CHECK(joined(omniscient) ==
          "H:move(room) R:add_salt() H:grab_pasta() R:turn_on_stove() H:move(kitchen) R:IDLE H:pour_pasta()");

    const auto observed = plan(cooking(), "scenario_b", BeliefModel::observed);
    CHECK(observed.status == hatp::PlanStatus::solved);
    CHECK(joined(observed) ==
          "H:move(room) R:add_salt() H:grab_pasta() R:turn_on_stove() H:move(kitchen) R:IDLE "
          "R:COM(salt_in_pot=true) H:pour_pasta()");
    CHECK(observed.cost == 9);  // six actions and one communication of cost 3

    const auto& steps = observed.nodes[observed.root].steps;
    REQUIRE(steps.size() == 8);
    // The salt goes in while the human is in the room: it does not see it.
    CHECK(steps[1].text() == "R:add_salt()");
    REQUIRE(steps[1].divergences.size() == 1);
    CHECK(steps[1].divergences[0].instance == "salt_in_pot");
    CHECK(steps[1].divergences[0].believed == "false");
    CHECK(steps[1].divergences[0].truth == "true");
    // The stove is lit while the human is away too; it sees it on coming back.
    CHECK(steps[3].divergences.size() == 2);
    CHECK(steps[4].text() == "H:move(kitchen)");
    CHECK(steps[4].divergences.size() == 1);
    // The communication carries exactly the relevant divergence and removes it.
    CHECK(steps[6].kind == hatp::StepKind::communicate);
    CHECK(steps[6].agent == hatp::AgentRole::robot);
    CHECK(steps[6].cost == 3);
    REQUIRE(steps[6].payload.size() == 1);
    CHECK(steps[6].payload[0].instance == "salt_in_pot");
    CHECK(steps[6].payload[0].value == "true");
    CHECK(steps[6].divergences.empty());
}

TEST_CASE("scenario_c (oracle row 9): omniscient fails NA, observed sees the pasta from the start") {
    const auto omniscient = plan(cooking(), "scenario_c", BeliefModel::omniscient);
    CHECK(omniscient.status == hatp::PlanStatus::unsolved);
    REQUIRE(omniscient.failure);
    CHECK(omniscient.failure->kind == hatp::FailureKind::na);
    CHECK(omniscient.failure->step == "H:grab_pasta()");
    CHECK(joined(omniscient) == "H:move(room) R:add_salt() FAIL:NA");
    CHECK(divergence_texts(omniscient.initial_divergences) == std::vector<std::string>{"pasta_at: room (kitchen)"});

    const auto observed = plan(cooking(), "scenario_c", BeliefModel::observed);
    CHECK(observed.status == hatp::PlanStatus::solved);
    CHECK(joined(observed) == "H:grab_pasta() R:add_salt() H:WAIT R:turn_on_stove() H:pour_pasta()");
    // Situation assessment before the first step: the human is in the kitchen with the pasta.
    CHECK(observed.initial_divergences.empty());
    CHECK(texts(observed)[2] == "H:WAIT");
    CHECK(observed.nodes[observed.root].steps[2].cost == 2);
    CHECK(observed.cost == 6);  // four actions and one human WAIT of cost 2
}

TEST_CASE("the cooking renderings are well formed") {
    const auto policy = plan(cooking(), "scenario_b", BeliefModel::observed);
    const std::string tree = hatp::render_policy(policy, hatp::PolicyFormat::tree);
    CHECK(tree.find("R:COM(salt_in_pot=true)  [cost 3]") != std::string::npos);
    CHECK(tree.find("human believes salt_in_pot = false (truth true)") != std::string::npos);
    CHECK(hatp::render_policy(policy, hatp::PolicyFormat::plans) ==
          "H:move(room) R:add_salt() H:grab_pasta() R:turn_on_stove() H:move(kitchen) R:IDLE "
          "R:COM(salt_in_pot=true) H:pour_pasta()\n");
    const std::string dot = hatp::render_policy(policy, hatp::PolicyFormat::dot);
    CHECK(dot.rfind("digraph policy {", 0) == 0);
    CHECK(dot.find("shape=note") != std::string::npos);  // the communication
    CHECK(dot.find("shape=doublecircle") != std::string::npos);  // success
}
