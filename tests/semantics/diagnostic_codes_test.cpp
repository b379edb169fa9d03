// Every diagnostic code the sources can emit is documented in docs/diagnostics.md, and every
// documented code is emitted somewhere (codes are stable: none silently added or dropped).
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

namespace {

std::string read(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::set<std::string> codes_in(const std::string& text, const std::regex& pattern) {
    std::set<std::string> codes;
    for (std::sregex_iterator it(text.begin(), text.end(), pattern), end; it != end; ++it) codes.insert((*it)[1].str());
    return codes;
}

} // namespace

TEST_CASE("every emitted diagnostic code is documented, and only those", "[semantics][docs]") {
    const std::regex emitted(R"re("((?:E0[1-5]|W0)[0-9]{2})")re");
    std::set<std::string> in_sources;
    for (const char* dir : {"/src", "/grammar"}) {
        for (const auto& entry : std::filesystem::recursive_directory_iterator(std::string(HATP_SOURCE_DIR) + dir)) {
            if (!entry.is_regular_file()) continue;
            auto codes = codes_in(read(entry.path()), emitted);
            in_sources.insert(codes.begin(), codes.end());
        }
    }
    const std::regex documented(R"(### ((?:E0[1-5]|W0)[0-9]{2}) )");
    auto in_docs = codes_in(read(HATP_SOURCE_DIR "/docs/diagnostics.md"), documented);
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
