// Message validation, lifecycle and request handlers of the language server (lsp_server.hpp).
#include "lsp_server.hpp"

#include <algorithm>
#include <exception>
#include <stdexcept>
#include <utility>

namespace hatp::lsp {
namespace {

// Thrown by a handler whose params do not have the shape the method needs.
struct InvalidParams : std::runtime_error {
    using std::runtime_error::runtime_error;
};

enum MessageType : int { log_error = 1 };

const Json& member(const Json& object, const char* key, Json::value_t type, const char* what) {
    if (!object.is_object()) throw InvalidParams(std::string("expected an object with `") + key + "`");
    const auto it = object.find(key);
    if (it == object.end()) throw InvalidParams(std::string("missing `") + what + "`");
    if (it->type() != type && !(type == Json::value_t::number_integer && it->is_number_unsigned()))
        throw InvalidParams(std::string("`") + what + "` has the wrong type");
    return *it;
}

const std::string& uri_of(const Json& params) {
    const Json& text_document = member(params, "textDocument", Json::value_t::object, "textDocument");
    return member(text_document, "uri", Json::value_t::string, "textDocument.uri").get_ref<const std::string&>();
}

Json success(const Json& id, Json result) {
    return Json{{"jsonrpc", "2.0"}, {"id", id}, {"result", std::move(result)}};
}

Json notification(const char* method, Json params) {
    return Json{{"jsonrpc", "2.0"}, {"method", method}, {"params", std::move(params)}};
}

Json log_message(const std::string& message) {
    return notification("window/logMessage", {{"type", log_error}, {"message", "hatp: " + message}});
}

} // namespace

std::vector<Json> Server::framing_error(const std::string& what) {
    return {error_response(nullptr, parse_error, "bad message header: " + what)};
}

std::vector<Json> Server::handle(std::string_view body) {
    return handle_batch({std::string(body)});
}

std::vector<Json> Server::handle_batch(const std::vector<std::string>& bodies) {
    std::vector<Json> out;
    // Parsed without exceptions; nlohmann's parser is iterative, so deep nesting is no threat.
    std::vector<Json> messages;
    messages.reserve(bodies.size());
    for (const std::string& body : bodies) messages.push_back(Json::parse(body, nullptr, false));
    // The ids that a `$/cancelRequest` of this batch names.
    std::vector<Json> cancelled;
    for (const Json& message : messages) {
        if (!message.is_object()) continue;
        const auto method = message.find("method");
        const auto params = message.find("params");
        if (method == message.end() || *method != "$/cancelRequest" || params == message.end() || !params->is_object()) continue;
        const auto id = params->find("id");
        if (id != params->end() && (id->is_string() || id->is_number_integer())) cancelled.push_back(*id);
    }
    for (const Json& message : messages) {
        if (message.is_discarded()) out.push_back(error_response(nullptr, parse_error, "the message body is not valid JSON"));
        else dispatch(message, out, cancelled);
    }
    return out;
}

std::vector<Json> Server::analyse_pending() {
    std::vector<std::string> uris;
    uris.swap(pending_);
    for (const std::string& uri : uris)
        if (const auto it = documents_.find(uri); it != documents_.end()) bring_up_to_date(it->second);
    std::vector<Json> out;
    out.swap(notifications_);
    return out;
}

void Server::bring_up_to_date(Document& document) {
    if (!document.stale()) return;
    document.analyse();
    publish_diagnostics(document);
    std::erase(pending_, document.uri());
}

void Server::dispatch(const Json& message, std::vector<Json>& out, const std::vector<Json>& cancelled) {
    if (!message.is_object()) {
        const char* what = message.is_array() ? "batches are not supported" : "a request must be a JSON object";
        out.push_back(error_response(nullptr, invalid_request, what));
        return;
    }
    const auto id_field = message.find("id");
    const bool has_id = id_field != message.end();
    if (has_id && !id_field->is_string() && !id_field->is_number_integer() && !id_field->is_null()) {
        out.push_back(error_response(nullptr, invalid_request, "`id` must be a number or a string"));
        return;
    }
    const Json id = has_id ? *id_field : Json(nullptr);
    const auto method_field = message.find("method");
    if (method_field == message.end()) {
        // A response to a request of ours: the server sends none, so there is nothing to match.
        if (has_id && (message.contains("result") || message.contains("error"))) return;
        out.push_back(error_response(id, invalid_request, "missing `method`"));
        return;
    }
    if (!method_field->is_string()) {
        out.push_back(error_response(id, invalid_request, "`method` must be a string"));
        return;
    }
    const std::string& method = method_field->get_ref<const std::string&>();
    const auto params_field = message.find("params");
    // JSON-RPC wants params structured when present, but clients send `null` for methods
    // without any (eglot's `shutdown`): take that as absent.
    const bool no_params = params_field == message.end() || params_field->is_null();
    // A reference, not a copy: copying a JSON value recurses, and params can nest arbitrarily deep.
    static const Json no_params_object = Json::object();
    const Json& params = no_params ? no_params_object : *params_field;
    if (!params.is_object() && !params.is_array()) {
        if (has_id) out.push_back(error_response(id, invalid_params, "`params` must be an object or an array"));
        return;
    }

    if (method == "exit") {
        exit_status_ = shutdown_requested_ ? 0 : 1;
        return;
    }
    if (!initialized_ && method != "initialize") {
        if (has_id) out.push_back(error_response(id, server_not_initialized, "the server is not initialized yet"));
        return;  // notifications before initialize are dropped (LSP §initialize)
    }
    if (shutdown_requested_) {
        if (has_id) out.push_back(error_response(id, invalid_request, "the server is shutting down"));
        return;
    }

    static const std::map<std::string, Handler, std::less<>> requests = {
        {"initialize", &Server::initialize},
        {"shutdown", &Server::shutdown},
        {"textDocument/documentSymbol", &Server::document_symbol},
        {"textDocument/hover", &Server::hover},
        {"textDocument/definition", &Server::definition},
        {"textDocument/references", &Server::references},
        {"textDocument/completion", &Server::completion},
        {"textDocument/codeAction", &Server::code_action},
    };
    static const std::map<std::string, Handler, std::less<>> notifications = {
        {"textDocument/didOpen", &Server::did_open},
        {"textDocument/didChange", &Server::did_change},
        {"textDocument/didClose", &Server::did_close},
    };

    if (has_id && std::find(cancelled.begin(), cancelled.end(), id) != cancelled.end()) {
        out.push_back(error_response(id, request_cancelled, "the request was cancelled"));
        return;
    }
    const auto& table = has_id ? requests : notifications;
    const auto handler = table.find(method);
    if (handler == table.end()) {
        // Unknown notifications (`initialized`, `$/cancelRequest`, `textDocument/didSave`, …)
        // need no answer; an unknown request does.
        if (has_id) out.push_back(error_response(id, method_not_found, "unknown method `" + method + "`"));
        return;
    }
    notifications_.clear();
    try {
        Json result = (this->*handler->second)(params);
        if (has_id) out.push_back(success(id, std::move(result)));
    } catch (const InvalidParams& e) {
        out.push_back(has_id ? error_response(id, invalid_params, e.what())
                             : log_message(method + ": invalid params: " + e.what()));
    } catch (const std::exception& e) {
        out.push_back(has_id ? error_response(id, internal_error, e.what()) : log_message(method + ": " + e.what()));
    }
    for (Json& n : notifications_) out.push_back(std::move(n));
    notifications_.clear();
}

Json Server::initialize(const Json&) {
    if (initialized_) throw InvalidParams("the server is already initialized");
    initialized_ = true;
    const Json capabilities = {
        {"textDocumentSync", {{"openClose", true}, {"change", 1}}},  // 1: the full text on each change
        {"documentSymbolProvider", true},
        {"hoverProvider", true},
        {"definitionProvider", true},
        {"referencesProvider", true},
        {"completionProvider", {{"triggerCharacters", {"(", ",", ":"}}}},
        {"codeActionProvider", {{"codeActionKinds", {"quickfix"}}}},
    };
    return Json{{"capabilities", capabilities}, {"serverInfo", {{"name", "hatp"}, {"version", version()}}}};
}

Json Server::shutdown(const Json&) {
    shutdown_requested_ = true;
    return nullptr;
}

Json Server::did_open(const Json& params) {
    const Json& text_document = member(params, "textDocument", Json::value_t::object, "textDocument");
    const std::string& uri = member(text_document, "uri", Json::value_t::string, "textDocument.uri").get_ref<const std::string&>();
    const std::string& text = member(text_document, "text", Json::value_t::string, "textDocument.text").get_ref<const std::string&>();
    auto [it, inserted] = documents_.try_emplace(uri, uri, text);
    if (!inserted) it->second.set_text(text);  // re-opened: the client's text wins
    std::erase(pending_, uri);
    publish_diagnostics(it->second);
    return nullptr;
}

Json Server::did_change(const Json& params) {
    const std::string& uri = uri_of(params);
    const Json& changes = member(params, "contentChanges", Json::value_t::array, "contentChanges");
    const auto it = documents_.find(uri);
    if (it == documents_.end()) throw InvalidParams("`" + uri + "` is not open");
    for (const Json& change : changes)
        if (!it->second.apply_change(change, Document::Analyse::later)) {
            // The changes before the malformed one stand: analyse and publish them now.
            bring_up_to_date(it->second);
            throw InvalidParams("malformed content change");
        }
    // Analysed when typing pauses (analyse_pending) or when a request needs it.
    if (std::find(pending_.begin(), pending_.end(), uri) == pending_.end()) pending_.push_back(uri);
    return nullptr;
}

Json Server::did_close(const Json& params) {
    const std::string uri = uri_of(params);
    std::erase(pending_, uri);
    if (documents_.erase(uri) > 0) publish_cleared(uri);
    return nullptr;
}

const Document* Server::document(const Json& params) {
    const auto it = documents_.find(uri_of(params));
    if (it == documents_.end()) return nullptr;
    bring_up_to_date(it->second);
    return &it->second;
}

std::uint32_t Server::position(const Json& params, const Document& document) const {
    const Json& position = member(params, "position", Json::value_t::object, "position");
    const auto offset = document.offset_of(position);
    if (!offset) throw InvalidParams("`position` needs non-negative integer `line` and `character`");
    return *offset;
}

Json Server::document_symbol(const Json& params) {
    const Document* doc = document(params);
    return doc ? doc->document_symbols() : Json::array();
}

Json Server::hover(const Json& params) {
    const Document* doc = document(params);
    if (!doc) return nullptr;
    return doc->hover(position(params, *doc));
}

Json Server::definition(const Json& params) {
    const Document* doc = document(params);
    if (!doc) return nullptr;
    return doc->definition(position(params, *doc));
}

Json Server::references(const Json& params) {
    const Document* doc = document(params);
    if (!doc) return Json::array();
    const std::uint32_t offset = position(params, *doc);
    bool include_declaration = false;
    if (const auto context = params.find("context"); context != params.end() && context->is_object()) {
        const auto flag = context->find("includeDeclaration");
        if (flag != context->end() && !flag->is_boolean()) throw InvalidParams("`includeDeclaration` must be a boolean");
        include_declaration = flag != context->end() && flag->get<bool>();
    }
    return doc->references(offset, include_declaration);
}

Json Server::completion(const Json& params) {
    const Document* doc = document(params);
    if (!doc) return Json{{"isIncomplete", false}, {"items", Json::array()}};
    return doc->completion(position(params, *doc));
}

Json Server::code_action(const Json& params) {
    const Document* doc = document(params);
    if (!doc) return Json::array();
    const Json& range = member(params, "range", Json::value_t::object, "range");
    const auto begin = doc->offset_of(member(range, "start", Json::value_t::object, "range.start"));
    const auto end = doc->offset_of(member(range, "end", Json::value_t::object, "range.end"));
    if (!begin || !end) throw InvalidParams("`range` needs positions with non-negative integer `line` and `character`");
    return doc->code_actions(Span{std::min(*begin, *end), std::max(*begin, *end)});
}

void Server::publish_diagnostics(const Document& document) {
    notifications_.push_back(
        notification("textDocument/publishDiagnostics", {{"uri", document.uri()}, {"diagnostics", document.diagnostics()}}));
}

void Server::publish_cleared(const std::string& uri) {
    notifications_.push_back(
        notification("textDocument/publishDiagnostics", {{"uri", uri}, {"diagnostics", Json::array()}}));
}

} // namespace hatp::lsp
