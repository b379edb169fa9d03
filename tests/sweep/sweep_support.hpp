// Helpers shared by the sweep tests: loading the example domains, reading TSV files, and the
// locations of the golden files and of the reference's per-problem results.
#pragma once

#include <hatp/hatp.hpp>

#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace sweep_test {

inline std::string source_path(const std::string& relative) { return std::string(HATP_SOURCE_DIR) + "/" + relative; }

// The reference's results live beside the repository, not in it (../shared/oracle).
inline std::string oracle_path(const std::string& file) { return source_path("../shared/oracle/" + file); }
inline std::string golden_path(const std::string& file) { return source_path("tests/sweep/golden/" + file); }

inline std::optional<std::string> read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return std::nullopt;
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// Loads an example domain; the caller REQUIREs the result to be non-null. Diagnostics that are
// errors are returned as text so a failing test says why.
struct LoadedExample {
    std::shared_ptr<hatp::Domain> domain;
    std::string errors;
};

inline LoadedExample load_example(const std::string& file) {
    const std::string path = source_path("examples/" + file);
    hatp::LoadResult loaded = hatp::load_file(path);
    LoadedExample result;
    result.domain = loaded.domain;
    if (loaded.unreadable) result.errors = loaded.io_error;
    for (const hatp::Diagnostic& diagnostic : loaded.diagnostics)
        if (diagnostic.severity == hatp::Severity::error)
            result.errors += hatp::render_diagnostics({diagnostic}, path, loaded.text, hatp::DiagnosticStyle::gnu);
    return result;
}

inline std::vector<std::string> split(const std::string& text, const std::string& separator) {
    std::vector<std::string> parts;
    std::size_t start = 0;
    for (;;) {
        const std::size_t at = text.find(separator, start);
        if (at == std::string::npos) {
            parts.push_back(text.substr(start));
            return parts;
        }
        parts.push_back(text.substr(start, at - start));
        start = at + separator.size();
    }
}

// A TSV file: a header row, then rows of cells; `cell(row, "name")` by column name.
struct Table {
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;

    int column(const std::string& name) const {
        for (std::size_t i = 0; i < header.size(); ++i)
            if (header[i] == name) return static_cast<int>(i);
        return -1;
    }
    const std::string& cell(std::size_t row, const std::string& name) const {
        static const std::string missing;
        const int c = column(name);
        if (c < 0 || row >= rows.size() || static_cast<std::size_t>(c) >= rows[row].size()) return missing;
        return rows[row][static_cast<std::size_t>(c)];
    }
};

inline Table parse_tsv(const std::string& text) {
    Table table;
    std::istringstream in(text);
    std::string line;
    bool first = true;
    while (std::getline(in, line)) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.empty()) continue;
        if (first) {
            table.header = split(line, "\t");
            first = false;
        } else {
            table.rows.push_back(split(line, "\t"));
        }
    }
    return table;
}

}  // namespace sweep_test
