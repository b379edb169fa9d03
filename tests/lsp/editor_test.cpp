// Real editors against the editor support: Neovim's built-in LSP client talking to `hatp lsp`,
// Vim loading editors/vim (filetype, syntax groups, `:make` into quickfix), Emacs loading
// editors/emacs/hatp-mode.el and connecting eglot, and the VS Code TextMate grammar checked by
// vscode-tmgrammar-test on the annotated files in editors/vscode/test. A test whose editor or
// tool is not installed says so and passes (Catch2 2 has no "skipped" state); scripts/setup.sh
// installs neovim, so CI runs the Neovim test at least.
#include "lsp_client.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

using hatp_test::CommandResult;
using hatp_test::Json;
using hatp_test::on_path;
using hatp_test::run_command;

namespace fs = std::filesystem;

namespace {

// A fresh directory, removed with its content at the end of the test.
struct ScratchDirectory {
    fs::path path;
    ScratchDirectory() {
        std::random_device seed;
        path = fs::temp_directory_path() / ("hatp-editor-test-" + std::to_string(seed()));
        fs::create_directories(path);
    }
    ~ScratchDirectory() {
        std::error_code ignored;
        fs::remove_all(path, ignored);
    }
    std::string write(const std::string& name, const std::string& content) const {
        std::ofstream(path / name, std::ios::binary) << content;
        return (path / name).string();
    }
};

Json read_json(const fs::path& file) {
    std::ifstream in(file);
    std::stringstream content;
    content << in.rdbuf();
    return Json::parse(content.str(), nullptr, false);
}

// A domain with one error, after non-ASCII text on the same line, and a documented attribute.
const std::string domain_with_error = R"(domain editors;
place kitchen, hall;
agent robot controllable;
agent human uncontrollable;
/// Where each agent is.
attribute at(a: agent) : place observable position;
action go(p: place) by robot { pre at(self) != p /* → é 😀 */ and nowhere; effect at(self) = p; }
problem start { init { at(robot) = hall; at(human) = hall; } agenda robot { go(kitchen); } }
)";

// Whether Neovim is there to test with (a test without it says so and passes).
bool neovim_installed() {
    if (on_path("nvim")) return true;
    WARN("skipped: nvim is not installed (apt-get install neovim)");
    return false;
}

// Opens `file` in headless Neovim, whose built-in LSP client talks to `hatp lsp`, and runs
// tests/lsp/nvim_diagnostics.lua there; `request` (`HATP_NVIM_HOVER=line:column`,
// `HATP_NVIM_ACTION=line:column`) says what the script asks at which position besides the
// diagnostics. Returns what the script wrote.
Json run_neovim(const ScratchDirectory& scratch, const std::string& file, const std::string& request) {
    const fs::path out = scratch.path / "nvim.json";
    const CommandResult run = run_command(
        {"env", "HATP_LSP_PROGRAM=" HATP_BINARY, "HATP_NVIM_FILE=" + file, "HATP_NVIM_OUT=" + out.string(), request,
         "nvim", "--headless", "--clean", "-u", "NONE", "-i", "NONE", "-c",
         "luafile " HATP_SOURCE_DIR "/tests/lsp/nvim_diagnostics.lua"},
        scratch.path.string(), std::chrono::seconds(60));
    INFO(run.output);
    REQUIRE_FALSE(run.timed_out);
    Json result = read_json(out);
    REQUIRE(result.is_object());
    return result;
}

} // namespace

TEST_CASE("Neovim's built-in LSP client receives the diagnostics of hatp lsp") {
    if (!neovim_installed()) return;
    ScratchDirectory scratch;
    const std::string file = scratch.write("editors.hatp", domain_with_error);
    // Hover and complete on the `at` of `at(self)` in the action (line 6, 0-based).
    const std::string line = "action go(p: place) by robot { pre at(self)";
    const Json result = run_neovim(scratch, file, "HATP_NVIM_HOVER=6:" + std::to_string(line.find("at(self)")));
    INFO(result.dump(2));
    CHECK(result["errors"].empty());
    CHECK(result["started"] == true);
    REQUIRE(result["received"] == true);
    REQUIRE(result["diagnostics"].size() == 1);
    const Json& d = result["diagnostics"][0];
    CHECK(d["code"] == "E0201");
    CHECK(d["severity"] == 1);  // vim.diagnostic.severity.ERROR
    CHECK(d["source"] == "hatp");
    CHECK(d["message"] == "unknown name `nowhere`");
    CHECK(d["lnum"] == 6);
    // Neovim turns the server's UTF-16 column back into a byte column: it lands on `nowhere`
    // only if the server counted the non-ASCII characters before it correctly.
    const std::string error_line = "action go(p: place) by robot { pre at(self) != p /* → é 😀 */ and nowhere;";
    CHECK(d["col"] == error_line.find("nowhere"));
    CHECK(d["end_col"] == error_line.find("nowhere") + 7);
    CHECK(result["hover"].get<std::string>().find("attribute at(a: agent) : place observable position") !=
          std::string::npos);
    CHECK(result["hover"].get<std::string>().find("Where each agent is.") != std::string::npos);
    const Json& completion = result["completion"];
    CHECK(std::find(completion.begin(), completion.end(), Json("kitchen")) != completion.end());
    CHECK(result["stopped"] == true);
}

TEST_CASE("Neovim applies the quick fixes of hatp lsp (code actions from help notes)") {
    if (!neovim_installed()) return;
    struct Case {
        std::string line;       // line 6 of the file, with one mistake
        std::string at;         // where the cursor is (the start of this text on the line)
        std::string title;      // the first action's title
        std::string fixed;      // the line after Neovim applied its edit
    };
    const std::string before = "action go(p: place) by robot { pre at(self) != p /* \xE2\x86\x92 \xC3\xA9 */ and ";
    const Case cases[] = {
        {before + "at(self) != kitchn; effect at(self) = p; }", "kitchn", "did you mean `kitchen`?",
         before + "at(self) != kitchen; effect at(self) = p; }"},
        {before + "at(self) != kitchen && true; effect at(self) = p; }", "&&", "write `and` for a conjunction",
         before + "at(self) != kitchen and true; effect at(self) = p; }"},
        {"action go(p: place) by robot { pre at(self) = p; effect at(self) = p; }", "= p", "write `==` to compare",
         "action go(p: place) by robot { pre at(self) == p; effect at(self) = p; }"},
        // A misspelt keyword (a syntax error) and a misplaced word: the parser's help notes.
        {"actoin go(p: place) by robot { pre at(self) == p; effect at(self) = p; }", "actoin",
         "did you mean `action`?", "action go(p: place) by robot { pre at(self) == p; effect at(self) = p; }"},
        {"attribute seen : bool inferable refutable = false; action go(p: place) by robot { effect at(self) = p; }",
         "refutable",
         "a belief is refuted by not seeing the value where it should be, so only `observable at EXPR refutable` "
         "and `observable position refutable` exist: remove `refutable`, or make the attribute observable",
         "attribute seen : bool inferable = false; action go(p: place) by robot { effect at(self) = p; }"},
    };
    for (const Case& c : cases) {
        INFO(c.line);
        ScratchDirectory scratch;
        const std::string text = "domain editors;\nplace kitchen, hall;\nagent robot controllable;\n"
                                 "agent human uncontrollable;\n/// Where each agent is.\n"
                                 "attribute at(a: agent) : place observable position;\n" +
                                 c.line + "\nproblem start { init { at(robot) = hall; at(human) = hall; } agenda robot { go(kitchen); } }\n";
        const std::string file = scratch.write("fix.hatp", text);
        // LSP columns are UTF-16 units: the arrow and the accent before the mistake take one each.
        std::size_t column = 0;
        const std::string prefix = c.line.substr(0, c.line.find(c.at));
        for (std::size_t i = 0; i < prefix.size(); ++i)
            if ((static_cast<unsigned char>(prefix[i]) & 0xC0) != 0x80) ++column;
        const Json result = run_neovim(scratch, file, "HATP_NVIM_ACTION=6:" + std::to_string(column));
        INFO(result.dump(2));
        CHECK(result["errors"].empty());
        REQUIRE(result["received"] == true);
        REQUIRE(result["actions"].is_array());
        REQUIRE_FALSE(result["actions"].empty());
        CHECK(result["actions"][0]["title"] == c.title);
        CHECK(result["actions"][0]["kind"] == "quickfix");
        CHECK(result["fixed_line"] == c.fixed);
    }
}

TEST_CASE("Vim: ftdetect, syntax groups, and :make with the gnu format fills the quickfix list") {
    if (!on_path("vim")) {
        WARN("skipped: vim is not installed");
        return;
    }
    ScratchDirectory scratch;
    const std::string text = "domain d;\nplace a, a;\n/// doc\nattribute at(x: agent) : place observable position;\n"
                             "action go(p: place) by robot { effect at(self) = p; cost 2; }\n"
                             "attribute door : place observable at door refutable;\n"
                             "task t() by robot { method quick weight 2 { go(a); } }\n"
                             "problem p { init { at(robot) = a; } agenda robot { t(); }\n  goal at(robot) == a; }\n";
    const std::string file = scratch.write("plain.hatp", text);
    const fs::path out = scratch.path / "vim.json";
    // Probes (1-based line:column) and the syntax group each must have.
    const std::string line4 = "attribute at(x: agent) : place observable position;";
    const std::string line5 = "action go(p: place) by robot { effect at(self) = p; cost 2; }";
    const std::vector<std::pair<std::string, std::string>> probes = {
        {"1:1", "hatpDeclaration"},
        {"1:8", "hatpDeclaredName"},
        {"3:1", "hatpDocComment"},
        {"4:" + std::to_string(line4.find("observable") + 1), "hatpStorageClass"},
        {"4:" + std::to_string(line4.find("position") + 1), "hatpStorageClass"},
        {"5:" + std::to_string(line5.find("go") + 1), "hatpDeclaredName"},
        {"5:" + std::to_string(line5.find("by") + 1), "hatpClause"},
        {"5:" + std::to_string(line5.find("self") + 1), "hatpSelf"},
        {"5:" + std::to_string(line5.find("2") + 1), "hatpNumber"},
        // The contextual words, where the language reads them as keywords.
        {"6:" + std::to_string(std::string("attribute door : place observable at door ").size() + 1), "hatpStorageClass"},
        {"7:" + std::to_string(std::string("task t() by robot { method quick ").size() + 1), "hatpClause"},
        {"9:3", "hatpClause"},
    };
    std::string probe_list;
    for (const auto& probe : probes) probe_list += probe.first + " ";
    const CommandResult run = run_command({"env", "HATP_EDITORS_VIM=" HATP_SOURCE_DIR "/editors/vim",
                                           "HATP_PROGRAM=" HATP_BINARY, "HATP_VIM_FILE=" + file,
                                           "HATP_VIM_PROBES=" + probe_list, "HATP_VIM_OUT=" + out.string(), "vim",
                                           "-Nu", "NONE", "-i", "NONE", "-es", "-S",
                                           HATP_SOURCE_DIR "/tests/lsp/vim_check.vim"},
                                          scratch.path.string(), std::chrono::seconds(60));
    INFO(run.output);
    REQUIRE_FALSE(run.timed_out);
    const Json result = read_json(out);
    REQUIRE(result.is_object());
    INFO(result.dump(2));
    CHECK(result["filetype"] == "hatp");
    CHECK(result["compiler"] == "hatp");
    for (const auto& [probe, group] : probes) {
        INFO(probe);
        CHECK(result["syntax"][probe] == group);
    }

    // The quickfix list holds what `hatp check --format gnu` reports, one valid entry each.
    const CommandResult check = run_command({HATP_BINARY, "check", "--format", "gnu", file});
    std::size_t expected = 0;
    for (char c : check.output) expected += c == '\n';
    const Json& quickfix = result["quickfix"];
    REQUIRE(quickfix.size() == expected);
    bool saw_duplicate = false;
    for (const Json& entry : quickfix) {
        CHECK(entry["valid"] == 1);
        CHECK(entry["file"].get<std::string>().find("plain.hatp") != std::string::npos);
        if (entry["text"].get<std::string>().find("[E0205]") != std::string::npos) {
            saw_duplicate = true;
            CHECK(entry["type"] == "e");
            CHECK(entry["lnum"] == 2);
            CHECK(entry["col"] == 10);
        }
    }
    CHECK(saw_duplicate);
}

TEST_CASE("VS Code: the TextMate grammar passes vscode-tmgrammar-test on the annotated samples") {
    if (!on_path("node") || !on_path("npm")) {
        WARN("skipped: node and npm are not installed");
        return;
    }
    const std::string extension = HATP_SOURCE_DIR "/editors/vscode";
    const std::string tool = extension + "/node_modules/.bin/vscode-tmgrammar-test";
    if (!fs::exists(tool)) {
        // The devDependencies come from the npm registry; without it there is nothing to run.
        const CommandResult install =
            run_command({"npm", "ci", "--no-audit", "--no-fund"}, extension, std::chrono::seconds(300));
        if (install.exit_code != 0 || !fs::exists(tool)) {
            WARN("skipped: `npm ci` in editors/vscode failed (is the npm registry reachable?):\n" + install.output);
            return;
        }
    }
    std::vector<std::string> command = {tool, "-g", "syntaxes/hatp.tmLanguage.json"};
    std::size_t samples = 0;
    for (const auto& entry : fs::directory_iterator(extension + "/test"))
        if (entry.path().string().size() > 10 && entry.path().string().ends_with(".test.hatp")) {
            command.push_back(entry.path().string());
            ++samples;
        }
    REQUIRE(samples >= 2);
    const CommandResult run = run_command(command, extension);
    INFO(run.output);
    CHECK(run.exit_code == 0);
    CHECK(run.output.find("successfuly") != std::string::npos);  // the tool's own spelling
}

TEST_CASE("Emacs: hatp-mode and eglot show the diagnostics of hatp lsp") {
    if (!on_path("emacs")) {
        WARN("skipped: emacs is not installed (apt-get install emacs-nox elpa-eglot)");
        return;
    }
    ScratchDirectory scratch;
    const std::string file = scratch.write("editors.hatp", domain_with_error);
    const fs::path out = scratch.path / "emacs.json";
    // --batch without -Q, so that Debian's site start-up finds the elpa-eglot package.
    const CommandResult run = run_command({"env", "HATP_EDITORS_EMACS=" HATP_SOURCE_DIR "/editors/emacs",
                                           "HATP_PROGRAM=" HATP_BINARY, "HATP_EMACS_FILE=" + file,
                                           "HATP_EMACS_OUT=" + out.string(), "emacs", "--batch", "-l",
                                           HATP_SOURCE_DIR "/tests/lsp/emacs_check.el"},
                                          scratch.path.string(), std::chrono::seconds(90));
    INFO(run.output);
    REQUIRE_FALSE(run.timed_out);
    const Json result = read_json(out);
    REQUIRE(result.is_object());
    INFO(result.dump(2));
    CHECK(result["mode"] == "hatp-mode");
    CHECK(result["action_face"] == "font-lock-keyword-face");
    CHECK(result["name_face"] == "font-lock-function-name-face");
    const std::string errors = result["errors"].dump();
    if (errors.find("Cannot open load file") != std::string::npos && errors.find("eglot") != std::string::npos) {
        WARN("eglot part skipped: eglot is not available (Emacs 29 has it built in; on Debian 12 install elpa-eglot)");
        return;
    }
    CHECK(result["errors"].empty());
    CHECK(result["connected"] == true);
    REQUIRE(result["diagnostics"].size() == 1);
    const Json& d = result["diagnostics"][0];
    CHECK(d["line"] == 7);
    const std::string error_line = "action go(p: place) by robot { pre at(self) != p /* → é 😀 */ and nowhere;";
    // Emacs counts characters (code points) from the line start: → é 😀 are one each.
    const std::string before = error_line.substr(0, error_line.find("nowhere"));
    CHECK(d["column"] == std::count_if(before.begin(), before.end(), [](char c) {
              return (static_cast<unsigned char>(c) & 0xC0) != 0x80;
          }));
    CHECK(d["type"] == "eglot-error");
    CHECK(d["text"].get<std::string>().find("unknown name `nowhere`") != std::string::npos);
    CHECK(result["shut_down"] == true);
}
