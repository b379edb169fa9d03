// posix_spawn with one pipe per output stream, drained together with poll() so that a child
// filling one pipe while we wait on the other cannot deadlock.
#include "run_program.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <stdexcept>

extern char** environ;

namespace hatp_test {
namespace {

std::vector<std::string> child_environment(const std::map<std::string, std::optional<std::string>>& changes) {
    std::vector<std::string> env;
    for (char** entry = environ; *entry != nullptr; ++entry) {
        const std::string variable = *entry;
        const std::string name = variable.substr(0, variable.find('='));
        if (changes.count(name) == 0) env.push_back(variable);
    }
    for (const auto& [name, value] : changes)
        if (value) env.push_back(name + "=" + *value);
    return env;
}

void check(bool ok, const char* what) {
    if (!ok) throw std::runtime_error(std::string(what) + ": " + std::strerror(errno));
}

std::string without_carriage_returns(std::string text) {
    std::string out;
    for (char c : text)
        if (c != '\r') out += c;
    return out;
}

} // namespace

bool pseudo_terminals_available() {
    const int master = ::posix_openpt(O_RDWR | O_NOCTTY | O_CLOEXEC);
    if (master < 0) return false;
    const bool usable = ::grantpt(master) == 0 && ::unlockpt(master) == 0 && ::ptsname(master) != nullptr;
    ::close(master);
    return usable;
}

RunResult run_hatp(const std::vector<std::string>& args, const RunOptions& options) {
    int in_pipe[2], out_pipe[2], err_pipe[2] = {-1, -1};
    check(::pipe2(in_pipe, O_CLOEXEC) == 0, "pipe");
    check(::pipe2(out_pipe, O_CLOEXEC) == 0, "pipe");
    int terminal_master = -1;
    std::string terminal_name;
    if (options.stderr_on_terminal) {
        terminal_master = ::posix_openpt(O_RDWR | O_NOCTTY | O_CLOEXEC);
        check(terminal_master >= 0, "posix_openpt");
        check(::grantpt(terminal_master) == 0 && ::unlockpt(terminal_master) == 0, "grantpt");
        terminal_name = ::ptsname(terminal_master);
    } else {
        check(::pipe2(err_pipe, O_CLOEXEC) == 0, "pipe");
    }

    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, in_pipe[0], STDIN_FILENO);
    posix_spawn_file_actions_adddup2(&actions, out_pipe[1], STDOUT_FILENO);
    if (options.stderr_on_terminal)
        posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, terminal_name.c_str(), O_RDWR | O_NOCTTY, 0);
    else
        posix_spawn_file_actions_adddup2(&actions, err_pipe[1], STDERR_FILENO);

    std::vector<std::string> argv_strings = {HATP_BINARY};
    argv_strings.insert(argv_strings.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : argv_strings) argv.push_back(a.data());
    argv.push_back(nullptr);
    std::vector<std::string> env_strings = child_environment(options.environment);
    std::vector<char*> envp;
    for (auto& e : env_strings) envp.push_back(e.data());
    envp.push_back(nullptr);

    pid_t pid = 0;
    const int spawned = ::posix_spawn(&pid, HATP_BINARY, &actions, nullptr, argv.data(), envp.data());
    posix_spawn_file_actions_destroy(&actions);
    ::close(in_pipe[0]);
    ::close(out_pipe[1]);
    if (err_pipe[1] >= 0) ::close(err_pipe[1]);
    if (spawned != 0) throw std::runtime_error(std::string("posix_spawn: ") + std::strerror(spawned));

    // Feed stdin (small texts in tests), ignoring a child that does not read it.
    ::signal(SIGPIPE, SIG_IGN);
    for (std::size_t done = 0; done < options.stdin_text.size();) {
        const ssize_t n = ::write(in_pipe[1], options.stdin_text.data() + done, options.stdin_text.size() - done);
        if (n <= 0) break;
        done += static_cast<std::size_t>(n);
    }
    ::close(in_pipe[1]);

    RunResult result;
    const int err_fd = options.stderr_on_terminal ? terminal_master : err_pipe[0];
    struct Stream {
        int fd;
        std::string* text;
    } streams[2] = {{out_pipe[0], &result.out}, {err_fd, &result.err}};
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(options.timeout_seconds);
    int open_streams = 2;
    while (open_streams > 0) {
        pollfd fds[2];
        for (int i = 0; i < 2; ++i) fds[i] = {streams[i].fd, POLLIN, 0};
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
        if (left.count() <= 0) {
            result.timed_out = true;
            ::kill(pid, SIGKILL);
            break;
        }
        const int ready = ::poll(fds, 2, static_cast<int>(std::min<long long>(left.count(), 1000)));
        if (ready < 0 && errno == EINTR) continue;
        check(ready >= 0, "poll");
        for (int i = 0; i < 2; ++i) {
            if (streams[i].fd < 0 || fds[i].revents == 0) continue;
            char buffer[65536];
            const ssize_t n = ::read(streams[i].fd, buffer, sizeof buffer);
            if (n > 0) {
                streams[i].text->append(buffer, static_cast<std::size_t>(n));
            } else if (n == 0 || errno != EINTR) {
                // End of file. A pseudo-terminal reports EIO once the child has closed its side;
                // glibc's posix_spawn returns only after the child opened it, so this cannot be
                // seen before the child starts writing.
                ::close(streams[i].fd);
                streams[i].fd = -1;
                --open_streams;
            }
        }
    }
    for (auto& stream : streams)
        if (stream.fd >= 0) ::close(stream.fd);

    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    result.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
    if (options.stderr_on_terminal) result.err = without_carriage_returns(result.err);
    return result;
}

TempDir::TempDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "hatp-cli-test-XXXXXX").string();
    check(::mkdtemp(pattern.data()) != nullptr, "mkdtemp");
    path_ = pattern;
}

TempDir::~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
}

std::string TempDir::write(const std::string& name, const std::string& text) const {
    const auto file = path_ / name;
    std::ofstream out(file, std::ios::binary);
    out << text;
    if (!out) throw std::runtime_error("cannot write " + file.string());
    return file.string();
}

} // namespace hatp_test
