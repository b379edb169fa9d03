// `hatp lsp` end to end: the real program over pipes, spoken to as an editor would.
//
// Each test starts a fresh server (LspClient), initializes it and exercises one part of the
// protocol: diagnostics on open/change/close with LSP positions (UTF-16 columns), the symbol
// queries, context-sensitive completion, the lifecycle and exit status, and malformed input of
// every kind, after which the server must still answer.
#include "lsp_client.hpp"

#include <catch2/catch.hpp>

#include <fstream>
#include <random>
#include <set>
#include <sstream>

using hatp_test::Json;
using hatp_test::LspClient;
using hatp_test::text_position;

namespace {

const std::string uri = "file:///tmp/kitchen.hatp";

// A small domain with one of everything, free of errors. Its names are chosen so that each one
// occurs only where the tests expect it.
const std::string clean_domain = R"(domain kitchen;

place kitchen_area, hall;
agent robot controllable;
agent human uncontrollable;
enum fire { off, on };

/// Where each agent is.
attribute at(a: agent) : place observable position;
/// The stove can be seen from the kitchen.
attribute stove : fire observable at kitchen_area;

/// Going somewhere.
action move(p: place) by robot, human {
  done at(self) == p;
  effect at(self) = p;
}

/// Lighting the stove.
action light() by robot {
  pre stove == off and at(self) == kitchen_area;
  effect stove = on;
}

task cook() by robot {
  method here when at(self) == kitchen_area { light(); }
  method walk when at(self) != kitchen_area { move(kitchen_area); light(); }
}

task wander() by human {
  method go { move(hall); }
}

problem start {
  init { at(robot) = hall; at(human) = hall; stove = off; }
  agenda robot { cook(); }
  agenda human { wander(); }
}
)";

std::string read_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream content;
    content << in.rdbuf();
    return content.str();
}

// The LSP position of the `occurrence`-th (0-based) `needle` in `text`, plus `shift` bytes,
// computed independently of the server: 0-based line, UTF-16 column.
Json position_of(const std::string& text, const std::string& needle, int occurrence = 0, std::size_t shift = 0) {
    std::size_t offset = text.find(needle);
    for (int k = 0; k < occurrence && offset != std::string::npos; ++k) offset = text.find(needle, offset + 1);
    REQUIRE(offset != std::string::npos);
    offset += shift;
    int line = 0;
    std::size_t line_start = 0;
    for (std::size_t i = 0; i < offset; ++i)
        if (text[i] == '\n') ++line, line_start = i + 1;
    int units = 0;
    for (std::size_t i = line_start; i < offset; ++i) {
        const auto c = static_cast<unsigned char>(text[i]);
        if ((c & 0xC0) == 0x80) continue;  // continuation byte
        units += c >= 0xF0 ? 2 : 1;        // four-byte sequences are surrogate pairs
    }
    return {{"line", line}, {"character", units}};
}

Json request_at(LspClient& client, const std::string& method, const std::string& text, const std::string& needle,
                int occurrence = 0, std::size_t shift = 0, Json extra = Json::object()) {
    Json params = {{"textDocument", {{"uri", uri}}}, {"position", position_of(text, needle, occurrence, shift)}};
    params.update(extra);
    return client.request(method, params);
}

std::set<std::string> labels(const Json& completion_response) {
    std::set<std::string> names;
    for (const Json& item : completion_response["result"]["items"]) names.insert(item["label"].get<std::string>());
    return names;
}

// Completion with the cursor right after `prefix` in `text` + `prefix` (a document being typed).
std::set<std::string> complete_after(const std::string& prefix) {
    LspClient client;
    client.initialize();
    const std::string text = clean_domain + prefix;
    client.open(uri, text);
    return labels(request_at(client, "textDocument/completion", text, prefix, 0, prefix.size()));
}

const Json* find_symbol(const Json& symbols, const std::string& name) {
    for (const Json& s : symbols) {
        if (s["name"] == name) return &s;
        if (s.contains("children"))
            if (const Json* found = find_symbol(s["children"], name)) return found;
    }
    return nullptr;
}

void shut_down(LspClient& client) {
    CHECK(client.request("shutdown")["result"].is_null());
    client.notify("exit");
    CHECK(client.process().wait(std::chrono::seconds(10)) == 0);
}

} // namespace

TEST_CASE("initialize advertises the capabilities the server implements") {
    LspClient client;
    const Json response = client.initialize();
    const Json& capabilities = response["result"]["capabilities"];
    CHECK(capabilities["textDocumentSync"]["openClose"] == true);
    CHECK(capabilities["textDocumentSync"]["change"] == 1);
    CHECK(capabilities["hoverProvider"] == true);
    CHECK(capabilities["definitionProvider"] == true);
    CHECK(capabilities["referencesProvider"] == true);
    CHECK(capabilities["documentSymbolProvider"] == true);
    CHECK(capabilities["completionProvider"].is_object());
    CHECK(response["result"]["serverInfo"]["name"] == "hatp");
    shut_down(client);
}

TEST_CASE("a clean domain and the reference domain publish no diagnostics") {
    LspClient client;
    client.initialize();
    CHECK(client.open(uri, clean_domain)["diagnostics"].empty());
    const Json cooking = client.open("file:///cooking.hatp", read_file(HATP_SOURCE_DIR "/examples/cooking.hatp"));
    CHECK(cooking["uri"] == "file:///cooking.hatp");
    CHECK(cooking["diagnostics"].empty());
    shut_down(client);
}

TEST_CASE("diagnostics carry code, severity, message and UTF-16 ranges") {
    LspClient client;
    client.initialize();
    // Non-ASCII text before the error on the same line: é is one UTF-16 unit, 😀 two.
    std::string text = clean_domain;
    const std::string broken = "  pre stove == off /* café 😀 */ and nowhere;";
    text.replace(text.find("  pre stove == off and at(self) == kitchen_area;"),
                 std::string("  pre stove == off and at(self) == kitchen_area;").size(), broken);
    const Json published = client.open(uri, text);
    CHECK(published["uri"] == uri);
    const Json& diagnostics = published["diagnostics"];
    REQUIRE(diagnostics.size() == 1);
    const Json& d = diagnostics[0];
    CHECK(d["severity"] == 1);
    CHECK(d["code"] == "E0201");
    CHECK(d["source"] == "hatp");
    CHECK(d["message"].get<std::string>().find("`nowhere`") != std::string::npos);
    CHECK(d["range"]["start"] == position_of(text, "nowhere"));
    CHECK(d["range"]["end"] == position_of(text, "nowhere", 0, 7));
    // The byte column differs from the UTF-16 one here, which is the point of the check.
    CHECK(d["range"]["start"]["character"].get<int>() < static_cast<int>(broken.find("nowhere")));
    shut_down(client);
}

TEST_CASE("notes with a place become relatedInformation") {
    LspClient client;
    client.initialize();
    const std::string text = clean_domain + "place hall;\n";
    const Json diagnostics = client.open(uri, text)["diagnostics"];
    REQUIRE(diagnostics.size() == 1);
    const Json& d = diagnostics[0];
    CHECK(d["code"] == "E0205");
    CHECK(d["range"]["start"] == position_of(text, "place hall;", 0, 6));
    REQUIRE(d.contains("relatedInformation"));
    const Json& related = d["relatedInformation"][0];
    CHECK(related["location"]["uri"] == uri);
    CHECK(related["location"]["range"]["start"] == position_of(text, "hall"));
    CHECK_FALSE(related["message"].get<std::string>().empty());
    shut_down(client);
}

TEST_CASE("warnings are published with severity 2") {
    LspClient client;
    client.initialize();
    const std::string text = clean_domain + "action unused() by robot { }\n";
    const Json diagnostics = client.open(uri, text)["diagnostics"];
    REQUIRE(diagnostics.size() == 1);
    CHECK(diagnostics[0]["severity"] == 2);
    CHECK(diagnostics[0]["code"].get<std::string>().front() == 'W');
    CHECK(diagnostics[0]["range"]["start"] == position_of(text, "unused"));
    shut_down(client);
}

TEST_CASE("didChange re-checks (full and ranged changes) and didClose clears the diagnostics") {
    LspClient client;
    client.initialize();
    const std::string broken = clean_domain + "action oops() by robot { pre missing_name; }\n";
    CHECK_FALSE(client.open(uri, broken)["diagnostics"].empty());

    client.notify("textDocument/didChange", {{"textDocument", {{"uri", uri}, {"version", 2}}},
                                             {"contentChanges", {{{"text", clean_domain}}}}});
    auto published = client.wait_notification("textDocument/publishDiagnostics");
    REQUIRE(published);
    CHECK((*published)["params"]["diagnostics"].empty());

    // A ranged edit: replace `hall` in `move(hall)` by an unknown name.
    const Json start = position_of(clean_domain, "move(hall)", 0, 5);
    const Json end = position_of(clean_domain, "move(hall)", 0, 9);
    client.notify("textDocument/didChange",
                  {{"textDocument", {{"uri", uri}, {"version", 3}}},
                   {"contentChanges", {{{"range", {{"start", start}, {"end", end}}}, {"text", "attic"}}}}});
    published = client.wait_notification("textDocument/publishDiagnostics");
    REQUIRE(published);
    const Json& diagnostics = (*published)["params"]["diagnostics"];
    REQUIRE(diagnostics.size() == 1);
    CHECK(diagnostics[0]["code"] == "E0201");
    CHECK(diagnostics[0]["range"]["start"] == start);

    client.notify("textDocument/didClose", {{"textDocument", {{"uri", uri}}}});
    published = client.wait_notification("textDocument/publishDiagnostics");
    REQUIRE(published);
    CHECK((*published)["params"]["uri"] == uri);
    CHECK((*published)["params"]["diagnostics"].empty());
    // The document is gone: queries about it find nothing.
    CHECK(request_at(client, "textDocument/hover", clean_domain, "stove")["result"].is_null());
    shut_down(client);
}

TEST_CASE("a burst of changes is re-checked once, for the latest text") {
    LspClient client;
    client.initialize();
    client.open(uri, clean_domain);
    // Five edits written at once, as fast typing sends them: each adds one unknown name.
    std::string burst;
    std::string text = clean_domain;
    for (int k = 1; k <= 5; ++k) {
        text += "action typo" + std::to_string(k) + "() by robot { pre missing" + std::to_string(k) + "; }\n";
        const Json change = {{"jsonrpc", "2.0"},
                             {"method", "textDocument/didChange"},
                             {"params", {{"textDocument", {{"uri", uri}, {"version", k + 1}}},
                                         {"contentChanges", {{{"text", text}}}}}}};
        const std::string body = change.dump();
        burst += "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body;
    }
    client.send_raw(burst);
    const auto published = client.wait_notification("textDocument/publishDiagnostics");
    REQUIRE(published);
    CHECK((*published)["params"]["diagnostics"].size() == 5);  // the last text, not an earlier one
    // Nothing else was published for the burst: the next message is the answer to this request.
    client.send({{"jsonrpc", "2.0"}, {"id", 99}, {"method", "textDocument/documentSymbol"},
                 {"params", {{"textDocument", {{"uri", uri}}}}}});
    const auto next = client.next_message();
    REQUIRE(next);
    CHECK((*next)["id"] == 99);
    shut_down(client);
}

TEST_CASE("documentSymbol lists the declarations, methods inside their task") {
    LspClient client;
    client.initialize();
    client.open(uri, clean_domain);
    const Json symbols = client.request("textDocument/documentSymbol", {{"textDocument", {{"uri", uri}}}})["result"];
    REQUIRE(symbols.is_array());
    for (const char* name : {"kitchen", "kitchen_area", "hall", "robot", "human", "fire", "at", "stove", "move", "light",
                             "cook", "wander", "start"})
        CHECK(find_symbol(symbols, name) != nullptr);
    const Json* light = find_symbol(symbols, "light");
    REQUIRE(light);
    CHECK((*light)["kind"] == 12);  // Function
    CHECK((*light)["selectionRange"]["start"] == position_of(clean_domain, "light() by"));
    const Json* cook = find_symbol(symbols, "cook");
    REQUIRE(cook);
    REQUIRE((*cook).contains("children"));
    std::set<std::string> methods;
    for (const Json& child : (*cook)["children"]) methods.insert(child["name"].get<std::string>());
    CHECK(methods == std::set<std::string>{"here", "walk"});
    // Parameters are not outline entries.
    CHECK(find_symbol(symbols, "p") == nullptr);
    shut_down(client);
}

TEST_CASE("hover shows the declaration, the doc comment, an attribute's observability and location") {
    LspClient client;
    client.initialize();
    client.open(uri, clean_domain);
    // On a use of `stove` inside an action.
    const Json hover = request_at(client, "textDocument/hover", clean_domain, "stove == off", 0, 2);
    const std::string value = hover["result"]["contents"]["value"];
    CHECK(hover["result"]["contents"]["kind"] == "markdown");
    CHECK(value.find("attribute stove : fire observable at kitchen_area") != std::string::npos);
    CHECK(value.find("The stove can be seen from the kitchen.") != std::string::npos);
    CHECK(hover["result"]["range"]["start"] == position_of(clean_domain, "stove == off"));

    // An action lists the agents that have it.
    const std::string action = request_at(client, "textDocument/hover", clean_domain, "move(kitchen_area)")["result"]
                                   ["contents"]["value"];
    CHECK(action.find("action move(p: place) by robot, human") != std::string::npos);
    CHECK(action.find("Going somewhere.") != std::string::npos);

    // On the declaring name itself, and on nothing.
    CHECK(request_at(client, "textDocument/hover", clean_domain, "light() by")["result"]["contents"]["value"]
              .get<std::string>()
              .find("action light() by robot") != std::string::npos);
    CHECK(request_at(client, "textDocument/hover", clean_domain, "domain kitchen;", 0, 0)["result"].is_null());
    shut_down(client);
}

TEST_CASE("definition jumps from a use to the declaring name") {
    LspClient client;
    client.initialize();
    client.open(uri, clean_domain);
    const Json response = request_at(client, "textDocument/definition", clean_domain, "light();", 0, 1);
    CHECK(response["result"]["uri"] == uri);
    CHECK(response["result"]["range"]["start"] == position_of(clean_domain, "light() by"));
    CHECK(response["result"]["range"]["end"] == position_of(clean_domain, "light() by", 0, 5));
    const Json parameter = request_at(client, "textDocument/definition", clean_domain, "== p;", 0, 3);
    CHECK(parameter["result"]["range"]["start"] == position_of(clean_domain, "p: place"));
    CHECK(request_at(client, "textDocument/definition", clean_domain, "init {", 0, 0)["result"].is_null());
    shut_down(client);
}

TEST_CASE("references finds every use, with the declaration on request") {
    LspClient client;
    client.initialize();
    client.open(uri, clean_domain);
    // `light` is declared once and used twice.
    const Json without = request_at(client, "textDocument/references", clean_domain, "light();", 0, 0,
                                    {{"context", {{"includeDeclaration", false}}}})["result"];
    REQUIRE(without.size() == 2);
    CHECK(without[0]["range"]["start"] == position_of(clean_domain, "light();", 0));
    CHECK(without[1]["range"]["start"] == position_of(clean_domain, "light();", 1));
    const Json with = request_at(client, "textDocument/references", clean_domain, "light() by", 0, 2,
                                 {{"context", {{"includeDeclaration", true}}}})["result"];
    REQUIRE(with.size() == 3);
    CHECK(with[0]["range"]["start"] == position_of(clean_domain, "light() by"));
    shut_down(client);
}

TEST_CASE("completion offers what fits the position") {
    SECTION("declaration keywords at the top level") {
        const auto names = complete_after("\n");
        CHECK(names.count("action"));
        CHECK(names.count("problem"));
        CHECK_FALSE(names.count("robot"));
    }
    SECTION("agents after `by`") {
        CHECK(complete_after("action wave() by ") == std::set<std::string>{"robot", "human"});
        CHECK(complete_after("task t() by robot, h") == std::set<std::string>{"robot", "human"});
    }
    SECTION("action clauses at the start of a statement in an action") {
        CHECK(complete_after("action wave() by robot {\n  ") == std::set<std::string>{"pre", "done", "effect", "cost"});
    }
    SECTION("constants, attributes, parameters and self in an expression") {
        const auto names = complete_after("action wave(q: place) by robot {\n  pre at(self) == ");
        for (const char* name : {"kitchen_area", "hall", "robot", "on", "off", "at", "stove", "q", "self", "not"}) {
            INFO(name);
            CHECK(names.count(name));
        }
        CHECK_FALSE(names.count("p"));  // another action's parameter
        CHECK_FALSE(names.count("move"));
        CHECK_FALSE(names.count("pre"));
    }
    SECTION("the agent's tasks and actions in an agenda") {
        const std::string problem = "problem other {\n  agenda human { ";
        CHECK(complete_after(problem) == std::set<std::string>{"move", "wander"});
        CHECK(complete_after("problem other {\n  agenda robot { ") == std::set<std::string>{"move", "light", "cook"});
    }
    SECTION("the task's agent's tasks and actions in a method body") {
        CHECK(complete_after("task idle_about() by human {\n  method m { ") == std::set<std::string>{"move", "wander"});
    }
    SECTION("types after a parameter's colon; observability after the type") {
        const auto types = complete_after("action wave(q: ");
        for (const char* name : {"place", "agent", "fire"}) CHECK(types.count(name));
        CHECK_FALSE(types.count("hall"));
        CHECK(complete_after("attribute lit : bool observable ") == std::set<std::string>{"at", "position"});
    }
    SECTION("the kinds of a top-level cost, then the agents") {
        CHECK(complete_after("cost ") == std::set<std::string>{"wait", "idle", "delay"});
        CHECK(complete_after("cost delay(") == std::set<std::string>{"robot", "human"});
    }
    SECTION("problem clauses, and attributes in init") {
        CHECK(complete_after("problem p2 {\n  ") == std::set<std::string>{"init", "belief", "agenda", "first", "goal"});
        CHECK(complete_after("problem p2 {\n  init { ") == std::set<std::string>{"at", "stove"});
    }
    SECTION("nothing inside a comment or where a new name is written") {
        CHECK(complete_after("// by ").empty());
        CHECK(complete_after("action ").empty());
    }
}

TEST_CASE("requests before initialize are refused, then the server works") {
    LspClient client;
    const Json early = client.request("textDocument/hover", text_position(uri, 0, 0));
    CHECK(early["error"]["code"] == -32002);
    client.initialize();
    CHECK(client.request("initialize")["error"]["code"] == -32602);  // only once
    shut_down(client);
}

TEST_CASE("malformed messages get JSON-RPC errors and the server keeps answering") {
    LspClient client;
    client.initialize();
    auto expect_error = [&](const std::string& raw, int code) {
        client.send_raw(raw);
        const auto reply = client.next_message();
        REQUIRE(reply);
        CHECK((*reply)["error"]["code"] == code);
        CHECK((*reply)["jsonrpc"] == "2.0");
    };
    auto framed = [](const std::string& body) {
        return "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body;
    };
    SECTION("a header that is not a header") { expect_error("this is not a header\r\n\r\n{}", -32700); }
    SECTION("a header block without Content-Length") { expect_error("Content-Type: x\r\n\r\n{}", -32700); }
    SECTION("a Content-Length that is not a number") { expect_error("Content-Length: lots\r\n\r\n{}", -32700); }
    SECTION("an absurd Content-Length") { expect_error("Content-Length: 99999999999999\r\n\r\n{}", -32700); }
    SECTION("a body that is not JSON") { expect_error(framed("{\"jsonrpc\": \"2.0\", \"id\": 5,"), -32700); }
    SECTION("JSON that is not a request") {
        expect_error(framed("[1, 2, 3]"), -32600);
        expect_error(framed("\"hello\""), -32600);
        expect_error(framed(R"({"jsonrpc":"2.0","id":{"x":1},"method":"shutdown"})"), -32600);
        expect_error(framed(R"({"jsonrpc":"2.0","id":7,"method":42})"), -32600);
    }
    SECTION("a request without a method") {
        client.send_raw(framed(R"({"jsonrpc":"2.0","id":8})"));
        const auto reply = client.next_message();
        REQUIRE(reply);
        CHECK((*reply)["error"]["code"] == -32600);
        CHECK((*reply)["id"] == 8);
    }
    SECTION("an unknown method") {
        const Json reply = client.request("textDocument/rename", text_position(uri, 0, 0));
        CHECK(reply["error"]["code"] == -32601);
    }
    SECTION("invalid params") {
        client.open(uri, clean_domain);
        CHECK(client.request("textDocument/hover", {{"textDocument", {{"uri", uri}}}})["error"]["code"] == -32602);
        CHECK(client.request("textDocument/hover", {{"textDocument", 3}})["error"]["code"] == -32602);
        CHECK(client.request("textDocument/completion", text_position(uri, -1, 2))["error"]["code"] == -32602);
        CHECK(client.request("textDocument/definition", Json::array({1, 2}))["error"]["code"] == -32602);
        // A notification with bad params cannot be answered; the server logs it instead.
        client.notify("textDocument/didOpen", {{"textDocument", {{"uri", 12}}}});
        const auto logged = client.wait_notification("window/logMessage");
        REQUIRE(logged);
        CHECK((*logged)["params"]["message"].get<std::string>().find("invalid params") != std::string::npos);
    }
    SECTION("params that are neither structured nor null") {
        client.send_raw(framed(R"({"jsonrpc":"2.0","id":9,"method":"textDocument/hover","params":"x"})"));
        const auto reply = client.next_message();
        REQUIRE(reply);
        CHECK((*reply)["error"]["code"] == -32602);
        CHECK((*reply)["id"] == 9);
    }
    SECTION("deeply nested JSON") {
        expect_error(framed(std::string(100000, '[')), -32700);
        // Well-formed and deep, inside the params of a request the server handles.
        const std::string deep = std::string(200000, '[') + std::string(200000, ']');
        client.send_raw(framed(R"({"jsonrpc":"2.0","id":11,"method":"textDocument/hover","params":{"deep":)" + deep +
                               R"(,"textDocument":{"uri":"file:///none"},"position":{"line":0,"character":0}}})"));
        const auto reply = client.next_message();
        REQUIRE(reply);
        CHECK((*reply)["id"] == 11);
        CHECK((*reply)["result"].is_null());
    }
    SECTION("positions past the end are clamped") {
        client.open(uri, clean_domain);
        CHECK(client.request("textDocument/hover", text_position(uri, 100000, 100000))["result"].is_null());
        CHECK(client.request("textDocument/completion", text_position(uri, 3, 100000))["result"]["items"].is_array());
    }
    // Whatever came before, the server still works and shuts down cleanly.
    CHECK(client.request("textDocument/documentSymbol", {{"textDocument", {{"uri", "file:///none"}}}})["result"] ==
          Json::array());
    shut_down(client);
}

TEST_CASE("random bytes never crash or hang the server") {
    std::mt19937 random(20261212);
    for (int round = 0; round < 20; ++round) {
        LspClient client;
        client.initialize();
        std::string garbage;
        const std::size_t length = 1 + random() % 4000;
        for (std::size_t i = 0; i < length; ++i) garbage.push_back(static_cast<char>(random() % 256));
        // Sometimes garbage behind a plausible header, sometimes raw.
        if (round % 2 == 0) garbage = "Content-Length: " + std::to_string(garbage.size()) + "\r\n\r\n" + garbage;
        client.send_raw(garbage);
        client.send_raw("\r\n\r\n");
        // A valid request after the garbage is still answered (resynchronised on its header).
        const Json reply = client.request("shutdown");
        CHECK(reply.contains("result"));
        client.notify("exit");
        const auto status = client.process().wait(std::chrono::seconds(10));
        REQUIRE(status);
        CHECK(*status == 0);
    }
}

TEST_CASE("shutdown then exit gives status 0, exit alone 1, and the end of input ends the server") {
    SECTION("shutdown with null params, as eglot sends it") {
        LspClient client;
        client.initialize();
        client.send({{"jsonrpc", "2.0"}, {"id", 99}, {"method", "shutdown"}, {"params", nullptr}});
        const auto reply = client.next_message();
        REQUIRE(reply);
        CHECK((*reply)["id"] == 99);
        CHECK((*reply)["result"].is_null());
        CHECK_FALSE(reply->contains("error"));
        client.send({{"jsonrpc", "2.0"}, {"method", "exit"}, {"params", nullptr}});
        CHECK(client.process().wait(std::chrono::seconds(10)) == 0);
    }
    SECTION("shutdown, then requests are refused, then exit") {
        LspClient client;
        client.initialize();
        CHECK(client.request("shutdown")["result"].is_null());
        CHECK(client.request("textDocument/hover", text_position(uri, 0, 0))["error"]["code"] == -32600);
        client.notify("exit");
        CHECK(client.process().wait(std::chrono::seconds(10)) == 0);
    }
    SECTION("exit without shutdown") {
        LspClient client;
        client.initialize();
        client.notify("exit");
        CHECK(client.process().wait(std::chrono::seconds(10)) == 1);
    }
    SECTION("end of input without shutdown") {
        LspClient client;
        client.initialize();
        client.process().close_stdin();
        CHECK(client.process().wait(std::chrono::seconds(10)) == 1);
    }
    SECTION("end of input in the middle of a message") {
        LspClient client;
        client.send_raw("Content-Length: 100\r\n\r\n{\"jsonrpc\"");
        client.process().close_stdin();
        CHECK(client.process().wait(std::chrono::seconds(10)) == 1);
    }
}

TEST_CASE("the modelling clauses: completion, hover and the outline know goal, refutable, weight and cost EXPR") {
    SECTION("completion") {
        CHECK(complete_after("problem q {\n  ").count("goal"));
        CHECK(complete_after("attribute seen : bool observable position ").count("refutable"));
        CHECK(complete_after("attribute spot : place observable at hall ").count("refutable"));
        const auto after_method = complete_after("task pick() by human {\n  method m ");
        CHECK(after_method.count("weight"));
        CHECK(after_method.count("when"));
        CHECK(complete_after("task pick() by human {\n  method m weight 2 ").count("when"));
    }
    SECTION("hover and outline") {
        const std::string text = R"(domain d;
place kitchen, room;
agent robot controllable;
agent human uncontrollable;
attribute at(a: agent) : place observable position refutable;
attribute n : int observable at kitchen = 0;
action step() by human { cost 1 + n; }
task t() by human {
  method heavy weight 3 { step(); }
  method light { step(); }
}
problem p {
  init { at(robot) = kitchen; at(human) = kitchen; }
  agenda human { t(); }
  goal n == 0;
}
)";
        LspClient client;
        client.initialize();
        CHECK(client.open(uri, text)["diagnostics"].empty());
        const auto hover_value = [&](const std::string& needle, std::size_t shift) {
            const Json hover = request_at(client, "textDocument/hover", text, needle, 0, shift);
            return hover["result"].is_null() ? std::string() : hover["result"]["contents"]["value"].get<std::string>();
        };
        CHECK(hover_value("at(a: agent)", 0).find("observable position refutable") != std::string::npos);
        CHECK(hover_value("step() by", 0).find("cost 1 + n") != std::string::npos);
        CHECK(hover_value("heavy", 0).find("method heavy weight 3") != std::string::npos);
        CHECK(hover_value("goal n", 1).find("GOAL") != std::string::npos);
        CHECK(hover_value("weight 3", 1).find("weighted mean") != std::string::npos);
        CHECK(hover_value("refutable;", 1).find("learns its true value") != std::string::npos);
        CHECK(hover_value("cost 1", 1).find("evaluated in the actor's own state") != std::string::npos);
        const Json symbols = client.request("textDocument/documentSymbol", {{"textDocument", {{"uri", uri}}}})["result"];
        const Json* problem = find_symbol(symbols, "p");
        REQUIRE(problem);
        CHECK((*problem)["detail"] == "problem p, goal n == 0");
        const Json* heavy = find_symbol(symbols, "heavy");
        REQUIRE(heavy);
        CHECK((*heavy)["detail"] == "method heavy weight 3 of task t");
        shut_down(client);
    }
}
