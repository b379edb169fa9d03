// The differential test: on random domains the real planner must give exactly what a plain
// tree search written straight from the semantics gives (outcome, failure, value, plans), in
// both belief models. The fixed seeds here run in seconds; scripts/differential.sh runs more
// (HATP_DIFFERENTIAL_SEEDS=FIRST:COUNT).
#include "api/domain_impl.hpp"  // white-box: the IR behind a loaded Domain, for the naive planner
#include "differential/generator.hpp"
#include "differential/naive_planner.hpp"

#include <hatp/hatp.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <iomanip>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace {

struct Range {
    std::uint64_t first = 1, count = 250;
};

Range seeds() {
    Range range;
    if (const char* text = std::getenv("HATP_DIFFERENTIAL_SEEDS")) {
        const std::string s = text;
        const auto colon = s.find(':');
        range.first = std::stoull(s.substr(0, colon));
        if (colon != std::string::npos) range.count = std::stoull(s.substr(colon + 1));
    }
    return range;
}

std::string describe(const std::vector<std::string>& plans) {
    std::string out;
    for (const auto& p : plans) out += "    " + p + "\n";
    return out;
}

} // namespace

TEST_CASE("the planner agrees with a naive tree search on generated domains") {
    const Range range = seeds();
    std::uint64_t real_nodes = 0;
    std::uint64_t domains = 0, runs = 0, compared = 0, skipped = 0, with_loop = 0, solved = 0, disagreements = 0;
    for (std::uint64_t seed = range.first; seed < range.first + range.count; ++seed) {
        const auto generated = differential::generate_domain(seed);
        const auto loaded = hatp::load_string(generated.text);
        std::string messages;
        for (const auto& d : loaded.diagnostics) messages += d.code + ": " + d.message + "\n";
        INFO("seed " << seed << "\n" << generated.text << messages);
        REQUIRE_FALSE(loaded.has_errors());
        ++domains;
        const auto& ir = *hatp::impl_of(*loaded.domain).ir;
        for (const auto& name : generated.problems) {
            const auto found = std::find_if(ir.problems.begin(), ir.problems.end(),
                                            [&](const auto& p) { return p.name == name; });
            REQUIRE(found != ir.problems.end());
            for (auto model : {hatp::BeliefModel::omniscient, hatp::BeliefModel::observed}) {
                ++runs;
                const auto naive = differential::naive_plan(ir, *found, model, 60'000);
                if (!naive.finished) {
                    ++skipped;
                    continue;
                }
                hatp::PlanOptions options;
                options.beliefs = model;
                options.max_nodes = 4'000'000;
                const auto real = loaded.domain->plan(name, options);
                real_nodes += real.stats.nodes;
                ++compared;
                auto real_plans = real.plans();
                auto naive_plans = naive.plans;
                std::sort(real_plans.begin(), real_plans.end());
                std::sort(naive_plans.begin(), naive_plans.end());
                if (std::any_of(naive_plans.begin(), naive_plans.end(),
                                [](const std::string& p) { return p.find("FAIL:LOOP") != std::string::npos; }))
                    ++with_loop;
                const bool same_status = (real.status == hatp::PlanStatus::solved) == naive.solved &&
                                         real.status != hatp::PlanStatus::limit;
                const bool same_failure = naive.solved || (real.failure && naive.failure && real.failure->kind == *naive.failure);
                const bool same_value = !naive.solved || real.cost == naive.value;
                const bool same = same_status && same_failure && same_value && real_plans == naive_plans;
                if (naive.solved) ++solved;
                if (!same) {
                    ++disagreements;
                    INFO(std::setprecision(17) << "problem " << name << ", " << hatp::to_string(model) << "\nreal: " << (real.status == hatp::PlanStatus::solved ? "solved" : real.status == hatp::PlanStatus::limit ? "limit" : "unsolved")
                                    << (real.failure ? std::string(" ") + hatp::to_string(real.failure->kind) : "")
                                    << " cost " << real.cost << "\n" << describe(real_plans) << "naive: "
                                    << (naive.solved ? "solved" : "unsolved")
                                    << (naive.failure ? std::string(" ") + hatp::to_string(*naive.failure) : "")
                                    << " cost " << naive.value << "\n" << describe(naive_plans));
                    CHECK(same);
                }
            }
        }
    }
    std::printf("differential: seeds %llu..%llu: %llu domains, %llu runs (problem x model), %llu compared "
                "(%llu solved, %llu with a LOOP branch), %llu skipped (naive search too large), %llu disagreements; the planner expanded %llu nodes\n",
                static_cast<unsigned long long>(range.first),
                static_cast<unsigned long long>(range.first + range.count - 1),
                static_cast<unsigned long long>(domains), static_cast<unsigned long long>(runs),
                static_cast<unsigned long long>(compared), static_cast<unsigned long long>(solved),
                static_cast<unsigned long long>(with_loop), static_cast<unsigned long long>(skipped),
                static_cast<unsigned long long>(disagreements), static_cast<unsigned long long>(real_nodes));
    CHECK(disagreements == 0);
    CHECK(domains >= std::min<std::uint64_t>(range.count, 200));
    // The generated set must exercise what the test is for: cycles and solved problems, and
    // most problems must be small enough for the naive search.
    if (range.count >= 200) {
        CHECK(with_loop > 0);
        CHECK(solved > 0);
        CHECK(skipped * 4 < runs);
    }
}

TEST_CASE("the naive planner gives the cases' answers (its independence check)") {
    struct Expected {
        const char* file;
        double cost;
        std::vector<std::string> plans;
    };
    const std::vector<Expected> cases = {
        {"shared_result_hides_loop", 3.75,
         {"H:a() R:go() H:x() R:finish()", "H:a() R:go() H:y()", "H:b() R:finish()"}},
        {"tie_floating_point", 7.0 / 3.0, {"R:ra() H:h0()", "R:ra() H:h0()", "R:ra() H:h1()"}},
        {"refinement_rest_of_agenda", 1, {"H:a()"}},
    };
    for (const auto& c : cases) {
        std::ifstream in(std::string(HATP_SOURCE_DIR) + "/tests/planner/cases/" + c.file + ".hatp");
        std::stringstream text;
        text << in.rdbuf();
        const auto loaded = hatp::load_string(text.str());
        REQUIRE_FALSE(loaded.has_errors());
        const auto& ir = *hatp::impl_of(*loaded.domain).ir;
        for (auto model : {hatp::BeliefModel::omniscient, hatp::BeliefModel::observed}) {
            INFO(c.file << ", " << hatp::to_string(model));
            const auto naive = differential::naive_plan(ir, ir.problems.front(), model, 10'000);
            REQUIRE(naive.finished);
            CHECK(naive.solved);
            CHECK(naive.value == c.cost);
            CHECK(naive.plans == c.plans);
        }
    }
}
