// `hatp`: the command-line program. It builds the CLI11 application from the registered
// subcommands (cli.hpp explains how a cmd_*.cpp file registers itself), parses the command line,
// and turns every way of ending into one of the documented exit codes (docs/exit-codes.md) —
// CLI11's own codes (105, 106, …) are not part of the contract.
#include "cli.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <exception>
#include <string>

int main(int argc, char** argv) {
    using namespace hatp::cli;

    CLI::App app{"hatp — check .hatp domains and plan human-aware tasks with HATP/EHDA", "hatp"};
    app.set_version_flag("--version", fmt::format("hatp {}", hatp::version()), "Print the version and exit");
    app.require_subcommand(1);
    app.footer("Exit codes: 0 success, 1 errors in the input, 2 usage, 3 not solved, 4 limit reached "
               "(docs/exit-codes.md).");

    int exit_code = exit_success;
    for (const Subcommand& subcommand : subcommands()) subcommand.install(app, exit_code);

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        // --help and --version arrive here too, with CLI11 exit code 0; app.exit prints them on
        // stdout. A real usage error gets one line on stderr.
        if (e.get_exit_code() == 0) return app.exit(e);
        const auto selected = app.get_subcommands();
        const std::string help = selected.empty() ? "hatp --help" : fmt::format("hatp {} --help", selected.front()->get_name());
        print_error(fmt::format("{} (see `{}`)", e.what(), help));
        return exit_usage;
    } catch (const std::exception& e) {
        std::fflush(stdout);
        print_error(fmt::format("internal error: {}", e.what()));
        return exit_internal;
    }
    return exit_code;
}
