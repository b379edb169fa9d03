// `hatp lsp`: the Language Server Protocol server on stdin/stdout (tools.md, docs/editors.md).
//
// This file is only the transport: it reads framed messages from stdin, hands them to
// `lsp::Server`, and writes what comes back to stdout. stdout carries nothing but protocol.
// The loop ends on `exit` (status 0 after `shutdown`, else 1) or at the end of input (likewise:
// an editor that closes the pipe without shutting down gets 1, as LSP prescribes for `exit`).
#include "cli.hpp"
#include "lsp_jsonrpc.hpp"
#include "lsp_server.hpp"

#include <csignal>
#include <memory>

#include <unistd.h>

namespace hatp::cli {
namespace {

int run_lsp() {
    // A client that goes away mid-write must end the server with an error, not a SIGPIPE.
    std::signal(SIGPIPE, SIG_IGN);
    lsp::MessageReader reader(STDIN_FILENO);
    lsp::Server server;
    for (;;) {
        lsp::ReadResult read = reader.next();
        std::vector<lsp::Json> replies;
        switch (read.kind) {
        case lsp::ReadResult::Kind::end_of_input: return server.end_of_input_status();
        case lsp::ReadResult::Kind::framing_error: replies = server.framing_error(read.error); break;
        case lsp::ReadResult::Kind::message: replies = server.handle(read.body); break;
        }
        for (const lsp::Json& reply : replies)
            // The client has gone away: as at the end of input.
            if (!lsp::write_message(STDOUT_FILENO, reply)) return server.end_of_input_status();
        if (server.exit_status()) return *server.exit_status();
    }
}

void register_lsp(CLI::App& app, int& exit_code) {
    CLI::App* command = app.add_subcommand("lsp", "Run the Language Server Protocol server on stdin/stdout");
    command->footer("Exit status: 0 after `shutdown` then `exit`; 1 when `exit` or the end of input comes "
                    "without `shutdown` (LSP). Set-up for VS Code, Neovim, Vim and Emacs: docs/editors.md.");
    command->callback([&exit_code] { exit_code = run_lsp(); });
}

const bool registered = add_subcommand({"lsp", 60, register_lsp});

} // namespace
} // namespace hatp::cli
