// The C++ side of bench/python_overhead.py: the cost of Domain::plan (every problem of the
// cooking domain, both belief models) and of Domain::sweep (the cooking paper sweep, both models,
// one thread), best of several repetitions, so that the Python module's overhead can be measured
// against it on the same machine.
//
//   bench_api_overhead [REPETITIONS]      (default 20)
//
// Prints `plan_us_per_call VALUE` and `sweep_ms VALUE` lines (what python_overhead.py reads).
#include <hatp/hatp.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>

int main(int argc, char** argv) {
    const int repetitions = argc > 1 ? std::max(1, std::atoi(argv[1])) : 20;
    const hatp::LoadResult loaded = hatp::load_file(std::string(HATP_SOURCE_DIR) + "/examples/cooking.hatp");
    if (!loaded.domain) {
        std::fprintf(stderr, "cannot load examples/cooking.hatp\n");
        return 1;
    }
    const hatp::Domain& domain = *loaded.domain;
    using clock = std::chrono::steady_clock;
    constexpr int plans_per_round = 50;

    double best_plan_us = std::numeric_limits<double>::infinity();
    std::size_t calls = 0;
    for (int r = 0; r < repetitions; ++r) {
        const auto start = clock::now();
        std::size_t round_calls = 0;
        for (int k = 0; k < plans_per_round; ++k)
            for (const std::string& problem : domain.problems())
                for (const auto model : {hatp::BeliefModel::observed, hatp::BeliefModel::omniscient}) {
                    hatp::PlanOptions options;
                    options.beliefs = model;
                    const hatp::Policy policy = domain.plan(problem, options);
                    round_calls += policy.nodes.empty() ? 0 : 1;
                }
        const double us = std::chrono::duration<double, std::micro>(clock::now() - start).count();
        calls = round_calls;
        best_plan_us = std::min(best_plan_us, us / static_cast<double>(round_calls));
    }

    double best_sweep_ms = std::numeric_limits<double>::infinity();
    for (int r = 0; r < repetitions; ++r) {
        hatp::SweepOptions options;
        options.jobs = 1;
        const auto start = clock::now();
        const hatp::SweepResult result = domain.sweep("paper", options);
        const double ms = std::chrono::duration<double, std::milli>(clock::now() - start).count();
        if (result.rows.size() != 512) {
            std::fprintf(stderr, "the cooking sweep has %zu rows, not 512\n", result.rows.size());
            return 1;
        }
        best_sweep_ms = std::min(best_sweep_ms, ms);
    }
    std::printf("plans_per_round %zu\n", calls);
    std::printf("plan_us_per_call %.3f\n", best_plan_us);
    std::printf("sweep_ms %.3f\n", best_sweep_ms);
    return 0;
}
