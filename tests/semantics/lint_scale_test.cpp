// The whole-file checks on inputs that used to take seconds or minutes (issue: the recursion lint
// 52 s on a 2.7 KB file, the trigger lint cubic in the file size, "did you mean" comparing every
// unknown name with every constant). Each must still give its diagnostics; their time is
// measured by bench/hostile_inputs.cpp, never asserted here.
#include "semantics/suggest.hpp"

#include <catch2/catch.hpp>

#include <hatp/hatp.hpp>

#include <string>

namespace {

const std::string header =
    "domain d;\nplace kitchen, room;\nagent robot controllable;\nagent human uncontrollable;\n"
    "attribute at(a: agent) : place observable position;\n";
const std::string footer = "problem p { init { at(robot) = kitchen; at(human) = room; } }\n";

std::size_t count_code(const hatp::Analysis& analysis, const std::string& code) {
    std::size_t n = 0;
    for (const auto& d : analysis.diagnostics) n += d.code == code;
    return n;
}

}  // namespace

TEST_CASE("the recursion lint on tasks with every argument combination still warns", "[semantics][lint]") {
    // Ten tasks in a ring over three parameters of a 16-constant type, calling one another before
    // any action with arguments read from an attribute: 40,960 ground tasks.
    std::string text = header + "type k;\nobject ";
    for (int c = 0; c < 16; ++c) text += (c ? ", c" : "c") + std::to_string(c);
    text += " : k;\nattribute pick : k hidden = c0;\naction wave() by robot { }\n";
    for (int t = 0; t < 10; ++t) {
        const std::string next = std::to_string((t + 1) % 10), after = std::to_string((t + 2) % 10);
        text += "task t" + std::to_string(t) + "(x: k, y: k, z: k) by robot {\n";
        text += "  method a { t" + next + "(x, pick, pick); t" + after + "(pick, x, pick); wave(); }\n";
        text += "  method c { t" + next + "(y, z, pick); }\n}\n";
    }
    // A task outside the ring that calls into it is not recursive itself.
    text += "task enter() by robot { method m { t0(c1, c2, c3); } }\n";
    text += "problem p { init { at(robot) = kitchen; at(human) = room; } agenda robot { enter(); } }\n";
    const hatp::Analysis analysis = hatp::analyze(text);
    CHECK(count_code(analysis, "W0003") >= 1);
    for (const auto& d : analysis.diagnostics) {
        CHECK(d.severity == hatp::Severity::warning);
        if (d.code == "W0003") CHECK(d.message.find("`enter`") == std::string::npos);
    }
}

TEST_CASE("the trigger lint over a long task chain warns for every trigger", "[semantics][lint]") {
    constexpr int count = 600;
    std::string text = header + "attribute stuck : bool hidden = false;\nattribute n : int hidden = 0;\n"
                                "attribute calm : bool hidden = false;\n";
    for (int a = 0; a < count; ++a) text += "action act" + std::to_string(a) + "() by robot { effect n += 1; }\n";
    text += "action settle() by robot { effect calm = true; }\n";
    for (int t = 0; t < count; ++t)
        text += "task chain" + std::to_string(t) + "() by robot { method m { act" + std::to_string(t) + "();" +
                (t + 1 < count ? " chain" + std::to_string(t + 1) + "();" : " settle();") + " } }\n";
    for (int t = 0; t < count; ++t)
        text += "trigger watch" + std::to_string(t) + " by robot when stuck { chain" + std::to_string(t) + "(); }\n";
    // The chain's last task writes `calm`: a trigger on `calm` can stop, one on `stuck` cannot.
    text += "trigger waits by robot when not calm { chain0(); }\n";
    const hatp::Analysis analysis = hatp::analyze(text + footer);
    CHECK(count_code(analysis, "W0004") == count);
    for (const auto& d : analysis.diagnostics) CHECK(d.message.find("`waits`") == std::string::npos);
}

TEST_CASE("the recursion lint on a task with one method per constant warns only where its guard applies", "[semantics][lint]") {
    // `step(x)` has one method per constant, `when x == cK`, calling `step(cK+1)` before any
    // action (boxes-chain's `prepare`): 4,000 ground calls of 4,000 methods each. The chain ends
    // at the last constant, except when its method calls the first again: a cycle.
    constexpr int count = 4000;
    for (const bool closed : {false, true}) {
        INFO(closed);
        std::string text = header + "type k;\nobject ";
        for (int c = 0; c < count; ++c) text += (c ? ", c" : "c") + std::to_string(c);
        text += " : k;\naction wave() by robot { }\ntask step(x: k) by robot {\n  method idle when x == c0 and x != c0 { step(x); }\n";
        for (int c = 0; c < count; ++c) {
            text += "  method m" + std::to_string(c) + " when c" + std::to_string(c) + " == x { ";
            if (c + 1 < count) text += "step(c" + std::to_string(c + 1) + "); ";
            else if (closed) text += "step(c0); ";
            text += "wave(); }\n";
        }
        text += "}\nproblem p { init { at(robot) = kitchen; at(human) = room; } agenda robot { step(c0); } }\n";
        const hatp::Analysis analysis = hatp::analyze(text);
        CHECK(count_code(analysis, "W0003") == (closed ? 1 : 0));
        for (const auto& d : analysis.diagnostics) CHECK(d.severity == hatp::Severity::warning);
    }
}

TEST_CASE("did you mean: thousands of unknown names among thousands of constants", "[semantics][suggest]") {
    constexpr int count = 3000;
    std::string text = header + "type spot;\nobject ";
    for (int c = 0; c < count; ++c) text += (c ? ", s" : "s") + std::to_string(100000 + c);
    text += " : spot;\nattribute here : spot hidden = s100000;\n";
    // One typo (a dropped letter), repeated in every action: looked up once, remembered.
    for (int a = 0; a < count; ++a) text += "action go" + std::to_string(a) + "() by robot { pre here == s10042; }\n";
    // And distinct typos: each differs from its constant by one digit.
    for (int a = 0; a < 20; ++a)
        text += "action back" + std::to_string(a) + "() by robot { pre here == t" + std::to_string(100000 + a) + "; }\n";
    const hatp::Analysis analysis = hatp::analyze(text + footer);
    std::size_t repeated = 0, distinct = 0;
    for (const auto& d : analysis.diagnostics) {
        if (d.code != "E0201") continue;
        REQUIRE(d.notes.size() == 1);
        if (d.message == "unknown name `s10042`") {
            ++repeated;
            // Any of s100042, s100420 … is one edit away; the first declared of them wins.
            CHECK(d.notes[0].message.find("did you mean `s1") == 0);
        } else {
            ++distinct;
            const std::string typo = d.message.substr(d.message.find('`') + 2, 6);
            CHECK(d.notes[0].message == "did you mean `s" + typo + "`?");
        }
    }
    CHECK(repeated == count);
    CHECK(distinct == 20);
}

TEST_CASE("suggestions: bounded edit distance, length index, transpositions, alphabetical on ties", "[semantics][suggest]") {
    using namespace hatp::sema;
    CHECK(bounded_edit_distance("kitten", "sitting", 5) == 3);
    CHECK(bounded_edit_distance("kitten", "sitting", 2) == 3);  // more than the limit: limit + 1
    CHECK(bounded_edit_distance("abc", "abcdefgh", 2) == 3);
    CHECK(bounded_edit_distance("", "ab", 2) == 2);
    CHECK(bounded_edit_distance("mvoe", "move", 3) == 1);    // an adjacent transposition is one edit
    CHECK(bounded_edit_distance("humna", "human", 3) == 1);
    CHECK(bounded_edit_distance("ca", "abc", 3) == 3);       // optimal string alignment, not Damerau
    CHECK(bounded_edit_distance("lihgt", "light", 0) == 1);  // over the limit: limit + 1
    CHECK(suggestion_distance("ab") == 1);
    CHECK(suggestion_distance("salt_in_pot") == 3);

    SuggestionBudget budget;
    SuggestionIndex index({"salt_in_pot", "kitchen", "stove", "stoves", "stave"});
    REQUIRE(index.closest("salt_in_po", budget));
    CHECK(index.closest("salt_in_po", budget)->name == "salt_in_pot");
    CHECK(index.closest("stov", budget)->name == "stove");     // `stove` and `stave`... only `stove` is 1 away
    CHECK(index.closest("stxve", budget)->name == "stave");    // both 1 away: the alphabetically first wins
    SuggestionIndex reversed({"stove", "stave"});
    CHECK(reversed.closest("stxve", budget)->name == "stave");  // whatever the order given
    CHECK_FALSE(index.closest("zzzzzzz", budget));

    SuggestionBudget empty;
    empty.comparisons_left = 0;
    SuggestionIndex other({"kitchen"});
    CHECK_FALSE(other.closest("kitchn", empty));  // past the budget: no suggestion rather than a guess
}
