// The sweep machinery: numbering and instantiation of a sweep's problems, parallel runs, the
// Table-1 / TSV / JSON renderings, the published Table-1 figures, and golden TSV files of the
// example sweeps (these run without the reference's results).
#include "sweep_support.hpp"

#include "api/domain_impl.hpp"
#include "api/sweep.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

namespace {

// Three places, a flag, and a sweep whose dimensions have different sizes (so digit order shows).
const char* const tiny_domain = R"(
domain tiny;
place a, b, c;
agent r controllable;
agent h uncontrollable;
attribute at(x: agent) : place observable position;
attribute flag : bool inferable;
action go(p: place) by r, h { done at(self) == p; effect at(self) = p; }
task visit(p: place) by h { method walk { go(p); } }
problem base {
  init { at(r) = a; at(h) = a; flag = false; }
  belief h { flag = true; }
  agenda h { visit(c); }
}
sweep mixed of base {
  vary at(r) : a, b, c;
  vary belief h at(r) : c, a;
  vary first : r, h;
  vary flag : true, false;
}
sweep override of base {
  vary belief h flag : false, true;
}
)";

std::shared_ptr<hatp::Domain> load_tiny() {
    hatp::LoadResult loaded = hatp::load_string(tiny_domain);
    std::string errors;
    for (const auto& d : loaded.diagnostics)
        if (d.severity == hatp::Severity::error) errors += d.code + " " + d.message + "\n";
    INFO(errors);
    REQUIRE(loaded.domain);
    return loaded.domain;
}

const hatp::ir::Sweep& sweep_named(const hatp::Domain& domain, const std::string& name) {
    const int index = hatp::impl_of(domain).sweep_index(name);
    REQUIRE(index >= 0);
    return hatp::impl_of(domain).ir->sweeps[static_cast<std::size_t>(index)];
}

hatp::ir::InstanceId instance_named(const hatp::ir::Domain& ir, const std::string& text) {
    for (std::size_t i = 0; i < ir.instances.size(); ++i)
        if (ir.instances[i].text == text) return static_cast<hatp::ir::InstanceId>(i);
    FAIL("no instance " << text);
    return -1;
}

hatp::ir::Value constant_named(const hatp::ir::Domain& ir, const std::string& name) {
    for (std::size_t c = 0; c < ir.constants.size(); ++c)
        if (ir.constants[c].name == name) return static_cast<hatp::ir::Value>(c);
    FAIL("no constant " << name);
    return -1;
}

}  // namespace

TEST_CASE("problem n of a sweep takes the first dimension as its most significant digit", "[sweep]") {
    const auto domain = load_tiny();
    const hatp::ir::Sweep& sweep = sweep_named(*domain, "mixed");
    REQUIRE(sweep.problem_count() == 24);
    CHECK(hatp::sweeps::digits(sweep, 0) == std::vector<std::size_t>{0, 0, 0, 0});
    CHECK(hatp::sweeps::digits(sweep, 1) == std::vector<std::size_t>{0, 0, 0, 1});
    CHECK(hatp::sweeps::digits(sweep, 11) == std::vector<std::size_t>{1, 0, 1, 1});  // 11 = 1·8 + 0·4 + 1·2 + 1
    CHECK(hatp::sweeps::digits(sweep, 13) == std::vector<std::size_t>{1, 1, 0, 1});
    CHECK(hatp::sweeps::digits(sweep, 23) == std::vector<std::size_t>{2, 1, 1, 1});
}

TEST_CASE("an instantiated problem applies truth, then belief, then first", "[sweep]") {
    const auto domain = load_tiny();
    const hatp::ir::Domain& ir = *hatp::impl_of(*domain).ir;
    const hatp::ir::Sweep& sweep = sweep_named(*domain, "mixed");
    const hatp::ir::InstanceId at_r = instance_named(ir, "at(r)");
    const hatp::ir::InstanceId flag = instance_named(ir, "flag");

    // 11 = digits {1, 0, 1, 1}: at(r) = b, the human believes at(r) = c, h first, flag = false.
    const hatp::ir::Problem problem = hatp::sweeps::instantiate(ir, sweep, 11);
    CHECK(problem.name == "mixed[11]");
    CHECK(problem.truth[static_cast<std::size_t>(at_r)] == constant_named(ir, "b"));
    CHECK(problem.truth[static_cast<std::size_t>(flag)] == 0);
    CHECK(problem.first == hatp::ir::human);
    // The base problem's belief override stays; the belief dimension adds its own.
    using Override = std::pair<hatp::ir::InstanceId, hatp::ir::Value>;
    CHECK(std::count(problem.human_belief.begin(), problem.human_belief.end(), Override{flag, 1}) == 1);
    CHECK(std::count(problem.human_belief.begin(), problem.human_belief.end(),
                     Override{at_r, constant_named(ir, "c")}) == 1);
    CHECK(problem.human_belief.size() == 2);
    // The agenda is the base problem's.
    CHECK(problem.agenda[hatp::ir::human].size() == 1);

    const hatp::ir::Problem first = hatp::sweeps::instantiate(ir, sweep, 0);
    CHECK(first.first == hatp::ir::robot);
    CHECK(first.truth[static_cast<std::size_t>(at_r)] == constant_named(ir, "a"));
    CHECK(first.truth[static_cast<std::size_t>(flag)] == 1);
}

TEST_CASE("a belief dimension replaces the base problem's override of the same instance", "[sweep]") {
    const auto domain = load_tiny();
    const hatp::ir::Domain& ir = *hatp::impl_of(*domain).ir;
    const hatp::ir::Sweep& sweep = sweep_named(*domain, "override");
    const hatp::ir::InstanceId flag = instance_named(ir, "flag");
    for (std::uint64_t n = 0; n < 2; ++n) {
        const hatp::ir::Problem problem = hatp::sweeps::instantiate(ir, sweep, n);
        REQUIRE(problem.human_belief.size() == 1);
        CHECK(problem.human_belief[0] == std::pair<hatp::ir::InstanceId, hatp::ir::Value>{flag, static_cast<hatp::ir::Value>(n)});
    }
}

TEST_CASE("an unknown sweep gives an empty result", "[sweep]") {
    const auto domain = load_tiny();
    const hatp::SweepResult result = domain->sweep("nonexistent");
    CHECK(result.name.empty());
    CHECK(result.rows.empty());
}

TEST_CASE("sweep results do not depend on the number of jobs, and progress counts every problem", "[sweep]") {
    const sweep_test::LoadedExample loaded = sweep_test::load_example("cooking.hatp");
    INFO(loaded.errors);
    REQUIRE(loaded.domain);
    hatp::SweepOptions serial;
    const std::string one = hatp::render_sweep(loaded.domain->sweep("paper", serial), hatp::SweepFormat::tsv);

    hatp::SweepOptions parallel;
    parallel.jobs = 3;
    std::vector<std::uint64_t> reported;
    std::uint64_t total_seen = 0;
    parallel.progress = [&](std::uint64_t done, std::uint64_t total) {
        reported.push_back(done);
        total_seen = total;
    };
    const hatp::SweepResult result = loaded.domain->sweep("paper", parallel);
    CHECK(hatp::render_sweep(result, hatp::SweepFormat::tsv) == one);
    CHECK(total_seen == 512);
    REQUIRE(reported.size() == 512);
    for (std::size_t i = 0; i < reported.size(); ++i) CHECK(reported[i] == i + 1);
}

TEST_CASE("an exception thrown by the progress callback reaches the caller, whatever the jobs", "[sweep]") {
    const sweep_test::LoadedExample loaded = sweep_test::load_example("cooking.hatp");
    INFO(loaded.errors);
    REQUIRE(loaded.domain);
    for (unsigned jobs : {1u, 2u}) {
        hatp::SweepOptions options;
        options.jobs = jobs;
        options.progress = [](std::uint64_t done, std::uint64_t) {
            if (done == 10) throw std::runtime_error("cancelled");
        };
        CHECK_THROWS_WITH(loaded.domain->sweep("paper", options), "cancelled");
    }
}

// ---------------------------------------------------------------------------------------------
// Rendering, on a result built by hand with the cooking experiment's published counts.

namespace {

hatp::SweepResult published_cooking_counts() {
    hatp::SweepResult result;
    result.name = "paper";
    result.dimension_headers = {"at(robot)", "first"};
    result.models = {hatp::BeliefModel::omniscient, hatp::BeliefModel::observed};
    for (std::uint64_t n = 0; n < 512; ++n) {
        hatp::SweepRow row;
        row.index = n;
        row.dimension_values = {n % 2 ? "room" : "kitchen", "robot"};
        hatp::SweepRow::Outcome omniscient;
        omniscient.result = n < 95 ? "S" : n < 95 + 321 ? "NA" : "IDL";
        omniscient.plans = {"R:add_salt()"};
        hatp::SweepRow::Outcome observed;
        observed.result = "S";
        observed.communicates = n < 281;
        observed.human_waits = n < 56;
        observed.plans = {"R:add_salt() H:WAIT", "R:COM(stove=off)"};
        row.outcomes = {omniscient, observed};
        result.rows.push_back(row);
    }
    return result;
}

}  // namespace

TEST_CASE("the table shows counts and percentages truncated to two decimals", "[sweep][render]") {
    const std::string table = hatp::render_sweep(published_cooking_counts(), hatp::SweepFormat::table);
    INFO(table);
    CHECK(table.find("sweep paper: 512 problems") != std::string::npos);
    CHECK(table.find("95/512   18.55 %") != std::string::npos);
    CHECK(table.find("321/417   76.97 %") != std::string::npos);
    CHECK(table.find("96/417   23.02 %") != std::string::npos);   // 23.021…: truncated
    CHECK(table.find("512/512  100.00 %") != std::string::npos);
    CHECK(table.find("281/512   54.88 %") != std::string::npos);
    CHECK(table.find("56/512   10.93 %") != std::string::npos);   // 10.9375: rounding would say 10.94
    CHECK(table.find("omniscient") < table.find("observed"));
}

TEST_CASE("the TSV has one column per dimension and eight per belief model", "[sweep][render]") {
    const std::string tsv = hatp::render_sweep(published_cooking_counts(), hatp::SweepFormat::tsv);
    const sweep_test::Table table = sweep_test::parse_tsv(tsv);
    CHECK(table.header == std::vector<std::string>{"n", "at(robot)", "first", "omniscient", "omniscient_com",
                                                   "omniscient_human_wait", "omniscient_cost",
                                                   "omniscient_communications", "omniscient_human_waits",
                                                   "omniscient_failure", "omniscient_plans", "observed",
                                                   "observed_com", "observed_human_wait", "observed_cost",
                                                   "observed_communications", "observed_human_waits",
                                                   "observed_failure", "observed_plans"});
    REQUIRE(table.rows.size() == 512);
    CHECK(table.rows[1] == std::vector<std::string>{"1", "room", "robot", "S", "0", "0", "0", "0", "0", "-",
                                                    "R:add_salt()", "S", "1", "1", "0", "0", "0", "-",
                                                    "R:add_salt() H:WAIT / R:COM(stove=off)"});
    CHECK(table.cell(400, "omniscient") == "NA");
    CHECK(table.cell(500, "observed_com") == "0");
}

TEST_CASE("the JSON rendering carries the summary and every row", "[sweep][render]") {
    const auto json = nlohmann::json::parse(hatp::render_sweep(published_cooking_counts(), hatp::SweepFormat::json));
    CHECK(json["sweep"] == "paper");
    CHECK(json["problems"] == 512);
    CHECK(json["summary"]["omniscient"]["NA"]["count"] == 321);
    CHECK(json["summary"]["omniscient"]["NA"]["of"] == 417);
    CHECK(json["summary"]["omniscient"]["IDL"]["percent"] == Approx(23.02));
    CHECK(json["summary"]["observed"]["Com"]["count"] == 281);
    REQUIRE(json["rows"].size() == 512);
    CHECK(json["rows"][1]["values"]["at(robot)"] == "room");
    CHECK(json["rows"][1]["observed"]["plans"].size() == 2);
    CHECK(json["rows"][1]["observed"]["com"] == true);
}

// ---------------------------------------------------------------------------------------------
// The example sweeps themselves.

namespace {

struct Figures {
    std::uint64_t solved = 0, na = 0, idl = 0, com = 0, human_wait = 0, problems = 0;
};

Figures figures(const hatp::SweepResult& result, std::size_t model) {
    Figures f;
    f.problems = result.rows.size();
    for (const hatp::SweepRow& row : result.rows) {
        const auto& outcome = row.outcomes[model];
        f.solved += outcome.result == "S";
        f.na += outcome.result == "NA";
        f.idl += outcome.result == "IDL";
        f.com += outcome.communicates;
        f.human_wait += outcome.human_waits;
    }
    return f;
}

hatp::SweepResult run_example(const std::string& file, const std::string& sweep) {
    const sweep_test::LoadedExample loaded = sweep_test::load_example(file);
    INFO(loaded.errors);
    REQUIRE(loaded.domain);
    hatp::SweepOptions options;
    options.jobs = 2;
    return loaded.domain->sweep(sweep, options);
}

}  // namespace

TEST_CASE("the cooking sweep gives the paper's Table-1 figures", "[sweep][table1]") {
    const hatp::SweepResult result = run_example("cooking.hatp", "paper");
    REQUIRE(result.models.size() == 2);
    const Figures omniscient = figures(result, 0);
    const Figures observed = figures(result, 1);
    CHECK(omniscient.problems == 512);
    CHECK(omniscient.solved == 95);
    CHECK(omniscient.na == 321);
    CHECK(omniscient.idl == 96);
    CHECK(observed.solved == 512);
    CHECK(observed.com == 281);
    CHECK(observed.human_wait == 56);
}

TEST_CASE("the box sweep gives the paper's Table-1 figures", "[sweep][table1]") {
    const hatp::SweepResult result = run_example("box.hatp", "paper");
    const Figures omniscient = figures(result, 0);
    const Figures observed = figures(result, 1);
    CHECK(omniscient.problems == 128);
    CHECK(omniscient.solved == 32);
    CHECK(omniscient.na == 80);
    CHECK(omniscient.idl == 16);
    CHECK(observed.solved == 128);
    CHECK(observed.com == 88);
    CHECK(observed.human_wait == 72);
}

TEST_CASE("the reference's 512 box runs were 128 problems, each run 4 times", "[sweep][table1]") {
    // Where the full sweep has the reference's effective values — capacity 2 and a belief about
    // box 2 equal to the truth — its rows are exactly the paper sweep's rows.
    const hatp::SweepResult paper = run_example("box.hatp", "paper");
    const hatp::SweepResult full = run_example("box.hatp", "full");
    REQUIRE(full.rows.size() == 512);
    REQUIRE(full.dimension_headers.size() == 9);
    std::size_t matched = 0;
    for (const hatp::SweepRow& row : full.rows) {
        const auto& v = row.dimension_values;  // bucket capacity box1 box2 stick hstick hbox1 hbox2 first
        if (v[1] != "2" || v[7] != v[3]) continue;
        const std::vector<std::string> effective = {v[0], v[2], v[3], v[4], v[5], v[6], v[8]};
        const auto same = std::find_if(paper.rows.begin(), paper.rows.end(),
                                       [&](const hatp::SweepRow& p) { return p.dimension_values == effective; });
        REQUIRE(same != paper.rows.end());
        for (std::size_t m = 0; m < 2; ++m) {
            CHECK(row.outcomes[m].result == same->outcomes[m].result);
            CHECK(row.outcomes[m].plans == same->outcomes[m].plans);
        }
        ++matched;
    }
    CHECK(matched == 128);
}

TEST_CASE("the cooking scenarios behave as the examples describe", "[sweep][examples]") {
    const sweep_test::LoadedExample loaded = sweep_test::load_example("cooking.hatp");
    INFO(loaded.errors);
    REQUIRE(loaded.domain);
    hatp::PlanOptions omniscient;
    omniscient.beliefs = hatp::BeliefModel::omniscient;
    hatp::PlanOptions observed;

    const hatp::Policy a_omniscient = loaded.domain->plan("scenario_a", omniscient);
    const hatp::Policy a_observed = loaded.domain->plan("scenario_a", observed);
    CHECK(a_omniscient.status == hatp::PlanStatus::solved);
    CHECK(a_observed.status == hatp::PlanStatus::solved);
    CHECK_FALSE(hatp::sweeps::summarise(a_observed).communicates);

    const hatp::Policy b_observed = loaded.domain->plan("scenario_b", observed);
    CHECK(b_observed.status == hatp::PlanStatus::solved);
    const auto b_plans = b_observed.plans();
    REQUIRE(b_plans.size() == 1);
    CHECK(b_plans[0].find("R:COM(salt_in_pot=true) H:pour_pasta()") != std::string::npos);

    const hatp::Policy c_omniscient = loaded.domain->plan("scenario_c", omniscient);
    CHECK(c_omniscient.status == hatp::PlanStatus::unsolved);
    REQUIRE(c_omniscient.failure);
    CHECK(c_omniscient.failure->kind == hatp::FailureKind::na);
    const hatp::Policy c_observed = loaded.domain->plan("scenario_c", observed);
    CHECK(c_observed.status == hatp::PlanStatus::solved);
    CHECK_FALSE(hatp::sweeps::summarise(c_observed).communicates);
    CHECK(hatp::sweeps::summarise(c_observed).human_waits);
}

// ---------------------------------------------------------------------------------------------
// Golden files: our own TSV of every example sweep. Set HATP_UPDATE_GOLDEN=1 to rewrite them
// after a deliberate change (and review the diff).

namespace {

void check_golden(const std::string& example, const std::string& sweep, const std::string& golden_file) {
    const std::string tsv = hatp::render_sweep(run_example(example, sweep), hatp::SweepFormat::tsv);
    const std::string path = sweep_test::golden_path(golden_file);
    if (std::getenv("HATP_UPDATE_GOLDEN")) {
        std::ofstream(path, std::ios::binary) << tsv;
        WARN("rewrote " << path);
        return;
    }
    const auto golden = sweep_test::read_text(path);
    INFO("golden file " << path << " (HATP_UPDATE_GOLDEN=1 rewrites it)");
    REQUIRE(golden);
    if (*golden == tsv) {
        SUCCEED();
        return;
    }
    // Name the first row that differs rather than dumping two 500-line files.
    const auto expected = sweep_test::split(*golden, "\n");
    const auto actual = sweep_test::split(tsv, "\n");
    std::size_t line = 0;
    while (line < expected.size() && line < actual.size() && expected[line] == actual[line]) ++line;
    INFO("first difference at line " << line + 1 << ":\n  golden: "
                                     << (line < expected.size() ? expected[line] : "<end>")
                                     << "\n  now:    " << (line < actual.size() ? actual[line] : "<end>"));
    CHECK(*golden == tsv);
}

}  // namespace

TEST_CASE("golden: cooking paper sweep", "[sweep][golden]") {
    check_golden("cooking.hatp", "paper", "cooking_paper.tsv");
}
TEST_CASE("golden: box paper sweep", "[sweep][golden]") { check_golden("box.hatp", "paper", "box_paper.tsv"); }
TEST_CASE("golden: box full sweep", "[sweep][golden]") { check_golden("box.hatp", "full", "box_full.tsv"); }

TEST_CASE("X3: GOAL is a failure kind of its own in every sweep format") {
    // The robot can water only with a full can; the goal asks for the plant watered.
    const char* const text = R"(
domain garden;
place hall, yard;
agent robot controllable;
agent human uncontrollable;
attribute at(a: agent) : place observable position;
attribute watered : bool observable at hall;
attribute can_full : bool observable at hall;
action water() by robot { pre can_full; effect watered = true; }
task help() by robot {
  method tend when can_full { water(); }
  method idle when not can_full { }
}
problem base {
  init { at(robot) = hall; at(human) = hall; watered = false; can_full = true; }
  agenda robot { help(); }
  goal watered;
}
sweep cans of base { vary can_full : true, false; vary watered : true, false; }
)";
    hatp::LoadResult loaded = hatp::load_string(text);
    REQUIRE(loaded.domain);
    const hatp::SweepResult result = loaded.domain->sweep("cans");
    REQUIRE(result.rows.size() == 4);
    for (const auto& outcome : result.rows[3].outcomes) CHECK(outcome.result == "GOAL");
    for (std::size_t n = 0; n < 3; ++n)
        for (const auto& outcome : result.rows[n].outcomes) CHECK(outcome.result == "S");
    const std::string table = hatp::render_sweep(result, hatp::SweepFormat::table);
    CHECK(table.find("  GOAL         1/1  100.00 %  (of the failures)\n") != std::string::npos);
    // Beside NA and IDL in the omniscient column.
    CHECK(table.find("IDL          0/1    0.00 %  (of the failures)\n  GOAL") != std::string::npos);
    const std::string tsv = hatp::render_sweep(result, hatp::SweepFormat::tsv);
    CHECK(tsv.find("3\tfalse\tfalse\tGOAL\t0\t0\t0\t0\t0\t-\tFAIL:GOAL\tGOAL\t0\t0\t0\t0\t0\t-\tFAIL:GOAL\n") !=
          std::string::npos);
    const auto json = nlohmann::json::parse(hatp::render_sweep(result, hatp::SweepFormat::json));
    for (const char* model : {"omniscient", "observed"}) {
        CHECK(json["summary"][model]["GOAL"]["count"] == 1);
        CHECK(json["summary"][model]["GOAL"]["of"] == 1);
    }
}

TEST_CASE("a sweep's rows are what each problem's Policy gives, plan texts included", "[sweep][outline]") {
    // A sweep's rows come from the search's records (planner::plan_outline, and
    // PolicyBuilder::plan_texts for the plans), not from a Policy: each must be what Domain::plan's
    // Policy gives for that problem, in both models, under both rules (with delay too), and when
    // a node limit stops the search.
    struct Case {
        const char* file;
        const char* sweep;
        hatp::Semantics semantics;
        bool delay;
    };
    const Case cases[] = {{"cooking.hatp", "paper", hatp::Semantics::v2022, false},
                          {"box.hatp", "paper", hatp::Semantics::v2022, false},
                          {"cooking_2023.hatp", "paper", hatp::Semantics::v2023, false},
                          {"box_2023.hatp", "paper", hatp::Semantics::v2023, false},
                          {"salt_delay.hatp", "starts", hatp::Semantics::v2023, true}};
    std::size_t branching = 0, failing = 0, limited = 0, with_metrics = 0, delayed = 0, diverging = 0;
    for (const Case& c : cases) {
        for (const std::uint64_t max_nodes : {std::uint64_t{0}, std::uint64_t{6}}) {
            INFO(c.file << " max_nodes " << max_nodes);
            const sweep_test::LoadedExample loaded = sweep_test::load_example(c.file);
            INFO(loaded.errors);
            REQUIRE(loaded.domain);
            hatp::SweepOptions options;
            options.semantics = c.semantics;
            options.delay = c.delay;
            options.max_nodes = max_nodes;
            const hatp::SweepResult result = loaded.domain->sweep(c.sweep, options);
            REQUIRE(result.error.empty());
            REQUIRE(result.rows.size() == result.problems);
            for (const hatp::SweepRow& row : result.rows) {
                const hatp::Domain::SweepProblem problem = loaded.domain->sweep_problem(c.sweep, row.index);
                REQUIRE(problem.error.empty());
                REQUIRE(row.outcomes.size() == options.models.size());
                for (std::size_t m = 0; m < options.models.size(); ++m) {
                    INFO("row " << row.index << " model " << m);
                    hatp::PlanOptions plan_options;
                    plan_options.beliefs = options.models[m];
                    if (plan_options.beliefs == hatp::BeliefModel::observed) {  // as the sweep plans it
                        plan_options.semantics = c.semantics;
                        plan_options.delay = c.delay;
                    }
                    plan_options.max_nodes = max_nodes;
                    plan_options.overrides = problem.overrides;
                    const hatp::Policy policy = loaded.domain->plan(problem.problem, plan_options);
                    bool truncated = true;
                    const std::vector<std::string> plans = policy.plans(&truncated);
                    const hatp::SweepRow::Outcome& outcome = row.outcomes[m];
                    CHECK(outcome.plans == plans);
                    CHECK(outcome.plans_truncated == truncated);
                    const hatp::SweepRow::Outcome expected = hatp::sweeps::summarise(policy);
                    CHECK(outcome.result == expected.result);
                    CHECK(outcome.communicates == expected.communicates);
                    CHECK(outcome.human_waits == expected.human_waits);
                    CHECK(outcome.delayed == expected.delayed);
                    CHECK(outcome.non_rel_div == expected.non_rel_div);
                    CHECK(outcome.cost == expected.cost);
                    CHECK(outcome.communications == expected.communications);
                    CHECK(outcome.human_wait_steps == expected.human_wait_steps);
                    REQUIRE(outcome.metrics.has_value() == expected.metrics.has_value());
                    if (outcome.metrics) {
                        CHECK(outcome.metrics->com == expected.metrics->com);
                        CHECK(outcome.metrics->human_wait == expected.metrics->human_wait);
                        CHECK(outcome.metrics->length == expected.metrics->length);
                        CHECK(outcome.metrics->delay == expected.metrics->delay);
                    }
                    REQUIRE(outcome.failure.has_value() == expected.failure.has_value());
                    if (outcome.failure) {
                        CHECK(outcome.failure->kind == expected.failure->kind);
                        CHECK(outcome.failure->step == expected.failure->step);
                        CHECK(outcome.failure->message == expected.failure->message);
                    }
                    branching += plans.size() > 1 ? 1 : 0;
                    failing += !plans.empty() && plans.front().find("FAIL:") != std::string::npos ? 1 : 0;
                    limited += policy.status == hatp::PlanStatus::limit ? 1 : 0;
                    with_metrics += policy.metrics ? 1 : 0;
                    delayed += policy.delayed ? 1 : 0;
                    diverging += policy.non_rel_div ? 1 : 0;
                }
            }
        }
    }
    // The comparison covers policies with several branches, failing branches and LIMIT results,
    // and under the 2023 rules metrics, DELAYs and final divergences.
    CHECK(branching > 0);
    CHECK(failing > 0);
    CHECK(limited > 0);
    CHECK(with_metrics > 0);
    CHECK(delayed > 0);
    CHECK(diverging > 0);
}

TEST_CASE("a sweep without plans summarises every problem as the one with plans does", "[sweep][outline]") {
    // SweepOptions::plans = false leaves the plan texts out: every other column must be the same
    // (the test above compares both with each problem's Policy).
    for (const char* file : {"cooking.hatp", "box.hatp"}) {
        INFO(file);
        const sweep_test::LoadedExample loaded = sweep_test::load_example(file);
        INFO(loaded.errors);
        REQUIRE(loaded.domain);
        hatp::SweepOptions with_plans;
        hatp::SweepOptions without_plans;
        without_plans.plans = false;
        const hatp::SweepResult full = loaded.domain->sweep("paper", with_plans);
        const hatp::SweepResult outlined = loaded.domain->sweep("paper", without_plans);
        REQUIRE(full.error.empty());
        REQUIRE(outlined.error.empty());
        REQUIRE(full.rows.size() == outlined.rows.size());
        std::size_t communicating = 0, failing = 0, waiting = 0;
        for (std::size_t r = 0; r < full.rows.size(); ++r) {
            REQUIRE(full.rows[r].outcomes.size() == outlined.rows[r].outcomes.size());
            for (std::size_t m = 0; m < full.rows[r].outcomes.size(); ++m) {
                const auto& a = full.rows[r].outcomes[m];
                const auto& b = outlined.rows[r].outcomes[m];
                INFO("row " << r << " model " << m);
                CHECK(a.result == b.result);
                CHECK(a.communicates == b.communicates);
                CHECK(a.human_waits == b.human_waits);
                CHECK(a.cost == b.cost);
                CHECK(a.communications == b.communications);
                CHECK(a.human_wait_steps == b.human_wait_steps);
                CHECK(a.failure.has_value() == b.failure.has_value());
                if (a.failure && b.failure) {
                    CHECK(a.failure->kind == b.failure->kind);
                    CHECK(a.failure->step == b.failure->step);
                    CHECK(a.failure->message == b.failure->message);
                }
                CHECK_FALSE(a.plans.empty());
                CHECK(b.plans.empty());
                communicating += a.communicates ? 1 : 0;
                failing += a.failure ? 1 : 0;
                waiting += a.human_waits ? 1 : 0;
            }
        }
        // The comparison covers communications, waits and failures.
        CHECK(communicating > 0);
        CHECK(failing > 0);
        CHECK(waiting > 0);
    }
}
