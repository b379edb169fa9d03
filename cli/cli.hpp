// What the `hatp` subcommands share: exit codes, the subcommand registry, and the few rules about
// output that every subcommand follows (docs/cli.md).
//
// The program is a client of the public header only (hatp/hatp.hpp). Each subcommand lives in its
// own file `cli/cmd_NAME.cpp`, which defines `register_NAME(CLI::App&, int& exit_code)` — it adds
// its `CLI::App` subcommand with an options struct, and its callback stores the exit code — and
// adds itself to the registry with one line at namespace scope:
//
//     const bool registered = hatp::cli::add_subcommand({"repl", 50, register_repl});
//
// so that a new subcommand needs no edit anywhere else. `order` sorts `hatp --help`.
//
// Output rules: stdout carries data only; diagnostics, progress and error messages go to stderr;
// an error message is one line `hatp: …`; colour only when stderr is a terminal and NO_COLOR is
// unset or empty.
#pragma once

#include <hatp/hatp.hpp>

#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hatp::cli {

// docs/exit-codes.md
enum ExitCode : int {
    exit_success = 0,       // no errors; for `plan`, the problem was solved
    exit_input_errors = 1,  // the input has syntax or semantic errors
    exit_usage = 2,         // bad command line, unreadable file, unknown problem or sweep
    exit_unsolved = 3,      // `plan`: the problem is not solved
    exit_limit = 4,         // a limit (--max-nodes, --timeout) was reached
    exit_internal = 70,     // a bug: an exception escaped the library
};

using RegisterFunction = void (*)(CLI::App& app, int& exit_code);

struct Subcommand {
    const char* name;
    int order;
    RegisterFunction install;
};

// Called from a static initialiser in each cmd_*.cpp; returns true so it can initialise a
// namespace-scope constant.
bool add_subcommand(Subcommand subcommand);
// Registered subcommands sorted by `order` (then name).
std::vector<Subcommand> subcommands();

bool stderr_is_terminal();
// Colour on stderr: a terminal, and NO_COLOR unset or empty (https://no-color.org).
bool colour_on_stderr();
// The diagnostic style used when none is asked for: human on a terminal, gnu otherwise (so
// that editors and CI logs get parseable lines).
DiagnosticStyle default_diagnostic_style();

// Prints `hatp: MESSAGE` as one line on stderr.
void print_error(std::string_view message);

// Loads a file like hatp::load_file, but a directory is unreadable too (reading one would
// otherwise yield an empty text and misleading "missing declaration" errors).
LoadResult load_source_file(const std::string& path);

// Loads a file and prints its diagnostics (errors and warnings) on stderr in `style`. Returns the
// domain, or the exit code to end with: exit_usage for an unreadable file, exit_input_errors for
// errors in the text.
struct Loaded {
    std::shared_ptr<Domain> domain;
    int exit_code = exit_success;
};
Loaded load_and_report(const std::string& path, DiagnosticStyle style);

// Picks a problem or sweep by name. With no name, the only one is chosen; otherwise, or when the
// name is unknown, prints an error naming the choices and returns nothing. `kind` is "problem"
// or "sweep"; `option` is the option that names one ("--problem").
std::optional<std::string> choose(std::string_view kind, std::string_view option, const std::string& requested,
                                  const std::vector<std::string>& available, const std::string& file);

// Option checks with messages a user can act on (CLI11's numeric ranges print their bounds
// with 300 digits): a whole number, 0 or more; a number of seconds, 0 or more.
CLI::Validator whole_number();
CLI::Validator seconds();

// The planner rules of `plan`, `sweep` and `repl` (docs/cli.md, planning.md "The 2023 rules and
// delay"): `--semantics 2022|2023` (default 2022) and `--delay` (2023 only).
struct RulesOptions {
    std::string semantics = "2022";
    bool delay = false;
    Semantics rules() const { return semantics == "2023" ? Semantics::v2023 : Semantics::v2022; }
};
void add_rules_options(CLI::App& command, RulesOptions& options);
// The usage error of a combination that cannot run, empty when it can: `--delay` without
// `--semantics 2023`, or the 2023 rules with no observed model to apply to (`observed` is false
// for `--beliefs omniscient`).
std::string rules_error(const RulesOptions& options, bool observed);

// `a, b, c`, each name in backticks.
std::string quoted_list(const std::vector<std::string>& names);
// "1 file", "2 files".
std::string plural(std::size_t count, std::string_view word);

} // namespace hatp::cli
