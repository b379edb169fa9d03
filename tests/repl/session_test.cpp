// The REPL's session in-process (the internal library hatp_repl, cli/repl_session.cpp): the
// scripted sessions of tests/repl give the same transcript as through the program, and the
// completions the terminal offers.
#include "repl_session.hpp"

#include <catch2/catch.hpp>

#include <hatp/hatp.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using hatp::cli::repl::Session;

std::string read_text(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// A session on `file` (relative to the source directory), as `hatp repl` would start it from
// the options of a `# args:` line.
struct Started {
    std::shared_ptr<hatp::Domain> domain;
    std::unique_ptr<Session> session;
};

Started start(const std::vector<std::string>& args) {
    REQUIRE(args.size() >= 2);
    REQUIRE(args[0] == "repl");
    std::string problem;
    hatp::PlanOptions options;
    bool rules_2023 = false;
    for (std::size_t i = 2; i < args.size(); ++i) {
        const std::string& option = args[i];
        const std::string value = i + 1 < args.size() ? args[i + 1] : std::string();
        if (option == "--problem")
            problem = value, ++i;
        else if (option == "--semantics")
            rules_2023 = value == "2023", ++i;
        else if (option == "--delay")
            options.delay = true;
        else if (option == "--max-nodes")
            options.max_nodes = std::stoull(value), ++i;
        else
            FAIL("an option this test does not know: " << option);
    }
    if (rules_2023) options.semantics = hatp::Semantics::v2023;
    hatp::LoadResult loaded = hatp::load_file(args[1]);
    REQUIRE(loaded.domain);
    Started started;
    started.domain = loaded.domain;
    started.session = std::make_unique<Session>(args[1], loaded.domain, problem, options);
    return started;
}

std::vector<std::string> words(const std::string& text) {
    std::istringstream in(text);
    std::vector<std::string> out;
    for (std::string word; in >> word;) out.push_back(word);
    return out;
}

bool has(const std::vector<std::string>& list, const std::string& word) {
    return std::find(list.begin(), list.end(), word) != list.end();
}

} // namespace

TEST_CASE("in-process sessions give the transcripts of the scripted sessions") {
    const fs::path dir = fs::path(HATP_SOURCE_DIR) / "tests/repl";
    std::vector<fs::path> inputs;
    for (const auto& entry : fs::directory_iterator(dir))
        if (entry.path().extension() == ".in") inputs.push_back(entry.path());
    std::sort(inputs.begin(), inputs.end());
    std::size_t compared = 0;
    for (const fs::path& input : inputs) {
        std::istringstream lines(read_text(input));
        std::string first;
        std::getline(lines, first);
        REQUIRE(first.rfind("# args:", 0) == 0);
        // Sessions that edit their file in a scratch directory need the program's test.
        if (first.find("$TMP") != std::string::npos) continue;
        DYNAMIC_SECTION(input.filename().string()) {
            Started started = start(words(first.substr(7)));
            std::string transcript;
            for (std::string line; std::getline(lines, line);) {
                const hatp::cli::repl::Response response = started.session->execute(line);
                transcript += response.text;
                if (response.quit) break;
            }
            fs::path expected = input;
            expected.replace_extension(".out");
            CHECK(transcript == read_text(expected));
        }
        ++compared;
    }
    CHECK(compared >= 5);
}

TEST_CASE("the session completes commands, problem names and instances") {
    Started started = start({"repl", "examples/cooking.hatp", "--problem", "scenario_a"});
    const Session& session = *started.session;
    const auto commands = session.completions("", "st");
    CHECK(has(commands, "state"));
    CHECK(has(commands, "step"));
    CHECK_FALSE(has(commands, "help"));
    const auto problems = session.completions("problem ", "scenario_");
    CHECK(has(problems, "scenario_a"));
    CHECK(has(problems, "scenario_c"));
    CHECK_FALSE(has(problems, "base"));
    const auto set = session.completions("set ", "");
    CHECK(has(set, "belief"));
    CHECK(set.size() > 1); // the instances after `belief`
    CHECK(session.completions("frobnicate ", "").empty());
}
