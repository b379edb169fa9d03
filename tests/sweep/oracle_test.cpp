// The paper's Table 1, problem by problem: both reference sweeps, in both belief models, against
// the reference implementation's own per-problem results (../shared/oracle/*.tsv).
//
// For every problem we compare the dimension values (so the numbering is the reference's), the
// outcome in both models, the failing action of an omniscient failure, whether the observed
// policy communicates or makes the human wait, and the plans themselves as multisets of
// branches, after translating the reference's names to the examples' names.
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

// `FAIL H:grab_pasta RNA` names the failing action (`H:grab_pasta`); a deadlock is just `FAIL`.
std::string reference_failing_action(const Vocabulary& v, const std::string& cell) {
    const std::vector<std::string> words = split(cell, " ");
    if (words.size() < 2 || words[0] != "FAIL") return "";
    const std::string step = words[1];
    const std::size_t colon = step.find(':');
    if (colon == std::string::npos) return step;
    return step.substr(0, colon + 1) + translate_name(v, step.substr(colon + 1));
}

// `H:grab_pasta()` -> `H:grab_pasta`: the reference names the action without its arguments.
std::string action_without_arguments(const std::string& step) { return step.substr(0, step.find('(')); }

// Runs the sweep in both models and lists every difference from the reference's results.
std::vector<std::string> compare_with_oracle(const std::string& example, const std::string& oracle_file,
                                             const Vocabulary& vocabulary) {
    std::vector<std::string> differences;
    const auto oracle_text = sweep_test::read_text(sweep_test::oracle_path(oracle_file));
    if (!oracle_text) return differences;
    const sweep_test::Table oracle = sweep_test::parse_tsv(*oracle_text);

    const sweep_test::LoadedExample loaded = sweep_test::load_example(example);
    INFO(loaded.errors);
    REQUIRE(loaded.domain);
    hatp::SweepOptions options;
    options.models = {hatp::BeliefModel::omniscient, hatp::BeliefModel::observed};
    options.jobs = 2;
    const hatp::SweepResult result = loaded.domain->sweep("paper", options);
    REQUIRE(result.rows.size() == oracle.rows.size());

    const hatp::Domain::Impl& impl = hatp::impl_of(*loaded.domain);
    const hatp::ir::Sweep& sweep = impl.ir->sweeps[static_cast<std::size_t>(impl.sweep_index("paper"))];

    for (std::size_t r = 0; r < oracle.rows.size(); ++r) {
        const hatp::SweepRow& row = result.rows[r];
        const std::string where = "problem " + std::to_string(r) + ": ";
        compare_dimensions(result, row, oracle, r, vocabulary, differences);

        const hatp::SweepRow::Outcome& omniscient = row.outcomes[0];
        const hatp::SweepRow::Outcome& observed = row.outcomes[1];
        const std::string reference_omniscient = oracle.cell(r, "omniscient");
        if (omniscient.result != reference_omniscient) {
            differences.push_back(where + "omniscient " + omniscient.result + ", reference " + reference_omniscient +
                                  " (" + oracle.cell(r, "omniscient_plans") + ")" + joined(omniscient.plans));
        } else if (reference_omniscient == "S") {
            const auto expected = sorted(translate_plans(vocabulary, oracle.cell(r, "omniscient_plans")));
            if (sorted(omniscient.plans) != expected)
                differences.push_back(where + "omniscient plans differ:\n    ours:" + joined(sorted(omniscient.plans)) +
                                      "\n    reference:" + joined(expected));
        } else if (reference_omniscient == "NA") {
            // The plans column holds only the failing action: compare it with the failure we report.
            hatp::PlanOptions plan_options;
            plan_options.beliefs = hatp::BeliefModel::omniscient;
            const hatp::Policy policy =
                hatp::planner::plan(*impl.ir, hatp::sweeps::instantiate(*impl.ir, sweep, row.index), plan_options,
                                    impl.functions);
            const std::string ours = policy.failure ? action_without_arguments(policy.failure->step) : "";
            const std::string expected = reference_failing_action(vocabulary, oracle.cell(r, "omniscient_plans"));
            if (ours != expected)
                differences.push_back(where + "omniscient NA on " + ours + ", reference on " + expected);
        }

        const std::string reference_observed = oracle.cell(r, "observed");
        if (observed.result != reference_observed)
            differences.push_back(where + "observed " + observed.result + ", reference " + reference_observed +
                                  joined(observed.plans));
        if ((observed.communicates ? "1" : "0") != oracle.cell(r, "observed_com"))
            differences.push_back(where + "observed_com differs");
        if ((observed.human_waits ? "1" : "0") != oracle.cell(r, "observed_human_wait"))
            differences.push_back(where + "observed_human_wait differs");
        const auto expected = sorted(translate_plans(vocabulary, oracle.cell(r, "observed_plans")));
        if (sorted(observed.plans) != expected)
            differences.push_back(where + "observed plans differ:\n    ours:" + joined(sorted(observed.plans)) +
                                  "\n    reference:" + joined(expected));
    }
    return differences;
}

void check_against_oracle(const std::string& example, const std::string& oracle_file, const Vocabulary& vocabulary) {
    if (!sweep_test::read_text(sweep_test::oracle_path(oracle_file))) {
        WARN("skipped: the reference results " << sweep_test::oracle_path(oracle_file) << " are not present");
        return;
    }
    const std::vector<std::string> differences = compare_with_oracle(example, oracle_file, vocabulary);
    std::string report;
    for (std::size_t i = 0; i < differences.size() && i < 40; ++i) report += differences[i] + "\n";
    INFO(differences.size() << " differences from the reference:\n" << report);
    CHECK(differences.empty());
}

}  // namespace

TEST_CASE("the cooking sweep reproduces the reference problem by problem", "[oracle]") {
    check_against_oracle("cooking.hatp", "cooking.tsv", cooking_vocabulary());
}

TEST_CASE("the box sweep reproduces the reference problem by problem", "[oracle]") {
    check_against_oracle("box.hatp", "box.tsv", box_vocabulary());
}
