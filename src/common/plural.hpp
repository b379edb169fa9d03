// Counts in messages and outputs: "1 node", "2 nodes" (never "1 nodes").
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace hatp {

// `count` and the word, with an `s` unless the count is one; `plural` for the irregular ones.
inline std::string counted(std::uint64_t count, std::string_view singular, std::string_view plural = {}) {
    std::string out = std::to_string(count);
    out += ' ';
    if (count == 1) out += singular;
    else if (!plural.empty()) out += plural;
    else (out += singular) += 's';
    return out;
}

} // namespace hatp
