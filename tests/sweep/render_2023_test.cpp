// The sweep renderings of results planned under the 2023 rules (planning.md §9.5, §9.8), on a
// result built by hand: a model whose outcomes carry metrics gains `M_delayed`,
// `M_non_rel_div` and `M_metrics` in the TSV, and `Com`, `HWait`, `Delayed`, `NonRelDiv` over
// the solved problems plus the mean root metrics in the table; a model without metrics (the
// omniscient column of `--beliefs both`) keeps the 2022 layout.
#include "sweep_support.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace {

// Ten problems. Omniscient (2022): six solved, four NA. Observed (2023): nine solved and one
// UNRESOLVED whose figures must not count; among the solved, five communicate (even n), one has
// a human WAIT (n = 1, a third of its branches), two delay (n = 2, 3), one ends with a
// non-relevant divergence (n = 4), and the lengths are 5, 5.5, …, 9.
hatp::SweepResult result_2023() {
    hatp::SweepResult result;
    result.name = "rules";
    result.dimension_headers = {"first"};
    result.models = {hatp::BeliefModel::omniscient, hatp::BeliefModel::observed};
    for (std::uint64_t n = 0; n < 10; ++n) {
        hatp::SweepRow row;
        row.index = n;
        row.dimension_values = {n % 2 ? "human" : "robot"};
        hatp::SweepRow::Outcome omniscient;
        omniscient.result = n < 6 ? "S" : "NA";
        omniscient.plans = {"R:add_salt()"};
        hatp::SweepRow::Outcome observed;
        const bool solved = n < 9;
        observed.result = solved ? "S" : "UNRESOLVED";
        observed.communicates = solved && n % 2 == 0;
        observed.human_waits = n == 1;
        observed.delayed = n == 2 || n == 3;
        observed.non_rel_div = n == 4;
        observed.metrics = solved ? hatp::Metrics{n % 2 == 0 ? 1.0 : 0.0, n == 1 ? 1.0 / 3.0 : 0.0,
                                                  5 + static_cast<double>(n) * 0.5, observed.delayed ? 1.0 : 0.0}
                                  : hatp::Metrics{7, 7, 7, 7};
        observed.plans = {"R:DELAY H:move(kitchen)", "R:COM(salt=true)"};
        row.outcomes = {omniscient, observed};
        result.rows.push_back(row);
    }
    return result;
}

}  // namespace

TEST_CASE("2023 TSV: delayed, non_rel_div and metrics follow the model's human_wait column", "[sweep][render][2023]") {
    const sweep_test::Table table = sweep_test::parse_tsv(hatp::render_sweep(result_2023(), hatp::SweepFormat::tsv));
    CHECK(table.header == std::vector<std::string>{"n", "first", "omniscient", "omniscient_com",
                                                   "omniscient_human_wait", "omniscient_cost",
                                                   "omniscient_communications", "omniscient_human_waits",
                                                   "omniscient_failure", "omniscient_plans", "observed",
                                                   "observed_com", "observed_human_wait", "observed_delayed",
                                                   "observed_non_rel_div", "observed_metrics", "observed_cost",
                                                   "observed_communications", "observed_human_waits",
                                                   "observed_failure", "observed_plans"});
    REQUIRE(table.rows.size() == 10);
    CHECK(table.rows[1] == std::vector<std::string>{"1", "human", "S", "0", "0", "0", "0", "0", "-", "R:add_salt()", "S",
                                                    "0", "1", "0", "0", "(0, 0.3333333333333333, 5.5, 0)", "0", "0", "0",
                                                    "-", "R:DELAY H:move(kitchen) / R:COM(salt=true)"});
    CHECK(table.cell(2, "observed_delayed") == "1");
    CHECK(table.cell(2, "observed_metrics") == "(1, 0, 6, 1)");
    CHECK(table.cell(4, "observed_non_rel_div") == "1");
    CHECK(table.cell(9, "observed") == "UNRESOLVED");
    CHECK(table.cell(9, "observed_metrics") == "(7, 7, 7, 7)");
}

TEST_CASE("2023 table: shares of the solved problems and the mean root metrics", "[sweep][render][2023]") {
    const std::string table = hatp::render_sweep(result_2023(), hatp::SweepFormat::table);
    const std::string expected = "sweep rules: 10 problems\n"
                                 "\n"
                                 "omniscient\n"
                                 "  S           6/10   60.00 %\n"
                                 "  NA           4/4  100.00 %  (of the failures)\n"
                                 "  IDL          0/4    0.00 %  (of the failures)\n"
                                 "\n"
                                 "observed (2023 rules)\n"
                                 "  S               9/10   90.00 %\n"
                                 "  UNRESOLVED       1/1  100.00 %  (of the failures)\n"
                                 "  Com              5/9   55.55 %  (of the solved)\n"
                                 "  HWait            1/9   11.11 %  (of the solved)\n"
                                 "  Delayed          2/9   22.22 %  (of the solved)\n"
                                 "  NonRelDiv        1/9   11.11 %  (of the solved)\n"
                                 "  mean metrics of the solved: com 0.5555555555555556, human_wait "
                                 "0.037037037037037035, length 7, delay 0.2222222222222222\n";
    CHECK(table == expected);
}

TEST_CASE("2023 JSON: per-row flags and metrics, and the summary's 2023 figures", "[sweep][render][2023]") {
    const auto json = nlohmann::json::parse(hatp::render_sweep(result_2023(), hatp::SweepFormat::json));
    const auto& observed = json["summary"]["observed"];
    CHECK(observed["Com"]["count"] == 5);
    CHECK(observed["Com"]["of"] == 9);
    CHECK(observed["Delayed"]["count"] == 2);
    CHECK(observed["NonRelDiv"]["count"] == 1);
    CHECK(observed["mean_metrics"]["length"] == 7.0);
    CHECK(observed["mean_metrics"]["com"] == 5.0 / 9.0);
    CHECK_FALSE(json["summary"]["omniscient"].contains("Delayed"));

    const auto& row = json["rows"][2];
    CHECK(row["observed"]["delayed"] == true);
    CHECK(row["observed"]["non_rel_div"] == false);
    CHECK(row["observed"]["metrics"]["delay"] == 1.0);
    CHECK_FALSE(row["omniscient"].contains("metrics"));
}

TEST_CASE("a sweep without 2023 results keeps every 2022 column and line", "[sweep][render][2023]") {
    hatp::SweepResult result = result_2023();
    for (auto& row : result.rows) row.outcomes[1].metrics.reset();
    const std::string tsv = hatp::render_sweep(result, hatp::SweepFormat::tsv);
    CHECK(tsv.find("delayed") == std::string::npos);
    CHECK(tsv.find("metrics") == std::string::npos);
    const std::string table = hatp::render_sweep(result, hatp::SweepFormat::table);
    CHECK(table.find("2023") == std::string::npos);
    CHECK(table.find("  Com         5/10   50.00 %\n") != std::string::npos);  // of all problems, as in 2022
}
