// `hatp repl FILE [--problem NAME] [--beliefs observed|omniscient] [--semantics 2022|2023] [--delay]
//  [--max-nodes N] [--timeout S]`:
// step through a problem's policy interactively (docs/cli.md, docs/repl.md). The limits apply to
// each search the session makes (the first `options`, a replan after `set`, `why`).
//
// The file is loaded as for `plan` (diagnostics on stderr, exit 1 on errors, 2 when unreadable
// or the problem is unknown, or the file declares none); the session then runs until `quit` or the end of input and ends
// with status 0 whatever happened inside it: errors in commands are answers, not exits.
#include "cli.hpp"
#include "repl_session.hpp"
#include "repl_terminal.hpp"

#include <cstdint>
#include <memory>
#include <string>

#include <unistd.h>

namespace hatp::cli {
namespace {

struct ReplCommandOptions {
    std::string file;
    std::string problem;
    std::string beliefs = "observed";
    RulesOptions rules;
    std::uint64_t max_nodes = 0;
    double timeout_seconds = 0;
};

int run_repl(const ReplCommandOptions& options) {
    if (const std::string error = rules_error(options.rules, options.beliefs == "observed"); !error.empty()) {
        print_error(error);
        return exit_usage;
    }
    const Loaded loaded = load_and_report(options.file, default_diagnostic_style());
    if (!loaded.domain) return loaded.exit_code;
    std::string problem = options.problem;
    if (loaded.domain->problems().empty()) {
        // Nothing to step through: the same message and exit code as `plan`.
        choose("problem", "--problem", problem, {}, options.file);
        return exit_usage;
    }
    if (!problem.empty() && !loaded.domain->has_problem(problem)) {
        // `choose` prints the error naming the choices.
        if (!choose("problem", "--problem", problem, loaded.domain->problems(), options.file)) return exit_usage;
    }
    PlanOptions plan_options;
    plan_options.beliefs = options.beliefs == "omniscient" ? BeliefModel::omniscient : BeliefModel::observed;
    plan_options.semantics = options.rules.rules();
    plan_options.delay = options.rules.delay;
    plan_options.max_nodes = options.max_nodes;
    plan_options.timeout_seconds = options.timeout_seconds;
    repl::Session session(options.file, loaded.domain, problem, plan_options);
    if (::isatty(STDIN_FILENO)) repl::run_terminal(session);
    else repl::run_plain(session);
    return exit_success;
}

void register_repl(CLI::App& app, int& exit_code) {
    auto options = std::make_shared<ReplCommandOptions>();
    CLI::App* command = app.add_subcommand("repl", "Step through a problem's policy interactively");
    command->add_option("file", options->file, "The .hatp file")->required();
    command->add_option("--problem", options->problem, "The problem to start with (default: the file's first)");
    command->add_option("--beliefs", options->beliefs, "How the human's beliefs evolve: observed or omniscient")
        ->check(CLI::IsMember({"observed", "omniscient"}))
        ->capture_default_str();
    add_rules_options(*command, options->rules);
    command->add_option("--max-nodes", options->max_nodes, "Stop each search after N nodes (0: no limit)")
        ->check(whole_number());
    command->add_option("--timeout", options->timeout_seconds, "Stop each search after SECONDS (0: no limit)")
        ->check(seconds());
    command->callback([options, &exit_code] { exit_code = run_repl(*options); });
}

const bool registered = add_subcommand({"repl", 50, register_repl});

} // namespace
} // namespace hatp::cli
