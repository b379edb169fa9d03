// `hatp lsp`: the Language Server Protocol server on stdin/stdout (docs/editors.md).
//
// This file is only the transport: it reads framed messages from stdin, hands them to
// `lsp::Server`, and writes what comes back to stdout. stdout carries nothing but protocol.
// Changes are re-checked after a short pause in typing (lsp_server.hpp explains the batching).
// The loop ends on `exit` (status 0 after `shutdown`, else 1) or at the end of input (likewise:
// an editor that closes the pipe without shutting down gets 1, as LSP prescribes for `exit`).
#include "cli.hpp"
#include "lsp_jsonrpc.hpp"
#include "lsp_server.hpp"

#include <csignal>
#include <memory>
#include <string>
#include <vector>

#include <unistd.h>

namespace hatp::cli {
namespace {

// How long typing must pause before a changed document is re-analysed and its diagnostics
// published. Short enough to feel immediate, long enough that a burst of keystrokes costs one
// analysis of the latest text.
constexpr int default_pause_ms = 150;

bool send(const std::vector<lsp::Json>& replies) {
    for (const lsp::Json& reply : replies)
        if (!lsp::write_message(STDOUT_FILENO, reply)) return false;  // the client has gone away
    return true;
}

int run_lsp(int pause_ms) {
    // A client that goes away mid-write must end the server with an error, not a SIGPIPE.
    std::signal(SIGPIPE, SIG_IGN);
    lsp::MessageReader reader(STDIN_FILENO);
    lsp::Server server;
    for (;;) {
        // With an analysis pending, wait only for the pause; when it passes in silence, analyse.
        if (server.has_pending_analysis() && !reader.ready(pause_ms)) {
            if (!send(server.analyse_pending())) return server.end_of_input_status();
            continue;
        }
        // Take every message already at hand as one batch, so a `$/cancelRequest` can reach a
        // request that came before it and a burst of changes is analysed once.
        std::vector<std::string> batch;
        std::vector<lsp::Json> replies;
        bool end_of_input = false;
        do {
            lsp::ReadResult read = reader.next();
            if (read.kind == lsp::ReadResult::Kind::end_of_input) {
                end_of_input = true;
                break;
            }
            if (read.kind == lsp::ReadResult::Kind::framing_error) {
                // Keep the order of answers: what came before the bad header is handled first.
                for (lsp::Json& reply : server.handle_batch(batch)) replies.push_back(std::move(reply));
                batch.clear();
                for (lsp::Json& reply : server.framing_error(read.error)) replies.push_back(std::move(reply));
                break;  // answer it now: what follows may be garbage that only more input resolves
            } else {
                batch.push_back(std::move(read.body));
            }
        } while (batch.size() < 256 && reader.ready(0));
        for (lsp::Json& reply : server.handle_batch(batch)) replies.push_back(std::move(reply));
        if (!send(replies)) return server.end_of_input_status();
        if (server.exit_status()) return *server.exit_status();
        if (end_of_input) return server.end_of_input_status();
    }
}

void register_lsp(CLI::App& app, int& exit_code) {
    CLI::App* command = app.add_subcommand("lsp", "Run the Language Server Protocol server on stdin/stdout");
    command->footer("Exit status: 0 after `shutdown` then `exit`; 1 when `exit` or the end of input comes "
                    "without `shutdown` (LSP). Set-up for VS Code, Neovim, Vim and Emacs: docs/editors.md.");
    static int pause_ms = default_pause_ms;
    command->add_option("--pause-ms", pause_ms, "Milliseconds of quiet after a change before it is re-checked")
        ->check(CLI::Range(0, 10000))
        ->capture_default_str();
    command->callback([&exit_code] { exit_code = run_lsp(pause_ms); });
}

const bool registered = add_subcommand({"lsp", 60, register_lsp});

} // namespace
} // namespace hatp::cli
