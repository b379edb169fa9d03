// The diagnostic-code registry (common/diagnostic_codes.hpp) and docs/diagnostics.md describe
// the same codes: every registered code has a section whose heading carries the registry's title,
// in the registry's order, and every section is a registered code (codes are stable: none
// silently added or dropped). Codes the sources still spell as literals must be registered too.
#include <catch2/catch.hpp>

#include "common/diagnostic_codes.hpp"
#include "support/source_files.hpp"

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

using hatp_test::is_diagnostic_code;
using hatp_test::read_text;

// Codes written as string literals ("E0201") in a text.
std::set<std::string> literal_codes(const std::string& text) {
    std::set<std::string> codes;
    for (std::size_t at = text.find('"'); at != std::string::npos; at = text.find('"', at + 1)) {
        if (at + 6 < text.size() && text[at + 6] == '"' && is_diagnostic_code(std::string_view(text).substr(at + 1, 5)))
            codes.insert(text.substr(at + 1, 5));
    }
    return codes;
}

} // namespace

TEST_CASE("the registry and docs/diagnostics.md list the same codes, titles and order", "[semantics][docs]") {
    const auto docs = hatp_test::documented_codes();
    REQUIRE(docs.size() > 40);
    std::size_t k = 0;
    for (const auto& entry : hatp::diag::registry) {
        INFO("registry entry " << entry.code << " (" << entry.name << ")");
        REQUIRE(k < docs.size());
        CHECK(docs[k].code == entry.code);
        CHECK(docs[k].title == entry.title);
        ++k;
    }
    for (; k < docs.size(); ++k) {
        INFO("documented but not registered: " << docs[k].code);
        CHECK(false);
    }
}

TEST_CASE("registry entries are well formed and unique", "[semantics][docs]") {
    std::set<std::string_view> codes, names;
    for (const auto& entry : hatp::diag::registry) {
        INFO(entry.code);
        CHECK(is_diagnostic_code(entry.code));
        CHECK(codes.insert(entry.code).second);
        CHECK(names.insert(entry.name).second);
        // the stage follows from the code's group (docs/diagnostics.md's table)
        using S = hatp::diag::Stage;
        const S expected =
            entry.code[0] == 'W' ? S::warnings
                                 : std::array{S::syntax, S::syntax,   S::names, S::types,
                                              S::agents, S::problems, S::limits}[static_cast<std::size_t>(
                                       entry.code[2] - '0')];
        CHECK(entry.stage == expected);
        CHECK(hatp::diag::find_code(entry.code) == &entry);
    }
    CHECK(hatp::diag::find_code("E9999") == nullptr);
    CHECK(hatp::diag::code::unknown_name.text() == "E0201");
    CHECK(hatp::diag::Code("E0201") == hatp::diag::code::unknown_name);
}

TEST_CASE("every code the sources spell as a literal is registered", "[semantics][docs]") {
    std::set<std::string> in_sources;
    for (const char* dir : {"/src", "/grammar", "/cli"}) {
        for (const auto& entry : std::filesystem::recursive_directory_iterator(std::string(HATP_SOURCE_DIR) + dir)) {
            if (!entry.is_regular_file() || entry.path().filename() == "diagnostic_codes.hpp") continue;
            auto codes = literal_codes(read_text(entry.path()));
            in_sources.insert(codes.begin(), codes.end());
        }
    }
    for (const auto& code : in_sources) {
        INFO("spelt in the sources but not registered: " << code);
        CHECK(hatp::diag::find_code(code) != nullptr);
    }
}
