// `hatp sweep FILE [--sweep NAME] [--beliefs observed|omniscient|both] [--semantics 2022|2023]
//  [--delay] [--format table|tsv|json] [--jobs N]` (tools.md): plan every problem of a sweep and
// print the figures (table), one row per problem (tsv) or everything (json) on stdout. The 2023
// rules apply to the observed model; with `--beliefs both` the omniscient column stays 2022's.
//
// A progress bar is drawn on stderr only when stderr is a terminal, so logs and pipes stay clean.
#include "cli.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <memory>

namespace hatp::cli {
namespace {

struct SweepCommandOptions {
    std::string file;
    std::string sweep;
    std::string beliefs = "both";
    std::string format = "table";
    RulesOptions rules;
    unsigned jobs = 1;
    std::uint64_t max_nodes = 0;
    double timeout_seconds = 0;
};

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
    if (const std::string error = rules_error(options.rules, options.beliefs != "omniscient"); !error.empty()) {
        print_error(error);
        return exit_usage;
    }
    const Loaded loaded = load_and_report(options.file, default_diagnostic_style());
    if (!loaded.domain) return loaded.exit_code;
    const Domain& domain = *loaded.domain;
    const auto sweep = choose("sweep", "--sweep", options.sweep, domain.sweeps(), options.file);
    if (!sweep) return exit_usage;

    SweepOptions sweep_options;
    if (options.beliefs == "observed") sweep_options.models = {BeliefModel::observed};
    if (options.beliefs == "omniscient") sweep_options.models = {BeliefModel::omniscient};
    sweep_options.semantics = options.rules.rules();
    sweep_options.delay = options.rules.delay;
    sweep_options.jobs = options.jobs;
    sweep_options.max_nodes = options.max_nodes;
    sweep_options.timeout_seconds = options.timeout_seconds;
    const bool show_progress = stderr_is_terminal();
    if (show_progress) sweep_options.progress = draw_progress;

    const SweepResult result = domain.sweep(*sweep, sweep_options);
    if (show_progress) erase_progress();

    const SweepFormat format = options.format == "tsv"    ? SweepFormat::tsv
                               : options.format == "json" ? SweepFormat::json
                                                          : SweepFormat::table;
    std::string text = render_sweep(result, format);
    if (!text.empty() && text.back() != '\n') text += '\n';
    std::fputs(text.c_str(), stdout);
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
    add_rules_options(*command, options->rules);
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
    command->callback([options, &exit_code] { exit_code = run_sweep(*options); });
}

const bool registered = add_subcommand({"sweep", 30, register_sweep});

} // namespace
} // namespace hatp::cli
