// `hatp dump --stage ast|ir FILE`: debug views of the pipeline's stages (docs/cli.md).
//
// `ast` shows what the parser built, even for a text with errors (the diagnostics go to stderr
// and the exit code is 1), since seeing how far the parser got is the point of dumping it. `ir`
// needs a text without errors: it is the checked, compiled domain the planner runs on.
#include "cli.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <memory>

namespace hatp::cli {
namespace {

struct DumpOptions {
    std::string stage;
    std::string file;
};

int dump_ast_of(const std::string& file) {
    // Read through load_file so that "unreadable" means the same everywhere; the checker's
    // diagnostics it also produces are not the AST's, so only dump_ast's are shown.
    const LoadResult loaded = load_source_file(file);
    if (loaded.unreadable) {
        print_error(loaded.io_error.empty() ? fmt::format("cannot read `{}`", file) : loaded.io_error);
        return exit_usage;
    }
    const std::string& text = loaded.text;
    std::vector<Diagnostic> diagnostics;
    const std::string dump = dump_ast(text, diagnostics);
    std::fputs(dump.c_str(), stdout);
    if (!dump.empty() && dump.back() != '\n') std::fputs("\n", stdout);
    if (!diagnostics.empty()) {
        sort_diagnostics(diagnostics);
        const std::string rendered =
            render_diagnostics(diagnostics, file, text, default_diagnostic_style(), colour_on_stderr());
        std::fputs(rendered.c_str(), stderr);
    }
    for (const Diagnostic& d : diagnostics)
        if (d.severity == Severity::error) return exit_input_errors;
    return exit_success;
}

int dump_ir_of(const std::string& file) {
    const Loaded loaded = load_and_report(file, default_diagnostic_style());
    if (!loaded.domain) return loaded.exit_code;
    const std::string dump = loaded.domain->dump_ir();
    std::fputs(dump.c_str(), stdout);
    if (!dump.empty() && dump.back() != '\n') std::fputs("\n", stdout);
    return exit_success;
}

void register_dump(CLI::App& app, int& exit_code) {
    auto options = std::make_shared<DumpOptions>();
    CLI::App* command = app.add_subcommand("dump", "Show a stage of the pipeline: the AST or the IR");
    command->add_option("--stage", options->stage, "ast (the parser's tree) or ir (the compiled domain)")
        ->required()
        ->check(CLI::IsMember({"ast", "ir"}));
    command->add_option("file", options->file, "The .hatp file")->required();
    command->callback([options, &exit_code] {
        exit_code = options->stage == "ast" ? dump_ast_of(options->file) : dump_ir_of(options->file);
    });
}

const bool registered = add_subcommand({"dump", 90, register_dump});

} // namespace
} // namespace hatp::cli
