// The RO-MAN 2023 results, problem by problem: the 2023 cooking and box sweeps with the 2023
// rules (planning.md §9), without and with delay, against the reference's stored results
// (../shared/oracle/2023/*.tsv); and the 2022 examples under the 2023 rules without delay
// against the 2022 reference (../shared/oracle/*.tsv), in every observed column.
//
// Per problem we compare the dimension values (the numbering), the outcome, `com`, `h_wait`,
// `delayed`, `non_rel_div`, the root's metrics (as binary64 values), the policy's branches and every
// branch of the whole tree, each as a list in tree order and as a multiset, after translating
// the reference's names to the examples' names.
#include "oracle_vocabulary.hpp"
#include "sweep_support.hpp"

#include "api/domain_impl.hpp"
#include "api/sweep.hpp"
#include "planner/planner.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <map>

namespace {

using namespace sweep_test;

// Every branch of the whole tree (every child of every choice, selected or not), in tree order.
std::vector<std::string> whole_tree(const hatp::Policy& policy) {
    std::vector<std::string> out;
    if (policy.nodes.empty()) return out;
    struct Item {
        std::uint32_t node;
        std::string prefix;
    };
    std::vector<Item> stack{{policy.root, ""}};
    while (!stack.empty()) {
        Item item = std::move(stack.back());
        stack.pop_back();
        const hatp::PolicyNode& node = policy.nodes[item.node];
        for (const hatp::Step& step : node.steps) {
            if (!item.prefix.empty()) item.prefix += ' ';
            item.prefix += step.text();
        }
        if (node.children.empty()) {
            out.push_back(item.prefix);
            continue;
        }
        for (std::size_t k = node.children.size(); k-- > 0;) stack.push_back(Item{node.children[k], item.prefix});
    }
    return out;
}

// `(1, 0, 15, 0)` or `(1.1666666666666665, 0.0, 5.25, 0.0)`.
std::optional<std::vector<double>> parse_metrics(const std::string& cell) {
    if (cell.size() < 2 || cell.front() != '(' || cell.back() != ')') return std::nullopt;
    std::vector<double> values;
    for (const std::string& item : split(cell.substr(1, cell.size() - 2), ",")) values.push_back(std::stod(item));
    if (values.size() != 4) return std::nullopt;
    return values;
}

std::string metrics_text(const std::optional<hatp::Metrics>& m) {
    if (!m) return "none";
    return "(" + std::to_string(m->com) + ", " + std::to_string(m->human_wait) + ", " + std::to_string(m->length) +
           ", " + std::to_string(m->delay) + ")";
}

std::string bit(bool value) { return value ? "1" : "0"; }


struct Agreement {
    std::vector<std::string> differences;
    std::size_t rows = 0;
    std::size_t agreeing_rows = 0;
};

Agreement compare_2023(const std::string& example, const std::string& oracle_file, const Vocabulary& vocabulary,
                       bool delay) {
    Agreement agreement;
    auto& differences = agreement.differences;
    const auto oracle_text = sweep_test::read_text(sweep_test::oracle_path(oracle_file));
    if (!oracle_text) return agreement;
    const sweep_test::Table oracle = sweep_test::parse_tsv(*oracle_text);

    const sweep_test::LoadedExample loaded = sweep_test::load_example(example);
    INFO(loaded.errors);
    REQUIRE(loaded.domain);
    hatp::SweepOptions options;
    options.models = {hatp::BeliefModel::observed};
    options.semantics = hatp::Semantics::v2023;
    options.delay = delay;
    options.jobs = 2;
    const hatp::SweepResult result = loaded.domain->sweep("paper", options);
    REQUIRE(result.rows.size() == oracle.rows.size());
    agreement.rows = result.rows.size();

    const hatp::Domain::Impl& impl = hatp::impl_of(*loaded.domain);
    const hatp::ir::Sweep& sweep = impl.ir->sweeps[static_cast<std::size_t>(impl.sweep_index("paper"))];
    hatp::PlanOptions plan_options;
    plan_options.semantics = hatp::Semantics::v2023;
    plan_options.delay = delay;

    for (std::size_t r = 0; r < oracle.rows.size(); ++r) {
        const std::size_t before = differences.size();
        const hatp::SweepRow& row = result.rows[r];
        const std::string where = "problem " + std::to_string(r) + ": ";
        compare_dimensions(result, row, oracle, r, vocabulary, differences);
        const hatp::SweepRow::Outcome& outcome = row.outcomes[0];
        if (outcome.result != oracle.cell(r, "success"))
            differences.push_back(where + "outcome " + outcome.result + ", reference " + oracle.cell(r, "success"));
        const std::pair<const char*, bool> flags[] = {{"com", outcome.communicates},
                                                      {"h_wait", outcome.human_waits},
                                                      {"delayed", outcome.delayed},
                                                      {"non_rel_div", outcome.non_rel_div}};
        for (const auto& [column, value] : flags)
            if (bit(value) != oracle.cell(r, column))
                differences.push_back(where + column + " " + bit(value) + ", reference " + oracle.cell(r, column));
        const auto expected_metrics = parse_metrics(oracle.cell(r, "metrics"));
        const auto& m = outcome.metrics;
        // Exactly: the reference prints the shortest text that reads back as its binary64 value.
        if (!expected_metrics || !m || m->com != (*expected_metrics)[0] || m->human_wait != (*expected_metrics)[1] ||
            m->length != (*expected_metrics)[2] || m->delay != (*expected_metrics)[3])
            differences.push_back(where + "metrics " + metrics_text(m) + ", reference " + oracle.cell(r, "metrics"));

        const auto expected_policy = translate_plans(vocabulary, oracle.cell(r, "policy"));
        if (outcome.plans != expected_policy)
            differences.push_back(where + std::string(sorted(outcome.plans) == sorted(expected_policy)
                                                          ? "policy in another order"
                                                          : "policy differs") +
                                  ":\n    ours:" + joined(outcome.plans) + "\n    reference:" + joined(expected_policy));

        const hatp::Policy policy = hatp::planner::plan(*impl.ir, hatp::sweeps::instantiate(*impl.ir, sweep, row.index),
                                                        plan_options, impl.functions);
        const auto tree = whole_tree(policy);
        const auto expected_tree = translate_plans(vocabulary, oracle.cell(r, "plans"));
        if (tree != expected_tree)
            differences.push_back(where + std::string(sorted(tree) == sorted(expected_tree) ? "tree in another order"
                                                                                              : "tree differs") +
                                  ":\n    ours:" + joined(tree) + "\n    reference:" + joined(expected_tree));
        if (differences.size() == before) ++agreement.agreeing_rows;
    }
    return agreement;
}

void check_2023(const std::string& example, const std::string& oracle_file, const Vocabulary& vocabulary, bool delay) {
    if (!sweep_test::read_text(sweep_test::oracle_path(oracle_file))) {
        WARN("skipped: the reference results " << sweep_test::oracle_path(oracle_file) << " are not present");
        return;
    }
    const Agreement agreement = compare_2023(example, oracle_file, vocabulary, delay);
    std::string report;
    for (std::size_t i = 0; i < agreement.differences.size() && i < 30; ++i) report += agreement.differences[i] + "\n";
    INFO(agreement.agreeing_rows << "/" << agreement.rows << " rows agree; " << agreement.differences.size()
                                 << " differences from the reference:\n"
                                 << report);
    CHECK(agreement.rows == 512);
    CHECK(agreement.differences.empty());
}

// The 2022 examples under the 2023 rules without delay: every observed column of the 2022
// reference (outcome, communication, human wait, plans as multisets).
void check_2022_oracle_under_2023(const std::string& example, const std::string& oracle_file,
                                  const Vocabulary& vocabulary) {
    const auto oracle_text = sweep_test::read_text(sweep_test::oracle_path(oracle_file));
    if (!oracle_text) {
        WARN("skipped: the reference results " << sweep_test::oracle_path(oracle_file) << " are not present");
        return;
    }
    const sweep_test::Table oracle = sweep_test::parse_tsv(*oracle_text);
    const sweep_test::LoadedExample loaded = sweep_test::load_example(example);
    INFO(loaded.errors);
    REQUIRE(loaded.domain);
    hatp::SweepOptions options;
    options.models = {hatp::BeliefModel::observed};
    options.semantics = hatp::Semantics::v2023;
    options.jobs = 2;
    const hatp::SweepResult result = loaded.domain->sweep("paper", options);
    REQUIRE(result.rows.size() == oracle.rows.size());
    std::vector<std::string> differences;
    for (std::size_t r = 0; r < oracle.rows.size(); ++r) {
        const hatp::SweepRow& row = result.rows[r];
        const std::string where = "problem " + std::to_string(r) + ": ";
        compare_dimensions(result, row, oracle, r, vocabulary, differences);
        const hatp::SweepRow::Outcome& observed = row.outcomes[0];
        if (observed.result != oracle.cell(r, "observed"))
            differences.push_back(where + "observed " + observed.result + ", reference " + oracle.cell(r, "observed"));
        if (bit(observed.communicates) != oracle.cell(r, "observed_com"))
            differences.push_back(where + "observed_com differs");
        if (bit(observed.human_waits) != oracle.cell(r, "observed_human_wait"))
            differences.push_back(where + "observed_human_wait differs");
        const auto expected = sorted(translate_plans(vocabulary, oracle.cell(r, "observed_plans")));
        if (sorted(observed.plans) != expected)
            differences.push_back(where + "observed plans differ:\n    ours:" + joined(sorted(observed.plans)) +
                                  "\n    reference:" + joined(expected));
    }
    std::string report;
    for (std::size_t i = 0; i < differences.size() && i < 30; ++i) report += differences[i] + "\n";
    INFO(differences.size() << " differences from the reference:\n" << report);
    CHECK(differences.empty());
}

}  // namespace

TEST_CASE("2023 rules: the cooking sweep reproduces the reference without delay", "[oracle][2023]") {
    check_2023("cooking_2023.hatp", "2023/cook.tsv", cooking_vocabulary(), false);
}

TEST_CASE("2023 rules: the cooking sweep reproduces the reference with delay", "[oracle][2023]") {
    check_2023("cooking_2023.hatp", "2023/cook_delay.tsv", cooking_vocabulary(), true);
}

TEST_CASE("2023 rules: the box sweep reproduces the reference without delay", "[oracle][2023]") {
    check_2023("box_2023.hatp", "2023/box.tsv", box_vocabulary(true), false);
}

TEST_CASE("2023 rules: the box sweep reproduces the reference with delay", "[oracle][2023]") {
    check_2023("box_2023.hatp", "2023/box_delay.tsv", box_vocabulary(true), true);
}

TEST_CASE("2023 rules without delay still reproduce the 2022 cooking reference", "[oracle][2023]") {
    check_2022_oracle_under_2023("cooking.hatp", "cooking.tsv", cooking_vocabulary());
}

TEST_CASE("2023 rules without delay still reproduce the 2022 box reference", "[oracle][2023]") {
    check_2022_oracle_under_2023("box.hatp", "box.tsv", box_vocabulary(false));
}
