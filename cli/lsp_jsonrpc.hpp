// JSON-RPC 2.0 over a byte stream with LSP's `Content-Length` framing.
//
// `MessageReader` pulls one framed message at a time from a file descriptor. It never trusts the
// peer: a header block without a usable `Content-Length` (missing, not a number, absurdly large)
// is reported as a framing error, after which the reader resynchronises on the next
// `Content-Length:` it sees, so one garbled message costs one error response, not a stalled or
// crashed server. `write_message` frames and writes one JSON value. The error codes are the
// JSON-RPC/LSP ones a response carries.
#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>

namespace hatp::lsp {

using Json = nlohmann::json;

// JSON-RPC and LSP error codes.
enum ErrorCode : int {
    parse_error = -32700,
    invalid_request = -32600,
    method_not_found = -32601,
    invalid_params = -32602,
    internal_error = -32603,
    server_not_initialized = -32002,
    request_cancelled = -32800,
};

// The largest body accepted; a bigger Content-Length is treated as a framing error rather than
// an instruction to buffer gigabytes.
inline constexpr std::size_t max_body_bytes = 64u * 1024u * 1024u;

struct ReadResult {
    enum class Kind { message, framing_error, end_of_input } kind = Kind::end_of_input;
    std::string body;   // the message body (kind == message)
    std::string error;  // what was wrong with the header (kind == framing_error)
};

class MessageReader {
public:
    explicit MessageReader(int fd) : fd_(fd) {}
    ReadResult next();
    // Whether more input is at hand: unread bytes are buffered, or the descriptor becomes readable
    // (or reaches its end) within `timeout_ms` (negative: wait as long as it takes).
    bool ready(int timeout_ms) const;

private:
    bool fill();                                  // reads more bytes; false at end of input
    bool read_line(std::string& line);            // up to "\n" (the "\r" is stripped)
    bool skip_to_next_header();                   // discards bytes up to the next "Content-Length:"


    int fd_;
    std::string buffer_;
    std::size_t position_ = 0;  // next unread byte of buffer_
    bool resynchronise_ = false;  // the last header was bad: skip to the next Content-Length
};

// Serialises `message` (invalid UTF-8 replaced, never thrown on) and writes it framed. Returns
// false when the peer has gone away.
bool write_message(int fd, const Json& message);

// `{"jsonrpc":"2.0","id":ID,"error":{"code":CODE,"message":MESSAGE}}`
Json error_response(const Json& id, int code, const std::string& message);

} // namespace hatp::lsp
