// Every diagnostic code the sources can emit is documented in docs/diagnostics.md, and every
// documented code is emitted somewhere (codes are stable: none silently added or dropped).
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <algorithm>
#include <set>
#include <sstream>

namespace {

std::string read(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// Codes written as `PREFIX` + `E0ddd`/`W0ddd` + `SUFFIX` (a string literal `"E0201"`, a heading
// `### E0201 `). A hand-written scan: GCC 12 warns falsely inside std::regex under ASan.
std::set<std::string> codes_in(const std::string& text, const std::string& prefix, char suffix) {
    std::set<std::string> codes;
    for (std::size_t at = text.find(prefix); at != std::string::npos; at = text.find(prefix, at + 1)) {
        std::size_t start = at + prefix.size();
        if (start + 6 > text.size()) break;
        std::string code = text.substr(start, 5);
        bool shaped = (code[0] == 'E' || code[0] == 'W') && code[1] == '0' &&
                      std::all_of(code.begin() + 1, code.end(), [](char c) { return c >= '0' && c <= '9'; });
        if (code[0] == 'E' && (code[2] < '1' || code[2] > '6')) shaped = false;  // E01xx–E06xx
        if (shaped && text[start + 5] == suffix) codes.insert(code);
    }
    return codes;
}

} // namespace

TEST_CASE("every emitted diagnostic code is documented, and only those", "[semantics][docs]") {
    std::set<std::string> in_sources;
    for (const char* dir : {"/src", "/grammar"}) {
        for (const auto& entry : std::filesystem::recursive_directory_iterator(std::string(HATP_SOURCE_DIR) + dir)) {
            if (!entry.is_regular_file()) continue;
            auto codes = codes_in(read(entry.path()), "\"", '"');
            in_sources.insert(codes.begin(), codes.end());
        }
    }
    auto in_docs = codes_in(read(HATP_SOURCE_DIR "/docs/diagnostics.md"), "### ", ' ');
    REQUIRE(in_sources.size() > 40);
    for (const auto& code : in_sources) {
        INFO("emitted but not documented: " << code);
        CHECK(in_docs.count(code) == 1);
    }
    for (const auto& code : in_docs) {
        INFO("documented but never emitted: " << code);
        CHECK(in_sources.count(code) == 1);
    }
}
