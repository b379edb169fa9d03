// Pathological domains and run-time errors: each ends with a failure kind or a plan within the
// limits, never with a crash, a hang or a stack overflow (planning.md §3.5, §6).
#include "planner_support.hpp"

using namespace planner_test;
using hatp::FailureKind;
using hatp::PlanStatus;

namespace {

hatp::Policy plan_with(const std::string& text, const std::string& problem, std::uint64_t max_nodes,
                       double timeout_seconds) {
    hatp::PlanOptions options;
    options.max_nodes = max_nodes;
    options.timeout_seconds = timeout_seconds;
    return load(text)->plan(problem, options);
}

// A trigger that rises every other step and adds three calls each time (X2: it fires once per
// rise of its condition, and each `ping()` flips the condition): the agenda grows for ever and
// no state repeats.
const std::string ever_growing = R"(
    attribute flag : bool inferable = true;
    action ping() by robot { effect flag = not flag; }
    action read() by human { }
    trigger again by robot when flag { ping(); ping(); ping(); }
    problem p {
      init { at(robot) = here; at(human) = here; }
      agenda human { read(); }
      first human;
    }
)";

} // namespace

TEST_CASE("a trigger that always fires is stopped by the node limit") {
    const auto policy = plan_with(domain_with(ever_growing), "p", 5000, 0);
    CHECK(policy.status == PlanStatus::limit);
    REQUIRE(policy.failure);
    CHECK(policy.failure->kind == FailureKind::limit);
    CHECK(policy.stats.nodes == 5000);
    CHECK(policy.stats.states >= 5000);
}

TEST_CASE("a trigger that always fires is stopped by the timeout") {
    // No time is asserted: without the timeout this search runs until its memory budget.
    const auto policy = plan_with(domain_with(ever_growing), "p", 0, 0.2);
    CHECK(policy.status == PlanStatus::limit);
    REQUIRE(policy.failure);
    CHECK(policy.failure->kind == FailureKind::limit);
    CHECK(policy.failure->message.find("timeout") != std::string::npos);
}

TEST_CASE("tens of millions of branches over a few shared states") {
    // 25 human choices in a row, both alternatives leading to the same state: 2^25 branches, but
    // the search shares the states and the policy shares the nodes.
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
    const auto policy = plan(text, "p");
    CHECK(policy.status == PlanStatus::solved);
    CHECK(policy.cost == 25);
    CHECK(policy.stats.states < 200);
    CHECK(policy.nodes.size() < 200);
    bool truncated = false;
    const auto branches = policy.plans(&truncated);
    // `plans` lists the first 100,000 branches and says (in a flag, not a fake plan) that more were left out.
    REQUIRE(branches.size() == 100000);
    CHECK(truncated);
    std::string all_left;
    for (int k = 0; k < 25; ++k) all_left += k ? " H:left() R:IDLE" : "H:left() R:IDLE";
    CHECK(branches.front() == all_left);
    CHECK(branches.back().find("omitted") == std::string::npos);
    CHECK(hatp::render_policy(policy, hatp::PolicyFormat::plans).find("... (more than 100000 branches") != std::string::npos);
    const std::string tree = hatp::render_policy(policy, hatp::PolicyFormat::tree);
    CHECK(tree.find("truncated") != std::string::npos);
    CHECK(hatp::render_policy(policy, hatp::PolicyFormat::dot).size() < 100000);  // each node drawn once
}

TEST_CASE("a refinement that expands more than 10,000 tasks ends in ERROR") {
    // descend(o0) -> descend(o1) -> ... : distinct task instances, no action in sight.
    constexpr int count = 10005;
    std::string objects, links;
    for (int k = 0; k < count; ++k) {
        objects += (k ? ", o" : "o") + std::to_string(k);
        links += "next(o" + std::to_string(k) + ") = o" + std::to_string(k + 1 < count ? k + 1 : k) + "; ";
    }
    const std::string text = domain_with("type thing;\nobject " + objects + " : thing;\n" + R"(
        attribute next(x: thing) : thing hidden;
        task descend(x: thing) by robot { method deeper { descend(next(x)); } }
        problem p {
          init { at(robot) = here; at(human) = here; )" + links + R"( }
          agenda robot { descend(o0); }
        }
    )");
    const auto policy = plan(text, "p");
    REQUIRE(policy.failure);
    CHECK(policy.failure->kind == FailureKind::error);
    CHECK(policy.failure->message.find("10000") != std::string::npos);
}

TEST_CASE("run-time errors end the branch in ERROR with a message") {
    const std::string text = domain_with(R"(
        attribute n : int hidden;
        attribute flag(p: place) : bool hidden = false;
        attribute holder : place | agent observable at here;
        extern function lucky() : bool;
        action grow() by robot { effect n = n * 1000000000000; }
        action mark(p: place) by robot { effect { flag(p) = true; flag(here) = false; } }
        action move(p: place) by robot { effect at(self) = p; }
        action gamble() by robot { pre lucky(); }
        task fetch() by robot { method go { move(holder); } }
        problem overflow {
          init { at(robot) = here; at(human) = here; n = 1000000000; holder = here; }
          agenda robot { grow(); }
        }
        problem twice {
          init { at(robot) = here; at(human) = here; n = 0; holder = here; }
          agenda robot { mark(here); }
        }
        problem outside {
          init { at(robot) = here; at(human) = here; n = 0; holder = human; }
          agenda robot { fetch(); }
        }
        problem unregistered {
          init { at(robot) = here; at(human) = here; n = 0; holder = here; }
          agenda robot { gamble(); }
        }
    )");
    auto domain = load(text);
    auto error_of = [&](const std::string& problem) {
        const auto policy = domain->plan(problem);
        INFO(problem);
        CHECK(policy.status == PlanStatus::unsolved);
        REQUIRE(policy.failure);
        CHECK(policy.failure->kind == FailureKind::error);
        return policy.failure->message;
    };
    CHECK(error_of("overflow").find("overflow") != std::string::npos);
    CHECK(error_of("twice").find("two assignments to `flag(here)`") != std::string::npos);
    CHECK(error_of("outside").find("`move`") != std::string::npos);
    CHECK(error_of("unregistered").find("`lucky`") != std::string::npos);

    // Once the host provides the function, the same problem plans.
    CHECK(domain->register_function("lucky", [](const std::vector<std::int64_t>&) { return 1; }).empty());
    const auto lucky = domain->plan("unregistered");
    CHECK(lucky.status == PlanStatus::solved);
    CHECK(joined(lucky) == "R:gamble()");
}
