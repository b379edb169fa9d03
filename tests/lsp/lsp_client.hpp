// Test-side helpers for the language server: a child process with pipes, and an LSP client.
//
// `ChildProcess` starts a program with its stdin and stdout on pipes (stderr inherited, so the
// test log shows what the server complains about) and reads with a deadline, so a server that
// hangs fails the test instead of stalling the suite. `LspClient` runs `hatp lsp` in one, frames
// and parses messages, matches responses to requests by id and queues the notifications that
// arrive meanwhile. `run_command` runs a program to completion (for the editor tests).
#pragma once

#include <nlohmann/json.hpp>

#include <chrono>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include <sys/types.h>

namespace hatp_test {

using Json = nlohmann::json;

class ChildProcess {
public:
    ChildProcess(const std::vector<std::string>& argv, const std::string& working_directory = {});
    ~ChildProcess();
    ChildProcess(const ChildProcess&) = delete;
    ChildProcess& operator=(const ChildProcess&) = delete;

    // False when the child has closed its stdin.
    bool write(const std::string& bytes);
    void close_stdin();
    // Reads what is available, waiting at most `timeout`; false at end of output or timeout.
    bool read_some(std::string& into, std::chrono::milliseconds timeout);
    // The exit status if the child has ended (128 + signal when killed by one).
    std::optional<int> exited();
    // The exit status, or nothing when it did not end in time (it is then killed).
    std::optional<int> wait(std::chrono::milliseconds timeout);

private:
    pid_t pid_ = -1;
    int stdin_fd_ = -1;
    int stdout_fd_ = -1;
    std::optional<int> status_;
};

struct CommandResult {
    int exit_code = -1;  // -1 when it was killed or did not start
    bool timed_out = false;
    std::string output;  // stdout and stderr together
};
CommandResult run_command(const std::vector<std::string>& argv, const std::string& working_directory = {},
                          std::chrono::seconds timeout = std::chrono::seconds(120));
// Whether `program` is on PATH.
bool on_path(const std::string& program);

class LspClient {
public:
    LspClient();  // starts `HATP_BINARY lsp`

    void send(const Json& message);
    void send_raw(const std::string& bytes);
    // Sends a request and returns its response (the whole object, `result` or `error`);
    // notifications that arrive first are queued.
    Json request(const std::string& method, const Json& params = Json::object());
    void notify(const std::string& method, const Json& params = Json::object());
    // The next message from the server, queued or new; nothing on timeout or end of output.
    std::optional<Json> next_message(std::chrono::milliseconds timeout = std::chrono::seconds(10));
    // The next notification with this method (others are dropped); nothing on timeout.
    std::optional<Json> wait_notification(const std::string& method,
                                          std::chrono::milliseconds timeout = std::chrono::seconds(10));
    // initialize + initialized.
    Json initialize();
    // Opens a document and returns the diagnostics published for it.
    Json open(const std::string& uri, const std::string& text);

    ChildProcess& process() { return process_; }

private:
    std::optional<Json> read_message(std::chrono::milliseconds timeout);

    ChildProcess process_;
    std::string buffer_;
    std::deque<Json> queued_;
    int next_id_ = 1;
};

// `{"textDocument":{"uri":URI},"position":{"line":LINE,"character":CHARACTER}}`
Json text_position(const std::string& uri, int line, int character);

} // namespace hatp_test
