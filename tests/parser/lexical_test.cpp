// The shared lexical scanner (src/common/lexical.hpp) and UTF-8 decoding (src/common/utf8.hpp)
// on their own: the grammar's recovery, the parser's error tokens and the language server's
// completion all rely on these token boundaries.
#include "common/lexical.hpp"
#include "common/utf8.hpp"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

namespace {

namespace lexical = hatp::lexical;
using lexical::TokenKind;

std::vector<std::string> texts(const lexical::Tokens& tokens) {
    std::vector<std::string> out;
    for (const auto& t : tokens.tokens) out.emplace_back(t.text);
    return out;
}

} // namespace

TEST_CASE("tokens: words, numbers, operators kept whole, comments skipped") {
    const std::string text = "action go(p: place) /* c */ -> a == b && x += 12 // end\n}";
    const lexical::Tokens tokens = lexical::tokenize(text);
    CHECK(texts(tokens) == std::vector<std::string>{"action", "go", "(", "p", ":", "place", ")", "->", "a", "==", "b",
                                                    "&&", "x", "+=", "12", "}"});
    CHECK_FALSE(tokens.ends_in_comment);
    CHECK(tokens.tokens[0].kind == TokenKind::word);
    CHECK(tokens.tokens[2].kind == TokenKind::punctuation);
    CHECK(tokens.tokens[14].kind == TokenKind::number);
    CHECK(tokens.tokens[1].offset == 7);
    CHECK(text.substr(tokens.tokens.back().offset) == "}");
}

TEST_CASE("tokens: comments on request, and text that ends inside one") {
    const lexical::Tokens with_comments = lexical::tokenize("a /* b */ c // d", true);
    CHECK(texts(with_comments) == std::vector<std::string>{"a", "/* b */", "c", "// d"});
    CHECK(with_comments.tokens[1].kind == TokenKind::comment);
    CHECK(with_comments.ends_in_comment); // a line comment without its line break
    CHECK(lexical::tokenize("a /* b").ends_in_comment);
    CHECK_FALSE(lexical::tokenize("a /* b */").ends_in_comment);
    CHECK_FALSE(lexical::tokenize("a // b\n").ends_in_comment);
}

TEST_CASE("tokens: a non-ASCII character is one token, whatever its length") {
    const lexical::Tokens tokens = lexical::tokenize("caf\xC3\xA9 \xF0\x9F\x98\x80!");
    CHECK(texts(tokens) == std::vector<std::string>{"caf", "\xC3\xA9", "\xF0\x9F\x98\x80", "!"});
    CHECK(tokens.tokens[1].kind == TokenKind::other);
}

TEST_CASE("separators, words and line starts") {
    const std::string text = "\xEF\xBB\xBF"
                             "domain x; // c\n  /* d */ place p;";
    const char* begin = text.data();
    const char* end = begin + text.size();
    CHECK(lexical::first_on_line(begin, begin + 3)); // after a byte-order mark
    const char* semicolon = begin + text.find(';');
    const char* place = lexical::skip_separators(semicolon + 1, end);
    CHECK(lexical::word_at(place, end) == "place");
    CHECK_FALSE(lexical::first_on_line(begin, place)); // a comment comes before it on its line
    CHECK(lexical::word_at(semicolon, end).empty());
    CHECK(lexical::skip_separators(end, end) == end);
}

TEST_CASE("UTF-8: lengths, validity and decoding") {
    using namespace hatp::utf8;
    CHECK(sequence_length('a') == 1);
    CHECK(sequence_length(0xC3) == 2);
    CHECK(sequence_length(0xE2) == 3);
    CHECK(sequence_length(0xF0) == 4);
    CHECK(sequence_length(0x80) == 1); // a stray continuation byte counts as one
    CHECK(announced_length(0x80) == 0);
    CHECK(utf16_units(4) == 2);
    CHECK(utf16_units(3) == 1);
    CHECK(valid_sequence_length("\xC3\xA9", 0) == 2);
    CHECK(valid_sequence_length("\xC0\xAF", 0) == 0);         // overlong
    CHECK(valid_sequence_length("\xE0\x80\xAF", 0) == 0);     // overlong
    CHECK(valid_sequence_length("\xED\xA0\x80", 0) == 0);     // a surrogate
    CHECK(valid_sequence_length("\xF4\x90\x80\x80", 0) == 0); // past U+10FFFF
    CHECK(valid_sequence_length("\xE2\x86", 0) == 0);         // cut short
    CHECK(valid_sequence_length("\xF0\x9F\x98\x80", 0) == 4);
    CHECK(decode("\xC3\xA9") == U'\u00E9');
    CHECK(decode("\xF0\x9F\x98\x80") == U'\U0001F600');
}
