// The helpers of cli.hpp: the subcommand registry, terminal detection and the shared ways of
// reporting a file's diagnostics and choosing a problem or a sweep.
#include "cli.hpp"

#include <hatp/hatp.hpp>

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

namespace hatp::cli {
namespace {

// A function-local static, so that registrations from other files' static initialisers find it
// constructed whatever the order those files are initialised in.
std::vector<Subcommand>& registry() {
    static std::vector<Subcommand> all;
    return all;
}

} // namespace

bool add_subcommand(Subcommand subcommand) {
    registry().push_back(subcommand);
    return true;
}

std::vector<Subcommand> subcommands() {
    std::vector<Subcommand> sorted = registry();
    std::sort(sorted.begin(), sorted.end(), [](const Subcommand& a, const Subcommand& b) {
        return a.order != b.order ? a.order < b.order : std::string_view(a.name) < std::string_view(b.name);
    });
    return sorted;
}

bool stderr_is_terminal() { return ::isatty(STDERR_FILENO) == 1; }

bool colour_on_stderr() {
    const char* no_colour = std::getenv("NO_COLOR");
    return stderr_is_terminal() && (no_colour == nullptr || *no_colour == '\0');
}

DiagnosticStyle default_diagnostic_style() {
    return stderr_is_terminal() ? DiagnosticStyle::human : DiagnosticStyle::gnu;
}

void print_error(std::string_view message) {
    std::string line = fmt::format("hatp: {}\n", message);
    std::fputs(line.c_str(), stderr);
}

LoadResult load_source_file(const std::string& path) {
    std::error_code ignored;
    if (std::filesystem::is_directory(path, ignored)) {
        LoadResult result;
        result.unreadable = true;
        result.io_error = fmt::format("cannot read `{}`: it is a directory", path);
        return result;
    }
    return load_file(path);
}

Loaded load_and_report(const std::string& path, DiagnosticStyle style) {
    LoadResult result = load_source_file(path);
    if (result.unreadable) {
        print_error(result.io_error.empty() ? fmt::format("cannot read `{}`", path) : result.io_error);
        return {nullptr, exit_usage};
    }
    if (!result.diagnostics.empty()) {
        // JSON belongs on stdout as one array, which only `check` assembles; elsewhere the
        // diagnostics are context for a human or an editor reading stderr.
        const DiagnosticStyle shown = style == DiagnosticStyle::json ? DiagnosticStyle::gnu : style;
        std::string text = render_diagnostics(result.diagnostics, path, result.text, shown, colour_on_stderr());
        std::fputs(text.c_str(), stderr);
    }
    if (result.has_errors() || !result.domain) return {nullptr, exit_input_errors};
    return {result.domain, exit_success};
}

CLI::Validator whole_number() {
    return CLI::Validator(
        [](std::string& value) -> std::string {
            const bool digits = !value.empty() && std::all_of(value.begin(), value.end(), [](char c) {
                return c >= '0' && c <= '9';
            });
            return digits && value.size() <= 18 ? "" : fmt::format("`{}` is not a whole number (0 or more)", value);
        },
        "N");
}

CLI::Validator seconds() {
    return CLI::Validator(
        [](std::string& value) -> std::string {
            char* end = nullptr;
            const double parsed = std::strtod(value.c_str(), &end);
            const bool valid = !value.empty() && end == value.c_str() + value.size() && std::isfinite(parsed) && parsed >= 0;
            return valid ? "" : fmt::format("`{}` is not a number of seconds (0 or more)", value);
        },
        "SECONDS");
}

void add_rules_options(CLI::App& command, RulesOptions& options) {
    command.add_option("--semantics", options.semantics, "Planner rules: 2022 (AAAI23) or 2023 (metrics, delay)")
        ->check(CLI::IsMember({"2022", "2023"}))
        ->capture_default_str();
    command.add_flag("--delay", options.delay, "Let the robot delay unseen actions (needs --semantics 2023)");
}

std::string rules_error(const RulesOptions& options, bool observed) {
    if (options.delay && options.rules() != Semantics::v2023)
        return "--delay needs --semantics 2023 (the 2022 rules never delay)";
    if (options.rules() == Semantics::v2023 && !observed)
        return "--semantics 2023 applies to the observed belief model only, not to --beliefs omniscient";
    return {};
}

std::string plural(std::size_t count, std::string_view word) {
    return fmt::format("{} {}{}", count, word, count == 1 ? "" : "s");
}

std::string quoted_list(const std::vector<std::string>& names) {
    std::string list;
    for (const std::string& name : names) {
        if (!list.empty()) list += ", ";
        list += fmt::format("`{}`", name);
    }
    return list;
}

std::optional<std::string> choose(std::string_view kind, std::string_view option, const std::string& requested,
                                  const std::vector<std::string>& available, const std::string& file) {
    if (!requested.empty()) {
        if (std::find(available.begin(), available.end(), requested) != available.end()) return requested;
        if (available.empty())
            print_error(fmt::format("no {} `{}` in `{}`, which declares no {}", kind, requested, file, kind));
        else if (const auto closest = closest_name(requested, available))
            print_error(fmt::format("no {} `{}` in `{}`; did you mean `{}`? ({}s: {})", kind, requested, file,
                                    *closest, kind, quoted_list(available)));
        else
            print_error(fmt::format("no {} `{}` in `{}`; choose one of {}", kind, requested, file,
                                    quoted_list(available)));
        return std::nullopt;
    }
    if (available.size() == 1) return available.front();
    if (available.empty())
        print_error(fmt::format("`{}` declares no {}", file, kind));
    else
        print_error(fmt::format("`{}` declares {} {}s; choose one with {}: {}", file, available.size(), kind, option,
                                quoted_list(available)));
    return std::nullopt;
}

} // namespace hatp::cli
