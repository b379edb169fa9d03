// The `hatp lsp` server's brain: JSON-RPC message in, responses and notifications out.
//
// `Server` knows nothing about file descriptors, so the protocol logic is separate from the
// transport (cmd_lsp.cpp pumps messages between the two). It keeps the open documents by URI
// and answers the requests docs/editors.md lists. A change does not re-analyse at once: the document is
// marked stale and analysed (and its diagnostics published) when the transport reports a pause
// in typing (`analyse_pending`), so a burst of changes costs one analysis, and a newer change
// supersedes an older one that was never analysed. A request about a stale document analyses it
// first, so answers are never about an older text. Messages that arrive together are handled
// as a batch, in which `$/cancelRequest` cancels a request of the same batch (it is answered
// with RequestCancelled and not computed). It validates every message: a body that is not JSON, a request that is not a
// JSON-RPC object, a method it does not know, parameters of the wrong shape — each gets the
// matching JSON-RPC error (a notification, which has no response, gets a `window/logMessage`).
// Lifecycle: requests before `initialize` are refused (ServerNotInitialized), requests after
// `shutdown` are invalid, and `exit` ends the server with 0 after `shutdown` and 1 otherwise.
#pragma once

#include "lsp_document.hpp"
#include "lsp_jsonrpc.hpp"

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hatp::lsp {

class Server {
public:
    // Handles one message body; returns what to send back, in order.
    std::vector<Json> handle(std::string_view body);
    // Handles message bodies that arrived together, in order; a `$/cancelRequest` among them
    // cancels a request among them, wherever it stands.
    std::vector<Json> handle_batch(const std::vector<std::string>& bodies);
    // Some document changed since it was last analysed.
    bool has_pending_analysis() const { return !pending_.empty(); }
    // Analyses every changed document and returns its publishDiagnostics notifications.
    std::vector<Json> analyse_pending();
    // A message whose header could not be read.
    std::vector<Json> framing_error(const std::string& what);

    // Set once `exit` arrived: the exit status the server ends with.
    std::optional<int> exit_status() const { return exit_status_; }
    // The status for the end of input without `exit`.
    int end_of_input_status() const { return shutdown_requested_ ? 0 : 1; }

private:
    using Handler = Json (Server::*)(const Json& params);

    void dispatch(const Json& message, std::vector<Json>& out, const std::vector<Json>& cancelled = {});
    Json initialize(const Json& params);
    Json shutdown(const Json& params);
    Json did_open(const Json& params);
    Json did_change(const Json& params);
    Json did_close(const Json& params);
    Json document_symbol(const Json& params);
    Json hover(const Json& params);
    Json definition(const Json& params);
    Json references(const Json& params);
    Json completion(const Json& params);
    Json code_action(const Json& params);

    // The open document `params.textDocument.uri` names, or null when it is not open; a stale
    // one is analysed first (and its diagnostics published). Throws `InvalidParams` when params
    // have no such field.
    const Document* document(const Json& params);
    // Analyses a stale document and publishes its diagnostics.
    void bring_up_to_date(Document& document);
    // The byte offset of `params.position` in `document` (throws `InvalidParams`).
    std::uint32_t position(const Json& params, const Document& document) const;
    void publish_diagnostics(const Document& document);
    void publish_cleared(const std::string& uri);

    std::map<std::string, Document, std::less<>> documents_;
    std::vector<std::string> pending_;  // URIs of documents changed but not analysed, first changed first
    std::vector<Json> notifications_;  // produced while handling the current message
    bool initialized_ = false;
    bool shutdown_requested_ = false;
    std::optional<int> exit_status_;
};

} // namespace hatp::lsp
