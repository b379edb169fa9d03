// The server's scheduling, without a process: changes wait for a pause in typing and are
// analysed once per burst, requests about a changed document see its latest text, and
// `$/cancelRequest` cancels a request that arrived in the same batch.
#include "lsp_server.hpp"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

using hatp::lsp::Json;
using hatp::lsp::Server;

namespace {

const std::string uri = "file:///tmp/batch.hatp";

const std::string clean = R"(domain d;
place here, there;
agent robot controllable;
agent human uncontrollable;
attribute at(a: agent) : place observable position;
action move(p: place) by robot, human { effect at(self) = p; }
task go() by robot { method m { move(there); } }
task stay() by human { method m { move(here); } }
problem start {
  init { at(robot) = here; at(human) = here; }
  agenda robot { go(); }
  agenda human { stay(); }
}
)";

std::string body(const Json& message) { return message.dump(); }

Json request(int id, const std::string& method, Json params) {
    return Json{{"jsonrpc", "2.0"}, {"id", id}, {"method", method}, {"params", std::move(params)}};
}

Json notification(const std::string& method, Json params) {
    return Json{{"jsonrpc", "2.0"}, {"method", method}, {"params", std::move(params)}};
}

Json full_change(const std::string& text, int version) {
    return notification("textDocument/didChange", {{"textDocument", {{"uri", uri}, {"version", version}}},
                                                   {"contentChanges", {{{"text", text}}}}});
}

std::vector<Json> published(const std::vector<Json>& out) {
    std::vector<Json> found;
    for (const Json& m : out)
        if (m.value("method", "") == "textDocument/publishDiagnostics") found.push_back(m);
    return found;
}

Server opened_server() {
    Server server;
    server.handle(body(request(1, "initialize", Json::object())));
    const auto out = server.handle(body(notification(
        "textDocument/didOpen", {{"textDocument", {{"uri", uri}, {"languageId", "hatp"}, {"version", 1}, {"text", clean}}}})));
    REQUIRE(published(out).size() == 1);  // an opened document is checked at once
    return server;
}

} // namespace

TEST_CASE("a burst of changes is analysed once, after the pause, with the latest text") {
    Server server = opened_server();
    const std::string broken = clean + "action a() by robot { pre nope; }\n";
    const std::string broken_twice = broken + "action b() by robot { pre nope_again; }\n";
    CHECK(published(server.handle(body(full_change(broken, 2)))).empty());
    CHECK(server.has_pending_analysis());
    CHECK(published(server.handle(body(full_change(broken_twice, 3)))).empty());
    const auto out = server.analyse_pending();
    REQUIRE(published(out).size() == 1);
    CHECK(out[0]["params"]["diagnostics"].size() == 2);  // both unknown names: the latest text
    CHECK_FALSE(server.has_pending_analysis());
    CHECK(server.analyse_pending().empty());  // nothing left to do
}

TEST_CASE("a request about a changed document analyses it first and publishes the result") {
    Server server = opened_server();
    server.handle(body(full_change(clean + "/// The far place.\nplace attic;\naction up() by robot { effect at(self) = attic; }\n", 2)));
    const auto out = server.handle(body(request(
        5, "textDocument/hover", {{"textDocument", {{"uri", uri}}}, {"position", {{"line", 14}, {"character", 7}}}})));
    REQUIRE(published(out).size() == 1);
    CHECK_FALSE(server.has_pending_analysis());
    bool answered = false;
    for (const Json& m : out)
        if (m.contains("id") && m["id"] == 5) {
            answered = true;
            REQUIRE(m["result"].is_object());
            CHECK(m["result"]["contents"]["value"].get<std::string>().find("far place") != std::string::npos);
        }
    CHECK(answered);
}

TEST_CASE("$/cancelRequest cancels a request of the same batch and the others are answered") {
    Server server = opened_server();
    const Json position = {{"textDocument", {{"uri", uri}}}, {"position", {{"line", 5}, {"character", 8}}}};
    const auto out = server.handle_batch({body(request(7, "textDocument/hover", position)),
                                          body(request(8, "textDocument/definition", position)),
                                          body(notification("$/cancelRequest", {{"id", 7}}))});
    REQUIRE(out.size() == 2);
    CHECK(out[0]["id"] == 7);
    CHECK(out[0]["error"]["code"] == -32800);
    CHECK(out[1]["id"] == 8);
    CHECK(out[1].contains("result"));
    // A cancel for a request already answered, or never sent, changes nothing.
    CHECK(server.handle(body(notification("$/cancelRequest", {{"id", 8}}))).empty());
}

TEST_CASE("closing a changed document drops its pending analysis") {
    Server server = opened_server();
    server.handle(body(full_change(clean + "oops", 2)));
    const auto out = server.handle(body(notification("textDocument/didClose", {{"textDocument", {{"uri", uri}}}})));
    REQUIRE(published(out).size() == 1);
    CHECK(out[0]["params"]["diagnostics"].empty());
    CHECK_FALSE(server.has_pending_analysis());
}
