// The REPL end to end: scripted sessions (tests/repl/*.in against *.out), the exit statuses
// around a session, and the interactive mode on a real pseudo-terminal.
//
// A session file `NAME.in` is sent line by line to `hatp repl` on stdin; its stdout must equal
// `NAME.out`. Its first line names the command line: `# args: FILE [--problem NAME]`. Lines
// `#! copy SRC DST` are done by the test, not sent: it waits for the answers to the lines before
// (until the output is quiet), then copies SRC to DST — that is how a session edits its file
// before `reload`. `$TMP` in arguments and paths is a fresh directory, and appears as `$TMP` in
// the expected output. Set HATP_UPDATE_GOLDEN=1 to rewrite the .out files from the actual output.
#include "repl_process.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>

using repl_test::ReplProcess;
using repl_test::TempDir;

namespace {

namespace fs = std::filesystem;

const fs::path source_dir = HATP_SOURCE_DIR;

std::string read_text(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

std::string replace_all(std::string text, const std::string& from, const std::string& to) {
    for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
        text.replace(at, from.size(), to);
    return text;
}

std::vector<std::string> split_words(const std::string& text) {
    std::istringstream in(text);
    std::vector<std::string> out;
    for (std::string word; in >> word;) out.push_back(word);
    return out;
}

struct Session {
    std::vector<std::string> args;
    std::vector<std::string> lines;  // commands and `#!` directives, in order
};

Session read_session(const fs::path& path, const std::string& tmp) {
    Session session;
    std::istringstream in(read_text(path));
    std::string line;
    std::getline(in, line);
    REQUIRE(line.rfind("# args:", 0) == 0);
    session.args = split_words(replace_all(line.substr(7), "$TMP", tmp));
    while (std::getline(in, line)) session.lines.push_back(line);
    return session;
}

void apply_directive(const std::string& line, const std::string& tmp) {
    const auto words = split_words(replace_all(line.substr(2), "$TMP", tmp));
    REQUIRE(words.size() == 3);
    REQUIRE(words[0] == "copy");
    fs::copy_file(source_dir / words[1], words[2], fs::copy_options::overwrite_existing);
}

} // namespace

TEST_CASE("scripted sessions give their expected output") {
    std::vector<fs::path> inputs;
    for (const auto& entry : fs::directory_iterator(source_dir / "tests/repl"))
        if (entry.path().extension() == ".in") inputs.push_back(entry.path());
    std::sort(inputs.begin(), inputs.end());
    REQUIRE(inputs.size() >= 5);
    for (const fs::path& input : inputs) {
        DYNAMIC_SECTION(input.filename().string()) {
            TempDir tmp;
            const std::string tmp_text = tmp.path.string();
            const Session session = read_session(input, tmp_text);
            std::size_t next = 0;
            // Directives before the first command prepare the files the session starts with.
            for (; next < session.lines.size() && session.lines[next].rfind("#!", 0) == 0; ++next)
                apply_directive(session.lines[next], tmp_text);
            ReplProcess repl(session.args, false);
            for (; next < session.lines.size(); ++next) {
                const std::string& line = session.lines[next];
                if (line.rfind("#!", 0) == 0) {
                    repl.wait_quiet(0);
                    apply_directive(line, tmp_text);
                } else {
                    repl.send(line + "\n");
                }
            }
            const int status = repl.finish();
            const std::string actual = replace_all(repl.out(), tmp_text, "$TMP");
            fs::path expected_path = input;
            expected_path.replace_extension(".out");
            if (std::getenv("HATP_UPDATE_GOLDEN")) std::ofstream(expected_path, std::ios::binary) << actual;
            INFO("stderr: " << repl.err());
            CHECK(status == 0);
            CHECK(actual == read_text(expected_path));
        }
    }
}

TEST_CASE("the session's file and problem are checked before it starts") {
    SECTION("an unknown problem: status 2, the choices named") {
        ReplProcess repl({"repl", "examples/cooking.hatp", "--problem", "nope"}, false);
        CHECK(repl.finish() == 2);
        CHECK(repl.err().find("scenario_b") != std::string::npos);
        CHECK(repl.out().empty());
    }
    SECTION("a file without problems: status 2 and the message `plan` gives") {
        ReplProcess repl({"repl", "tests/repl/noproblem.hatp"}, false);
        CHECK(repl.finish() == 2);
        CHECK(repl.err() == "hatp: `tests/repl/noproblem.hatp` declares no problem\n");
        CHECK(repl.out().empty());
        ReplProcess plan({"plan", "tests/repl/noproblem.hatp"}, false);  // the same words from `plan`
        CHECK(plan.finish() == 2);
        CHECK(plan.err() == repl.err());
    }
    SECTION("`set` names an invalid value even at the end of a branch") {
        ReplProcess repl({"repl", "examples/cooking.hatp", "--problem", "scenario_b"}, false);
        repl.send("run\nset stove = banana\n");
        CHECK(repl.finish() == 0);
        CHECK(repl.out().find("banana") != std::string::npos);
        CHECK(repl.out().find("the branch has ended here") == std::string::npos);
    }
    SECTION("a file with errors: status 1, its diagnostics on stderr") {
        TempDir tmp;
        const fs::path file = tmp.path / "broken.hatp";
        std::ofstream(file) << "domain broken;\nplace here\n";
        ReplProcess repl({"repl", file.string()}, false);
        CHECK(repl.finish() == 1);
        CHECK(repl.err().find("error") != std::string::npos);
    }
    SECTION("an unreadable file: status 2") {
        ReplProcess repl({"repl", "tests/repl/no-such-file.hatp"}, false);
        CHECK(repl.finish() == 2);
    }
}

TEST_CASE("on a terminal: prompt, history recall, tab completion, persistent history") {
    if (!repl_test::pseudo_terminals_available()) {
        WARN("no pseudo-terminal on this machine: skipped");
        return;
    }
    TempDir home;
    // A history left by an earlier session is offered again.
    std::ofstream(home.path / ".hatp_history") << "_HiStOrY_V2_\nproblems\n";
    ReplProcess repl({"repl", "examples/cooking.hatp", "--problem", "scenario_b"}, true,
                     {{"HOME", home.path.string()}, {"TERM", "xterm"}});
    REQUIRE(repl.wait_for("[0 human]> "));

    // A command, then the same again with the up arrow.
    std::size_t mark = repl.out().size();
    repl.send("diff\r");
    REQUIRE(repl.wait_for("[0 human]> ", mark));
    CHECK(repl.out().find("no divergences", mark) != std::string::npos);
    mark = repl.out().size();
    repl.send("\x1b[A\r");
    REQUIRE(repl.wait_for("[0 human]> ", mark));
    CHECK(repl.out().find("no divergences", mark) != std::string::npos);

    // Two steps back in the history: the earlier session's `problems`.
    mark = repl.out().size();
    repl.send("\x1b[A\x1b[A\r");
    REQUIRE(repl.wait_for("[0 human]> ", mark));
    CHECK(repl.out().find("* scenario_b", mark) != std::string::npos);

    // Completion of a command, an attribute instance and a value.
    mark = repl.out().size();
    repl.send("ste\t\r");
    REQUIRE(repl.wait_for("[1 robot]> ", mark));
    CHECK(repl.out().find("H:move(room)", mark) != std::string::npos);
    mark = repl.out().size();
    repl.send("set belief salt_\t= tr\t\r");
    REQUIRE(repl.wait_for("[1 robot]> ", mark));
    CHECK(repl.out().find("salt_in_pot = true in the human's belief", mark) != std::string::npos);
    mark = repl.out().size();
    repl.send("problem scenario_c\t\r");
    REQUIRE(repl.wait_for("[0 human]> ", mark));
    CHECK(repl.out().find("problem scenario_c, step 0", mark) != std::string::npos);

    repl.send("quit\r");
    CHECK(repl.finish() == 0);
    const std::string history = read_text(home.path / ".hatp_history");
    CHECK(history.find("diff") != std::string::npos);
    CHECK(history.find("quit") != std::string::npos);
}

#ifdef HATP_NOT_LIBEDIT_DIR
TEST_CASE("on a terminal where libedit cannot be loaded: the prompt over plain lines") {
    // The program does not link libedit; the REPL loads it on a terminal. Here the library it
    // finds by libedit's name is not libedit (tests/repl/not_libedit), so the session reads plain
    // lines, as a build without libedit does: same greeting and prompt, no history.
    if (!repl_test::pseudo_terminals_available()) {
        WARN("no pseudo-terminal on this machine: skipped");
        return;
    }
    TempDir home;
    ReplProcess repl({"repl", "examples/cooking.hatp", "--problem", "scenario_b"}, true,
                     {{"HOME", home.path.string()}, {"TERM", "xterm"}, {"LD_LIBRARY_PATH", HATP_NOT_LIBEDIT_DIR}});
    REQUIRE(repl.wait_for("[0 human]> "));
    CHECK(repl.out().find("Type `help` for the commands.") != std::string::npos);

    std::size_t mark = repl.out().size();
    repl.send("diff\r");
    REQUIRE(repl.wait_for("[0 human]> ", mark));
    CHECK(repl.out().find("no divergences", mark) != std::string::npos);
    // The up arrow is no history recall here: the session gets the escape sequence as a line.
    mark = repl.out().size();
    repl.send("\x1b[A\r");
    REQUIRE(repl.wait_for("[0 human]> ", mark));
    CHECK(repl.out().find("no divergences", mark) == std::string::npos);
    CHECK(repl.out().find("error:", mark) != std::string::npos);

    repl.send("quit\r");
    CHECK(repl.finish() == 0);
    CHECK_FALSE(std::filesystem::exists(home.path / ".hatp_history"));
}
#endif
