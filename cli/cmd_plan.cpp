// `hatp plan FILE [PROBLEM | --problem NAME | --sweep S --row N] [--init ATTR=VALUE]…
//  [--belief ATTR=VALUE]… [--beliefs observed|omniscient] [--semantics 2022|2023] [--delay]
//  [--format tree|plans|json|dot|svg] [--no-stats] [--selected-only] [--max-vertices N]
//  [--max-nodes N] [--timeout SECONDS]` (docs/cli.md).
//
// The policy goes to stdout in the chosen format; when the problem is not solved, or a limit
// stopped the search, one line on stderr says so. Exit code: 0 solved, 3 not solved, 4 limit
// (and 1/2 as for every subcommand). `svg` is the `dot` rendering laid out by Graphviz; a picture
// with more vertices than Graphviz lays out in reasonable time is refused with a suggestion.
#include "cli.hpp"

#include <fmt/format.h>

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

extern char** environ;

namespace hatp::cli {
namespace {

struct PlanCommandOptions {
    std::string file;
    std::string problem;             // positional
    std::string problem_option;      // --problem
    std::string sweep;               // --sweep, with --row
    std::string row;                 // a whole number, empty: not given
    std::vector<std::string> init;   // ATTR=VALUE
    std::vector<std::string> belief;
    bool no_stats = false;
    bool selected_only = false;
    std::uint64_t max_vertices = 5000;
    std::string beliefs = "observed";
    std::string format = "tree";
    RulesOptions rules;
    std::uint64_t max_nodes = 0;
    double timeout_seconds = 0;
};

// The path of `program` found in PATH, or empty.
std::string find_in_path(std::string_view program) {
    const char* path = std::getenv("PATH");
    std::string_view dirs = path ? path : "";
    while (!dirs.empty()) {
        const auto colon = dirs.find(':');
        std::string dir(dirs.substr(0, colon));
        dirs = colon == std::string_view::npos ? std::string_view{} : dirs.substr(colon + 1);
        if (dir.empty()) dir = ".";
        std::string candidate = dir + "/" + std::string(program);
        if (::access(candidate.c_str(), X_OK) == 0) return candidate;
    }
    return {};
}

// Pipes DOT text through `dot -Tsvg`, whose output goes straight to our stdout. Writing all the
// input first cannot deadlock: dot reads the whole graph before it writes anything, and its
// output is not a pipe we would have to drain.
bool write_svg(const std::string& dot_text) {
    const std::string dot = find_in_path("dot");
    if (dot.empty()) {
        print_error("--format svg needs Graphviz's `dot` program, which is not installed "
                    "(apt-get install graphviz); --format dot prints the graph itself");
        return false;
    }
    int pipe_fds[2];
    if (::pipe(pipe_fds) != 0) {
        print_error(fmt::format("cannot run `dot`: {}", std::strerror(errno)));
        return false;
    }
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, pipe_fds[0], STDIN_FILENO);
    posix_spawn_file_actions_addclose(&actions, pipe_fds[0]);
    posix_spawn_file_actions_addclose(&actions, pipe_fds[1]);
    std::string arg0 = "dot", arg1 = "-Tsvg";
    char* argv[] = {arg0.data(), arg1.data(), nullptr};
    std::fflush(stdout);
    pid_t pid = 0;
    const int spawned = posix_spawn(&pid, dot.c_str(), &actions, nullptr, argv, environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(pipe_fds[0]);
    if (spawned != 0) {
        ::close(pipe_fds[1]);
        print_error(fmt::format("cannot run `{}`: {}", dot, std::strerror(spawned)));
        return false;
    }
    // If dot dies early, a write must fail with EPIPE rather than kill us with SIGPIPE.
    void (*previous_handler)(int) = std::signal(SIGPIPE, SIG_IGN);
    bool written = true;
    for (std::size_t done = 0; done < dot_text.size();) {
        const ssize_t n = ::write(pipe_fds[1], dot_text.data() + done, dot_text.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            written = false;
            break;
        }
        done += static_cast<std::size_t>(n);
    }
    ::close(pipe_fds[1]);
    std::signal(SIGPIPE, previous_handler);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    if (!written || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        print_error(fmt::format("`{} -Tsvg` failed on the plan's graph", dot));
        return false;
    }
    return true;
}

std::string failure_text(const Policy& policy) {
    if (!policy.failure) return "";
    const Failure& failure = *policy.failure;
    std::string text = to_string(failure.kind);
    if (!failure.step.empty()) text += fmt::format(" at {}", failure.step);
    if (!failure.message.empty()) text += fmt::format(": {}", failure.message);
    return text;
}

// `ATTR=VALUE` (spaces around either allowed) as an instance and a value.
std::optional<InstanceValue> parse_assignment(const std::string& text) {
    const std::size_t equals = text.find('=');
    if (equals == std::string::npos) return std::nullopt;
    auto trim = [](std::string part) {
        const auto begin = part.find_first_not_of(" \t");
        const auto end = part.find_last_not_of(" \t");
        return begin == std::string::npos ? std::string() : part.substr(begin, end - begin + 1);
    };
    InstanceValue assignment{trim(text.substr(0, equals)), trim(text.substr(equals + 1))};
    if (assignment.instance.empty() || assignment.value.empty()) return std::nullopt;
    return assignment;
}

std::string rules_text(const PlanCommandOptions& options) {
    std::string text = options.beliefs + " beliefs, " + options.rules.semantics + " rules";
    if (options.rules.delay) text += " with delay";
    return text;
}

int run_plan(const PlanCommandOptions& options) {
    if (const std::string error = rules_error(options.rules, options.beliefs == "observed"); !error.empty()) {
        print_error(error);
        return exit_usage;
    }
    const int named = (!options.problem.empty()) + (!options.problem_option.empty()) + (!options.sweep.empty());
    if (named > 1) {
        print_error("name the problem once: as PROBLEM, with --problem, or with --sweep S --row N");
        return exit_usage;
    }
    if (options.sweep.empty() != options.row.empty()) {
        print_error("--sweep and --row go together: --sweep S --row N plans row N of sweep S");
        return exit_usage;
    }
    const Loaded loaded = load_and_report(options.file, default_diagnostic_style());
    if (!loaded.domain) return loaded.exit_code;
    const Domain& domain = *loaded.domain;

    PlanOptions plan_options;
    std::optional<std::string> problem;
    if (!options.sweep.empty()) {
        const auto sweep = choose("sweep", "--sweep", options.sweep, domain.sweeps(), options.file);
        if (!sweep) return exit_usage;
        Domain::SweepProblem row = domain.sweep_problem(*sweep, std::stoull(options.row));
        if (!row.error.empty()) {
            print_error(row.error);
            return exit_usage;
        }
        problem = row.problem;
        plan_options.overrides = std::move(row.overrides);
    } else {
        problem = choose("problem", "--problem", options.problem.empty() ? options.problem_option : options.problem,
                         domain.problems(), options.file);
        if (!problem) return exit_usage;
    }
    for (const auto& [texts, target] : {std::pair{&options.init, &plan_options.overrides.init},
                                        std::pair{&options.belief, &plan_options.overrides.belief}}) {
        for (const std::string& text : *texts) {
            const auto assignment = parse_assignment(text);
            if (!assignment) {
                print_error(fmt::format("`{}` is not ATTR=VALUE (for example `at(human)=kitchen`)", text));
                return exit_usage;
            }
            target->push_back(*assignment);
        }
    }
    if (const std::string error = domain.check_overrides(*problem, plan_options.overrides); !error.empty()) {
        print_error(error);
        return exit_usage;
    }

    plan_options.beliefs = options.beliefs == "omniscient" ? BeliefModel::omniscient : BeliefModel::observed;
    plan_options.semantics = options.rules.rules();
    plan_options.delay = options.rules.delay;
    plan_options.max_nodes = options.max_nodes;
    plan_options.timeout_seconds = options.timeout_seconds;
    const Policy policy = domain.plan(*problem, plan_options);

    RenderOptions render;
    render.stats = !options.no_stats;
    render.selected_only = options.selected_only;
    render.domain = domain.name();
    render.problem = options.sweep.empty() ? *problem : fmt::format("{}[{}]", options.sweep, options.row);
    render.rules = rules_text(options);
    if (options.format == "dot" || options.format == "svg") {
        // Graphviz's layout takes minutes on a few ten thousand vertices: refuse rather than hang.
        const std::size_t vertices = dot_vertex_count(policy, options.selected_only);
        if (options.max_vertices > 0 && vertices > options.max_vertices) {
            const std::size_t selected = dot_vertex_count(policy, true);
            std::string suggestion =
                !options.selected_only && selected <= options.max_vertices
                    ? fmt::format("--selected-only draws the robot's policy alone ({} vertices)", selected)
                    : std::string("--format tree or plans shows it as text");
            print_error(fmt::format("the picture would have {} vertices, more than --max-vertices {} that Graphviz "
                                    "lays out in reasonable time; {}, or raise --max-vertices (0: no limit)",
                                    vertices, options.max_vertices, suggestion));
            return exit_usage;
        }
    }
    if (options.format == "svg") {
        if (!write_svg(render_policy(policy, PolicyFormat::dot, render))) return exit_usage;
    } else if (options.format == "plans") {
        // Branch by branch: a policy with very many branches is never held as one text.
        render_policy_plans(policy, [](std::string_view line) { std::fwrite(line.data(), 1, line.size(), stdout); });
    } else {
        const PolicyFormat format = options.format == "json"  ? PolicyFormat::json
                                    : options.format == "dot" ? PolicyFormat::dot
                                                              : PolicyFormat::tree;
        std::string text = render_policy(policy, format, render);
        if (!text.empty() && text.back() != '\n') text += '\n';
        std::fputs(text.c_str(), stdout);
    }

    switch (policy.status) {
    case PlanStatus::solved: return exit_success;
    case PlanStatus::unsolved:
        print_error(fmt::format("problem `{}` is not solved: {}", *problem, failure_text(policy)));
        return exit_unsolved;
    case PlanStatus::limit:
        print_error(fmt::format("planning `{}` stopped at a limit: {}", *problem, failure_text(policy)));
        return exit_limit;
    }
    return exit_unsolved;
}

void register_plan(CLI::App& app, int& exit_code) {
    auto options = std::make_shared<PlanCommandOptions>();
    CLI::App* command = app.add_subcommand("plan", "Plan one problem and print the robot's policy");
    command->add_option("file", options->file, "The .hatp file")->required();
    command->add_option("problem", options->problem, "The problem to plan (default: the file's only problem)");
    command->add_option("--problem", options->problem_option, "The problem to plan, as an option");
    command->add_option("--sweep", options->sweep, "Plan a row of this sweep (with --row)");
    command->add_option("--row", options->row, "The row (problem number n) of --sweep to plan")->check(whole_number());
    command->add_option("--init", options->init, "Override the true value of an attribute: ATTR=VALUE (repeatable)")
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    command->add_option("--belief", options->belief, "Override the human's belief: ATTR=VALUE (repeatable)")
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    command->add_flag("--no-stats", options->no_stats, "Leave out the search statistics and timing (for diffs)");
    command->add_flag("--selected-only", options->selected_only, "dot, svg: draw only the robot's policy");
    command->add_option("--max-vertices", options->max_vertices,
                        "dot, svg: refuse a picture with more vertices than N (0: no limit)")
        ->check(whole_number())
        ->capture_default_str();
    command->add_option("--beliefs", options->beliefs, "How the human's beliefs evolve: observed or omniscient")
        ->check(CLI::IsMember({"observed", "omniscient"}))
        ->capture_default_str();
    add_rules_options(*command, options->rules);
    command->add_option("--format", options->format, "tree, plans, json, dot, or svg (needs Graphviz)")
        ->check(CLI::IsMember({"tree", "plans", "json", "dot", "svg"}))
        ->capture_default_str();
    command->add_option("--max-nodes", options->max_nodes, "Stop after expanding N search nodes (0: no limit)")
        ->check(whole_number());
    command->add_option("--timeout", options->timeout_seconds, "Stop after SECONDS (0: no limit)")
        ->check(seconds());
    command->callback([options, &exit_code] { exit_code = run_plan(*options); });
}

const bool registered = add_subcommand({"plan", 20, register_plan});

} // namespace
} // namespace hatp::cli
