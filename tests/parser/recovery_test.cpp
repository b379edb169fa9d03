// Syntax errors: codes, positions and wording of the messages, recovery at declaration and
// statement boundaries (N independent mistakes give N errors), and hostile input that must
// neither crash nor hang.
#include <catch2/catch.hpp>

#include <parser/ast.hpp>

#include <algorithm>
#include <random>
#include <string>

using namespace hatp;
using namespace hatp::syntax;

namespace {

struct Parsed {
    Module module;
    std::vector<Diagnostic> diagnostics;
};

Parsed parse_text(const std::string& text) {
    Parsed p;
    p.module = parse(text, p.diagnostics);
    return p;
}

std::string codes(const std::vector<Diagnostic>& ds) {
    std::string out;
    for (const auto& d : ds) out += (out.empty() ? "" : " ") + d.code;
    return out;
}

LineColumn where(const std::string& text, const Diagnostic& d) { return line_column(text, d.span.begin); }
LineColumn where(const std::string& text, std::uint32_t offset) { return line_column(text, offset); }

} // namespace

TEST_CASE("a missing semicolon names the construct, points right after the last token and says what came", "[errors]") {
    const std::string text =
        "action move(p: place) by robot {\n"
        "  done at(self) == p;\n"
        "  effect at(self) = p\n"
        "}\n";
    const Parsed p = parse_text(text);
    REQUIRE(p.diagnostics.size() == 1);
    const Diagnostic& d = p.diagnostics[0];
    CHECK(d.code == "E0102");
    CHECK(d.message == "expected `;` after the effect, found `}`, in action `move`");
    CHECK(where(text, d).line == 3);
    CHECK(where(text, d).column == 22);  // just after `p`
    CHECK_FALSE(d.at_end_of_input);
    CHECK(d.severity == Severity::error);
    // the action survives, without the broken clause
    REQUIRE(p.module.decls.size() == 1);
    const auto& a = std::get<ActionDecl>(p.module.decls[0].body);
    CHECK(a.done.size() == 1);
    CHECK(a.effects.empty());
}

TEST_CASE("`=` in a condition and `==` in an assignment have their own codes", "[errors]") {
    const std::string text =
        "action a() by r {\n"
        "  pre x = 1;\n"
        "  effect y == 2;\n"
        "}\n"
        "problem p { init { z == 3; } }\n";
    const Parsed p = parse_text(text);
    REQUIRE(p.diagnostics.size() == 3);
    CHECK(p.diagnostics[0].code == "E0107");
    CHECK(p.diagnostics[0].message == "expected `==` to compare, found `=`, in action `a`");
    CHECK(where(text, p.diagnostics[0]).line == 2);
    CHECK(where(text, p.diagnostics[0]).column == 9);
    CHECK(p.diagnostics[1].code == "E0108");
    CHECK(p.diagnostics[1].message.rfind("use `=` to assign", 0) == 0);
    CHECK(where(text, p.diagnostics[1]).column == 12);
    CHECK(p.diagnostics[2].code == "E0108");
    // the error productions keep the statements: they are read as meant
    const auto& a = std::get<ActionDecl>(p.module.decls[0].body);
    REQUIRE(a.pre.size() == 1);
    CHECK(a.pre[0].binary_op == BinaryOp::eq);
    REQUIRE(a.effects.size() == 1);
    CHECK(a.effects[0][0].kind == Effect::Kind::assign);
    CHECK(std::get<ProblemDecl>(p.module.decls[1].body).inits[0].assignments.size() == 1);
}

TEST_CASE("messages give the enclosing construct", "[errors]") {
    SECTION("a method inside a task") {
        const Parsed p = parse_text("task t() by h {\n  method walk { move(x) }\n}\n");
        REQUIRE(p.diagnostics.size() == 1);
        CHECK(p.diagnostics[0].message == "expected `;` after the subtask, found `}`, in method `walk` of task `t`");
    }
    SECTION("a missing name does not name the construct") {
        const Parsed p = parse_text("action (p: place) by r { }\n");
        REQUIRE(p.diagnostics.size() == 1);
        CHECK(p.diagnostics[0].code == "E0101");
        CHECK(p.diagnostics[0].message == "expected the action's name after `action`, found `(`");
    }
    SECTION("a keyword where a name was expected is called out") {
        const Parsed p = parse_text("place kitchen, type;\n");
        REQUIRE(p.diagnostics.size() == 1);
        CHECK(p.diagnostics[0].message == "expected a place name, found the reserved word `type`, in a `place` declaration");
    }
    SECTION("a declaration without a name") {
        const Parsed p = parse_text("communicate robot human;\n");
        REQUIRE(p.diagnostics.size() == 1);
        CHECK(p.diagnostics[0].code == "E0117");
        CHECK(p.diagnostics[0].message == "expected `->` and the agent being told, found `human`, in a `communicate` declaration");
    }
    SECTION("top-level cost") {
        const Parsed p = parse_text("cost 3;\n");
        REQUIRE(p.diagnostics.size() == 1);
        CHECK(p.diagnostics[0].code == "E0116");
    }
}

TEST_CASE("five independent mistakes give exactly five errors", "[errors][recovery]") {
    const std::string text =
        "domain d;\n"
        "place kitchen room;\n"                          // 1: missing comma
        "agent robot controllable;\n"
        "agent human;\n"                                 // 2: missing kind
        "attribute at(a: agent) : place observable position;\n"
        "action move(p: place) by robot, human {\n"
        "  pre at(self) != p\n"                          // 3: missing `;`
        "  effect at(self) = p;\n"
        "}\n"
        "task cook() by robot {\n"
        "  method m { move(kitchen) move(room); }\n"     // 4: missing `;`
        "}\n"
        "problem base {\n"
        "  init { at(robot) = ; }\n"                     // 5: missing value
        "  agenda robot { cook(); }\n"
        "}\n"
        "sweep s of base { vary at(robot) : kitchen, room; }\n";
    const Parsed p = parse_text(text);
    INFO(codes(p.diagnostics));
    REQUIRE(p.diagnostics.size() == 5);
    const std::uint32_t lines[] = {2, 4, 7, 11, 14};
    for (std::size_t i = 0; i < 5; ++i) CHECK(where(text, p.diagnostics[i]).line == lines[i]);
    // everything after each mistake was still read
    int actions = 0, tasks = 0, problems = 0, sweeps = 0;
    for (const auto& d : p.module.decls) {
        actions += std::holds_alternative<ActionDecl>(d.body);
        tasks += std::holds_alternative<TaskDecl>(d.body);
        problems += std::holds_alternative<ProblemDecl>(d.body);
        sweeps += std::holds_alternative<SweepDecl>(d.body);
    }
    CHECK(actions == 1);
    CHECK(tasks == 1);
    CHECK(problems == 1);
    CHECK(sweeps == 1);
    for (const auto& d : p.module.decls)
        if (const auto* a = std::get_if<ActionDecl>(&d.body)) CHECK(a->effects.size() == 1);  // the effect after the broken `pre` survived
}

TEST_CASE("a missing closing brace does not swallow the next declaration", "[errors][recovery]") {
    const std::string text =
        "action a() by r {\n"
        "  pre true;\n"
        "\n"
        "action b() by r { pre false; }\n";
    const Parsed p = parse_text(text);
    REQUIRE(p.diagnostics.size() == 1);
    CHECK(p.diagnostics[0].code == "E0103");
    CHECK(p.diagnostics[0].message == "expected `}` to close the action's body, found `action`, in action `a`");
    CHECK(where(text, p.diagnostics[0]).line == 2);  // after `pre true;`
    // with a note at the `{` left open
    REQUIRE(p.diagnostics[0].notes.size() == 1);
    CHECK(p.diagnostics[0].notes[0].message == "the `{` opened here is not closed");
    REQUIRE(p.diagnostics[0].notes[0].span);
    CHECK(where(text, p.diagnostics[0].notes[0].span->begin).line == 1);
    CHECK(where(text, p.diagnostics[0].notes[0].span->begin).column == 17);
    REQUIRE(p.module.decls.size() == 1);
    CHECK(std::get<ActionDecl>(p.module.decls[0].body).name.text == "b");
}

TEST_CASE("garbage between declarations is one error per run", "[errors][recovery]") {
    const std::string text = "domain d;\n@@@ ### !!!\nplace a;\nwhatever here;\nplace b;\n";
    const Parsed p = parse_text(text);
    CHECK(codes(p.diagnostics) == "E0100 E0100");
    CHECK(p.module.decls.size() == 3);
}

TEST_CASE("errors at the end of the input are flagged as such", "[errors]") {
    for (const char* text : {"domain", "action a() by r {", "problem p { init { x = 1; }", "place a, ", "task t() by h { method m { a("}) {
        INFO(text);
        const Parsed p = parse_text(text);
        REQUIRE(p.diagnostics.size() == 1);
        CHECK(p.diagnostics[0].at_end_of_input);
        CHECK(p.diagnostics[0].span.begin == std::string(text).size());
    }
    const Parsed complete = parse_text("domain d; place");
    REQUIRE(complete.diagnostics.size() == 1);
    CHECK(complete.diagnostics[0].at_end_of_input);
    const Parsed middle = parse_text("domain ; place a;");
    REQUIRE(middle.diagnostics.size() == 1);
    CHECK_FALSE(middle.diagnostics[0].at_end_of_input);
}

TEST_CASE("hostile input: empty text, comments only", "[hostile]") {
    CHECK(parse_text("").diagnostics.empty());
    CHECK(parse_text("").module.decls.empty());
    CHECK(parse_text("   \n\t\r\n// c\n/* d */").diagnostics.empty());
}

TEST_CASE("hostile input: a UTF-8 byte order mark and CRLF line ends are accepted", "[hostile]") {
    const Parsed p = parse_text("\xEF\xBB\xBF/// doc\r\ndomain d;\r\nplace a, b;\r\n");
    CHECK(p.diagnostics.empty());
    REQUIRE(p.module.decls.size() == 2);
    CHECK(p.module.decls[0].doc == "doc");
}

TEST_CASE("hostile input: invalid UTF-8", "[hostile]") {
    SECTION("in a comment: only the encoding error") {
        const std::string text = "domain d; // caf\xC3\xA9 ok, \xFF\xFE bad\nplace a;\n";
        const Parsed p = parse_text(text);
        REQUIRE(p.diagnostics.size() == 1);
        CHECK(p.diagnostics[0].code == "E0111");
        CHECK(p.diagnostics[0].span.begin == text.find('\xFF'));
        CHECK(p.module.decls.size() == 2);
    }
    SECTION("overlong encodings and surrogates are invalid too") {
        CHECK(codes(parse_text("// \xC0\xAF").diagnostics) == "E0111");
        CHECK(codes(parse_text("// \xED\xA0\x80").diagnostics) == "E0111");
        CHECK(parse_text("// \xF0\x9F\x98\x80 emoji").diagnostics.empty());
    }
}

TEST_CASE("hostile input: binary garbage", "[hostile]") {
    std::mt19937 random(12345);
    std::string text(200000, '\0');
    for (char& c : text) c = static_cast<char>(random() & 0xFF);
    const Parsed p = parse_text(text);  // its time is measured by bench/hostile_inputs.cpp
    REQUIRE_FALSE(p.diagnostics.empty());
    CHECK(p.diagnostics.size() <= 102);  // the encoding error, at most 100 syntax errors, then E0119
    CHECK(p.diagnostics.front().code == "E0111");
}

TEST_CASE("after 100 syntax errors the parser stops with E0119", "[hostile]") {
    std::string text;
    for (int i = 0; i < 150; ++i) text += "garbage;\n";
    text += "domain d;\n";
    const Parsed p = parse_text(text);
    REQUIRE(p.diagnostics.size() == 101);
    CHECK(p.diagnostics[99].code == "E0100");
    CHECK(p.diagnostics.back().code == "E0119");
    CHECK(line_column(text, p.diagnostics.back().span.begin).line == 101);
    CHECK(p.module.decls.empty());
}

TEST_CASE("hostile input: integers outside the 64-bit range", "[hostile]") {
    const Parsed p = parse_text(
        "attribute n : int hidden = 9223372036854775808;\n"
        "attribute m : int hidden = -9223372036854775809;\n"
        "attribute k : int hidden = 9223372036854775807;\n");
    CHECK(codes(p.diagnostics) == "E0109 E0109");
    CHECK(p.module.decls.size() == 3);
}

TEST_CASE("hostile input: deep nesting is refused, not recursed into", "[hostile]") {
    SECTION("20,000 parentheses") {
        const std::string text = "action a() by r { pre " + std::string(20000, '(') + "x" + std::string(20000, ')') + "; }\n";
        const Parsed p = parse_text(text);
        CHECK(codes(p.diagnostics) == "E0110");
        REQUIRE(p.module.decls.size() == 1);  // the action survives without its precondition
    }
    SECTION("20,000 `not`") {
        std::string text = "action a() by r { pre ";
        for (int i = 0; i < 20000; ++i) text += "not ";
        text += "x; }\n";
        CHECK(codes(parse_text(text).diagnostics) == "E0110");
    }
    SECTION("20,000 nested `if` effects") {
        std::string text = "action a() by r { effect ";
        for (int i = 0; i < 20000; ++i) text += "if c { ";
        text += "x = 1;" + std::string(20000, '}') + " }\n";
        const Parsed p = parse_text(text);
        CHECK(codes(p.diagnostics) == "E0110");
    }
    SECTION("nesting within the limit parses") {
        const std::string text = "action a() by r { pre " + std::string(90, '(') + "x" + std::string(90, ')') + "; }\n";
        CHECK(parse_text(text).diagnostics.empty());
    }
    SECTION("a very long operator chain is cut, not built into a deep tree") {
        std::string text = "action a() by r { pre x";
        for (int i = 0; i < 5000; ++i) text += " + x";
        text += " == 1; }\n";
        CHECK(codes(parse_text(text).diagnostics) == "E0110");
    }
    SECTION("a long `and` or `or` chain is not nesting: it is accepted whatever its length") {
        for (const char* op : {" and x", " or x"}) {
            std::string text = "action a() by r { pre x";
            for (int i = 0; i < 5000; ++i) text += op;
            text += "; }\n";
            CHECK(parse_text(text).diagnostics.empty());
        }
    }
}

TEST_CASE("hostile input: an unterminated block comment", "[hostile]") {
    const Parsed p = parse_text("domain d;\naction a() by r { /* never closed\n pre x; }\n");
    CHECK(codes(p.diagnostics) == "E0112");
}

TEST_CASE("hostile input: a 1 MB file parses without a diagnostic", "[hostile]") {
    // The 10 MB version, with its time, is bench/hostile_inputs.cpp: no test measures time.
    std::string text = "domain big;\nplace kitchen, room;\nagent robot controllable;\n";
    for (int i = 0; text.size() < 1024 * 1024; ++i) {
        const std::string n = std::to_string(i);
        text += "action a" + n + "(p: place) by robot {\n  pre at(self) != p and x" + n +
                " >= 2 * (y + 1);\n  effect { at(self) = p; x" + n + " += 1; }\n  cost 1;\n}\n";
    }
    const Parsed p = parse_text(text);
    CHECK(p.diagnostics.empty());
    CHECK(p.module.decls.size() > 5000);
}

TEST_CASE("hints where users of other languages go wrong, with the fix as a replacement", "[errors][hints]") {
    struct Case {
        std::string text;
        std::string help;
        std::string replacement;  // empty: a hint without a replacement
    };
    const Case cases[] = {
        {"action a() by r { pre x && y; }\n", "write `and` for a conjunction", "and"},
        {"action a() by r { pre x || y; }\n", "write `or` for a disjunction", "or"},
        {"action a() by r { pre !x; }\n", "write `not` for a negation", "not "},
        {"# a comment\ndomain d;\n", "comments start with `//` (or are written `/* ... */`)", "//"},
        {"place k\xC3\xBC" "che;\n", "names are ASCII: letters, digits and `_`, starting with a letter or `_`", ""},
        {"action a() by r { pre x = y; }\n", "write `==` to compare", "=="},
        {"problem p { init { x == 1; } }\n", "write `=` to assign", "="},
    };
    for (const auto& c : cases) {
        INFO(c.text);
        const Parsed p = parse_text(c.text);
        REQUIRE_FALSE(p.diagnostics.empty());
        const auto& notes = p.diagnostics[0].notes;
        const auto help = std::find_if(notes.begin(), notes.end(), [](const Note& n) { return n.kind == NoteKind::help; });
        REQUIRE(help != notes.end());
        CHECK(help->message == c.help);
        if (c.replacement.empty()) {
            CHECK_FALSE(help->replacement);
        } else {
            REQUIRE(help->replacement);
            CHECK(help->replacement->text == c.replacement);
        }
    }
}
