// The library's stepper on its own (hatp::Stepper): it follows the same policy the planner
// returns, numbers and selects alternatives as the policy does, and explains communications by
// replanning.
#include <hatp/hatp.hpp>

#include <catch2/catch.hpp>

#include <string>

namespace {

std::shared_ptr<hatp::Domain> load(const std::string& relative) {
    auto loaded = hatp::load_file(std::string(HATP_SOURCE_DIR) + "/" + relative);
    REQUIRE(loaded.domain);
    return loaded.domain;
}

std::unique_ptr<hatp::Stepper> start(const std::shared_ptr<hatp::Domain>& domain, const std::string& problem,
                                     hatp::BeliefModel beliefs = hatp::BeliefModel::observed) {
    std::string error;
    hatp::PlanOptions options;
    options.beliefs = beliefs;
    auto stepper = hatp::Stepper::create(domain, problem, options, error);
    REQUIRE(stepper);
    CHECK(error.empty());
    return stepper;
}

std::string joined(const std::vector<hatp::Step>& steps) {
    std::string text;
    for (const auto& step : steps) text += (text.empty() ? "" : " ") + step.text();
    return text;
}

} // namespace

TEST_CASE("run follows the policy's first plan, on every example problem and both belief models") {
    for (const char* file : {"examples/cooking.hatp", "examples/box.hatp", "tests/repl/choices.hatp"}) {
        const auto domain = load(file);
        for (const auto model : {hatp::BeliefModel::observed, hatp::BeliefModel::omniscient}) {
            for (const auto& problem : domain->problems()) {
                hatp::PlanOptions options;
                options.beliefs = model;
                const hatp::Policy policy = domain->plan(problem, options);
                auto stepper = start(domain, problem, model);
                std::vector<hatp::Step> taken;
                const hatp::StepperStatus status = stepper->run(taken);
                INFO(file << " " << problem << " " << hatp::to_string(model));
                CHECK(status.ok());
                CHECK(stepper->at_end());
                std::string branch = joined(taken);
                if (const auto failure = stepper->end_failure())
                    branch += (branch.empty() ? "FAIL:" : " FAIL:") + std::string(hatp::to_string(failure->kind));
                REQUIRE(!policy.plans().empty());
                CHECK(branch == policy.plans().front());
                CHECK(stepper->step_number() == taken.size());
            }
        }
    }
}

TEST_CASE("options number the turn's alternatives with the policy's pick and values") {
    const auto domain = load("tests/repl/choices.hatp");
    auto stepper = start(domain, "pick");
    hatp::StepperOptions options = stepper->options();
    REQUIRE(options.actor == hatp::AgentRole::robot);
    REQUIRE(options.alternatives.size() == 2);
    CHECK(options.chosen == std::size_t{0});
    CHECK(joined(options.alternatives[0].steps) == "R:fill(box1)");
    CHECK(options.alternatives[0].value == 2);
    CHECK(options.alternatives[1].value == 6);
    CHECK(options.solved);
    CHECK(options.value == domain->plan("pick").cost);

    REQUIRE(stepper->step(1).ok());
    options = stepper->options();
    CHECK(options.actor == hatp::AgentRole::human);
    CHECK(!options.chosen);
    CHECK(options.alternatives.size() == 2);
    CHECK(!stepper->step(2).ok());
    CHECK(stepper->back().ok());
    CHECK(!stepper->back().ok());
    CHECK(stepper->step_number() == 0);
}

TEST_CASE("why replans without communication: IDL for the salt, NA for the door") {
    SECTION("cooking scenario_b") {
        auto stepper = start(load("examples/cooking.hatp"), "scenario_b");
        CHECK(!stepper->why().status.ok());
        std::vector<hatp::Step> taken;
        REQUIRE(stepper->run(taken).ok());
        const hatp::StepperExplanation why = stepper->why();
        REQUIRE(why.status.ok());
        CHECK(why.communication.text() == "R:COM(salt_in_pot=true)");
        REQUIRE(why.fixed.size() == 1);
        CHECK(why.fixed[0].instance == "salt_in_pot");
        CHECK(why.fixed[0].believed == "false");
        CHECK(why.fixed[0].truth == "true");
        CHECK(why.without.status == hatp::PlanStatus::unsolved);
        REQUIRE(why.without.failure);
        CHECK(why.without.failure->kind == hatp::FailureKind::idl);
    }
    SECTION("the door: the human would walk into it") {
        auto stepper = start(load("tests/repl/choices.hatp"), "door");
        REQUIRE(stepper->step(0).ok());
        const hatp::StepperExplanation why = stepper->why();
        REQUIRE(why.status.ok());
        CHECK(why.communication.text() == "R:COM(door=false)");
        CHECK(why.replanned_from == 0);
        REQUIRE(why.without.failure);
        CHECK(why.without.failure->kind == hatp::FailureKind::na);
        CHECK(why.without.failure->step == "H:go_through()");
    }
}

TEST_CASE("set is a replanned what-if, bad instances and values are messages") {
    const auto domain = load("tests/repl/choices.hatp");
    auto stepper = start(domain, "stuck");
    CHECK(!stepper->options().solved);
    CHECK(stepper->set("balls(box3)", "1", false).message == "there is no attribute instance `balls(box3)`");
    CHECK(!stepper->set("balls(box2)", "one", false).ok());
    CHECK(!stepper->set("door", "open", false).ok());
    CHECK(stepper->step_number() == 0);
    REQUIRE(stepper->set("balls( box2 )", "1", false).ok());
    CHECK(stepper->options().solved);
    CHECK(stepper->divergences().empty());  // the human is here and sees the ball
    REQUIRE(stepper->set("balls(box2)", "0", true).ok());
    REQUIRE(stepper->divergences().size() == 1);
    CHECK(stepper->divergences()[0].believed == "0");
    CHECK(stepper->moves().size() == 2);
    CHECK(stepper->values("door") == std::vector<std::string>{"false", "true"});
    CHECK(stepper->values("at(human)") == std::vector<std::string>{"here", "there"});
    CHECK(stepper->values("balls(box1)").empty());
}

TEST_CASE("moves replay onto a fresh stepper") {
    const auto domain = load("tests/repl/choices.hatp");
    auto first = start(domain, "pick");
    REQUIRE(first->step(1).ok());
    REQUIRE(first->set("balls(box1)", "4", false).ok());
    REQUIRE(first->step(1).ok());
    auto second = start(domain, "pick");
    for (const auto& move : first->moves()) REQUIRE(second->apply(move).ok());
    CHECK(second->step_number() == first->step_number());
    CHECK(joined(second->last_steps()) == joined(first->last_steps()));
    std::string error;
    CHECK(!hatp::Stepper::create(domain, "nope", {}, error));
    CHECK(error == "there is no problem `nope`");
    CHECK(!hatp::Stepper::create(domain, "pcik", {}, error));
    CHECK(error == "there is no problem `pcik`; did you mean `pick`?");
}

TEST_CASE("why after a DELAY replans from where the robot began delaying, with delay off") {
    const auto domain = load("examples/salt_delay.hatp");
    std::string error;
    hatp::PlanOptions options;
    options.semantics = hatp::Semantics::v2023;
    options.delay = true;
    auto stepper = hatp::Stepper::create(domain, "away", options, error);
    REQUIRE(stepper);
    CHECK(stepper->why().status.message == "no communication or DELAY on the path so far");
    REQUIRE(stepper->step(0).ok());  // H:grab_pasta()
    REQUIRE(stepper->step(1).ok());  // R:DELAY, the robot's pick
    REQUIRE(joined(stepper->last_steps()) == "R:DELAY");
    REQUIRE(stepper->step(0).ok());  // H:move(kitchen): the human is back, delaying ends

    const hatp::StepperExplanation why = stepper->why();
    REQUIRE(why.status.ok());
    CHECK(why.communication.kind == hatp::StepKind::delay);
    CHECK(why.step_number == 2);
    CHECK(why.replanned_from == 1);
    CHECK(why.fixed.empty());
    CHECK(why.without.status == hatp::PlanStatus::solved);
    CHECK(why.without.communicates);  // acting at once needs the communication the delay saved
    CHECK_FALSE(why.without.delayed);
    CHECK(why.without.plans() ==
          std::vector<std::string>{"R:add_salt() H:move(kitchen) R:IDLE R:COM(salt_in_pot=true) H:pour_pasta()"});
}
