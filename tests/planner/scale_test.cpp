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

namespace {

// Preparing Box with `n` boxes (bench/scale.cpp's `boxes-chain`): `work` has a method per box,
// the robot's `prepare` a grounded method per box.
std::string chain_boxes(int n) {
    std::string t = domain_with("type box;\n" + objects("b", n, "box") + R"(
        attribute bucket : int observable at here;
        attribute balls(b: box) : int inferable at here = 0;
        attribute sticker(b: box) : bool observable at here = false;
        attribute sent(b: box) : bool observable at here = false;
        attribute capacity : int observable at here = 2;
        action add_ball(b: box) by robot, human { pre bucket > 0 and balls(b) < capacity; effect { bucket -= 1; balls(b) = balls(b) + 1; } }
        action add_sticker(b: box) by robot { pre not sticker(b); effect sticker(b) = true; }
        action send(b: box) by human { pre balls(b) >= capacity and sticker(b); effect sent(b) = true; }
        task prepare(b: box) by human {
          method fill when balls(b) < capacity and bucket > 0 { add_ball(b); work(); }
          method ship when balls(b) >= capacity and sticker(b) { send(b); work(); }
        }
        task work() by robot, human {
    )");
    for (int i = 1; i <= n; ++i)
        t += "  method w" + std::to_string(i) + " when " + (i > 1 ? "sent(b" + std::to_string(i - 1) + ") and " : "") +
             "not sent(b" + std::to_string(i) + ") { prepare(b" + std::to_string(i) + "); }\n";
    t += "  method all_sent when sent(b" + std::to_string(n) + ") { }\n}\n";
    t += "task prepare(b: box) by robot {\n"
         "  method fill when balls(b) < capacity and bucket > 0 { add_ball(b); work(); }\n"
         "  method stick when not sticker(b) and balls(b) >= capacity { add_sticker(b); work(); }\n";
    for (int i = 1; i <= n; ++i)
        t += "  method next" + std::to_string(i) + " when b == b" + std::to_string(i) + " and sticker(b) and balls(b) >= capacity { " +
             (i < n ? "prepare(b" + std::to_string(i + 1) + "); " : "") + "}\n";
    t += "}\ncommunicate robot -> human;\n";
    t += "problem base { init { at(robot) = here; at(human) = here; bucket = " + std::to_string(2 * n + 1) +
         "; } agenda robot { work(); } agenda human { work(); } first robot; }\n";
    return t;
}

} // namespace

TEST_CASE("many boxes: the plan of a task with a method per box is the plan of a few", "[planner][scale]") {
    // 40 boxes: `work` (41 methods) goes through the guard cache, the robot's `prepare` (42
    // methods, 40 of them `b == bI`) through the method index; the plan must be box after box.
    const int n = 40;
    std::string expected;
    for (int i = 1; i <= n; ++i) {
        const std::string b = "(b" + std::to_string(i) + ")";
        expected += "R:add_ball" + b + " H:add_ball" + b + " R:add_sticker" + b + " H:send" + b + " ";
    }
    expected += "R:IDLE";
    for (auto beliefs : {hatp::BeliefModel::observed, hatp::BeliefModel::omniscient}) {
        const hatp::Policy policy = plan(chain_boxes(n), "base", beliefs);
        CHECK(policy.status == PlanStatus::solved);
        CHECK(joined(policy) == expected);
    }
}

TEST_CASE("many methods: guards the cache cannot follow are evaluated every time", "[planner][scale]") {
    // `work` has 20 methods: most read fixed instances (cached), one calls an extern function
    // (never cached: the host's answer may change).
    std::string body = R"(
        extern function open_now() : bool;
        attribute step : int observable at here = 0;
        attribute finished : bool observable at here = false;
        action tick() by robot { pre step < 5; effect step += 1; }
        action finish() by robot { pre not finished; effect finished = true; }
        task work() by robot {
    )";
    for (int i = 0; i < 18; ++i) body += "  method never" + std::to_string(i) + " when step == " + std::to_string(100 + i) + " { }\n";
    body += "  method gate when open_now() and step == 2 { finish(); }\n";
    body += "  method count when step < 3 { tick(); work(); }\n";
    body += R"(}
        problem p { init { at(robot) = here; at(human) = here; } agenda robot { work(); } }
    )";
    const auto domain = load(domain_with(body));
    int calls = 0;
    REQUIRE(domain->register_function("open_now", [&](const std::vector<std::int64_t>&) -> std::int64_t {
                ++calls;
                return 1;
            }).empty());
    const hatp::Policy policy = domain->plan("p");
    // At step 2 both `gate` and `count` hold: a robot choice; `gate` is cheaper.
    CHECK(policy.status == PlanStatus::solved);
    CHECK(joined(policy) == "R:tick() H:IDLE R:tick() H:IDLE R:finish()");
    CHECK(calls >= 3);  // evaluated in every state the task was refined in, not cached
}

TEST_CASE("divergences nobody reads are never part of a communication", "[planner][scale]") {
    // The human believes wrong values of 300 instances its task never reads, and of two it does:
    // the communication names exactly the two, in instance order.
    std::string body = "type note;\n" + objects("n", 300, "note") + "type key;\n" + objects("k", 2, "key") + R"(
        attribute noise(x: note) : int inferable at here = 0;
        attribute ok(x: key) : bool inferable at here = true;
        attribute finished : bool observable at here = false;
        action finish() by human { pre not finished; effect finished = true; }
        task go() by human { method now when ok(k1) and ok(k2) { finish(); } }
        communicate robot -> human;
        problem p {
          init { at(robot) = here; at(human) = here; }
          belief human {)";
    for (int i = 1; i <= 300; ++i) body += " noise(n" + std::to_string(i) + ") = 1;";
    body += R"( ok(k2) = false; ok(k1) = false; }
          agenda human { go(); }
          first human;
        }
    )";
    const hatp::Policy policy = plan(domain_with(body), "p");
    CHECK(joined(policy) == "R:COM(ok(k1)=true,ok(k2)=true) H:finish()");
}

TEST_CASE("the plans rendering streamed branch by branch is the plans text", "[planner][scale][render]") {
    // Four binary human choices whose branches meet again: a policy of a few shared nodes and
    // 16 branches.
    std::string body = "action left() by human { }\naction right() by human { }\n";
    for (int i = 1; i <= 4; ++i)
        body += "task c" + std::to_string(i) + "() by human { method l { left(); } method r { right(); } }\n";
    body += "problem p { init { at(robot) = here; at(human) = here; } agenda human { c1(); c2(); c3(); c4(); } first human; }\n";
    const hatp::Policy policy = plan(domain_with(body), "p");
    REQUIRE(policy.status == PlanStatus::solved);
    std::string streamed;
    std::size_t calls = 0;
    hatp::render_policy_plans(policy, [&](std::string_view line) {
        ++calls;
        CHECK(line.back() == '\n');
        CHECK(line.find('\n') == line.size() - 1);
        streamed += line;
    });
    CHECK(calls == 16);
    CHECK(streamed == hatp::render_policy(policy, hatp::PolicyFormat::plans));
    CHECK(policy.plans().size() == 16);
    CHECK(policy.plans().front() == "H:left() R:IDLE H:left() R:IDLE H:left() R:IDLE H:left()");
}

TEST_CASE("a method body is cached only when its arguments read no state", "[planner][scale]") {
    // `loop(x)`'s body reads only its parameter: refined four times, it gives the same calls each
    // time (from the cache after the first). `chase()`'s body reads `target`, which the first
    // tick changes: a cached body would tick k2 four times.
    const auto domain = load(domain_with(R"(
        type key;
        object k1, k2 : key;
        attribute count : int observable at here = 0;
        attribute target : key observable at here = k2;
        action tick(x: key) by robot { pre count < 4; effect { count += 1; target = k1; } }
        task loop(x: key) by robot {
          method again when count < 4 { tick(x); loop(x); }
          method stop when count >= 4 { }
        }
        task chase() by robot {
          method go when count < 4 { tick(target); chase(); }
          method stop when count >= 4 { }
        }
        problem pure { init { at(robot) = here; at(human) = here; } agenda robot { loop(k2); } }
        problem reading { init { at(robot) = here; at(human) = here; } agenda robot { chase(); } }
    )"));
    const hatp::Policy pure = domain->plan("pure");
    REQUIRE(pure.plans().size() == 1);
    CHECK(pure.plans()[0] == "R:tick(k2) H:IDLE R:tick(k2) H:IDLE R:tick(k2) H:IDLE R:tick(k2) H:IDLE");
    const hatp::Policy reading = domain->plan("reading");
    REQUIRE(reading.plans().size() == 1);
    CHECK(reading.plans()[0] == "R:tick(k2) H:IDLE R:tick(k1) H:IDLE R:tick(k1) H:IDLE R:tick(k1) H:IDLE");
}
