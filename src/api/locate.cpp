// See locate.hpp.
#include "api/locate.hpp"

#include <fmt/format.h>

#include <cstdint>

namespace hatp::locate {

std::string message(std::string message, std::string_view text) {
    static constexpr std::string_view marker = "(at byte ";
    std::size_t from = 0;
    for (;;) {
        const std::size_t at = message.find(marker, from);
        if (at == std::string::npos) return message;
        std::size_t end = at + marker.size();
        std::uint64_t offset = 0;
        while (end < message.size() && message[end] >= '0' && message[end] <= '9' && offset < (1ull << 40))
            offset = offset * 10 + static_cast<std::uint64_t>(message[end++] - '0');
        if (end >= message.size() || message[end] != ')' || end == at + marker.size() || offset > text.size()) {
            from = at + 1;
            continue;
        }
        const LineColumn where = line_column(text, static_cast<std::uint32_t>(offset));
        const std::string replacement = fmt::format("(at line {}, column {})", where.line, where.column);
        message.replace(at, end + 1 - at, replacement);
        from = at + replacement.size();
    }
}

void failure(Failure& failure, std::string_view text) { failure.message = message(std::move(failure.message), text); }

void policy(Policy& policy, std::string_view text) {
    if (policy.failure) failure(*policy.failure, text);
    for (PolicyNode& node : policy.nodes)
        if (node.failure) failure(*node.failure, text);
}

} // namespace hatp::locate
