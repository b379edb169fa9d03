// The 2023 rules (planning.md §9) one rule at a time, on small domains written for the rules the
// reference's results do not pin down (tests/sweep/oracle_2023_test.cpp covers the rest).
#include "planner_support.hpp"

using namespace planner_test;
using hatp::ChoiceKind;
using hatp::FailureKind;
using hatp::PlanStatus;

namespace {

hatp::Policy plan_2023(const std::string& text, const std::string& problem, bool delay) {
    hatp::PlanOptions options;
    options.semantics = hatp::Semantics::v2023;
    options.delay = delay;
    return load(text)->plan(problem, options);
}

// Every branch of the whole tree, selected or not, in tree order.
std::vector<std::string> whole_tree(const hatp::Policy& policy, std::uint32_t node, std::string prefix = "") {
    const hatp::PolicyNode& n = policy.nodes[node];
    for (const auto& step : n.steps) prefix += (prefix.empty() ? "" : " ") + step.text();
    if (n.children.empty()) return {prefix};
    std::vector<std::string> out;
    for (const auto child : n.children) {
        auto below = whole_tree(policy, child, prefix);
        out.insert(out.end(), below.begin(), below.end());
    }
    return out;
}

// The robot salts the water out of the human's sight; serving needs the human to know (the
// robot's `serve` has effects that differ in the human's belief), so the robot tells it, unless
// it postpones salting until the human can see it (delay).
std::string salt_domain(const std::string& human_part) {
    return domain_with(R"(
        attribute salted : bool inferable at here = false;
        attribute served : bool observable at here = false;
        action salt() by robot { effect salted = true; }
        action serve() by robot { effect served = salted; }
        action move(p: place) by robot, human { done at(self) == p; effect at(self) = p; }
        action work() by human { }
        action rest() by human { }
        communicate robot -> human;
    )" + human_part);
}

} // namespace

TEST_CASE("2023 rules: delay without them, or with the omniscient model, is an ERROR, not a crash") {
    const std::string text = salt_domain(R"(
        problem p { init { at(robot) = here; at(human) = there; } agenda robot { salt(); } first robot; }
    )");
    const auto domain = load(text);
    hatp::PlanOptions delay_alone;
    delay_alone.delay = true;
    const auto a = domain->plan("p", delay_alone);
    CHECK(a.status == PlanStatus::unsolved);
    REQUIRE(a.failure);
    CHECK(a.failure->kind == FailureKind::error);
    CHECK(a.failure->message.find("2023") != std::string::npos);
    hatp::PlanOptions omniscient;
    omniscient.semantics = hatp::Semantics::v2023;
    omniscient.beliefs = hatp::BeliefModel::omniscient;
    const auto b = domain->plan("p", omniscient);
    CHECK(b.status == PlanStatus::unsolved);
    REQUIRE(b.failure);
    CHECK(b.failure->kind == FailureKind::error);
    CHECK_FALSE(b.metrics);
    // The stepper refuses them the same way, with the message.
    std::string error;
    CHECK_FALSE(hatp::Stepper::create(domain, "p", delay_alone, error));
    CHECK(error == a.failure->message);
}

TEST_CASE("2023 rules: at a dominance tie the robot keeps the first alternative (9.3.3)") {
    const std::string text = domain_with(R"(
        action a() by robot { }
        action b() by robot { }
        task t() by robot { method one { a(); } method two { b(); b(); } }
        problem p { init { at(robot) = here; at(human) = here; } agenda robot { t(); } first robot; }
    )");
    const auto policy = plan_2023(text, "p", false);
    REQUIRE(policy.status == PlanStatus::solved);
    const auto& root = policy.nodes[policy.root];
    CHECK(root.choice == ChoiceKind::robot);
    REQUIRE(root.selected_child);
    CHECK(*root.selected_child == 0);
    // The second is longer and would cost more, but length and cost never decide; equal
    // (com, h_wait) keeps the first.
    CHECK(policy.plans() == std::vector<std::string>{"R:a()"});
    REQUIRE(policy.metrics);
    CHECK(policy.metrics->length == 1);
    CHECK_FALSE(policy.communicates);
}

TEST_CASE("2023 rules: a robot turn that starts with a communication is a human-kind choice (9.1, 9.2.2)") {
    const std::string text = domain_with(R"(
        attribute n : int inferable at here = 1;
        action bump() by robot { effect n = n + 1; }
        action other() by robot { }
        action other2() by robot { }
        task t() by robot { method one { bump(); } method two { other(); other2(); } }
        communicate robot -> human;
        problem p {
          init { at(robot) = here; at(human) = there; n = 1; }
          belief human { n = 0; }
          agenda robot { t(); }
          first robot;
        }
    )");
    const auto policy = plan_2023(text, "p", false);
    REQUIRE(policy.status == PlanStatus::solved);
    const auto& root = policy.nodes[policy.root];
    // The communication bump() needs comes before both alternatives, and the turn is then valued
    // like a human choice: every branch is in the policy, and the metrics are the means.
    REQUIRE(root.steps.size() == 1);
    CHECK(root.steps[0].text() == "R:COM(n=1)");
    CHECK(root.choice == ChoiceKind::human);
    CHECK(policy.plans() ==
          std::vector<std::string>{"R:COM(n=1) R:bump()", "R:COM(n=1) R:other() H:IDLE R:other2()"});
    REQUIRE(policy.metrics);
    CHECK(policy.metrics->com == 1);
    CHECK(policy.metrics->length == 2);  // (1 + 3) / 2
}

TEST_CASE("2023 rules: delaying an unseen action until the human can see it (D1-D4, D7, D9)") {
    const std::string text = salt_domain(R"(
        problem p {
          init { at(robot) = here; at(human) = there; }
          agenda robot { salt(); serve(); }
          agenda human { move(here); work(); }
          first robot;
        }
    )");
    const auto without = plan_2023(text, "p", false);
    CHECK(without.plans() == std::vector<std::string>{"R:salt() H:move(here) R:COM(salted=true) R:serve() H:work()"});
    CHECK(without.communicates);
    CHECK_FALSE(without.delayed);

    const auto with = plan_2023(text, "p", true);
    REQUIRE(with.status == PlanStatus::solved);
    const auto& root = with.nodes[with.root];
    // The turn had one alternative: with its DELAY alternative it is a robot choice, and the DELAY
    // alternative (no communication) dominates. Delaying stops once the agents are together (D4).
    CHECK(root.choice == ChoiceKind::robot);
    CHECK(whole_tree(with, with.root) ==
          std::vector<std::string>{"R:salt() H:move(here) R:COM(salted=true) R:serve() H:work()",
                                   "R:DELAY H:move(here) R:salt() H:work() R:serve()"});
    CHECK(with.plans() == std::vector<std::string>{"R:DELAY H:move(here) R:salt() H:work() R:serve()"});
    CHECK(with.delayed);
    CHECK_FALSE(with.communicates);
    REQUIRE(with.metrics);
    CHECK(with.metrics->delay == 1);
    CHECK(with.metrics->length == 5);
}

TEST_CASE("2023 rules: a DELAY alternative whose human runs out of work is abandoned (D6)") {
    const std::string text = salt_domain(R"(
        problem p {
          init { at(robot) = here; at(human) = there; }
          agenda robot { salt(); serve(); }
          agenda human { work(); }
          first robot;
        }
    )");
    const auto policy = plan_2023(text, "p", true);
    REQUIRE(policy.status == PlanStatus::solved);
    // Delaying, the human works and has nothing left while still apart: the DELAY alternative is
    // removed as if it had never been added, and the turn is no choice.
    CHECK(whole_tree(policy, policy.root) ==
          std::vector<std::string>{"R:salt() H:work() R:COM(salted=true) R:serve()"});
    CHECK(policy.nodes[policy.root].choice == ChoiceKind::none);
    CHECK_FALSE(policy.delayed);
}

TEST_CASE("2023 rules: a choice ends delaying, and a DELAY alternative below another is built (D5, D8)") {
    const std::string text = salt_domain(R"(
        task pastime() by human { method working { work(); } method resting { rest(); } }
        problem p {
          init { at(robot) = here; at(human) = there; }
          agenda robot { salt(); serve(); }
          agenda human { pastime(); }
          first robot;
        }
    )");
    const auto policy = plan_2023(text, "p", true);
    REQUIRE(policy.status == PlanStatus::solved);
    // Inside the DELAY alternative the human's choice ends delaying: the robot salts (unseen) at
    // once, and the communication that follows requests a DELAY alternative at that later turn,
    // which the human then abandons (its agenda is empty).
    CHECK(whole_tree(policy, policy.root) ==
          std::vector<std::string>{"R:salt() H:work() R:COM(salted=true) R:serve()",
                                   "R:salt() H:rest() R:COM(salted=true) R:serve()",
                                   "R:DELAY H:work() R:salt() H:IDLE R:COM(salted=true) R:serve()",
                                   "R:DELAY H:rest() R:salt() H:IDLE R:COM(salted=true) R:serve()"});
    // Both have one communication on every branch: the act-now alternative stays.
    CHECK(policy.plans() == std::vector<std::string>{"R:salt() H:work() R:COM(salted=true) R:serve()",
                                                     "R:salt() H:rest() R:COM(salted=true) R:serve()"});
}

TEST_CASE("2023 rules: a branch with a divergence that never matters sets non_rel_div (9.5)") {
    const std::string text = salt_domain(R"(
        problem p {
          init { at(robot) = here; at(human) = there; }
          agenda robot { salt(); }
          agenda human { work(); }
          first robot;
        }
    )");
    const auto policy = plan_2023(text, "p", true);
    REQUIRE(policy.status == PlanStatus::solved);
    CHECK(policy.plans() == std::vector<std::string>{"R:salt() H:work()"});
    CHECK(policy.non_rel_div);
    CHECK_FALSE(policy.communicates);
}

TEST_CASE("2023 rules: the robot goes on delaying while the agents are apart (D4)") {
    const std::string text = salt_domain(R"(
        problem p {
          init { at(robot) = here; at(human) = there; }
          agenda robot { salt(); serve(); }
          agenda human { work(); move(here); rest(); }
          first robot;
        }
    )");
    const auto policy = plan_2023(text, "p", true);
    REQUIRE(policy.status == PlanStatus::solved);
    CHECK(whole_tree(policy, policy.root) ==
          std::vector<std::string>{"R:salt() H:work() R:COM(salted=true) R:serve() H:move(here) R:IDLE H:rest()",
                                   "R:DELAY H:work() R:DELAY H:move(here) R:salt() H:rest() R:serve()"});
    CHECK(policy.plans() == std::vector<std::string>{"R:DELAY H:work() R:DELAY H:move(here) R:salt() H:rest() R:serve()"});
    REQUIRE(policy.metrics);
    CHECK(policy.metrics->delay == 2);
    CHECK(policy.metrics->length == 7);
}

TEST_CASE("2023 rules: the stepper walks the same tree, DELAY alternatives included, and picks as 9.3") {
    const std::string text = salt_domain(R"(
        problem p {
          init { at(robot) = here; at(human) = there; }
          agenda robot { salt(); serve(); }
          agenda human { work(); move(here); rest(); }
          first robot;
        }
    )");
    hatp::PlanOptions options;
    options.semantics = hatp::Semantics::v2023;
    options.delay = true;
    std::string error;
    auto stepper = hatp::Stepper::create(load(text), "p", options, error);
    REQUIRE(stepper);
    const hatp::StepperOptions first = stepper->options();
    REQUIRE(first.alternatives.size() == 2);
    CHECK(first.alternatives[1].steps.at(0).text() == "R:DELAY");
    REQUIRE(first.chosen);
    CHECK(*first.chosen == 1);
    REQUIRE(first.alternatives[0].metrics);
    REQUIRE(first.alternatives[1].metrics);
    CHECK(first.alternatives[0].metrics->com == 1);
    CHECK(first.alternatives[1].metrics->delay == 2);
    // `run` follows the policy: inside the DELAY alternative the robot delays again while apart.
    std::vector<hatp::Step> taken;
    REQUIRE(stepper->run(taken).ok());
    std::string text_taken;
    for (const auto& step : taken) text_taken += (text_taken.empty() ? "" : " ") + step.text();
    CHECK(text_taken == "R:DELAY H:work() R:DELAY H:move(here) R:salt() H:rest() R:serve()");
    // The act-now alternative, stepped into by hand, communicates.
    while (stepper->step_number() > 0) REQUIRE(stepper->back().ok());
    REQUIRE(stepper->step(0).ok());
    taken.clear();
    REQUIRE(stepper->run(taken).ok());
    text_taken.clear();
    for (const auto& step : taken) text_taken += (text_taken.empty() ? "" : " ") + step.text();
    CHECK(text_taken == "H:work() R:COM(salted=true) R:serve() H:move(here) R:IDLE H:rest()");
    // `why` explains the last communication by replanning from before it without communicating.
    const hatp::StepperExplanation why = stepper->why();
    REQUIRE(why.status.ok());
    CHECK(why.communication.text() == "R:COM(salted=true)");
    CHECK_FALSE(why.without.nodes.empty());
}

namespace {

// Every branch the stepper can walk from where it stands, in alternative order (each
// alternative taken, explored, and taken back).
void walk(hatp::Stepper& stepper, const std::string& prefix, std::vector<std::string>& out) {
    const hatp::StepperOptions turn = stepper.options();
    REQUIRE(turn.error.empty());
    if (turn.at_end || turn.alternatives.empty()) {
        out.push_back(prefix);
        return;
    }
    for (std::size_t k = 0; k < turn.alternatives.size(); ++k) {
        REQUIRE(stepper.step(k).ok());
        std::string next = prefix;
        for (const auto& step : stepper.last_steps()) next += (next.empty() ? "" : " ") + step.text();
        walk(stepper, next, out);
        REQUIRE(stepper.back().ok());
    }
}

} // namespace

TEST_CASE("2023 rules: on reference problems with delay, the stepper's tree and picks are the planner's") {
    struct Case {
        const char* file;
        const char* problem;
    };
    // Cooking problems 195 and 289 and box problem 1 of the reference's sweeps: a DELAY below a
    // human choice, a human wait, and a DELAY alternative the robot takes.
    const Case cases[] = {
        {"examples/cooking_2023.hatp", R"(
            problem extra {
              init { at(robot) = kitchen; at(human) = room; pasta_at = room; salt_in_pot = false; stove = off; }
              belief human { pasta_at = kitchen; stove = on; }
              agenda robot { cook(); come_clean_counter(); }
              agenda human { cook(); }
              first human;
            })"},
        {"examples/cooking_2023.hatp", R"(
            problem extra {
              init { at(robot) = room; at(human) = kitchen; pasta_at = kitchen; salt_in_pot = true; stove = off; }
              belief human { salt_in_pot = false; }
              agenda robot { cook(); come_clean_counter(); }
              agenda human { cook(); }
              first human;
            })"},
        {"examples/box_2023.hatp", R"(
            problem extra {
              init { at(robot) = place1; at(human) = place1; bucket = 6; }
              agenda robot { work(); }
              agenda human { work(); }
              first human;
            })"},
    };
    for (const Case& c : cases) {
        INFO(c.file << c.problem);
        const auto domain = load(read_file(std::string(HATP_SOURCE_DIR) + "/" + c.file) + c.problem);
        hatp::PlanOptions options;
        options.semantics = hatp::Semantics::v2023;
        options.delay = true;
        const hatp::Policy policy = domain->plan("extra", options);
        REQUIRE(policy.status == PlanStatus::solved);
        std::string error;
        auto stepper = hatp::Stepper::create(domain, "extra", options, error);
        REQUIRE(stepper);
        std::vector<std::string> walked;
        walk(*stepper, "", walked);
        CHECK(walked == whole_tree(policy, policy.root));
        std::vector<hatp::Step> taken;
        REQUIRE(stepper->run(taken).ok());
        std::string run;
        for (const auto& step : taken) run += (run.empty() ? "" : " ") + step.text();
        CHECK(run == policy.plans().front());
    }
}

TEST_CASE("2023 rules: the node limit holds in the tree search, with and without delay") {
    const std::string text =
        read_file(std::string(HATP_SOURCE_DIR) + "/examples/cooking_2023.hatp") + R"(
            problem extra {
              init { at(robot) = kitchen; at(human) = room; pasta_at = room; salt_in_pot = false; stove = off; }
              belief human { pasta_at = kitchen; stove = on; }
              agenda robot { cook(); come_clean_counter(); }
              agenda human { cook(); }
              first human;
            })";
    const auto domain = load(text);
    for (const bool delay : {false, true}) {
        hatp::PlanOptions options;
        options.semantics = hatp::Semantics::v2023;
        options.delay = delay;
        const auto whole = domain->plan("extra", options);
        REQUIRE(whole.status == PlanStatus::solved);
        options.max_nodes = whole.stats.nodes - 1;
        const auto limited = domain->plan("extra", options);
        CHECK(limited.status == PlanStatus::limit);
        REQUIRE(limited.failure);
        CHECK(limited.failure->kind == FailureKind::limit);
        options.max_nodes = whole.stats.nodes;
        CHECK(domain->plan("extra", options).status == PlanStatus::solved);
    }
}

TEST_CASE("2023 rules: co-presence at the start of a human turn ends delaying (D4)") {
    // Salting, the robot walks away: the human, who stays, does not see it. Postponed, the DELAY
    // starts where both are together, so delaying ends at once, at the human's turn; the human
    // then leaves, and the robot (no longer delaying, though they are apart) salts and follows,
    // seen where it arrives. Were delaying judged at robot turns only, the robot would delay
    // again and the human wait for ever (a LOOP).
    const std::string text = domain_with(R"(
        attribute salted : bool inferable at here = false;
        action salt_and_go() by robot { effect { salted = true; at(self) = there; } }
        action move(p: place) by human { done at(self) == p; effect at(self) = p; }
        action eat() by human { pre salted; }
        communicate robot -> human;
        problem p {
          init { at(robot) = here; at(human) = here; }
          agenda robot { salt_and_go(); }
          agenda human { move(there); eat(); }
          first robot;
        }
    )");
    const auto policy = plan_2023(text, "p", true);
    REQUIRE(policy.status == PlanStatus::solved);
    CHECK(whole_tree(policy, policy.root) ==
          std::vector<std::string>{"R:salt_and_go() H:move(there) R:IDLE R:COM(salted=true) H:eat()",
                                   "R:DELAY H:move(there) R:salt_and_go() H:eat()"});
    CHECK(policy.plans() == std::vector<std::string>{"R:DELAY H:move(there) R:salt_and_go() H:eat()"});
}

TEST_CASE("2023 rules: a tree too large to explore stops at the node limit or the timeout") {
    // 25 human choices in a row, both alternatives leading to the same state: the 2022 search
    // shares the states, but the 2023 rules explore the tree (metrics count from the root), 2^25
    // branches. The limits stop it with LIMIT.
    const std::string text = domain_with(R"(
        attribute n : int hidden;
        action left() by human { pre n > 0; effect n -= 1; }
        action right() by human { pre n > 0; effect n -= 1; }
        task choose() by human {
          done n == 0;
          method a { left(); choose(); }
          method b { right(); choose(); }
        }
        problem p {
          init { at(robot) = here; at(human) = here; n = 25; }
          agenda human { choose(); }
          first human;
        }
    )");
    const auto domain = load(text);
    hatp::PlanOptions options;
    options.semantics = hatp::Semantics::v2023;
    options.max_nodes = 100000;
    const auto by_nodes = domain->plan("p", options);
    CHECK(by_nodes.status == PlanStatus::limit);
    REQUIRE(by_nodes.failure);
    CHECK(by_nodes.failure->message.find("node limit") != std::string::npos);
    options.max_nodes = 0;
    options.timeout_seconds = 0.2;
    const auto by_time = domain->plan("p", options);
    CHECK(by_time.status == PlanStatus::limit);
    REQUIRE(by_time.failure);
    CHECK(by_time.failure->kind == FailureKind::limit);
}

// Found by fuzz_plan (docs/fuzzing.md): a run-time error while the robot's turn compares an
// action's effects (here an extern function without implementation in its precondition) ended
// the process under the 2023 rules; it ends the branch with ERROR naming the action (X8.8).
TEST_CASE("2023 rules: an error while comparing the robot's action ends the branch with ERROR, not the process") {
    const std::string text = R"(domain d;
place kitchen, room;
agent robot controllable;
agent human uncontrollable;
attribute at(a: agent) : place observable position;
extern function distance(a: place, b: place) : int;
action go(p: place) by robot { pre distance(at(self), p) < 3; effect at(self) = p; }
task t() by robot { method m { go(room); } }
problem p { init { at(robot) = kitchen; at(human) = room; } agenda robot { t(); } }
)";
    for (const bool delay : {false, true}) {
        const hatp::Policy policy = plan_2023(text, "p", delay);
        CHECK(policy.status == hatp::PlanStatus::unsolved);
        REQUIRE(policy.failure);
        CHECK(policy.failure->kind == hatp::FailureKind::error);
        CHECK(policy.failure->step == "R:go(room)");
        CHECK(policy.failure->message.find("`distance` has no implementation") != std::string::npos);
    }
}
