// Byte offsets to the line/column pairs that users and editors read.
#include "common/utf8.hpp"

#include <hatp/hatp.hpp>

namespace hatp {

LineColumn line_column(std::string_view text, std::uint32_t byte_offset) {
    if (byte_offset > text.size()) byte_offset = static_cast<std::uint32_t>(text.size());
    LineColumn lc;
    std::uint32_t line_start = 0;
    for (std::uint32_t i = 0; i < byte_offset; ++i) {
        if (text[i] == '\n') {
            ++lc.line;
            line_start = i + 1;
        }
    }
    lc.column = byte_offset - line_start + 1;
    return lc;
}

std::uint32_t utf16_column(std::string_view text, std::uint32_t byte_offset) {
    if (byte_offset > text.size()) byte_offset = static_cast<std::uint32_t>(text.size());
    std::uint32_t line_start = byte_offset;
    while (line_start > 0 && text[line_start - 1] != '\n') --line_start;
    std::uint32_t units = 0;
    for (std::uint32_t i = line_start; i < byte_offset;) {
        const std::uint32_t len = utf8::sequence_length(static_cast<unsigned char>(text[i]));
        units += utf8::utf16_units(len);
        i += len;
    }
    return units;
}

} // namespace hatp
