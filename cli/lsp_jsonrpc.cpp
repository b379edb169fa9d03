// Content-Length framing (lsp_jsonrpc.hpp explains the recovery rules).
#include "lsp_jsonrpc.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <optional>
#include <string_view>

#include <poll.h>
#include <unistd.h>

namespace hatp::lsp {
namespace {

constexpr std::string_view length_header = "Content-Length:";
// A header line longer than this is garbage, not a header; stop buffering it.
constexpr std::size_t max_header_line = 8192;

bool equals_ignoring_case(std::string_view a, std::string_view b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
               return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
           });
}

std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
    return s;
}

bool write_all(int fd, std::string_view bytes) {
    while (!bytes.empty()) {
        const ssize_t written = ::write(fd, bytes.data(), bytes.size());
        if (written < 0) {
            if (errno == EINTR) continue;
            return false;
        }
        bytes.remove_prefix(static_cast<std::size_t>(written));
    }
    return true;
}

} // namespace

bool MessageReader::fill() {
    // Drop what has been consumed once it dominates the buffer, so a long session does not grow it.
    if (position_ > 65536 && position_ * 2 > buffer_.size()) {
        buffer_.erase(0, position_);
        position_ = 0;
    }
    char chunk[65536];
    for (;;) {
        const ssize_t got = ::read(fd_, chunk, sizeof chunk);
        if (got > 0) {
            buffer_.append(chunk, static_cast<std::size_t>(got));
            return true;
        }
        if (got < 0 && errno == EINTR) continue;
        return false;
    }
}

bool MessageReader::read_line(std::string& line) {
    for (;;) {
        const std::size_t newline = buffer_.find('\n', position_);
        if (newline != std::string::npos) {
            std::size_t end = newline;
            if (end > position_ && buffer_[end - 1] == '\r') --end;
            line.assign(buffer_, position_, end - position_);
            position_ = newline + 1;
            return true;
        }
        if (buffer_.size() - position_ > max_header_line) {
            // Not a header: hand back what we have so the caller reports it, and move on.
            line.assign(buffer_, position_, max_header_line);
            position_ += max_header_line;
            return true;
        }
        if (!fill()) return false;
    }
}

bool MessageReader::skip_to_next_header() {
    for (;;) {
        const std::size_t found = buffer_.find(length_header, position_);
        if (found != std::string::npos) {
            position_ = found;
            return true;
        }
        // Keep a tail that could be the start of a header split across two reads.
        if (buffer_.size() - position_ > length_header.size()) position_ = buffer_.size() - length_header.size();
        if (!fill()) return false;
    }
}

bool MessageReader::ready(int timeout_ms) const {
    // Buffered bytes count, except garbage that next() would skip while resynchronising.
    if (position_ < buffer_.size() && (!resynchronise_ || buffer_.find(length_header, position_) != std::string::npos))
        return true;
    pollfd descriptor{fd_, POLLIN, 0};
    for (;;) {
        const int got = ::poll(&descriptor, 1, timeout_ms);
        if (got >= 0) return got > 0;  // readable, hung up or in error: next() will tell which
        if (errno != EINTR) return true;
    }
}

ReadResult MessageReader::next() {
    ReadResult result;
    if (resynchronise_) {
        resynchronise_ = false;
        if (!skip_to_next_header()) return result;
    }

    std::optional<std::size_t> content_length;
    std::string error;
    bool any_header = false;
    std::string line;
    for (;;) {
        if (!read_line(line)) return result;  // end of input inside a header block
        if (line.empty()) {
            if (!any_header) continue;  // stray blank lines between messages are harmless
            break;
        }
        any_header = true;
        const std::size_t colon = line.find(':');
        if (colon == std::string::npos) {
            if (error.empty()) error = "malformed header line (expected `Name: value`)";
            continue;
        }
        const std::string_view name = trim(std::string_view(line).substr(0, colon));
        const std::string_view value = trim(std::string_view(line).substr(colon + 1));
        if (!equals_ignoring_case(name, "Content-Length")) continue;  // Content-Type and others
        std::size_t length = 0;
        const auto [end, status] = std::from_chars(value.data(), value.data() + value.size(), length);
        if (status != std::errc{} || end != value.data() + value.size()) {
            if (error.empty()) error = "Content-Length is not a number";
        } else if (length > max_body_bytes) {
            if (error.empty()) error = "Content-Length is larger than the server accepts";
        } else {
            content_length = length;
        }
    }
    if (error.empty() && !content_length) error = "missing Content-Length header";
    if (!error.empty()) {
        result.kind = ReadResult::Kind::framing_error;
        result.error = std::move(error);
        resynchronise_ = true;
        return result;
    }

    while (buffer_.size() - position_ < *content_length)
        if (!fill()) return result;  // end of input inside a body
    result.kind = ReadResult::Kind::message;
    result.body.assign(buffer_, position_, *content_length);
    position_ += *content_length;
    return result;
}

bool write_message(int fd, const Json& message) {
    const std::string body = message.dump(-1, ' ', false, Json::error_handler_t::replace);
    const std::string header = "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n";
    return write_all(fd, header) && write_all(fd, body);
}

Json error_response(const Json& id, int code, const std::string& message) {
    return Json{{"jsonrpc", "2.0"}, {"id", id}, {"error", {{"code", code}, {"message", message}}}};
}

} // namespace hatp::lsp
