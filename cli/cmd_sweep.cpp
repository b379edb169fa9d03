// `hatp sweep FILE [--sweep NAME] [--beliefs observed|omniscient|both]
//  [--format table|tsv|json] [--jobs N] [--shard I/N]` (tools.md): plan every problem of a sweep
// (or of one shard of it) and print the figures (table), one row per problem (tsv) or everything
// (json) on stdout.
//
// A progress bar is drawn on stderr only when stderr is a terminal, so logs and pipes stay clean.
#include "cli.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <utility>

namespace hatp::cli {
namespace {

struct SweepCommandOptions {
    std::string file;
    std::string sweep;
    std::string beliefs = "both";
    std::string format = "table";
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

// `\r[#########           ]  212/512` redrawn in place; erased when the sweep ends.
void draw_progress(std::uint64_t done, std::uint64_t total) {
    constexpr std::uint64_t width = 30;
    const std::uint64_t filled = total == 0 ? width : done * width / total;
    std::string bar = fmt::format("\r[{}{}] {:>{}}/{}", std::string(filled, '#'), std::string(width - filled, ' '), done,
                                  std::to_string(total).size(), total);
    std::fputs(bar.c_str(), stderr);
    std::fflush(stderr);
}

void erase_progress() { std::fputs("\r\x1b[K", stderr); }

int run_sweep(const SweepCommandOptions& options) {
    const Loaded loaded = load_and_report(options.file, default_diagnostic_style());
    if (!loaded.domain) return loaded.exit_code;
    const Domain& domain = *loaded.domain;
    const auto sweep = choose("sweep", "--sweep", options.sweep, domain.sweeps(), options.file);
    if (!sweep) return exit_usage;

    SweepOptions sweep_options;
    if (options.beliefs == "observed") sweep_options.models = {BeliefModel::observed};
    if (options.beliefs == "omniscient") sweep_options.models = {BeliefModel::omniscient};
    sweep_options.jobs = options.jobs;
    sweep_options.max_nodes = options.max_nodes;
    sweep_options.timeout_seconds = options.timeout_seconds;
    if (!options.shard.empty()) {
        const auto shard = parse_shard(options.shard);  // validated by the option's check
        if (!shard) return exit_usage;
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
    const SweepResult heading = domain.sweep_heading(*sweep, sweep_options);
    if (!heading.error.empty()) {
        print_error(fmt::format("sweep `{}`: {}", *sweep, heading.error));
        return exit_usage;
    }
    SweepWriter writer(format, heading);
    auto write = [&](const std::string& text) {
        if (text.empty()) return;
        if (show_progress) erase_progress();
        std::fputs(text.c_str(), stdout);
    };
    write(writer.begin());
    sweep_options.on_row = [&](const SweepRow& row) { write(writer.row(row)); };

    const SweepResult result = domain.sweep(*sweep, sweep_options);
    if (show_progress) erase_progress();
    if (!result.error.empty()) {
        std::fflush(stdout);
        print_error(fmt::format("sweep `{}` stopped: {}", *sweep, result.error));
        return exit_limit;
    }
    write(writer.end(result.millis));
    return exit_success;
}

void register_sweep(CLI::App& app, int& exit_code) {
    auto options = std::make_shared<SweepCommandOptions>();
    CLI::App* command = app.add_subcommand("sweep", "Plan every problem of a sweep and summarise the results");
    command->add_option("file", options->file, "The .hatp file")->required();
    command->add_option("--sweep", options->sweep, "The sweep to run (default: the file's only sweep)");
    command->add_option("--beliefs", options->beliefs, "Belief models to run: observed, omniscient or both")
        ->check(CLI::IsMember({"observed", "omniscient", "both"}))
        ->capture_default_str();
    command->add_option("--format", options->format, "table (Table-1 figures), tsv (one row per problem) or json")
        ->check(CLI::IsMember({"table", "tsv", "json"}))
        ->capture_default_str();
    command->add_option("--jobs,-j", options->jobs, "Problems planned in parallel; results do not depend on it")
        ->check(CLI::Range(1u, 1024u))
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
    command->callback([options, &exit_code] { exit_code = run_sweep(*options); });
}

const bool registered = add_subcommand({"sweep", 30, register_sweep});

} // namespace
} // namespace hatp::cli
