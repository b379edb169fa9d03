// Every limit holds everywhere (docs/limits.md): the node limit and the timeout stop a search
// inside one expression evaluation or one effect collection, not only between search nodes; a
// limit met by the stepper is reported with its own message; a host function's exception ends a
// branch, and running out of memory is reported as exactly that. No test here measures time:
// each domain would run for hours without the limit it exercises, so a limit that does not hold
// shows as a test that does not finish.
#include "planner_support.hpp"

#include <new>
#include <stdexcept>

using namespace planner_test;
using hatp::FailureKind;
using hatp::PlanStatus;

namespace {

// Ten places, and six nested quantifiers over them: 10^6 evaluations of the body (the most the
// checker accepts in one expression).
const std::string ten_places = domain_with(R"(
    place p2, p3, p4, p5, p6, p7, p8, p9;
    attribute lit(p: place) : bool hidden = false;
    attribute count : int hidden = 0;
)");

const std::string six_nested = "exists a: place (exists b: place (exists c: place (exists d: place "
                               "(exists e: place (exists f: place (lit(f) and a == b))))))";

hatp::PlanOptions limited(std::uint64_t max_nodes, double timeout_seconds) {
    hatp::PlanOptions options;
    options.max_nodes = max_nodes;
    options.timeout_seconds = timeout_seconds;
    return options;
}

} // namespace

TEST_CASE("the node limit holds inside one expression evaluation", "[planner][limits]") {
    const auto domain = load(ten_places + "action probe() by robot { pre not " + six_nested + "; }\n" + R"(
        problem p { init { at(robot) = here; at(human) = here; } agenda robot { probe(); } }
    )");
    const hatp::Policy stopped = domain->plan("p", limited(3, 0));
    CHECK(stopped.status == PlanStatus::limit);
    REQUIRE(stopped.failure);
    CHECK(stopped.failure->kind == FailureKind::limit);
    CHECK(stopped.failure->message.find("node limit of 3 reached") == 0);
    CHECK(stopped.stats.nodes <= 1);  // stopped inside the first node's evaluation

    // Without the limit the same problem is solved: the limit, not the domain, stopped it.
    const hatp::Policy solved = domain->plan("p", limited(0, 0));
    CHECK(solved.status == PlanStatus::solved);
}

TEST_CASE("the node limit holds inside one effect collection", "[planner][limits]") {
    const auto domain = load(ten_places + R"(
        action sweep_all() by robot {
          effect forall a: place { forall b: place { forall c: place { forall d: place {
            forall e: place { forall f: place { if (lit(f) and a == b) { count += 1; } } } } } } }
        }
        problem p { init { at(robot) = here; at(human) = here; } agenda robot { sweep_all(); } }
    )");
    const hatp::Policy stopped = domain->plan("p", limited(2, 0));
    CHECK(stopped.status == PlanStatus::limit);
    REQUIRE(stopped.failure);
    CHECK(stopped.failure->message.find("node limit of 2 reached") == 0);
}

TEST_CASE("the timeout holds when every node evaluates a huge expression", "[planner][limits]") {
    // A thousand probes, each evaluating 10^6 quantifier bodies twice or more: hours of work.
    const auto domain = load(ten_places + "action probe() by robot { pre not " + six_nested +
                             "; effect count += 1; }\n" + R"(
        task repeat() by robot { done count == 1000; method again { probe(); repeat(); } }
        problem p { init { at(robot) = here; at(human) = here; } agenda robot { repeat(); } }
    )");
    const hatp::Policy stopped = domain->plan("p", limited(0, 0.05));
    CHECK(stopped.status == PlanStatus::limit);
    REQUIRE(stopped.failure);
    CHECK(stopped.failure->message.find("timeout") != std::string::npos);
}

TEST_CASE("the stepper reports the limit it met, in the library's words", "[planner][limits][stepper]") {
    const auto domain = load(ten_places + "action probe() by robot { pre not " + six_nested + "; }\n" + R"(
        problem p { init { at(robot) = here; at(human) = here; } agenda robot { probe(); } }
    )");
    std::string error;
    auto stepper = hatp::Stepper::create(domain, "p", limited(3, 0), error);
    REQUIRE(stepper);
    const hatp::StepperOptions options = stepper->options();
    CHECK(options.error.find("node limit of 3 reached") == 0);
    CHECK(options.error.find("--max-nodes") == std::string::npos);  // no CLI flags from the library
    const hatp::Policy policy = stepper->policy();
    CHECK(policy.status == PlanStatus::limit);
}

TEST_CASE("a host function that throws ends its branch with ERROR", "[planner][limits]") {
    const auto domain = load(domain_with(R"(
        extern function lucky() : bool;
        action try_luck() by robot { pre lucky(); }
        problem p { init { at(robot) = here; at(human) = here; } agenda robot { try_luck(); } }
    )"));
    REQUIRE(domain->register_function("lucky", [](const std::vector<std::int64_t>&) -> std::int64_t {
                throw std::runtime_error("sensor offline");
            }).empty());
    const hatp::Policy policy = domain->plan("p");
    CHECK(policy.status == PlanStatus::unsolved);
    REQUIRE(policy.failure);
    CHECK(policy.failure->kind == FailureKind::error);
    CHECK(policy.failure->message.find("extern function `lucky` failed: sensor offline") == 0);
}

TEST_CASE("running out of memory is reported as that, from the planner and the stepper", "[planner][limits]") {
    const auto domain = load(domain_with(R"(
        extern function lucky() : bool;
        action try_luck() by robot { pre lucky(); }
        problem p { init { at(robot) = here; at(human) = here; } agenda robot { try_luck(); } }
    )"));
    REQUIRE(domain->register_function("lucky", [](const std::vector<std::int64_t>&) -> std::int64_t {
                throw std::bad_alloc();
            }).empty());
    const hatp::Policy policy = domain->plan("p");
    CHECK(policy.status == PlanStatus::limit);
    REQUIRE(policy.failure);
    CHECK(policy.failure->kind == FailureKind::limit);
    CHECK(policy.failure->message == "out of memory (std::bad_alloc) while planning `p`");

    std::string error;
    auto stepper = hatp::Stepper::create(domain, "p", {}, error);
    REQUIRE(stepper);
    CHECK(stepper->options().error == "out of memory (std::bad_alloc) while searching from this state");
}

TEST_CASE("an attribute over a type without constants has no instances, and is not refused", "[planner][limits]") {
    const auto domain = load(domain_with(R"(
        type tool;
        attribute held(t: tool) : bool hidden;
        action check_tools() by robot { pre forall t: tool (held(t)); }
        problem p { init { at(robot) = here; at(human) = here; } agenda robot { check_tools(); } }
    )"));
    CHECK(domain->plan("p").status == PlanStatus::solved);
}
