// The compiled form of expressions and effects (planner/program.hpp) as the evaluator runs it:
// every operator's value, left-to-right short-circuits, the evaluation steps (which the node
// limit counts) and the run-time errors with their texts.
#include "api/domain_impl.hpp"  // white-box: the IR behind a loaded Domain
#include "planner/evaluator.hpp"
#include "planner/program.hpp"
#include "planner_support.hpp"

#include <catch2/catch.hpp>

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace {

using hatp::ir::Value;
using planner_test::domain_with;

// A domain whose action `probe(b: box, c: box)` has `pre` = the expression under test, with
// attributes of every kind the compiled form tells apart, and the evaluator over it.
class Probe {
public:
    explicit Probe(const std::string& pre, const std::string& effects = "")
        : domain_(planner_test::load(domain_with(R"(
            type box;
            object b1, b2, b3 : box;
            attribute n : int observable at here = 7;
            attribute yes : bool observable at here = true;
            attribute no : bool observable at here = false;
            attribute count(b: box) : int observable at here = 0;
            attribute full(b: box) : bool observable at here = false;
            attribute pair(b: box, c: box) : int observable at here = 0;
            attribute spot : place observable at here = here;
            extern function unknown(b: box) : int;
            action probe(b: box, c: box) by robot { pre )" + pre + "; " + effects + R"( }
            problem p {
              init { at(robot) = here; at(human) = here; count(b2) = 3; full(b3) = true; pair(b2, b3) = 23; }
              agenda robot { probe(b1, b2); }
            }
        )"))),
          ir_(*hatp::impl_of(*domain_).ir),
          program_(ir_),
          evaluator_(program_, no_functions_),
          state_(ir_.problems[0].truth),
          slots_(8, 0) {
        set_arguments("b1", "b2");
    }

    void set_arguments(const std::string& b, const std::string& c) {
        slots_[0] = constant(b);
        slots_[1] = constant(c);
    }
    Value constant(const std::string& name) const {
        for (std::size_t k = 0; k < ir_.constants.size(); ++k)
            if (ir_.constants[k].name == name) return static_cast<Value>(k);
        FAIL("no constant " << name);
        return -1;
    }
    Value& value_of(const std::string& instance) {
        for (std::size_t k = 0; k < ir_.instances.size(); ++k)
            if (ir_.instances[k].text == instance) return state_[k];
        FAIL("no instance " << instance);
        return state_[0];
    }
    const hatp::ir::Action& action() const { return ir_.actions[0]; }
    Value pre() { return evaluator_.eval(action().pre, state_.data(), slots_.data(), self()); }
    std::vector<hatp::planner::Write> writes() {
        std::vector<hatp::planner::Write> out;
        evaluator_.collect_writes(action(), state_.data(), slots_.data(), self(), out);
        return out;
    }
    std::string error_of_pre() {
        try {
            pre();
        } catch (const hatp::RuntimeError& e) {
            return e.message;
        }
        return "no error";
    }
    std::uint32_t byte_of(const std::string& text, const std::string& part) const {
        return static_cast<std::uint32_t>(text.find(part));
    }
    hatp::planner::Evaluator& evaluator() { return evaluator_; }
    std::vector<Value>& state() { return state_; }
    const hatp::ir::Domain& ir() const { return ir_; }

private:
    hatp::ir::ConstId self() const { return ir_.agent_constant[hatp::ir::robot]; }

    std::shared_ptr<hatp::Domain> domain_;
    const hatp::ir::Domain& ir_;
    std::vector<hatp::HostFunction> no_functions_;
    hatp::planner::Program program_;
    hatp::planner::Evaluator evaluator_;
    std::vector<Value> state_;
    std::vector<Value> slots_;
};

bool holds(const std::string& pre) { return Probe(pre).pre() != 0; }

// The steps one evaluation of `pre` takes.
std::uint64_t steps_of(const std::string& pre) {
    Probe probe(pre);
    probe.pre();
    return probe.evaluator().steps();
}

} // namespace

TEST_CASE("compiled expressions: every operator", "[planner][program]") {
    // Arithmetic, on reads of fixed instances and through tables.
    CHECK(holds("n + 3 == 10"));
    CHECK(holds("n - 10 == -3"));
    CHECK(holds("n * count(c) == 21"));
    CHECK(holds("-n == -7"));
    CHECK(holds("-(n - count(c)) == -4"));
    // Comparisons, both ways round.
    CHECK(holds("count(c) < n"));
    CHECK_FALSE(holds("n < count(c)"));
    CHECK(holds("count(c) <= 3"));
    CHECK_FALSE(holds("count(c) <= 2"));
    CHECK(holds("n > count(b)"));
    CHECK(holds("n >= 7"));
    CHECK_FALSE(holds("n >= 8"));
    CHECK(holds("n != count(c)"));
    CHECK(holds("b != c"));
    CHECK(holds("b == b1"));
    CHECK(holds("spot == here"));
    CHECK(holds("at(self) == here"));
    // Reads with a parameter, a constant and a computed argument; two-parameter attributes.
    CHECK(holds("count(c) == 3 and count(b1) == 0 and count(b2) == 3"));
    CHECK(holds("pair(c, b3) == 23 and pair(b, c) == 0"));
    CHECK(holds("full(b3) and not full(b) and not full(c)"));
    // Logic: not, and/or chains of literals, comparisons and anything else.
    CHECK(holds("not no"));
    CHECK_FALSE(holds("not yes"));
    CHECK(holds("yes and not no and n > 3"));
    CHECK_FALSE(holds("yes and no"));
    CHECK(holds("no or n + 1 == 8"));
    CHECK_FALSE(holds("no or not yes or count(c) == 0"));
    CHECK(holds("(yes and no) or (n * 2 == 14 and (no or yes))"));
    // Quantifiers bind their variable's slot.
    CHECK(holds("exists x : box (count(x) == 3)"));
    CHECK_FALSE(holds("exists x : box (count(x) > 3)"));
    CHECK(holds("forall x : box (count(x) >= 0)"));
    CHECK_FALSE(holds("forall x : box (not full(x))"));
    CHECK(holds("exists x : box (exists y : box (pair(x, y) == 23 and x == c))"));
}

TEST_CASE("compiled expressions: short-circuits go left to right", "[planner][program]") {
    // `b` is bound to a constant outside its type: reading count(b) fails, unless a test to
    // its left decides the chain first.
    Probe decided_and("no and count(b) > 0");
    decided_and.set_arguments("here", "b2");
    CHECK(decided_and.pre() == 0);
    Probe decided_or("yes or count(b) > 0");
    decided_or.set_arguments("here", "b2");
    CHECK(decided_or.pre() == 1);
    Probe undecided("yes and count(b) > 0");
    undecided.set_arguments("here", "b2");
    CHECK(undecided.error_of_pre() == "argument 1 of `count` is 0 (here), outside its type `box`");
    // The first operand that fails is the one reported.
    Probe first("count(c) == pair(b, c)");
    first.set_arguments("here", "there");
    CHECK(first.error_of_pre() == "argument 1 of `count` is 1 (there), outside its type `box`");
}

TEST_CASE("compiled expressions: run-time errors and their texts", "[planner][program]") {
    Probe overflow("n * 9223372036854775807 > 0");
    CHECK(overflow.error_of_pre() == "arithmetic overflow (at byte " + std::to_string(overflow.ir().exprs[
                                         static_cast<std::size_t>(overflow.ir().expr_children[static_cast<std::size_t>(
                                             overflow.ir().exprs[static_cast<std::size_t>(overflow.action().pre)].first_child)])].source_begin) +
                                         ")");
    Probe negation("-n < 0");
    negation.value_of("n") = std::numeric_limits<Value>::min();
    CHECK(negation.error_of_pre().rfind("arithmetic overflow in negation (at byte ", 0) == 0);
    Probe sum("n + count(c) > 0");
    sum.value_of("n") = std::numeric_limits<Value>::max();
    CHECK(sum.error_of_pre().rfind("arithmetic overflow (at byte ", 0) == 0);
    Probe difference("n - count(c) > 0");
    difference.value_of("n") = std::numeric_limits<Value>::min();
    CHECK(difference.error_of_pre().rfind("arithmetic overflow (at byte ", 0) == 0);
    Probe two_parameters("pair(b, c) == 0");
    two_parameters.set_arguments("b1", "robot");
    CHECK(two_parameters.error_of_pre() == "argument 2 of `pair` is 2 (robot), outside its type `box`");
    Probe missing("unknown(b) == 1");
    CHECK(missing.error_of_pre().rfind("extern function `unknown` has no implementation (at byte ", 0) == 0);
}

TEST_CASE("compiled expressions: steps are the IR nodes evaluated", "[planner][program]") {
    CHECK(steps_of("yes") == 1);
    CHECK(steps_of("not no") == 2);
    CHECK(steps_of("count(c) < n") == 4);       // compare, read through a table (2), read
    CHECK(steps_of("n + 3 == 10") == 5);
    CHECK(steps_of("yes and n > 3") == 5);      // chain, read, compare and its two leaves
    CHECK(steps_of("no and n > 3") == 2);       // the chain stops at `no`
    CHECK(steps_of("yes and not yes and n > 3") == 4);  // stops at `not yes`
    CHECK(steps_of("no or count(c) == 3") == 6);
    CHECK(steps_of("pair(b, c) == 0") == 5);
    CHECK(steps_of("exists x : box (count(x) == 3)") == 1 + 2 * 4);  // stops at b2
    // A failing read counts its steps, and nothing after it.
    Probe failing("count(b) == count(c)");
    failing.set_arguments("here", "b2");
    CHECK(failing.error_of_pre() != "no error");
    CHECK(failing.evaluator().steps() == 3);
}

TEST_CASE("compiled expressions: the step check runs at every multiple of its period", "[planner][program]") {
    // 6 steps per evaluation (chain, read, comparison, read through a table (2), constant):
    // the counts pass the multiples of the period in mid-comparison.
    Probe probe("yes and count(c) > 1");
    std::vector<std::uint64_t> checked_at;
    probe.evaluator().set_step_check([&] { checked_at.push_back(probe.evaluator().steps()); });
    for (int k = 0; k < 5000; ++k) probe.pre();
    REQUIRE(probe.evaluator().steps() == 5000 * 6);
    REQUIRE(checked_at.size() == 5000 * 6 / hatp::planner::Evaluator::steps_per_check);
    for (std::size_t k = 0; k < checked_at.size(); ++k)
        CHECK(checked_at[k] == (k + 1) * hatp::planner::Evaluator::steps_per_check);
}

TEST_CASE("compiled effects: targets, values and their errors", "[planner][program]") {
    Probe probe("yes", "effect { n -= 1; count(b) = count(c) + 1; full(c) = true; pair(b, c) += 2; spot = there; }");
    const auto writes = probe.writes();
    REQUIRE(writes.size() == 5);
    std::vector<Value> after = probe.state();
    probe.evaluator().perform(writes, after);
    const auto value_after = [&](const std::string& text) {
        for (std::size_t k = 0; k < probe.ir().instances.size(); ++k)
            if (probe.ir().instances[k].text == text) return after[k];
        return Value{-1};
    };
    CHECK(value_after("n") == 6);
    CHECK(value_after("count(b1)") == 4);
    CHECK(value_after("full(b2)") == 1);
    CHECK(value_after("pair(b1,b2)") == 2);
    CHECK(value_after("spot") == probe.constant("there"));

    // Two writes to one instance.
    Probe twice("yes", "effect { count(b) = 1; count(c) = 2; }");
    twice.set_arguments("b3", "b3");
    CHECK_THROWS_WITH(twice.writes(), "two assignments to `count(b3)` in one action");
    // A target argument outside its type.
    Probe outside("yes", "effect { count(b) = 1; }");
    outside.set_arguments("robot", "b1");
    CHECK_THROWS_WITH(outside.writes(), "argument 1 of `count` is 2 (robot), outside its type `box`");
    // A result outside the attribute's type, and overflows of += and -=.
    // (The checker rejects `spot = b`: the write is made by hand.)
    Probe place("yes", "effect { spot = there; }");
    auto to_box = place.writes();
    REQUIRE(to_box.size() == 1);
    to_box[0].value = place.constant("b1");
    std::vector<Value> target = place.state();
    CHECK_THROWS_WITH(place.evaluator().perform(to_box, target), "`spot` cannot be b1, outside its type `place`");
    to_box[0].value = -1;
    CHECK_THROWS_WITH(place.evaluator().perform(to_box, target), "`spot` cannot be <-1>, outside its type `place`");
    Probe add("yes", "effect { n += n; }");
    add.value_of("n") = std::numeric_limits<Value>::max();
    const auto doubled = add.writes();
    target = add.state();
    CHECK_THROWS_WITH(add.evaluator().perform(doubled, target),
                      "arithmetic overflow in `n += 9223372036854775807`");
    Probe subtract("yes", "effect { n -= 2; }");
    subtract.value_of("n") = std::numeric_limits<Value>::min();
    const auto lowered = subtract.writes();
    target = subtract.state();
    CHECK_THROWS_WITH(subtract.evaluator().perform(lowered, target), "arithmetic overflow in `n -= 2`");
    // An overflow in a value made of two leaves, after both were read (and counted).
    Probe product("yes", "effect { count(b) = n * count(c); }");
    product.value_of("n") = std::numeric_limits<Value>::max();
    std::string product_error;
    try {
        product.writes();
    } catch (const hatp::RuntimeError& e) {
        product_error = e.message;
    }
    CHECK(product_error.rfind("arithmetic overflow (at byte ", 0) == 0);
    CHECK(product.evaluator().steps() == 1 + 1 + 1 + 1 + 2);  // effect, its argument, `*`, n, count(c)
    Probe boolean("yes", "effect { full(b) = n == 7; }");
    CHECK(boolean.writes().at(0).value == 1);
}
