// Times the 2023 rules against the 2022 ones on the same sweeps: for each file, its sweep planned
// in the observed model under `--semantics 2022`, `2023` and `2023 --delay`, single-threaded.
//
// Prints, per file and rules: problems, milliseconds per sweep (best of several repetitions, so a
// busy machine disturbs it less), time per problem, the ratio to the 2022 sweep of the same
// file, and how many problems communicate / delay (a check that the rules really ran: under 2022
// nothing delays, and a 2023 run whose rows carry no metrics is flagged).
//
//   bench_rules_2023_bench [--repetitions N] [--sweep NAME] [FILE.hatp ...]
//
// Default files: examples/cooking_2023.hatp and examples/box_2023.hatp; default sweep: the
// file's only (or first) sweep.
#include <hatp/hatp.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

namespace {

struct Rules {
    const char* label;
    hatp::Semantics semantics;
    bool delay;
};

const Rules all_rules[] = {
    {"2022", hatp::Semantics::v2022, false},
    {"2023", hatp::Semantics::v2023, false},
    {"2023+delay", hatp::Semantics::v2023, true},
};

struct Timing {
    double best_ms = std::numeric_limits<double>::infinity();
    std::size_t problems = 0;
    std::size_t communicate = 0;
    std::size_t delayed = 0;
    bool metrics = false;  // some row reported 2023 metrics
};

Timing time_sweep(const hatp::Domain& domain, const std::string& sweep, const Rules& rules, int repetitions) {
    hatp::SweepOptions options;
    options.models = {hatp::BeliefModel::observed};
    options.semantics = rules.semantics;
    options.delay = rules.delay;
    options.jobs = 1;
    Timing timing;
    for (int r = 0; r < repetitions; ++r) {
        const auto start = std::chrono::steady_clock::now();
        const hatp::SweepResult result = domain.sweep(sweep, options);
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        timing.best_ms = std::min(timing.best_ms, ms);
        timing.problems = result.rows.size();
        timing.communicate = timing.delayed = 0;
        for (const hatp::SweepRow& row : result.rows) {
            if (row.outcomes.empty()) continue;
            const auto& outcome = row.outcomes.front();
            timing.communicate += outcome.communicates;
            timing.delayed += outcome.delayed;
            timing.metrics = timing.metrics || outcome.metrics.has_value();
        }
    }
    return timing;
}

int usage() {
    std::fprintf(stderr, "usage: bench_rules_2023_bench [--repetitions N] [--sweep NAME] [FILE.hatp ...]\n");
    return 2;
}

}  // namespace

int main(int argc, char** argv) {
    int repetitions = 5;
    std::string sweep_name;
    std::vector<std::string> files;
    for (int k = 1; k < argc; ++k) {
        const std::string arg = argv[k];
        if ((arg == "--repetitions" || arg == "--sweep") && k + 1 < argc) {
            if (arg == "--sweep") sweep_name = argv[++k];
            else repetitions = std::max(1, std::atoi(argv[++k]));
        } else if (!arg.empty() && arg[0] == '-') {
            return usage();
        } else {
            files.push_back(arg);
        }
    }
    if (files.empty())
        files = {std::string(HATP_SOURCE_DIR) + "/examples/cooking_2023.hatp",
                 std::string(HATP_SOURCE_DIR) + "/examples/box_2023.hatp"};

    std::printf("%-12s %-10s %-11s %8s %12s %12s %9s %6s %8s\n", "domain", "sweep", "rules", "problems", "ms/sweep",
                "ms/problem", "vs 2022", "com", "delayed");
    int status = 0;
    for (const std::string& path : files) {
        const hatp::LoadResult loaded = hatp::load_file(path);
        if (!loaded.domain || loaded.domain->sweeps().empty()) {
            std::fprintf(stderr, "cannot load a sweep from %s%s\n", path.c_str(),
                         loaded.domain ? " (it declares none)" : " (unreadable or has errors)");
            status = 1;
            continue;
        }
        const std::string sweep = sweep_name.empty() ? loaded.domain->sweeps().front() : sweep_name;
        if (!loaded.domain->has_sweep(sweep)) {
            std::fprintf(stderr, "%s has no sweep %s\n", path.c_str(), sweep.c_str());
            status = 1;
            continue;
        }
        double baseline_ms = 0;
        for (const Rules& rules : all_rules) {
            const Timing t = time_sweep(*loaded.domain, sweep, rules, repetitions);
            if (rules.semantics == hatp::Semantics::v2022) baseline_ms = t.best_ms;
            const double per_problem = t.problems ? t.best_ms / static_cast<double>(t.problems) : 0;
            std::printf("%-12s %-10s %-11s %8zu %12.2f %12.4f %8.2fx %6zu %8zu%s\n", loaded.domain->name().c_str(),
                        sweep.c_str(), rules.label, t.problems, t.best_ms, per_problem,
                        baseline_ms > 0 ? t.best_ms / baseline_ms : 0.0, t.communicate, t.delayed,
                        rules.semantics == hatp::Semantics::v2023 && !t.metrics ? "  (no 2023 metrics reported)" : "");
        }
    }
    return status;
}
