// The lexical scanner of `.hatp` text, written once: the grammar's recovery (sync) rules, the
// parser's error positions and skipped-text words, and the language server's completion all read
// tokens through it.
//
// It is deliberately small and never fails: a token is a word (a name or keyword), a number, an
// operator or punctuation mark (two-character operators, ours and other languages', kept whole),
// a comment, or one other character (a whole UTF-8 sequence). It does not check the language —
// the PEGTL grammar does that — it only finds where tokens start and end, without recursion, so
// it can skip any text, however broken.
#pragma once

#include "common/utf8.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

namespace hatp::lexical {

constexpr bool is_word_start(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}
constexpr bool is_digit(char c) {
    return c >= '0' && c <= '9';
}
constexpr bool is_word_char(char c) {
    return is_word_start(c) || is_digit(c);
}
constexpr bool is_blank(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
}

// The two-character operators: the language's, and C's `&&`/`||` that the parser hints about.
inline constexpr std::array<std::string_view, 9> two_character_operators = {
    "&&", "||", "==", "!=", "<=", ">=", "+=", "-=", "->"};

// The end of the comment starting at `p` (which holds `//` or `/*`); `unterminated` tells whether
// it runs to `end` without its `*/` (or, for a line comment, without a line break).
inline const char* comment_end(const char* p, const char* end, bool* unterminated = nullptr) {
    bool open = false;
    if (p[1] == '/') {
        while (p < end && *p != '\n') ++p;
        open = p >= end;
    } else {
        p += 2;
        while (p < end && !(*p == '*' && p + 1 < end && p[1] == '/')) ++p;
        open = p >= end;
        p = open ? end : p + 2;
    }
    if (unterminated) *unterminated = open;
    return p;
}

inline bool comment_at(const char* p, const char* end) {
    return *p == '/' && p + 1 < end && (p[1] == '/' || p[1] == '*');
}

// Skips whitespace and comments from `p`; an unterminated block comment runs to `end`.
// `in_comment` (when given) tells whether the text ended inside a comment.
inline const char* skip_separators(const char* p, const char* end, bool* in_comment = nullptr) {
    if (in_comment) *in_comment = false;
    while (p < end) {
        if (is_blank(*p)) {
            ++p;
        } else if (comment_at(p, end)) {
            p = comment_end(p, end, in_comment);
        } else {
            break;
        }
    }
    return p;
}

// The end of the token starting at `p` (not a separator): a word or number, a two-character
// operator, a whole UTF-8 sequence, or one other byte.
inline const char* token_end(const char* p, const char* end) {
    if (p >= end) return p;
    if (is_word_char(*p)) {
        while (p < end && is_word_char(*p)) ++p;
        return p;
    }
    if (end - p >= 2) {
        const std::string_view pair(p, 2);
        for (std::string_view op : two_character_operators)
            if (pair == op) return p + 2;
    }
    if (static_cast<unsigned char>(*p) >= 0x80) {
        ++p;
        while (p < end && utf8::is_continuation(*p)) ++p;
        return p;
    }
    return p + 1;
}

// The word starting at `p`, or empty when none starts there.
inline std::string_view word_at(const char* p, const char* end) {
    if (p >= end || !is_word_start(*p)) return {};
    return {p, static_cast<std::size_t>(token_end(p, end) - p)};
}

// True when only spaces and tabs separate `p` from the start of its line (a byte-order mark
// before the first line counts as nothing).
inline bool first_on_line(const char* begin, const char* p) {
    while (p > begin && (p[-1] == ' ' || p[-1] == '\t' || p[-1] == '\r')) --p;
    return p == begin || p[-1] == '\n' || (p - begin == 3 && static_cast<unsigned char>(begin[0]) == 0xEF);
}

enum class TokenKind : std::uint8_t { word, number, punctuation, comment, other };

struct Token {
    TokenKind kind;
    std::string_view text;
    std::uint32_t offset; // from the start of the scanned text
};

struct Tokens {
    std::vector<Token> tokens;
    bool ends_in_comment = false; // the text ends inside a comment (an editor's cursor there)
};

// The tokens of `text`, comments included only when `keep_comments`.
inline Tokens tokenize(std::string_view text, bool keep_comments = false) {
    Tokens out;
    const char* const begin = text.data();
    const char* const end = begin + text.size();
    const char* p = begin;
    auto add = [&](TokenKind kind, const char* from, const char* to) {
        out.tokens.push_back({kind, std::string_view(from, static_cast<std::size_t>(to - from)),
                              static_cast<std::uint32_t>(from - begin)});
    };
    while (p < end) {
        if (is_blank(*p)) {
            ++p;
        } else if (comment_at(p, end)) {
            const char* e = comment_end(p, end, &out.ends_in_comment);
            if (keep_comments) add(TokenKind::comment, p, e);
            p = e;
        } else {
            const char* e = token_end(p, end);
            const TokenKind kind = is_word_start(*p)                        ? TokenKind::word
                                   : is_digit(*p)                           ? TokenKind::number
                                   : static_cast<unsigned char>(*p) >= 0x80 ? TokenKind::other
                                                                            : TokenKind::punctuation;
            add(kind, p, e);
            p = e;
        }
    }
    return out;
}

} // namespace hatp::lexical
