// `hatp check FILE… [--format human|gnu|json]`: parse and check files, report every error and
// warning of every file in one run (docs/cli.md).
//
// human and gnu go to stderr like any diagnostics; json is the command's data, so it goes to
// stdout as a single array covering all files. Exit code: 2 if a file could not be read, else 1
// if any file has errors, else 0 (warnings alone do not fail a check).
#include "cli.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <map>
#include <memory>

namespace hatp::cli {
namespace {

struct CheckOptions {
    std::vector<std::string> files;
    std::string format;  // empty: human on a terminal, gnu otherwise
};

DiagnosticStyle style_named(const std::string& format) {
    if (format == "human") return DiagnosticStyle::human;
    if (format == "json") return DiagnosticStyle::json;
    if (format == "gnu") return DiagnosticStyle::gnu;
    return default_diagnostic_style();
}


int run_check(const CheckOptions& options) {
    const DiagnosticStyle style = style_named(options.format);
    const bool colour = style == DiagnosticStyle::human && colour_on_stderr();
    int exit_code = exit_success;
    std::size_t errors = 0, warnings = 0;
    std::string json_items;     // comma-separated objects, all files
    bool reported_before = false;  // some earlier file's diagnostics are already on stderr

    for (const std::string& file : options.files) {
        const LoadResult result = load_source_file(file);
        if (result.unreadable) {
            print_error(result.io_error.empty() ? fmt::format("cannot read `{}`", file) : result.io_error);
            exit_code = exit_usage;
            continue;
        }
        for (const Diagnostic& d : result.diagnostics) {
            if (d.severity == Severity::error) ++errors;
            if (d.severity == Severity::warning) ++warnings;
        }
        if (result.has_errors() && exit_code == exit_success) exit_code = exit_input_errors;
        if (result.diagnostics.empty()) continue;

        const std::string rendered = render_diagnostics(result.diagnostics, file, result.text, style, colour);
        if (style == DiagnosticStyle::json) {
            if (!json_items.empty()) json_items += ',';
            json_items += rendered;
        } else {
            // Human reports are blocks; a blank line keeps two files' blocks apart.
            if (style == DiagnosticStyle::human && reported_before) std::fputs("\n", stderr);
            std::fputs(rendered.c_str(), stderr);
            reported_before = true;
        }
    }

    if (style == DiagnosticStyle::json) {
        std::string array = "[" + json_items + "]\n";
        std::fputs(array.c_str(), stdout);
    } else if (style == DiagnosticStyle::human && errors + warnings > 0) {
        std::string summary = fmt::format("\n{}, {} in {}\n", plural(errors, "error"), plural(warnings, "warning"),
                                          plural(options.files.size(), "file"));
        std::fputs(summary.c_str(), stderr);
    }
    return exit_code;
}

void register_check(CLI::App& app, int& exit_code) {
    auto options = std::make_shared<CheckOptions>();
    CLI::App* command = app.add_subcommand("check", "Parse and check .hatp files; report every error and warning");
    command->add_option("files", options->files, "The .hatp files to check")->required();
    command->add_option("--format", options->format,
                        "human (default on a terminal), gnu (FILE:LINE:COL: lines; default otherwise) or json "
                        "(one array on stdout)")
        ->check(CLI::IsMember({"human", "gnu", "json"}));
    command->callback([options, &exit_code] { exit_code = run_check(*options); });
}

const bool registered = add_subcommand({"check", 10, register_check});

} // namespace
} // namespace hatp::cli
