// Fuzzes the language server's message loop: the input is the byte stream an editor would send
// on stdin (Content-Length framing included), read by the server's own MessageReader from a
// memory file and dispatched to the Server. Garbled headers, bodies that are not JSON, requests
// of every shape, in any order: each must get its answer or error, never a crash or a hang.
#include "lsp_jsonrpc.hpp"
#include "lsp_server.hpp"

#include <cstddef>
#include <cstdint>

#include <sys/mman.h>
#include <unistd.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const int fd = memfd_create("hatp-lsp-fuzz", 0);
    if (fd < 0) return 0;
    std::size_t written = 0;
    while (written < size) {
        const ssize_t n = write(fd, data + written, size - written);
        if (n <= 0) break;
        written += static_cast<std::size_t>(n);
    }
    lseek(fd, 0, SEEK_SET);
    hatp::lsp::MessageReader reader(fd);
    hatp::lsp::Server server;
    // Every message gives at most a few replies; a bound on the number of messages keeps a run
    // finite whatever the framing does (a Content-Length of 1 on a 1 MB input is a million).
    for (int messages = 0; messages < 10000; ++messages) {
        hatp::lsp::ReadResult read = reader.next();
        std::vector<hatp::lsp::Json> replies;
        if (read.kind == hatp::lsp::ReadResult::Kind::end_of_input) break;
        if (read.kind == hatp::lsp::ReadResult::Kind::framing_error) replies = server.framing_error(read.error);
        else replies = server.handle(read.body);
        for (const hatp::lsp::Json& reply : replies) (void)reply.dump(-1, ' ', false, hatp::lsp::Json::error_handler_t::replace);
        if (server.exit_status()) break;
    }
    close(fd);
    return 0;
}
