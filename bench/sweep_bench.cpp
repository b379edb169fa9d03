// Times the example sweeps (the paper's experiment) in each belief model, single-threaded.
//
// Prints, per sweep and belief model (and both together): plans made, milliseconds per sweep
// (best of several repetitions, so a busy machine disturbs it less), plans per second, time per
// problem, and the speed-up over the reference implementation's time per problem on this
// machine (docs/reproduction.md).
//
//   bench_sweep_bench [REPETITIONS]      (default 10)
#include <hatp/hatp.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

namespace {

using hatp::BeliefModel;

struct Case {
    const char* file;
    const char* sweep;
    std::vector<BeliefModel> models;
    const char* label;
    // The Python reference's time per problem on this machine, summed over `models`.
    double reference_ms_per_problem;
};

const Case cases[] = {
    {"cooking.hatp", "paper", {BeliefModel::observed}, "observed", 12.5},
    {"cooking.hatp", "paper", {BeliefModel::omniscient}, "omniscient", 6.4},
    {"cooking.hatp", "paper", {BeliefModel::omniscient, BeliefModel::observed}, "both", 12.5 + 6.4},
    {"box.hatp", "paper", {BeliefModel::observed}, "observed", 108.0},
    {"box.hatp", "paper", {BeliefModel::omniscient}, "omniscient", 58.0},
    {"box.hatp", "paper", {BeliefModel::omniscient, BeliefModel::observed}, "both", 108.0 + 58.0},
    {"box.hatp", "full", {BeliefModel::observed}, "observed", 108.0},
    {"box.hatp", "full", {BeliefModel::omniscient}, "omniscient", 58.0},
    {"box.hatp", "full", {BeliefModel::omniscient, BeliefModel::observed}, "both", 108.0 + 58.0},
};

}  // namespace

int main(int argc, char** argv) {
    const int repetitions = argc > 1 ? std::max(1, std::atoi(argv[1])) : 10;
    std::printf("%-8s %-6s %-11s %8s %12s %14s %12s %10s\n", "domain", "sweep", "beliefs", "plans", "ms/sweep",
                "plans/s", "ms/problem", "speed-up");
    int status = 0;
    for (const Case& c : cases) {
        const std::string path = std::string(HATP_SOURCE_DIR) + "/examples/" + c.file;
        const hatp::LoadResult loaded = hatp::load_file(path);
        if (!loaded.domain || !loaded.domain->has_sweep(c.sweep)) {
            std::fprintf(stderr, "cannot load sweep %s of %s\n", c.sweep, path.c_str());
            status = 1;
            continue;
        }
        hatp::SweepOptions options;
        options.models = c.models;
        options.jobs = 1;
        double best_ms = std::numeric_limits<double>::infinity();
        std::size_t problems = 0;
        for (int r = 0; r < repetitions; ++r) {
            const auto start = std::chrono::steady_clock::now();
            const hatp::SweepResult result = loaded.domain->sweep(c.sweep, options);
            const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
            best_ms = std::min(best_ms, ms);
            problems = result.rows.size();
        }
        // A plan is one problem in one model: "both" plans each problem twice.
        const std::size_t plans = problems * c.models.size();
        const double per_problem = problems ? best_ms / static_cast<double>(problems) : 0;
        std::printf("%-8s %-6s %-11s %8zu %12.2f %14.0f %12.4f %9.0fx\n", loaded.domain->name().c_str(), c.sweep,
                    c.label, plans, best_ms, plans / (best_ms / 1000.0), per_problem,
                    per_problem > 0 ? c.reference_ms_per_problem / per_problem : 0.0);
    }
    return status;
}
