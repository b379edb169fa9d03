// The golden diagnostics driver: every tests/diagnostics/*.hatp file is loaded through the public
// API (`hatp::load_string`: parse, then check) and the multiset of (line, severity, code) it
// reports must equal the one its comments announce:
//
//     place kitchen room;   // error[E0102]
//     ...                   // error[E0101] warning[W0001]     (several on one line)
//     // error[E0103]@12    (an absolute line, e.g. for an error at the end of the file)
//     x = kitchn;           // error[E0201] col=5 "unknown name `kitchn`"
//
// An annotation may pin the column (`col=N`, 1-based, in bytes) and the message (in double
// quotes, exactly), clox style: then a diagnostic with that line and code must have them. A file
// without annotations must load without any diagnostic. Each file is its own test section.
#include <catch2/catch.hpp>

#include <hatp/hatp.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <string_view>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

namespace {

using Expectation = std::tuple<std::uint32_t, std::string, std::string>;  // line, severity, code

// What an annotation pins beyond line and code.
struct Pin {
    std::uint32_t line = 0;
    std::string code;
    std::uint32_t column = 0;  // 0: not pinned
    std::string message;       // empty: not pinned
};

std::string read_file(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// The annotations `severity[CODE]` or `severity[CODE]@LINE` in one comment (a hand-written
// scanner: std::regex trips GCC 12's -Wmaybe-uninitialized under the sanitizers).
void scan_comment(std::string_view comment, std::uint32_t line, std::vector<Expectation>& out,
                  std::vector<Pin>* pins = nullptr) {
    for (std::string_view severity : {"error", "warning"}) {
        const std::string opening = std::string(severity) + "[";
        for (std::size_t at = comment.find(opening); at != std::string_view::npos; at = comment.find(opening, at + 1)) {
            const std::size_t code_begin = at + opening.size();
            const std::string_view rest = comment.substr(code_begin);
            // a code is a letter and four digits, then `]`
            if (rest.size() < 6 || (rest[0] != 'E' && rest[0] != 'W') || !is_digit(rest[1]) || !is_digit(rest[2]) ||
                !is_digit(rest[3]) || !is_digit(rest[4]) || rest[5] != ']')
                continue;
            std::uint32_t target = line;
            std::size_t next = 6;
            if (rest.size() > 7 && rest[6] == '@' && is_digit(rest[7])) {
                target = 0;
                for (next = 7; next < rest.size() && is_digit(rest[next]); ++next)
                    target = target * 10 + static_cast<std::uint32_t>(rest[next] - '0');
            }
            out.emplace_back(target, std::string(severity), std::string(rest.substr(0, 5)));
            Pin pin{target, std::string(rest.substr(0, 5)), 0, {}};
            if (rest.substr(next, 5) == " col=") {
                for (next += 5; next < rest.size() && is_digit(rest[next]); ++next)
                    pin.column = pin.column * 10 + static_cast<std::uint32_t>(rest[next] - '0');
            }
            if (rest.substr(next, 2) == " \"") {
                const std::size_t close = rest.find('"', next + 2);
                if (close != std::string_view::npos) pin.message = std::string(rest.substr(next + 2, close - next - 2));
            }
            if (pins && (pin.column != 0 || !pin.message.empty())) pins->push_back(std::move(pin));
        }
    }
}

// The annotations of a file, from the `//` comment of each line.
std::vector<Expectation> annotations(const std::string& text, std::vector<Pin>* pins = nullptr) {
    std::vector<Expectation> out;
    std::istringstream lines(text);
    std::string line;
    std::uint32_t number = 0;
    while (std::getline(lines, line)) {
        ++number;
        const auto comment = line.find("//");
        if (comment != std::string::npos) scan_comment(std::string_view(line).substr(comment), number, out, pins);
    }
    std::sort(out.begin(), out.end());
    return out;
}

std::vector<Expectation> reported(const std::string& text, const std::vector<hatp::Diagnostic>& diagnostics) {
    std::vector<Expectation> out;
    for (const auto& d : diagnostics) {
        if (d.severity == hatp::Severity::note) continue;
        out.emplace_back(hatp::line_column(text, d.span.begin).line,
                         d.severity == hatp::Severity::error ? "error" : "warning", d.code);
    }
    std::sort(out.begin(), out.end());
    return out;
}

std::string show(const std::vector<Expectation>& es) {
    std::string s;
    for (const auto& [line, severity, code] : es) s += "  line " + std::to_string(line) + ": " + severity + "[" + code + "]\n";
    return s.empty() ? "  (none)\n" : s;
}

std::vector<std::filesystem::path> diagnostic_files() {
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(std::string(HATP_SOURCE_DIR) + "/tests/diagnostics"))
        if (entry.path().extension() == ".hatp") files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    return files;
}

} // namespace

TEST_CASE("every annotated diagnostics file reports exactly what it announces", "[diagnostics]") {
    const auto files = diagnostic_files();
    REQUIRE_FALSE(files.empty());
    for (const auto& path : files) {
        DYNAMIC_SECTION(path.filename().string()) {
            const std::string text = read_file(path);
            const hatp::LoadResult result = hatp::load_string(text);
            std::vector<Pin> pins;
            const auto expected = annotations(text, &pins);
            const auto actual = reported(text, result.diagnostics);
            std::string messages;
            for (const auto& d : result.diagnostics) {
                const auto at = hatp::line_column(text, d.span.begin);
                messages += "  " + std::to_string(at.line) + ":" + std::to_string(at.column) + ": " + d.code + " " + d.message + "\n";
            }
            INFO(path.filename().string() << "\nexpected:\n" << show(expected) << "reported:\n" << show(actual) << "messages:\n" << messages);
            CHECK(actual == expected);
            for (const Pin& pin : pins) {
                const bool found = std::any_of(result.diagnostics.begin(), result.diagnostics.end(), [&](const hatp::Diagnostic& d) {
                    const auto at = hatp::line_column(text, d.span.begin);
                    return at.line == pin.line && d.code == pin.code && (pin.column == 0 || at.column == pin.column) &&
                           (pin.message.empty() || d.message == pin.message);
                });
                INFO("pinned: line " << pin.line << " " << pin.code << " col=" << pin.column << " \"" << pin.message << "\"");
                CHECK(found);
            }
        }
    }
}

TEST_CASE("there are at least fifteen syntax-error files, one with five independent errors", "[diagnostics]") {
    int syntax_files = 0;
    bool five = false;
    for (const auto& path : diagnostic_files()) {
        if (path.filename().string().rfind("syntax_", 0) != 0) continue;
        ++syntax_files;
        const auto expected = annotations(read_file(path));
        if (expected.size() == 5) five = true;
        for (const auto& [line, severity, code] : expected) {
            INFO(path.filename().string() << " line " << line);
            CHECK(code.rfind("E01", 0) == 0);  // syntax files announce syntax errors only
        }
    }
    CHECK(syntax_files >= 15);
    CHECK(five);
}

TEST_CASE("the multi-error corpus: ten files or more, each with 3 to 6 mistakes pinned in full", "[diagnostics]") {
    int files = 0;
    for (const auto& path : diagnostic_files()) {
        if (path.filename().string().rfind("multi_", 0) != 0) continue;
        ++files;
        std::vector<Pin> pins;
        const auto expected = annotations(read_file(path), &pins);
        INFO(path.filename().string());
        CHECK(expected.size() >= 3);
        CHECK(expected.size() <= 6);
        // every mistake on its own line, with column and message pinned
        std::set<std::uint32_t> lines;
        for (const auto& [line, severity, code] : expected) lines.insert(line);
        CHECK(lines.size() == expected.size());
        CHECK(pins.size() == expected.size());
        for (const Pin& pin : pins) CHECK((pin.column != 0 && !pin.message.empty()));
    }
    CHECK(files >= 10);
}

TEST_CASE("the annotation reader", "[diagnostics]") {
    const auto e = annotations(
        "a; // error[E0102]\nb; // error[E0101] warning[W0001]\n// error[E0103]@7\nc; // no annotation, error[E12] error[x]\n");
    REQUIRE(e.size() == 4);
    CHECK(e[0] == Expectation{1, "error", "E0102"});
    CHECK(e[1] == Expectation{2, "error", "E0101"});
    CHECK(e[2] == Expectation{2, "warning", "W0001"});
    CHECK(e[3] == Expectation{7, "error", "E0103"});

    std::vector<Pin> pins;
    annotations("x; // error[E0201] col=5 \"unknown name `x`\" warning[W0001]\n", &pins);
    REQUIRE(pins.size() == 1);
    CHECK(pins[0].line == 1);
    CHECK(pins[0].code == "E0201");
    CHECK(pins[0].column == 5);
    CHECK(pins[0].message == "unknown name `x`");
}
