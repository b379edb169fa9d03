// `hatp sweep FILE… [--sweep NAME] [--beliefs observed|omniscient|both] [--semantics 2022|2023]
//  [--delay] [--format table|tsv|json|markdown|latex] [--decimals D] [--by DIM] [--no-stats]
//  [--jobs N] [--shard I/N]` (docs/cli.md): plan every problem of a sweep (or of one shard of it)
// and print the figures (table), one row per problem (tsv) or everything (json) on stdout; with
// several files, or `markdown`/`latex`, the figures of each file's sweep side by side as the
// paper's Table 1. `hatp sweep --merge SHARD…` joins shards' TSV or JSON outputs into exactly
// the unsharded output (sweep_merge.cpp). The 2023 rules apply to the observed model; with
// `--beliefs both` the omniscient column stays 2022's.
//
// A progress bar is drawn on stderr only when stderr is a terminal (at most ten times a second),
// so logs and pipes stay clean.
#include "cli.hpp"
#include "sweep_merge.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <algorithm>
#include <utility>
#include <vector>

namespace hatp::cli {
namespace {

struct SweepCommandOptions {
    std::vector<std::string> files;
    std::string sweep;
    bool merge = false;
    bool format_given = false;  // --format was on the command line
    unsigned decimals = 2;
    std::string by;
    bool no_stats = false;
    std::string beliefs = "both";
    std::string format = "table";
    RulesOptions rules;
    unsigned jobs = 1;
    std::uint64_t max_nodes = 0;
    double timeout_seconds = 0;
    std::string shard;  // `I/N`, empty: the whole sweep
};

// `I/N` with 0 <= I < N: the shard index and count; nothing when the text is not that.
std::optional<std::pair<std::uint64_t, std::uint64_t>> parse_shard(const std::string& text) {
    const std::size_t slash = text.find('/');
    if (slash == std::string::npos || slash == 0 || slash + 1 == text.size() || slash > 19 || text.size() - slash > 20)
        return std::nullopt;
    for (std::size_t i = 0; i < text.size(); ++i)
        if (i != slash && (text[i] < '0' || text[i] > '9')) return std::nullopt;
    const std::uint64_t index = std::stoull(text.substr(0, slash));
    const std::uint64_t count = std::stoull(text.substr(slash + 1));
    if (count == 0 || index >= count) return std::nullopt;
    return std::pair{index, count};
}

// `\r[#########           ]  212/512` redrawn in place, at most ten times a second (a
// million-problem sweep would otherwise write megabytes of escape codes); erased when the sweep
// ends.
void draw_progress(std::uint64_t done, std::uint64_t total) {
    using clock = std::chrono::steady_clock;
    static clock::time_point last{};
    const clock::time_point now = clock::now();
    if (done != total && done != 1 && now - last < std::chrono::milliseconds(100)) return;
    last = now;
    constexpr std::uint64_t width = 30;
    const std::uint64_t filled = total == 0 ? width : done * width / total;
    std::string bar = fmt::format("\r[{}{}] {:>{}}/{}", std::string(filled, '#'), std::string(width - filled, ' '), done,
                                  std::to_string(total).size(), total);
    std::fputs(bar.c_str(), stderr);
    std::fflush(stderr);
}

void erase_progress() { std::fputs("\r\x1b[K", stderr); }

SweepRenderOptions render_options(const SweepCommandOptions& options) {
    SweepRenderOptions render;
    render.decimals = options.decimals;
    render.by = options.by;
    render.stats = !options.no_stats;
    return render;
}

// One file's sweep, run: its figures (for markdown/latex), or its output written as it comes.
struct SweepRun {
    int exit_code = exit_success;
    std::string domain;
    std::string sweep;
    std::vector<SweepModelFigures> figures;
};

SweepRun run_one(const SweepCommandOptions& options, const std::string& file, bool figures_only) {
    SweepRun run;
    const Loaded loaded = load_and_report(file, default_diagnostic_style());
    if (!loaded.domain) {
        run.exit_code = loaded.exit_code;
        return run;
    }
    const Domain& domain = *loaded.domain;
    const auto sweep = choose("sweep", "--sweep", options.sweep, domain.sweeps(), file);
    if (!sweep) {
        run.exit_code = exit_usage;
        return run;
    }
    run.sweep = *sweep;
    run.domain = domain.name();

    SweepOptions sweep_options;
    if (options.beliefs == "observed") sweep_options.models = {BeliefModel::observed};
    if (options.beliefs == "omniscient") sweep_options.models = {BeliefModel::omniscient};
    sweep_options.semantics = options.rules.rules();
    sweep_options.delay = options.rules.delay;
    // --jobs 0: one per hardware thread, as the library does.
    sweep_options.jobs = options.jobs == 0 ? std::max(1u, std::thread::hardware_concurrency()) : options.jobs;
    sweep_options.max_nodes = options.max_nodes;
    sweep_options.timeout_seconds = options.timeout_seconds;
    if (!options.shard.empty()) {
        const auto shard = parse_shard(options.shard);  // validated by the option's check
        if (!shard) {
            run.exit_code = exit_usage;
            return run;
        }
        sweep_options.shard_index = shard->first;
        sweep_options.shard_count = shard->second;
    }
    const bool show_progress = stderr_is_terminal();
    if (show_progress) sweep_options.progress = draw_progress;

    // Every format is streamed: rows are written as they come and none is kept, so memory does
    // not grow with the number of problems (the table needs only counts).
    const SweepFormat format = options.format == "tsv"    ? SweepFormat::tsv
                               : options.format == "json" ? SweepFormat::json
                                                          : SweepFormat::table;
    sweep_options.plans = format != SweepFormat::table;  // only TSV and JSON print the plans
    const SweepResult heading = domain.sweep_heading(*sweep, sweep_options);
    if (!heading.error.empty()) {
        print_error(fmt::format("sweep `{}`: {}", *sweep, heading.error));
        run.exit_code = exit_usage;
        return run;
    }
    if (!options.by.empty()) {
        const auto& headers = heading.dimension_headers;
        if (std::find(headers.begin(), headers.end(), options.by) == headers.end()) {
            print_error(fmt::format("sweep `{}` has no dimension `{}`; --by takes one of {}", *sweep, options.by,
                                    quoted_list(headers)));
            run.exit_code = exit_usage;
            return run;
        }
    }
    SweepWriter writer(format, heading, render_options(options));
    auto write = [&](const std::string& text) {
        if (text.empty() || figures_only) return;
        if (show_progress) erase_progress();
        std::fputs(text.c_str(), stdout);
    };
    write(writer.begin());
    bool limit_reached = false;  // some problem stopped at a limit: the sweep exits 4, like `plan`
    sweep_options.on_row = [&](const SweepRow& row) {
        for (const SweepRow::Outcome& outcome : row.outcomes) limit_reached = limit_reached || outcome.result == "LIMIT";
        write(writer.row(row));
    };

    const SweepResult result = domain.sweep(*sweep, sweep_options);
    if (show_progress) erase_progress();
    if (!result.error.empty()) {
        std::fflush(stdout);
        print_error(fmt::format("sweep `{}` stopped: {}", *sweep, result.error));
        run.exit_code = exit_limit;
        return run;
    }
    write(writer.end(result.millis));
    run.figures = writer.figures();
    if (limit_reached) {
        std::fflush(stdout);
        print_error(fmt::format("a limit stopped at least one problem of sweep `{}` (LIMIT in its results)", *sweep));
        run.exit_code = exit_limit;
    }
    return run;
}

int run_sweep(const SweepCommandOptions& options) {
    if (const std::string error = rules_error(options.rules, options.beliefs != "omniscient"); !error.empty()) {
        print_error(error);
        return exit_usage;
    }
    if (options.merge) {
        if (!options.shard.empty()) {
            print_error("--merge joins shards' outputs; it takes no --shard");
            return exit_usage;
        }
        // Without --format, the merged output has the shards' format.
        return merge_sweep_outputs(options.files, options.format_given ? options.format : std::string(),
                                   render_options(options));
    }
    const bool side_by_side = options.format == "markdown" || options.format == "latex";
    if (options.files.size() > 1 && !side_by_side) {
        print_error("several files are compared side by side with --format markdown or latex (or use --merge for "
                    "shards' outputs)");
        return exit_usage;
    }
    if (!side_by_side) return run_one(options, options.files.front(), false).exit_code;
    std::vector<ComparedSweep> compared;
    int exit_code = exit_success;
    for (const std::string& file : options.files) {
        SweepRun run = run_one(options, file, true);
        if (run.exit_code != exit_success && run.exit_code != exit_limit) return run.exit_code;
        if (run.exit_code == exit_limit) exit_code = exit_limit;
        compared.push_back(ComparedSweep{run.domain, run.sweep, std::move(run.figures)});
    }
    const std::string table = options.format == "latex" ? latex_table(compared, options.decimals)
                                                        : markdown_table(compared, options.decimals);
    std::fputs(table.c_str(), stdout);
    return exit_code;
}

void register_sweep(CLI::App& app, int& exit_code) {
    auto options = std::make_shared<SweepCommandOptions>();
    CLI::App* command = app.add_subcommand("sweep", "Plan every problem of a sweep and summarise the results");
    command->add_option("files", options->files,
                        "The .hatp file (several: compared side by side; with --merge: shards' outputs)")
        ->required();
    command->add_flag("--merge", options->merge,
                      "Join the TSV or JSON outputs of --shard runs (the FILEs) into the unsharded output");
    command->add_option("--sweep", options->sweep, "The sweep to run (default: the file's only sweep)");
    command->add_option("--beliefs", options->beliefs, "Belief models to run: observed, omniscient or both")
        ->check(CLI::IsMember({"observed", "omniscient", "both"}))
        ->capture_default_str();
    add_rules_options(*command, options->rules);
    command->add_option("--format", options->format,
                        "table (Table-1 figures), tsv (one row per problem), json, or markdown/latex (Table 1 of "
                        "one or several files side by side)")
        ->check(CLI::IsMember({"table", "tsv", "json", "markdown", "latex"}))
        ->capture_default_str();
    command->add_option("--decimals", options->decimals, "Digits after the point in percentages (0-6, truncated)")
        ->check(CLI::Range(0u, 6u))
        ->capture_default_str();
    command->add_option("--by", options->by, "table: also the figures for each value of this dimension");
    command->add_flag("--no-stats", options->no_stats, "json: leave out the timing (for diffs)");
    command->add_option("--jobs,-j", options->jobs,
                        "Problems planned in parallel (0: one per core); results do not depend on it")
        ->check(CLI::Range(0u, 1024u))
        ->capture_default_str();
    command->add_option("--max-nodes", options->max_nodes, "Per problem: stop after N search nodes (0: no limit)")
        ->check(whole_number());
    command->add_option("--timeout", options->timeout_seconds, "Per problem: stop after SECONDS (0: no limit)")
        ->check(seconds());
    command->add_option("--shard", options->shard,
                        "Run only shard I of N (0 <= I < N): the problems n with n % N == I")
        ->check(CLI::Validator(
            [](std::string& text) -> std::string {
                return parse_shard(text) ? "" : fmt::format("`{}` is not a shard I/N (whole numbers, 0 <= I < N)", text);
            },
            "I/N"));
    command->callback([options, command, &exit_code] {
        options->format_given = command->get_option("--format")->count() > 0;
        exit_code = run_sweep(*options);
    });
}

const bool registered = add_subcommand({"sweep", 30, register_sweep});

} // namespace
} // namespace hatp::cli
