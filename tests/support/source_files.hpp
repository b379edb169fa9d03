// Reading the repository's own files in tests: a whole file as text, and the documented
// diagnostic codes (the `### CODE — title` headings of docs/diagnostics.md), so that every test
// that compares sources or docs with the code reads them the same way.
#pragma once

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

namespace hatp_test {

// The bytes of `path` (empty when it cannot be read).
inline std::string read_text(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// `E0201`, `W0401`: a letter E or W and four digits.
inline bool is_diagnostic_code(std::string_view text) {
    return text.size() == 5 && (text[0] == 'E' || text[0] == 'W') &&
           std::all_of(text.begin() + 1, text.end(), [](char c) { return c >= '0' && c <= '9'; });
}

struct DocumentedCode {
    std::string code;
    std::string title; // empty when the heading has none
};

// The `### CODE — title` headings of docs/diagnostics.md, in the order of the document.
inline std::vector<DocumentedCode> documented_codes() {
    std::vector<DocumentedCode> out;
    std::istringstream lines(read_text(HATP_SOURCE_DIR "/docs/diagnostics.md"));
    std::string line;
    const std::string dash = " \xE2\x80\x94 "; // an em dash between spaces
    while (std::getline(lines, line)) {
        if (line.rfind("### ", 0) != 0) continue;
        const std::string code = line.substr(4, 5);
        if (!is_diagnostic_code(code)) continue;
        std::string title;
        if (line.compare(9, dash.size(), dash) == 0) title = line.substr(9 + dash.size());
        out.push_back({code, title});
    }
    return out;
}

} // namespace hatp_test
