// Problems changed by the host (PlanOptions::overrides): each override kind gives the same
// policy as the `.hatp` problem written with that change, and every bad override is a message.
#include <hatp/hatp.hpp>

#include <catch2/catch.hpp>

namespace {

std::shared_ptr<hatp::Domain> cooking() {
    auto loaded = hatp::load_file(HATP_SOURCE_DIR "/examples/cooking.hatp");
    REQUIRE(loaded.domain);
    return loaded.domain;
}

hatp::PlanOptions with(hatp::ProblemOverrides overrides) {
    hatp::PlanOptions options;
    options.overrides = std::move(overrides);
    return options;
}

} // namespace

TEST_CASE("overriding who acts first turns scenario A into scenario B", "[overrides]") {
    auto domain = cooking();
    hatp::ProblemOverrides overrides;
    overrides.first = hatp::AgentRole::human;
    const auto derived = domain->plan("scenario_a", with(overrides));
    const auto written = domain->plan("scenario_b");
    REQUIRE(written.status == hatp::PlanStatus::solved);
    CHECK(derived.plans() == written.plans());
    CHECK(hatp::render_policy(derived, hatp::PolicyFormat::tree) == hatp::render_policy(written, hatp::PolicyFormat::tree));
}

TEST_CASE("overriding init and belief turns scenario B into scenario C", "[overrides]") {
    auto domain = cooking();
    hatp::ProblemOverrides overrides;
    overrides.init = {{"pasta_at", "kitchen"}};
    overrides.belief = {{"pasta_at", "room"}};
    for (auto model : {hatp::BeliefModel::observed, hatp::BeliefModel::omniscient}) {
        auto options = with(overrides);
        options.beliefs = model;
        hatp::PlanOptions plain;
        plain.beliefs = model;
        const auto derived = domain->plan("scenario_b", options);
        const auto written = domain->plan("scenario_c", plain);
        CHECK(derived.status == written.status);
        CHECK(derived.plans() == written.plans());
    }
}

TEST_CASE("a belief override replaces the problem's own belief of that instance", "[overrides]") {
    auto domain = cooking();
    hatp::ProblemOverrides overrides;
    overrides.belief = {{"pasta_at", "kitchen"}};  // scenario C's human believes room
    const auto derived = domain->plan("scenario_c", with(overrides));
    CHECK(derived.initial_divergences.empty());
}

TEST_CASE("agenda overrides replace an agent's agenda", "[overrides]") {
    auto domain = cooking();
    hatp::ProblemOverrides overrides;
    overrides.robot_agenda = std::vector<std::string>{"move(room)"};
    overrides.human_agenda = std::vector<std::string>{};
    const auto policy = domain->plan("scenario_a", with(overrides));
    REQUIRE(policy.status == hatp::PlanStatus::solved);
    REQUIRE(policy.plans().size() == 1);
    CHECK(policy.plans()[0].find("R:move(room)") != std::string::npos);
    CHECK(policy.plans()[0].find("cook") == std::string::npos);
    CHECK(policy.plans()[0].find("add_salt") == std::string::npos);
}

TEST_CASE("overrides reach the stepper", "[overrides]") {
    auto domain = cooking();
    hatp::PlanOptions options;
    options.overrides.init = {{"stove", "on"}};
    std::string error;
    auto stepper = hatp::Stepper::create(domain, "scenario_a", options, error);
    REQUIRE(stepper);
    bool found = false;
    for (const auto& entry : stepper->state())
        if (entry.instance == "stove") found = entry.value == "on";
    CHECK(found);
    options.overrides.init = {{"stove", "lit"}};
    CHECK_FALSE(hatp::Stepper::create(domain, "scenario_a", options, error));
    CHECK(error.find("`lit` is not a value of `stove`") != std::string::npos);
}

TEST_CASE("bad overrides are messages, and plan to an ERROR", "[overrides]") {
    auto domain = cooking();
    auto message = [&](hatp::ProblemOverrides overrides) { return domain->check_overrides("scenario_a", overrides); };
    hatp::ProblemOverrides ok;
    ok.init = {{"at( robot )", "room"}};
    ok.robot_agenda = std::vector<std::string>{" move( kitchen ) ", "cook()"};
    CHECK(message(ok) == "");

    hatp::ProblemOverrides unknown_instance;
    unknown_instance.init = {{"at(dog)", "room"}};
    CHECK(message(unknown_instance) == "init: there is no attribute instance `at(dog)`");
    hatp::ProblemOverrides bad_value;
    bad_value.belief = {{"salt_in_pot", "yes"}};
    CHECK(message(bad_value) == "belief: `yes` is not a value of `salt_in_pot` (bool: `true` or `false`)");
    hatp::ProblemOverrides unknown_task;
    unknown_task.human_agenda = std::vector<std::string>{"dance()"};
    CHECK(message(unknown_task) == "human agenda: the human has no task or action `dance`");
    hatp::ProblemOverrides robot_only;
    robot_only.human_agenda = std::vector<std::string>{"pour_pasta(1)"};
    CHECK(message(robot_only).find("takes 0 arguments") != std::string::npos);
    hatp::ProblemOverrides bad_argument;
    bad_argument.robot_agenda = std::vector<std::string>{"move(salt)"};
    CHECK(message(bad_argument).find("`salt` is not a value of parameter `p` of `move`") != std::string::npos);
    hatp::ProblemOverrides not_a_call;
    not_a_call.robot_agenda = std::vector<std::string>{"move(kitchen"};
    CHECK(message(not_a_call).find("is not a call") != std::string::npos);
    CHECK(domain->check_overrides("nowhere", ok) == "no problem named `nowhere`");

    const auto policy = domain->plan("scenario_a", with(unknown_instance));
    CHECK(policy.status == hatp::PlanStatus::unsolved);
    REQUIRE(policy.failure);
    CHECK(policy.failure->kind == hatp::FailureKind::error);
    CHECK(policy.failure->message == "init: there is no attribute instance `at(dog)`");
}
