// Large domains: what the planner does at scale must be what it does on small ones. Long flat
// `and`/`or` chains (one n-ary node, left to right, short-circuit), many boxes, many divergences
// (docs/performance.md).
#include "planner_support.hpp"

#include <string>

using namespace planner_test;
using hatp::FailureKind;
using hatp::PlanStatus;

namespace {

std::string objects(const std::string& prefix, int n, const std::string& type) {
    std::string text = "object ";
    for (int i = 1; i <= n; ++i) text += (i > 1 ? ", " : "") + prefix + std::to_string(i);
    return text + " : " + type + ";\n";
}

std::string chain(const std::string& op, int n, const std::string& term) {
    std::string text;
    for (int i = 1; i <= n; ++i) text += (i > 1 ? " " + op + " " : "") + term + "(k" + std::to_string(i) + ")";
    return text;
}

} // namespace

TEST_CASE("a flat `and` chain of 2,000 operands is accepted and planned", "[planner][scale]") {
    const std::string text = domain_with("type key;\n" + objects("k", 2000, "key") + R"(
        attribute ok(x: key) : bool observable at here = true;
        attribute finished : bool observable at here = false;
        action finish() by robot { pre not finished and )" + chain("and", 2000, "ok") + R"(; effect finished = true; }
        problem p { init { at(robot) = here; at(human) = here; } agenda robot { finish(); } }
        problem blocked { init { at(robot) = here; at(human) = here; ok(k2000) = false; } agenda robot { finish(); } }
    )");
    const auto domain = load(text);
    const hatp::Policy solved = domain->plan("p");
    CHECK(solved.status == PlanStatus::solved);
    CHECK(joined(solved) == "R:finish()");
    // The last operand decides: the action waits, and both agents end inactive.
    const hatp::Policy blocked = domain->plan("blocked");
    CHECK(blocked.status == PlanStatus::unsolved);
}

TEST_CASE("a flat `or` chain of 2,000 operands is accepted and planned", "[planner][scale]") {
    const std::string text = domain_with("type key;\n" + objects("k", 2000, "key") + R"(
        attribute ok(x: key) : bool observable at here = false;
        attribute finished : bool observable at here = false;
        action finish() by robot { pre not finished and ()" + chain("or", 2000, "ok") + R"(); effect finished = true; }
        problem p { init { at(robot) = here; at(human) = here; ok(k2000) = true; } agenda robot { finish(); } }
    )");
    CHECK(joined(load(text)->plan("p")) == "R:finish()");
}

TEST_CASE("`and` and `or` chains are evaluated left to right and stop at the deciding operand", "[planner][scale]") {
    // `missing()` has no implementation: evaluating it is an ERROR, so reaching it shows.
    const std::string body = R"(
        extern function missing() : bool;
        attribute yes : bool observable at here = true;
        attribute no : bool observable at here = false;
        attribute finished : bool observable at here = false;
        action stop_and() by robot { pre not finished and yes and no and missing(); effect finished = true; }
        action stop_or() by robot { pre not finished and (no or yes or missing()); effect finished = true; }
        action reach_and() by robot { pre not finished and yes and yes and missing(); effect finished = true; }
        action reach_or() by robot { pre not finished and (no or no or missing()); effect finished = true; }
        problem stops_and { init { at(robot) = here; at(human) = here; } agenda robot { stop_and(); } }
        problem stops_or { init { at(robot) = here; at(human) = here; } agenda robot { stop_or(); } }
        problem reaches_and { init { at(robot) = here; at(human) = here; } agenda robot { reach_and(); } }
        problem reaches_or { init { at(robot) = here; at(human) = here; } agenda robot { reach_or(); } }
    )";
    const auto domain = load(domain_with(body));
    // `no` decides the `and` before `missing()`: the action is not applicable, the robot waits.
    const hatp::Policy stops_and = domain->plan("stops_and");
    CHECK(stops_and.status == PlanStatus::unsolved);
    REQUIRE(stops_and.failure);
    CHECK(stops_and.failure->kind != FailureKind::error);
    CHECK(joined(domain->plan("stops_or")) == "R:stop_or()");
    for (const char* problem : {"reaches_and", "reaches_or"}) {
        const hatp::Policy reached = domain->plan(problem);
        REQUIRE(reached.failure);
        CHECK(reached.failure->kind == FailureKind::error);
        CHECK(reached.failure->message.find("extern function `missing` has no implementation") == 0);
    }
}

TEST_CASE("a parenthesised `and` inside an `and` chain means the same as the flat chain", "[planner][scale]") {
    const std::string body = R"(
        attribute a : bool observable at here = true;
        attribute b : bool observable at here = true;
        attribute c : bool observable at here = false;
        attribute finished : bool observable at here = false;
        action flat() by robot { pre not finished and a and b and not c; effect finished = true; }
        action grouped() by robot { pre (not finished and (a and b)) and (not c); effect finished = true; }
        problem p { init { at(robot) = here; at(human) = here; } agenda robot { flat(); } }
        problem q { init { at(robot) = here; at(human) = here; } agenda robot { grouped(); } }
    )";
    const auto domain = load(domain_with(body));
    CHECK(joined(domain->plan("p")) == "R:flat()");
    CHECK(joined(domain->plan("q")) == "R:grouped()");
}
