// The planning semantics (../shared/spec/planning.md) one rule at a time, each on a small domain
// written for it.
#include "planner_support.hpp"

#include <nlohmann/json.hpp>

using namespace planner_test;
using hatp::BeliefModel;
using hatp::FailureKind;
using hatp::PlanStatus;

TEST_CASE("situation assessment runs before the first step") {
    // The human wrongly believes the lamp is off. Where the lamp is visible, it learns the truth
    // before acting; elsewhere the robot must tell it.
    const std::string text = domain_with(R"(
        attribute lamp : bool observable at here;
        action read() by human { pre lamp; }
        communicate robot -> human;
        problem together {
          init { at(robot) = here; at(human) = here; lamp = true; }
          belief human { lamp = false; }
          agenda human { read(); }
          first human;
        }
        problem apart {
          init { at(robot) = here; at(human) = there; lamp = true; }
          belief human { lamp = false; }
          agenda human { read(); }
          first human;
        }
    )");
    const auto together = plan(text, "together");
    CHECK(together.initial_divergences.empty());
    CHECK(joined(together) == "H:read()");

    const auto apart = plan(text, "apart");
    CHECK(divergence_texts(apart.initial_divergences) == std::vector<std::string>{"lamp: false (true)"});
    CHECK(joined(apart) == "R:COM(lamp=true) H:read()");
}

TEST_CASE("robot actions are observed only by a co-present human, judged after the action") {
    // `door` is inferable: only watching the robot open it (or being told) updates the belief.
    const std::string text = domain_with(R"(
        attribute door : bool inferable at here = false;
        action open_door() by robot { effect door = true; }
        action move(p: place) by robot, human { done at(self) == p; effect at(self) = p; }
        action go_through() by human { pre door; }
        communicate robot -> human;
        problem watched {
          init { at(robot) = here; at(human) = here; }
          agenda robot { open_door(); }
          agenda human { move(here); go_through(); }
        }
        problem unwatched {
          init { at(robot) = here; at(human) = there; }
          agenda robot { open_door(); }
          agenda human { move(here); go_through(); }
        }
    )");
    // Watched: the human saw the door open; no communication.
    const auto watched = plan(text, "watched");
    CHECK(joined(watched) == "R:open_door() H:go_through()");
    CHECK(watched.nodes[watched.root].steps[0].divergences.empty());

    // Unwatched: the human was elsewhere; back here it does not know, and is told.
    const auto unwatched = plan(text, "unwatched");
    CHECK(joined(unwatched) == "R:open_door() H:move(here) R:IDLE R:COM(door=true) H:go_through()");
    const auto& first = unwatched.nodes[unwatched.root].steps[0];
    REQUIRE(first.divergences.size() == 1);
    CHECK(first.divergences[0].instance == "door");

    // Omniscient: every effect reaches everyone, nothing to tell.
    CHECK(joined(plan(text, "unwatched", BeliefModel::omniscient)) == "R:open_door() H:move(here) R:IDLE H:go_through()");
}

TEST_CASE("effects_differ: `x = x + 1` versus `x += 1` under a wrong belief") {
    // The human believes one ball, there are two. `set` sets the actor's belief plus one: computed
    // from the belief it gives 2, from the truth 3, so the robot first aligns the count. `add` adds
    // one to whatever the target holds: no difference, no communication.
    const std::string text = domain_with(R"(
        attribute balls : int inferable at here;
        action put_set() by robot { effect balls = balls + 1; }
        action put_add() by robot { effect balls += 1; }
        communicate robot -> human;
        problem with_set {
          init { at(robot) = here; at(human) = here; balls = 2; }
          belief human { balls = 1; }
          agenda robot { put_set(); }
        }
        problem with_add {
          init { at(robot) = here; at(human) = here; balls = 2; }
          belief human { balls = 1; }
          agenda robot { put_add(); }
        }
    )");
    const auto with_set = plan(text, "with_set");
    CHECK(joined(with_set) == "R:COM(balls=2) R:put_set()");
    CHECK(with_set.nodes[with_set.root].steps[1].divergences.empty());

    const auto with_add = plan(text, "with_add");
    CHECK(joined(with_add) == "R:put_add()");
    // The human saw one more ball go in: it now believes 2, the truth is 3.
    const auto& after = with_add.nodes[with_add.root].steps[0].divergences;
    REQUIRE(after.size() == 1);
    CHECK(after[0].believed == "2");
    CHECK(after[0].truth == "3");
}

namespace {
const std::string two_facts = R"(
    attribute a : bool hidden;
    attribute b : bool hidden;
    attribute c : bool hidden;
    action go() by human { pre a and b; }
    problem p {
      init { at(robot) = here; at(human) = here; a = true; b = true; c = true; }
      belief human { a = false; b = false; c = false; }
      agenda human { go(); }
      first human;
    }
)";
}

TEST_CASE("a relevant divergence that needs two attributes at once") {
    // Neither `a` nor `b` alone makes `go` applicable in the belief: the smallest set has both,
    // in divergence order, and leaves the irrelevant `c` alone.
    const auto policy = plan(domain_with(two_facts + "communicate robot -> human { cost 4; }"), "p");
    CHECK(policy.status == PlanStatus::solved);
    CHECK(joined(policy) == "R:COM(a=true,b=true) H:go()");
    const auto& com = policy.nodes[policy.root].steps[0];
    CHECK(com.cost == 4);
    REQUIRE(com.divergences.size() == 1);
    CHECK(com.divergences[0].instance == "c");
}

TEST_CASE("UNRESOLVED when the channel may not talk about the attribute") {
    const auto restricted = plan(domain_with(two_facts + "communicate robot -> human { about a, c; }"), "p");
    CHECK(restricted.status == PlanStatus::unsolved);
    REQUIRE(restricted.failure);
    CHECK(restricted.failure->kind == FailureKind::unresolved);
    CHECK(joined(restricted) == "FAIL:UNRESOLVED");

    const auto silent = plan(domain_with(two_facts), "p");  // no channel at all
    REQUIRE(silent.failure);
    CHECK(silent.failure->kind == FailureKind::unresolved);
}

TEST_CASE("deadlock after each agent's last two steps are inactive") {
    const std::string text = domain_with(R"(
        attribute ready : bool observable at here = false;
        action start() by robot, human { pre ready; }
        problem p {
          init { at(robot) = here; at(human) = here; }
          agenda robot { start(); }
          agenda human { start(); }
        }
    )");
    for (auto model : {BeliefModel::omniscient, BeliefModel::observed}) {
        const auto policy = plan(text, "p", model);
        REQUIRE(policy.failure);
        CHECK(policy.failure->kind == FailureKind::idl);
        CHECK(policy.failure->step == "H:WAIT");
        CHECK(joined(policy) == "R:WAIT H:WAIT R:WAIT H:WAIT FAIL:IDL");
    }
}

TEST_CASE("a trigger puts its subtasks in front of the agenda after a step") {
    const std::string text = domain_with(R"(
        attribute alarm : bool observable at here = false;
        attribute safe : bool observable at here = false;
        action ring() by robot { effect alarm = true; }
        action hide() by human { effect safe = true; }
        action read() by human { }
        trigger take_cover by human when alarm and not safe { hide(); }
        problem p {
          init { at(robot) = here; at(human) = here; }
          agenda robot { ring(); }
          agenda human { read(); }
        }
    )");
    const auto policy = plan(text, "p");
    CHECK(joined(policy) == "R:ring() H:hide() R:IDLE H:read()");
}

TEST_CASE("a robot choice takes the cheapest solved child, a human choice is worth the mean") {
    const std::string text = domain_with(R"(
        attribute done_r : bool observable at here = false;
        attribute done_h : bool observable at here = false;
        action quick() by robot { effect done_r = true; cost 1; }
        action slow() by robot { effect done_r = true; cost 5; }
        action stroll() by human { effect done_h = true; cost 1; }
        action run() by human { effect done_h = true; cost 3; }
        task work() by robot { method expensive { slow(); } method cheap { quick(); } }
        task play() by human { method walk { stroll(); } method jog { run(); } }
        problem robot_only {
          init { at(robot) = here; at(human) = here; }
          agenda robot { work(); }
        }
        problem human_only {
          init { at(robot) = here; at(human) = here; }
          agenda human { play(); }
          first human;
        }
    )");
    const auto r = plan(text, "robot_only");
    CHECK(r.status == PlanStatus::solved);
    const auto& root = r.nodes[r.root];
    CHECK(root.choice == hatp::ChoiceKind::robot);
    REQUIRE(root.children.size() == 2);
    REQUIRE(root.selected_child);
    CHECK(*root.selected_child == 1);
    CHECK(r.nodes[root.children[0]].value == 5);
    CHECK(r.nodes[root.children[1]].value == 1);
    CHECK(r.cost == 1);
    CHECK(r.plans() == std::vector<std::string>{"R:quick()"});  // only the selected child's branches

    const auto h = plan(text, "human_only");
    const auto& hroot = h.nodes[h.root];
    CHECK(hroot.choice == hatp::ChoiceKind::human);
    CHECK(h.cost == 2);  // (1 + 3) / 2
    CHECK(h.plans() == std::vector<std::string>{"H:stroll()", "H:run()"});

    const auto json = nlohmann::json::parse(hatp::render_policy(h, hatp::PolicyFormat::json));
    CHECK(json["status"] == "solved");
    CHECK(json["failure"].is_null());
    CHECK(json["cost"] == 2);
    CHECK(json["root"]["choice"] == "human");
    CHECK(json["root"]["children"].size() == 2);
    CHECK(json["root"]["children"][1]["steps"][0]["step"] == "H:run()");
    CHECK(json["root"]["children"][1]["steps"][0]["cost"] == 3);
    CHECK(json["plans"].size() == 2);
    CHECK(json["stats"]["nodes"].get<int>() >= 1);
}

namespace {
const std::string countdown = R"(
    attribute n : int hidden;
    action tick() by robot { pre n > 0; effect n -= 1; }
    task count_down() by robot {
      done n == 0;
      method step { tick(); count_down(); }
    }
    problem long_plan {
      init { at(robot) = here; at(human) = here; n = 100000; }
      agenda robot { count_down(); }
    }
    problem short_plan {
      init { at(robot) = here; at(human) = here; n = 50; }
      agenda robot { count_down(); }
    }
)";
}

TEST_CASE("LIMIT: the node limit stops the search with the statistics so far") {
    const auto policy = plan(domain_with(countdown), "short_plan", BeliefModel::observed, 10);
    CHECK(policy.status == PlanStatus::limit);
    REQUIRE(policy.failure);
    CHECK(policy.failure->kind == FailureKind::limit);
    CHECK(policy.stats.nodes == 10);
    CHECK(joined(policy) == "FAIL:LIMIT");
    CHECK(plan(domain_with(countdown), "short_plan").status == PlanStatus::solved);
}

TEST_CASE("a plan of 200,000 steps without exhausting the stack") {
    const auto policy = plan(domain_with(countdown), "long_plan");
    CHECK(policy.status == PlanStatus::solved);
    REQUIRE(policy.nodes.size() == 1);
    const auto& steps = policy.nodes[policy.root].steps;
    CHECK(steps.size() == 200000);  // 100,000 ticks and 100,000 human IDLEs
    CHECK(steps.front().text() == "R:tick()");
    CHECK(steps.back().text() == "H:IDLE");
    CHECK(policy.cost == 100000);
    // Every rendering walks it without recursion.
    CHECK(hatp::render_policy(policy, hatp::PolicyFormat::plans).size() > 1000000);
    CHECK(!hatp::render_policy(policy, hatp::PolicyFormat::tree).empty());
    CHECK(!hatp::render_policy(policy, hatp::PolicyFormat::json).empty());
    CHECK(!hatp::render_policy(policy, hatp::PolicyFormat::dot).empty());
}

TEST_CASE("a self-expanding task ends in ERROR, not in a stack overflow") {
    const std::string text = domain_with(R"(
        task forever() by robot { method again { forever(); } }
        problem p {
          init { at(robot) = here; at(human) = here; }
          agenda robot { forever(); }
        }
    )");
    const auto policy = plan(text, "p");
    CHECK(policy.status == PlanStatus::unsolved);
    REQUIRE(policy.failure);
    CHECK(policy.failure->kind == FailureKind::error);
    CHECK(policy.failure->message.find("forever") != std::string::npos);
}

TEST_CASE("a branch that comes back to a state on its own path ends in LOOP") {
    // The robot paces between two places for ever; the human has nothing to do.
    const std::string text = domain_with(R"(
        action move(p: place) by robot { effect at(self) = p; }
        task pace() by robot {
          method go when at(self) == here { move(there); pace(); }
          method back when at(self) == there { move(here); pace(); }
        }
        problem p {
          init { at(robot) = here; at(human) = here; }
          agenda robot { pace(); }
        }
    )");
    const auto policy = plan(text, "p");
    REQUIRE(policy.failure);
    CHECK(policy.failure->kind == FailureKind::loop);
    // The history of inactive steps is part of the state: the first repeat comes one round later.
    CHECK(joined(policy) ==
          "R:move(there) H:IDLE R:move(here) H:IDLE R:move(there) H:IDLE R:move(here) H:IDLE FAIL:LOOP");
}

TEST_CASE("NO_METHOD makes the agent wait and keeps the expanded agenda") {
    const std::string text = domain_with(R"(
        attribute light : bool observable at here = false;
        action switch_on() by robot { effect light = true; }
        action read() by human { }
        action nap() by human { }
        task evening() by human { method m { nap(); study(); } }
        task study() by human { method lit when light { read(); } }
        problem p {
          init { at(robot) = here; at(human) = here; }
          agenda robot { switch_on(); }
          agenda human { evening(); }
          first human;
        }
        problem dark {
          init { at(robot) = here; at(human) = here; }
          agenda human { study(); }
          first human;
        }
    )");
    // The human naps, then `study` has no applicable method until the light is on.
    CHECK(joined(plan(text, "p")) == "H:nap() R:switch_on() H:read()");
    CHECK(joined(plan(text, "dark")) == "H:WAIT R:IDLE H:WAIT R:IDLE FAIL:IDL");
}

TEST_CASE("a communication can be the last step of a successful branch") {
    // The human believes the letter is not posted yet; it is. With a true belief it has nothing
    // left to do, so the robot tells it, and the branch ends there.
    const std::string text = domain_with(R"(
        attribute posted : bool hidden;
        action post() by human { done posted; effect posted = true; }
        communicate robot -> human;
        problem p {
          init { at(robot) = here; at(human) = here; posted = true; }
          belief human { posted = false; }
          agenda human { post(); }
          first human;
        }
    )");
    const auto policy = plan(text, "p");
    CHECK(policy.status == PlanStatus::solved);
    CHECK(joined(policy) == "R:COM(posted=true)");
    CHECK(policy.cost == 3);
}

TEST_CASE("the robot's alignment stays when it then waits") {
    // The human believes the gate is open; the robot's `pass` needs it open. Its precondition
    // holds in the belief only, so the effects differ: the robot corrects the belief first, then
    // waits (pre false in the truth), and the human, who now knows, opens the gate.
    const std::string text = domain_with(R"(
        attribute gate : bool hidden;
        action pass() by robot { pre gate; }
        action open_gate() by human { done gate; effect gate = true; }
        communicate robot -> human;
        problem p {
          init { at(robot) = here; at(human) = here; gate = false; }
          belief human { gate = true; }
          agenda robot { pass(); }
          agenda human { open_gate(); }
        }
    )");
    const auto policy = plan(text, "p");
    CHECK(joined(policy) == "R:COM(gate=false) R:WAIT H:open_gate() R:pass()");
    const auto& steps = policy.nodes[policy.root].steps;
    REQUIRE(steps.size() == 4);
    CHECK(steps[1].kind == hatp::StepKind::wait);
    CHECK(steps[1].cost == 0);
    CHECK(steps[1].divergences.empty());
}

TEST_CASE("the failure reported: first steps of every alternative before anything deeper") {
    // Alternative 1 fails two steps in (NA on `late`), alternative 2 on its own first step (NA on
    // `early`): the second is reported.
    const std::string text = domain_with(R"(
        attribute key : bool hidden = false;
        action early() by human { pre key; }
        action fine() by human { }
        action late() by human { pre key; }
        task choose() by human {
          method a { fine(); late(); }
          method b { early(); }
        }
        problem p {
          init { at(robot) = here; at(human) = here; }
          belief human { key = true; }
          agenda human { choose(); }
          first human;
        }
    )");
    const auto policy = plan(text, "p", BeliefModel::omniscient);
    CHECK(policy.status == PlanStatus::unsolved);
    REQUIRE(policy.failure);
    CHECK(policy.failure->kind == FailureKind::na);
    CHECK(policy.failure->step == "H:early()");
    CHECK(policy.plans() == std::vector<std::string>{"H:fine() R:IDLE FAIL:NA", "FAIL:NA"});
}

TEST_CASE("cost overrides for WAIT and IDLE") {
    const std::string text = domain_with(R"(
        attribute ready : bool observable at here = false;
        action prepare() by robot { effect ready = true; cost 2; }
        action start() by human { pre ready; }
        action relax() by human { }
        cost wait(human) 7;
        cost idle(robot) 1;
        problem p {
          init { at(robot) = here; at(human) = here; }
          agenda robot { prepare(); }
          agenda human { start(); relax(); }
          first human;
        }
    )");
    const auto policy = plan(text, "p");
    CHECK(joined(policy) == "H:WAIT R:prepare() H:start() R:IDLE H:relax()");
    CHECK(policy.cost == 12);  // WAIT 7, prepare 2, start 1, IDLE 1, relax 1
}
