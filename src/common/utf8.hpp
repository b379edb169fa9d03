// UTF-8, decoded in one place: the parser's check of the raw bytes, the columns that editors
// count in UTF-16 code units, the caret lines of rendered diagnostics and the scanner's tokens.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace hatp::utf8 {

constexpr bool is_continuation(char c) {
    return (static_cast<unsigned char>(c) & 0xC0) == 0x80;
}

// The length announced by the lead byte `lead`, or 0 when it cannot start a sequence.
constexpr std::uint32_t announced_length(unsigned char lead) {
    if (lead < 0x80) return 1;
    if ((lead >> 5) == 0x6) return 2;
    if ((lead >> 4) == 0xE) return 3;
    if ((lead >> 3) == 0x1E) return 4;
    return 0;
}

// The length of the sequence that starts with `lead`, a stray byte counting as one (for walking
// text that may not be valid).
constexpr std::uint32_t sequence_length(unsigned char lead) {
    const std::uint32_t n = announced_length(lead);
    return n == 0 ? 1 : n;
}

// The UTF-16 code units of a sequence of `length` bytes (a 4-byte one is a surrogate pair).
constexpr std::uint32_t utf16_units(std::uint32_t length) {
    return length == 4 ? 2 : 1;
}

// The length of the well-formed sequence at `text[i]`, or 0 when the bytes there are not UTF-8
// (a bad lead byte, a missing continuation byte, an overlong form, a surrogate, past U+10FFFF).
constexpr std::size_t valid_sequence_length(std::string_view text, std::size_t i) {
    const auto c = static_cast<unsigned char>(text[i]);
    const std::size_t len = announced_length(c);
    if (len == 0 || i + len > text.size()) return 0;
    for (std::size_t k = 1; k < len; ++k)
        if (!is_continuation(text[i + k])) return 0;
    if (len == 2 && c < 0xC2) return 0; // overlong
    if (len == 3) {
        const auto c1 = static_cast<unsigned char>(text[i + 1]);
        if ((c == 0xE0 && c1 < 0xA0) || (c == 0xED && c1 >= 0xA0)) return 0; // overlong, surrogates
    }
    if (len == 4) {
        const auto c1 = static_cast<unsigned char>(text[i + 1]);
        if ((c == 0xF0 && c1 < 0x90) || (c == 0xF4 && c1 >= 0x90) || c > 0xF4) return 0;
    }
    return len;
}

// The code point of a sequence whose lead byte announced its length (not checked further).
constexpr char32_t decode(std::string_view bytes) {
    const auto lead = static_cast<unsigned char>(bytes[0]);
    if (bytes.size() == 1) return lead;
    char32_t cp = lead & (0x7F >> bytes.size());
    for (std::size_t i = 1; i < bytes.size(); ++i) cp = (cp << 6) | (static_cast<unsigned char>(bytes[i]) & 0x3F);
    return cp;
}

} // namespace hatp::utf8
