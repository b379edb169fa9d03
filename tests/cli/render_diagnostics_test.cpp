// render_diagnostics and sort_diagnostics: the three styles `hatp check` prints, on hand-made
// diagnostics so that these tests do not depend on what the parser or the checker report.
#include <catch2/catch.hpp>
#include <hatp/hatp.hpp>
#include <nlohmann/json.hpp>

#include <string>

namespace {

hatp::Diagnostic make(hatp::Severity severity, std::string code, std::string message, std::uint32_t begin,
                      std::uint32_t end) {
    hatp::Diagnostic d;
    d.severity = severity;
    d.code = std::move(code);
    d.message = std::move(message);
    d.span = {begin, end};
    return d;
}

std::uint32_t offset_of(std::string_view text, std::string_view needle) {
    const auto at = text.find(needle);
    REQUIRE(at != std::string_view::npos);
    return static_cast<std::uint32_t>(at);
}

} // namespace

TEST_CASE("human style shows code, location, source line and a caret under the span") {
    const std::string text = "domain d;\ntask cook() by robot { method m { clen(); } }\n";
    const auto begin = offset_of(text, "clen");
    auto d = make(hatp::Severity::error, "E0203", "unknown task `clen`", begin, begin + 4);
    d.notes.push_back({"did you mean `clean`?", std::nullopt});
    const std::string out = hatp::render_diagnostics({d}, "a.hatp", text, hatp::DiagnosticStyle::human);
    CHECK(out ==
          "error[E0203]: unknown task `clen`\n"
          " --> a.hatp:2:35\n"
          "  |\n"
          "2 | task cook() by robot { method m { clen(); } }\n"
          "  |                                   ^^^^\n"
          "  = note: did you mean `clean`?\n");
}

TEST_CASE("human style: a note with a span shows its own location and line") {
    const std::string text = "place kitchen;\nplace kitchen;\n";
    const auto second = offset_of(text, "kitchen;\n") + 15;
    auto d = make(hatp::Severity::error, "E0201", "duplicate place `kitchen`", second, second + 7);
    d.notes.push_back({"first declared here", hatp::Span{6, 13}});
    const std::string out = hatp::render_diagnostics({d}, "b.hatp", text, hatp::DiagnosticStyle::human);
    CHECK(out ==
          "error[E0201]: duplicate place `kitchen`\n"
          " --> b.hatp:2:7\n"
          "  |\n"
          "2 | place kitchen;\n"
          "  |       ^^^^^^^\n"
          "note: first declared here\n"
          " --> b.hatp:1:7\n"
          "  |\n"
          "1 | place kitchen;\n"
          "  |       -------\n");
}

TEST_CASE("human style expands tabs and counts UTF-8 characters for the caret") {
    // "é" is two bytes and one cell, the tab reaches column 4: the caret sits under `x`.
    const std::string text = "\t\xC3\xA9 x;\n";
    const auto begin = offset_of(text, "x");
    const auto d = make(hatp::Severity::warning, "W0001", "unused `x`", begin, begin + 1);
    const std::string out = hatp::render_diagnostics({d}, "c.hatp", text, hatp::DiagnosticStyle::human);
    CHECK(out ==
          "warning[W0001]: unused `x`\n"
          " --> c.hatp:1:5\n"
          "  |\n"
          "1 |     \xC3\xA9 x;\n"
          "  |       ^\n");
}

TEST_CASE("human style: wide characters take two cells, control bytes are not echoed") {
    const std::string text = "\xE6\x96\x99\x1B y\n";  // 料, ESC, space, y
    const auto begin = offset_of(text, "y");
    const auto d = make(hatp::Severity::error, "E0101", "unexpected `y`", begin, begin + 1);
    const std::string out = hatp::render_diagnostics({d}, "w.hatp", text, hatp::DiagnosticStyle::human);
    CHECK(out.find('\x1B') == std::string::npos);
    CHECK(out.find("  |     ^\n") != std::string::npos);
}

TEST_CASE("human style: an empty span or one at the end of input still gets one caret") {
    const std::string text = "domain d";
    auto d = make(hatp::Severity::error, "E0102", "expected `;`", 8, 8);
    d.at_end_of_input = true;
    const std::string out = hatp::render_diagnostics({d}, "e.hatp", text, hatp::DiagnosticStyle::human);
    CHECK(out ==
          "error[E0102]: expected `;`\n"
          " --> e.hatp:1:9\n"
          "  |\n"
          "1 | domain d\n"
          "  |         ^\n");
}

TEST_CASE("human style: a span over several lines is underlined to the end of its first line") {
    const std::string text = "task t() by robot {\n  method m { }\n";
    const auto d = make(hatp::Severity::error, "E0401", "bad task", 5, static_cast<std::uint32_t>(text.size()));
    const std::string out = hatp::render_diagnostics({d}, "m.hatp", text, hatp::DiagnosticStyle::human);
    CHECK(out.find("1 | task t() by robot {\n  |      ^^^^^^^^^^^^^^\n") != std::string::npos);
}

TEST_CASE("human style: spans outside the text are clamped, never read past it") {
    const std::string text = "a\nb";
    const auto d = make(hatp::Severity::error, "E0101", "oops", 90, 10);
    const std::string out = hatp::render_diagnostics({d}, "x.hatp", text, hatp::DiagnosticStyle::human);
    CHECK(out.find("--> x.hatp:2:2\n") != std::string::npos);
    CHECK(hatp::render_diagnostics({d}, "x.hatp", "", hatp::DiagnosticStyle::gnu) == "x.hatp:1:1: error: oops [E0101]\n");
}

TEST_CASE("human style: the gutter is as wide as the largest line number shown") {
    std::string text;
    for (int i = 0; i < 11; ++i) text += "place p" + std::to_string(i) + ";\n";
    const auto begin = offset_of(text, "p10");
    auto d = make(hatp::Severity::error, "E0201", "duplicate", begin, begin + 3);
    d.notes.push_back({"here", hatp::Span{6, 8}});
    const std::string out = hatp::render_diagnostics({d}, "g.hatp", text, hatp::DiagnosticStyle::human);
    CHECK(out.find("  --> g.hatp:11:7\n   |\n11 | place p10;\n   |       ^^^\n") != std::string::npos);
    CHECK(out.find(" 1 | place p0;\n") != std::string::npos);
}

TEST_CASE("human style uses ANSI colour only when asked") {
    const std::string text = "x\n";
    const auto d = make(hatp::Severity::error, "E0101", "bad", 0, 1);
    CHECK(hatp::render_diagnostics({d}, "f", text, hatp::DiagnosticStyle::human, false).find('\x1b') ==
          std::string::npos);
    const std::string coloured = hatp::render_diagnostics({d}, "f", text, hatp::DiagnosticStyle::human, true);
    CHECK(coloured.find("\x1b[1;31merror[E0101]") != std::string::npos);
    // Machine formats never carry colour, even when asked.
    CHECK(hatp::render_diagnostics({d}, "f", text, hatp::DiagnosticStyle::gnu, true).find('\x1b') == std::string::npos);
}

TEST_CASE("gnu style is one FILE:LINE:COL line per diagnostic, notes included") {
    const std::string text = "domain d;\n  agent r controllable;\n";
    auto error = make(hatp::Severity::error, "E0203", "unknown `r`\nsecond line", 18, 19);
    error.notes.push_back({"declared here", hatp::Span{7, 8}});
    error.notes.push_back({"try this", std::nullopt});
    const auto warning = make(hatp::Severity::warning, "W0101", "unused", 0, 6);
    const std::string out = hatp::render_diagnostics({warning, error}, "dir/a.hatp", text, hatp::DiagnosticStyle::gnu);
    CHECK(out ==
          "dir/a.hatp:1:1: warning: unused [W0101]\n"
          "dir/a.hatp:2:9: error: unknown `r` second line [E0203]\n"
          "dir/a.hatp:1:8: note: declared here\n"
          "dir/a.hatp:2:9: note: try this\n");
}

TEST_CASE("json style: comma-separated objects with 1-based positions, the end just after the span") {
    const std::string text = "ab\ncd\xFF\n";
    const auto first = make(hatp::Severity::error, "E0101", "bad \"quote\"", 3, 5);
    auto second = make(hatp::Severity::warning, "W0001", "byte \xFF", 1, 4);
    second.notes.push_back({"note", hatp::Span{0, 1}});
    const std::string out = hatp::render_diagnostics({first, second}, "j.hatp", text, hatp::DiagnosticStyle::json);
    const auto array = nlohmann::json::parse("[" + out + "]");
    REQUIRE(array.size() == 2);
    CHECK(array[0]["file"] == "j.hatp");
    CHECK(array[0]["line"] == 2);
    CHECK(array[0]["column"] == 1);
    CHECK(array[0]["end_line"] == 2);
    CHECK(array[0]["end_column"] == 3);
    CHECK(array[0]["severity"] == "error");
    CHECK(array[0]["code"] == "E0101");
    CHECK(array[0]["message"] == "bad \"quote\"");
    CHECK(array[1]["severity"] == "warning");
    CHECK(array[1]["line"] == 1);
    CHECK(array[1]["column"] == 2);
    CHECK(array[1]["end_line"] == 2);
    CHECK(array[1]["end_column"] == 2);
    CHECK(array[1]["message"] == "byte \xEF\xBF\xBD");  // invalid UTF-8 replaced, not thrown
    CHECK(array[1]["notes"][0]["line"] == 1);
    CHECK(hatp::render_diagnostics({}, "j.hatp", text, hatp::DiagnosticStyle::json).empty());
}

TEST_CASE("sort_diagnostics orders by position, errors first at one position, otherwise stable") {
    std::vector<hatp::Diagnostic> ds = {
        make(hatp::Severity::warning, "W1", "w at 5", 5, 6),
        make(hatp::Severity::error, "E2", "e at 9", 9, 10),
        make(hatp::Severity::error, "E1", "first e at 5", 5, 9),
        make(hatp::Severity::error, "E3", "second e at 5", 5, 6),
        make(hatp::Severity::error, "E0", "e at 0", 0, 1),
    };
    hatp::sort_diagnostics(ds);
    std::vector<std::string> codes;
    for (const auto& d : ds) codes.push_back(d.code);
    CHECK(codes == std::vector<std::string>{"E0", "E1", "E3", "W1", "E2"});
}

TEST_CASE("version is the project's dotted version") {
    const std::string v = hatp::version();
    CHECK(v.find('.') != std::string::npos);
    CHECK(std::count(v.begin(), v.end(), '.') == 2);
}
