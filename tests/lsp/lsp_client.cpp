// Child processes over pipes and the LSP test client (lsp_client.hpp).
#include "lsp_client.hpp"

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace hatp_test {

ChildProcess::ChildProcess(const std::vector<std::string>& argv, const std::string& working_directory) {
    // A test writing to a server that died must fail, not be killed by SIGPIPE.
    std::signal(SIGPIPE, SIG_IGN);
    int in[2], out[2];
    if (::pipe2(in, O_CLOEXEC) != 0 || ::pipe2(out, O_CLOEXEC) != 0) throw std::runtime_error("pipe failed");
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, in[0], STDIN_FILENO);
    posix_spawn_file_actions_adddup2(&actions, out[1], STDOUT_FILENO);
    // posix_spawn_file_actions_addchdir_np: glibc 2.29 and later (Debian 12 has 2.36).
    if (!working_directory.empty())
        posix_spawn_file_actions_addchdir_np(&actions, working_directory.c_str());
    std::vector<char*> args;
    for (const std::string& arg : argv) args.push_back(const_cast<char*>(arg.c_str()));
    args.push_back(nullptr);
    const int failed = posix_spawnp(&pid_, args[0], &actions, nullptr, args.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(in[0]);
    ::close(out[1]);
    stdin_fd_ = in[1];
    stdout_fd_ = out[0];
    if (failed != 0) {
        pid_ = -1;
        throw std::runtime_error("cannot start " + argv.front());
    }
}

ChildProcess::~ChildProcess() {
    close_stdin();
    if (pid_ > 0 && !status_ && !wait(std::chrono::seconds(5))) {
        ::kill(pid_, SIGKILL);
        ::waitpid(pid_, nullptr, 0);
    }
    if (stdout_fd_ >= 0) ::close(stdout_fd_);
}

bool ChildProcess::write(const std::string& bytes) {
    std::size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(stdin_fd_, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) return false;
        done += static_cast<std::size_t>(n);
    }
    return true;
}

void ChildProcess::close_stdin() {
    if (stdin_fd_ >= 0) ::close(stdin_fd_);
    stdin_fd_ = -1;
}

bool ChildProcess::read_some(std::string& into, std::chrono::milliseconds timeout) {
    pollfd descriptor{stdout_fd_, POLLIN, 0};
    const int ready = ::poll(&descriptor, 1, static_cast<int>(timeout.count()));
    if (ready <= 0) return false;
    char chunk[65536];
    const ssize_t n = ::read(stdout_fd_, chunk, sizeof chunk);
    if (n <= 0) return false;
    into.append(chunk, static_cast<std::size_t>(n));
    return true;
}

std::optional<int> ChildProcess::exited() {
    if (status_) return status_;
    int raw = 0;
    if (::waitpid(pid_, &raw, WNOHANG) == pid_) status_ = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
    return status_;
}

std::optional<int> ChildProcess::wait(std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    for (;;) {
        if (const auto status = exited()) return status;
        if (std::chrono::steady_clock::now() > deadline) {
            ::kill(pid_, SIGKILL);
            ::waitpid(pid_, nullptr, 0);
            status_ = -1;
            return std::nullopt;
        }
        ::usleep(10000);
    }
}

CommandResult run_command(const std::vector<std::string>& argv, const std::string& working_directory,
                          std::chrono::seconds timeout) {
    // stderr joins stdout so that a failing tool's explanation reaches the test log.
    std::vector<std::string> shell = {"/bin/sh", "-c", "exec \"$0\" \"$@\" 2>&1"};
    shell.insert(shell.end(), argv.begin(), argv.end());
    CommandResult result;
    ChildProcess child(shell, working_directory);
    child.close_stdin();
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
        if (child.read_some(result.output, std::chrono::milliseconds(200))) continue;
        // Nothing to read: either not yet, or the end, which the child's exit tells apart.
        if (const auto status = child.exited()) {
            while (child.read_some(result.output, std::chrono::milliseconds(0))) {}
            result.exit_code = *status;
            return result;
        }
    }
    result.timed_out = true;
    child.wait(std::chrono::milliseconds(0));  // kills it
    return result;
}

bool on_path(const std::string& program) {
    const char* path = std::getenv("PATH");
    if (!path) return false;
    std::string directories = path;
    std::size_t start = 0;
    while (start <= directories.size()) {
        const std::size_t end = std::min(directories.find(':', start), directories.size());
        const std::filesystem::path candidate = std::filesystem::path(directories.substr(start, end - start)) / program;
        if (::access(candidate.c_str(), X_OK) == 0) return true;
        start = end + 1;
    }
    return false;
}

LspClient::LspClient() : process_({HATP_BINARY, "lsp"}) {}

void LspClient::send_raw(const std::string& bytes) { process_.write(bytes); }

void LspClient::send(const Json& message) {
    const std::string body = message.dump();
    send_raw("Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body);
}

void LspClient::notify(const std::string& method, const Json& params) {
    send({{"jsonrpc", "2.0"}, {"method", method}, {"params", params}});
}

Json LspClient::request(const std::string& method, const Json& params) {
    const int id = next_id_++;
    send({{"jsonrpc", "2.0"}, {"id", id}, {"method", method}, {"params", params}});
    for (;;) {
        std::optional<Json> message = read_message(std::chrono::seconds(10));
        if (!message) throw std::runtime_error("no response to `" + method + "`");
        if (message->contains("id") && (*message)["id"] == id && !message->contains("method")) return *message;
        queued_.push_back(std::move(*message));
    }
}

std::optional<Json> LspClient::next_message(std::chrono::milliseconds timeout) {
    if (!queued_.empty()) {
        Json message = std::move(queued_.front());
        queued_.pop_front();
        return message;
    }
    return read_message(timeout);
}

std::optional<Json> LspClient::wait_notification(const std::string& method, std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    for (;;) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
        if (left.count() <= 0) return std::nullopt;
        std::optional<Json> message = next_message(left);
        if (!message) return std::nullopt;
        if (message->value("method", "") == method) return message;
    }
}

std::optional<Json> LspClient::read_message(std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    for (;;) {
        const std::size_t header_end = buffer_.find("\r\n\r\n");
        if (header_end != std::string::npos) {
            const std::string header = buffer_.substr(0, header_end);
            const std::size_t field = header.find("Content-Length: ");
            if (field == std::string::npos) throw std::runtime_error("server sent a header without Content-Length");
            const std::size_t length = std::stoul(header.substr(field + 16));
            if (buffer_.size() >= header_end + 4 + length) {
                Json message = Json::parse(buffer_.substr(header_end + 4, length));
                buffer_.erase(0, header_end + 4 + length);
                return message;
            }
        }
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
        if (left.count() <= 0 || !process_.read_some(buffer_, left)) return std::nullopt;
    }
}

Json LspClient::initialize() {
    Json response = request("initialize", {{"processId", nullptr}, {"rootUri", nullptr}, {"capabilities", Json::object()}});
    notify("initialized");
    return response;
}

Json LspClient::open(const std::string& uri, const std::string& text) {
    notify("textDocument/didOpen",
           {{"textDocument", {{"uri", uri}, {"languageId", "hatp"}, {"version", 1}, {"text", text}}}});
    std::optional<Json> published = wait_notification("textDocument/publishDiagnostics");
    if (!published) throw std::runtime_error("no diagnostics published for " + uri);
    return (*published)["params"];
}

Json text_position(const std::string& uri, int line, int character) {
    return {{"textDocument", {{"uri", uri}}}, {"position", {{"line", line}, {"character", character}}}};
}

} // namespace hatp_test
