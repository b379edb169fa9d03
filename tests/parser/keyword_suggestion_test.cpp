// A misspelt keyword gets a "did you mean" help note with its replacement (the diagnostics
// files pin the messages; this checks the notes, which they do not).
#include <catch2/catch.hpp>

#include <hatp/hatp.hpp>

#include <fstream>
#include <sstream>
#include <string>

namespace {

// The help note of the diagnostic at `line`, or "" when it has none.
std::string help_at(const hatp::LoadResult& result, std::uint32_t line, std::string* replacement = nullptr) {
    for (const auto& d : result.diagnostics) {
        if (hatp::line_column(result.text, d.span.begin).line != line) continue;
        for (const auto& note : d.notes) {
            if (note.kind != hatp::NoteKind::help) continue;
            if (replacement && note.replacement) *replacement = note.replacement->text;
            return note.message;
        }
    }
    return {};
}

} // namespace

TEST_CASE("a misspelt keyword gets the closest keyword that fits there", "[diagnostics]") {
    std::ifstream in(HATP_SOURCE_DIR "/tests/diagnostics/syntax_misspelt_keywords.hatp");
    std::ostringstream text;
    text << in.rdbuf();
    const hatp::LoadResult result = hatp::load_string(text.str());
    // the file opens with a three-line comment: its line 4 is `domain d;`
    std::string replacement;
    CHECK(help_at(result, 7, &replacement) == "did you mean `uncontrollable`?");
    CHECK(replacement == "uncontrollable");
    CHECK(help_at(result, 9) == "did you mean `observable`?");
    CHECK(help_at(result, 10, &replacement) == "did you mean `action`?");
    CHECK(replacement == "action");
    CHECK(help_at(result, 13) == "did you mean `effect`?");
    CHECK(help_at(result, 16) == "did you mean `method`?");
    CHECK(help_at(result, 19) == "did you mean `wait`?");
    CHECK(help_at(result, 22) == "did you mean `agenda`?");
}

TEST_CASE("a word far from every keyword, or a reserved word, gets no keyword suggestion", "[diagnostics]") {
    const auto result = hatp::load_string("domain d;\nbanana split;\nagent robot place;\n");
    for (const auto& d : result.diagnostics)
        for (const auto& note : d.notes) CHECK(note.message.rfind("did you mean", 0) != 0);
}

TEST_CASE("`refutable` after `inferable`: the help note's replacement removes the word and its blank", "[diagnostics]") {
    const std::string text = "attribute seen(p: place) : bool inferable  refutable = false;\n";
    const auto result = hatp::load_string(text);
    bool found = false;
    for (const auto& d : result.diagnostics) {
        if (d.code != "E0114") continue;
        CHECK(d.message == "`refutable` applies only to an observable attribute, not to an `inferable` one, in attribute `seen`");
        REQUIRE(d.notes.size() == 1);
        REQUIRE(d.notes[0].replacement);
        const auto& r = *d.notes[0].replacement;
        CHECK(text.substr(r.span.begin, r.span.end - r.span.begin) == "  refutable");
        CHECK(r.text.empty());
        found = true;
    }
    CHECK(found);
}
