// The planner's answers never depend on how the search shares work, values are exact, and the
// human's refinement is compared on the expansion its first action came from (extensions.md
// X8.1–X8.3). Each case file in tests/planner/cases/ states the answer in its header.
#include "planner_support.hpp"

#include <hatp/hatp.hpp>

#include <catch2/catch.hpp>

using hatp::BeliefModel;
using planner_test::joined;
using planner_test::plan;
using planner_test::read_file;

namespace {

std::string case_file(const std::string& name) {
    return read_file(std::string(HATP_SOURCE_DIR) + "/tests/planner/cases/" + name + ".hatp");
}

} // namespace

TEST_CASE("X8.1: a shared result is not reused where a state inside it lies above") {
    const std::string text = case_file("shared_result_hides_loop");
    for (auto model : {BeliefModel::omniscient, BeliefModel::observed}) {
        INFO(hatp::to_string(model));
        const auto policy = plan(text, "pr", model);
        CHECK(policy.status == hatp::PlanStatus::solved);
        CHECK(policy.cost == 3.75);
        CHECK(joined(policy) == "H:a() R:go() H:x() R:finish() / H:a() R:go() H:y() / H:b() R:finish()");
    }
}

TEST_CASE("X8.1: the same search state reached twice in a cycle-free domain is still shared") {
    // Two human orders lead to the same state; its result is computed once.
    const std::string text = planner_test::domain_with(
        "attribute p : bool observable at here = false;\n"
        "attribute q : bool observable at here = false;\n"
        "action sp() by human { effect p = true; }\n"
        "action sq() by human { effect q = true; }\n"
        "action work() by robot { pre p and q; }\n"
        "task h() by human { method pq { sp(); sq(); } method qp { sq(); sp(); } }\n"
        "task r() by robot { method m { work(); } }\n"
        "problem pr { init { at(robot) = here; at(human) = here; } agenda human { h(); } agenda robot { r(); }"
        " first human; }\n");
    const auto policy = plan(text, "pr", BeliefModel::observed);
    CHECK(policy.status == hatp::PlanStatus::solved);
    CHECK(policy.cost == 3);
    CHECK(joined(policy) == "H:sp() R:WAIT H:sq() R:work() / H:sq() R:WAIT H:sp() R:work()");
}

TEST_CASE("X8.2: a tie in exact arithmetic goes to the first alternative") {
    const std::string text = case_file("tie_floating_point");
    for (auto model : {BeliefModel::omniscient, BeliefModel::observed}) {
        INFO(hatp::to_string(model));
        const auto policy = plan(text, "pr", model);
        CHECK(policy.status == hatp::PlanStatus::solved);
        CHECK(policy.cost == 7.0 / 3.0);
        CHECK(joined(policy) == "R:ra() H:h0() / R:ra() H:h0() / R:ra() H:h1()");
    }
}

TEST_CASE("X8.3: the refined lists are the expansion the first action came from, not the rest of the agenda") {
    const std::string text = case_file("refinement_rest_of_agenda");
    for (auto model : {BeliefModel::omniscient, BeliefModel::observed}) {
        INFO(hatp::to_string(model));
        const auto policy = plan(text, "pr", model);
        CHECK(policy.status == hatp::PlanStatus::solved);
        CHECK(policy.cost == 1);
        CHECK(joined(policy) == "H:a()");
    }
    SECTION("without a channel there is nothing to resolve either") {
        std::string silent = text;
        const auto at = silent.find("communicate robot -> human;");
        REQUIRE(at != std::string::npos);
        silent.erase(at, std::string("communicate robot -> human;").size());
        const auto policy = plan(silent, "pr", BeliefModel::observed);
        CHECK(policy.status == hatp::PlanStatus::solved);
        CHECK(joined(policy) == "H:a()");
    }
}

TEST_CASE("X8.3: a difference inside the expansion still is relevant") {
    // The believed expansion of t1 is [a(), b()], the true one [a(), c()]: same first action,
    // different rest of the expansion, so the robot tells the human.
    const std::string text = planner_test::domain_with(
        "attribute d : bool inferable = false;\n"
        "communicate robot -> human;\n"
        "action a() by human { cost 1; }\n"
        "action b() by human { cost 1; }\n"
        "action c() by human { cost 1; }\n"
        "task t1() by human { method mb when d { a(); b(); } method mc when not d { a(); c(); } }\n"
        "problem pr { init { at(robot) = here; at(human) = here; } belief human { d = true; }"
        " agenda human { t1(); } first human; }\n");
    const auto policy = plan(text, "pr", BeliefModel::observed);
    CHECK(policy.status == hatp::PlanStatus::solved);
    CHECK(joined(policy) == "R:COM(d=false) H:a() R:IDLE H:c()");
}

TEST_CASE("X8.6: quantifiers range over bool") {
    const std::string text = planner_test::domain_with(
        "attribute lit : bool observable at here = false;\n"
        "action flip() by robot { pre exists v : bool (v == lit and not v); effect forall v : bool { if v { lit = v; } } }\n"
        "action check() by robot { pre forall v : bool (v == lit or v != lit); cost 0; }\n"
        "task t() by robot { method m { flip(); check(); } }\n"
        "problem pr { init { at(robot) = here; at(human) = here; } agenda robot { t(); } }\n");
    const auto policy = plan(text, "pr", BeliefModel::observed);
    CHECK(policy.status == hatp::PlanStatus::solved);
    CHECK(joined(policy) == "R:flip() H:IDLE R:check()");
}

TEST_CASE("X8.8: an assignment whose value leaves the attribute's type ends the branch naming the action") {
    // `spot : place | agent` may hold an agent; `seat : place` may not. The checker accepts the
    // assignment (the types overlap); the run-time value decides.
    const std::string text = planner_test::domain_with(
        "attribute spot : place | agent inferable = here;\n"
        "attribute seat : place inferable = here;\n"
        "action grab() by human { effect spot = self; cost 1; }\n"
        "action sit() by human { effect seat = spot; cost 1; }\n"
        "task t() by human { method m { grab(); sit(); } }\n"
        "problem pr { init { at(robot) = here; at(human) = here; } agenda human { t(); } first human; }\n");
    for (auto model : {BeliefModel::omniscient, BeliefModel::observed}) {
        INFO(hatp::to_string(model));
        const auto policy = plan(text, "pr", model);
        CHECK(policy.status == hatp::PlanStatus::unsolved);
        REQUIRE(policy.failure);
        CHECK(policy.failure->kind == hatp::FailureKind::error);
        CHECK(policy.failure->step == "H:sit()");
        CHECK(policy.failure->message.find("`seat` cannot be human") != std::string::npos);
    }
    SECTION("also when the error is met while the robot compares the human's belief and the truth") {
        // The human believes `spot` is `there` (a place), the truth is the human itself: the
        // relevance check computes `sit()` from both and meets the bad value first.
        std::string diverging = text;
        diverging.replace(diverging.find("first human; }"), 14,
                          "belief human { spot = there; } first human; }");
        diverging.replace(diverging.find("method m { grab(); sit(); }"), 27, "method m { sit(); }");
        diverging.replace(diverging.find("init { at(robot) = here;"), 24, "init { spot = human; at(robot) = here;");
        diverging += "communicate robot -> human;\n";
        const auto policy = plan(diverging, "pr", BeliefModel::observed);
        REQUIRE(policy.failure);
        CHECK(policy.failure->kind == hatp::FailureKind::error);
        CHECK(policy.failure->step == "H:sit()");
    }
}
