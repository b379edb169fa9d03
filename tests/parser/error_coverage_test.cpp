// Every entry of the grammar's error table (grammar/hatp_errors.hpp) is reached by a file of
// tests/diagnostics: an entry is reached when its message starts a diagnostic one of them
// reports. An entry no file reaches is either dead (remove it, with the rule's `must`) or
// untested (add a file, with its messages pinned), so a new entry comes with a file that reaches it.
#include <catch2/catch.hpp>

#include <hatp/hatp.hpp>

#include "support/source_files.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

using hatp_test::read_text;

// rule name → message, from the lines `error_info< RULE > = { code::NAME, "MESSAGE" };`.
std::map<std::string, std::string> error_table() {
    std::map<std::string, std::string> table;
    std::istringstream lines(read_text(HATP_SOURCE_DIR "/grammar/hatp_errors.hpp"));
    std::string line;
    const std::string opening = "error_info< ";
    while (std::getline(lines, line)) {
        const auto at = line.find(opening);
        const auto quote = line.find(", \"");
        if (line.rfind("template<>", 0) != 0 || at == std::string::npos || quote == std::string::npos) continue;
        const auto rule_end = line.find(" >", at);
        const auto message_end = line.rfind("\" }");
        if (rule_end == std::string::npos || message_end == std::string::npos || message_end < quote + 3) continue;
        table[line.substr(at + opening.size(), rule_end - at - opening.size())] =
            line.substr(quote + 3, message_end - quote - 3);
    }
    return table;
}

} // namespace

TEST_CASE("every entry of the grammar's error table is reached by a file in tests/diagnostics",
          "[diagnostics][coverage]") {
    const auto table = error_table();
    REQUIRE(table.size() > 100);
    std::vector<std::string> messages;
    for (const auto& entry : std::filesystem::directory_iterator(HATP_SOURCE_DIR "/tests/diagnostics")) {
        if (entry.path().extension() != ".hatp") continue;
        for (const auto& d : hatp::load_string(read_text(entry.path())).diagnostics) messages.push_back(d.message);
    }
    std::vector<std::string> unreached;
    for (const auto& [rule, message] : table) {
        const bool reached = std::any_of(messages.begin(), messages.end(),
                                         [&](const std::string& m) { return m.rfind(message, 0) == 0; });
        if (!reached) unreached.push_back(rule);
    }
    std::string text;
    for (const auto& u : unreached) text += "  " + u + ": " + table.at(u) + "\n";
    INFO(unreached.size() << " of " << table.size() << " entries are reached by no file:\n" << text);
    CHECK(unreached.empty());
}
