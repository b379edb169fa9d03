// Searches that share a SearchWorkspace (planner/workspace.hpp), as a sweep's do, plan exactly
// what fresh searches plan: only memory passes from one search to the next. The generated
// domains of the differential test are planned one after the other in one workspace, in both
// belief models and both rule sets, and compared with plans made without it.
#include "api/domain_impl.hpp"  // white-box: the IR behind a loaded Domain
#include "differential/generator.hpp"
#include "planner/domain_index.hpp"
#include "planner/interner.hpp"
#include "planner/planner.hpp"
#include "planner/workspace.hpp"

#include <hatp/hatp.hpp>

#include <catch2/catch.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace {

std::string rendered(const hatp::Policy& policy) {
    hatp::RenderOptions options;
    options.stats = false;
    return hatp::render_policy(policy, hatp::PolicyFormat::json, options) + " nodes=" +
           std::to_string(policy.stats.nodes) + " states=" + std::to_string(policy.stats.states);
}

} // namespace

TEST_CASE("plans made in a shared workspace are the plans made without one", "[planner][workspace]") {
    hatp::planner::SearchWorkspace workspace;
    std::size_t compared = 0;
    for (std::uint64_t seed = 1; seed <= 40; ++seed) {
        const auto generated = differential::generate_domain(seed);
        const auto loaded = hatp::load_string(generated.text);
        REQUIRE_FALSE(loaded.has_errors());
        const auto& impl = hatp::impl_of(*loaded.domain);
        const hatp::planner::DomainIndex index(*impl.ir);
        for (const auto& problem : impl.ir->problems) {
            for (auto model : {hatp::BeliefModel::omniscient, hatp::BeliefModel::observed}) {
                for (auto semantics : {hatp::Semantics::v2022, hatp::Semantics::v2023}) {
                    if (semantics == hatp::Semantics::v2023 && model != hatp::BeliefModel::observed) continue;
                    hatp::PlanOptions options;
                    options.beliefs = model;
                    options.semantics = semantics;
                    options.max_nodes = 20'000;  // a LIMIT is an answer too: it must be the same
                    INFO("seed " << seed << ", problem " << problem.name);
                    const auto fresh = hatp::planner::plan(*impl.ir, problem, options, impl.functions);
                    const auto reused = hatp::planner::plan(*impl.ir, problem, options, impl.functions, &index, &workspace);
                    CHECK(rendered(reused) == rendered(fresh));
                    ++compared;
                }
            }
        }
    }
    CHECK(compared > 100);
}

TEST_CASE("a search reset for each problem (a sweep's) plans what new searches plan", "[planner][workspace]") {
    std::size_t compared = 0, limited = 0;
    for (std::uint64_t seed = 41; seed <= 80; ++seed) {
        const auto generated = differential::generate_domain(seed);
        const auto loaded = hatp::load_string(generated.text);
        REQUIRE_FALSE(loaded.has_errors());
        const auto& impl = hatp::impl_of(*loaded.domain);
        const hatp::planner::DomainIndex index(*impl.ir);
        // Declared after the domain and its index: gone before them, with the search it keeps.
        hatp::planner::SearchWorkspace workspace;
        workspace.keep_search = true;
        // Every problem in every model and rule set, and each with a small node limit too, one
        // after the other in the same search: a LIMIT half-way must leave nothing behind either.
        for (int round = 0; round < 2; ++round) {
            for (const auto& problem : impl.ir->problems) {
                for (auto model : {hatp::BeliefModel::observed, hatp::BeliefModel::omniscient}) {
                    for (auto semantics : {hatp::Semantics::v2022, hatp::Semantics::v2023}) {
                        if (semantics == hatp::Semantics::v2023 && model != hatp::BeliefModel::observed) continue;
                        hatp::PlanOptions options;
                        options.beliefs = model;
                        options.semantics = semantics;
                        options.max_nodes = round == 0 ? 20'000 : 5;
                        INFO("seed " << seed << ", problem " << problem.name << ", round " << round);
                        const auto fresh = hatp::planner::plan(*impl.ir, problem, options, impl.functions);
                        const auto reused =
                            hatp::planner::plan(*impl.ir, problem, options, impl.functions, &index, &workspace);
                        CHECK(workspace.search != nullptr);
                        CHECK(rendered(reused) == rendered(fresh));
                        if (semantics == hatp::Semantics::v2022) {
                            const auto outline = hatp::planner::plan_outline(*impl.ir, problem, options, impl.functions,
                                                                             &index, &workspace);
                            CHECK(outline.status == fresh.status);
                            CHECK(outline.cost == fresh.cost);
                        }
                        limited += fresh.status == hatp::PlanStatus::limit;
                        ++compared;
                    }
                }
            }
        }
    }
    CHECK(compared > 200);
    CHECK(limited > 0);
}

TEST_CASE("an interner in recycled storage starts empty and numbers from 0", "[planner][workspace]") {
    hatp::planner::SequenceInterner first;
    std::vector<std::int64_t> values;
    for (std::int64_t k = 0; k < 1000; ++k) {
        values.assign({k, k * 3, -k});
        first.intern(values.data(), values.size());
    }
    hatp::planner::SequenceInterner second(first.release());
    CHECK(second.size() == 0);
    values.assign({999, 2997, -999});
    CHECK(second.intern(values.data(), values.size()) == 0);  // not found from before: a new id
    values.assign({1, 2});
    CHECK(second.intern(values.data(), values.size()) == 1);
    values.assign({999, 2997, -999});
    CHECK(second.intern(values.data(), values.size()) == 0);
    CHECK(second.get(1).size() == 2);
}

TEST_CASE("a workspace keeps small buffers and lets large ones go", "[planner][workspace]") {
    using hatp::planner::InternerStorage;
    using hatp::planner::SearchWorkspace;
    InternerStorage slot;
    InternerStorage small;
    small.pool.reserve(100);
    small.table.assign(64, 0);
    SearchWorkspace::keep(slot, std::move(small));
    CHECK(slot.pool.capacity() >= 100);
    InternerStorage large;
    large.table.assign(SearchWorkspace::max_kept_table * 2, 0);
    SearchWorkspace::keep(slot, std::move(large));
    CHECK(slot.table.empty());
    CHECK(slot.pool.capacity() == 0);
}
