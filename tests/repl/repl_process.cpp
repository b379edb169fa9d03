#include "repl_process.hpp"

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <random>
#include <stdexcept>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/ioctl.h>
#include <sys/wait.h>
#include <termios.h>
#include <unistd.h>

namespace repl_test {

namespace {

using Clock = std::chrono::steady_clock;

void check(bool ok, const char* what) {
    if (!ok) throw std::runtime_error(std::string(what) + ": " + std::strerror(errno));
}

} // namespace

bool pseudo_terminals_available() {
    const int master = ::posix_openpt(O_RDWR | O_NOCTTY);
    if (master < 0) return false;
    const bool usable = ::grantpt(master) == 0 && ::unlockpt(master) == 0 && ::ptsname(master) != nullptr;
    ::close(master);
    return usable;
}

ReplProcess::ReplProcess(const std::vector<std::string>& args, bool terminal,
                         const std::map<std::string, std::string>& environment)
    : terminal_(terminal) {
    int in_pipe[2] = {-1, -1}, out_pipe[2] = {-1, -1}, err_pipe[2] = {-1, -1};
    std::string slave_name;
    if (terminal) {
        const int master = ::posix_openpt(O_RDWR | O_NOCTTY);
        check(master >= 0, "posix_openpt");
        check(::grantpt(master) == 0 && ::unlockpt(master) == 0, "grantpt");
        slave_name = ::ptsname(master);
        in_ = out_fd_ = master;
    } else {
        check(::pipe(in_pipe) == 0 && ::pipe(out_pipe) == 0 && ::pipe(err_pipe) == 0, "pipe");
        in_ = in_pipe[1];
        out_fd_ = out_pipe[0];
        err_fd_ = err_pipe[0];
    }
    std::vector<std::string> argv_strings{HATP_BINARY};
    argv_strings.insert(argv_strings.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : argv_strings) argv.push_back(a.data());
    argv.push_back(nullptr);

    pid_ = ::fork();
    check(pid_ >= 0, "fork");
    if (pid_ == 0) {
        if (terminal) {
            ::setsid();
            const int slave = ::open(slave_name.c_str(), O_RDWR);
            if (slave < 0) ::_exit(127);
            ::ioctl(slave, TIOCSCTTY, 0);
            // A known size, so that line editing does not wrap the short lines of the test.
            struct winsize size {};
            size.ws_row = 40;
            size.ws_col = 200;
            ::ioctl(slave, TIOCSWINSZ, &size);
            ::dup2(slave, 0);
            ::dup2(slave, 1);
            ::dup2(slave, 2);
            if (slave > 2) ::close(slave);
            ::close(in_);
        } else {
            ::dup2(in_pipe[0], 0);
            ::dup2(out_pipe[1], 1);
            ::dup2(err_pipe[1], 2);
            for (int fd : {in_pipe[0], in_pipe[1], out_pipe[0], out_pipe[1], err_pipe[0], err_pipe[1]}) ::close(fd);
        }
        for (const auto& [name, value] : environment) ::setenv(name.c_str(), value.c_str(), 1);
        if (::chdir(HATP_SOURCE_DIR) != 0) ::_exit(127);
        ::execv(argv[0], argv.data());
        ::_exit(127);
    }
    if (!terminal) {
        ::close(in_pipe[0]);
        ::close(out_pipe[1]);
        ::close(err_pipe[1]);
    }
    ::signal(SIGPIPE, SIG_IGN);
}

ReplProcess::~ReplProcess() {
    if (pid_ > 0) {
        ::kill(pid_, SIGKILL);
        ::waitpid(pid_, nullptr, 0);
    }
    if (in_ >= 0) ::close(in_);
    if (out_fd_ >= 0 && out_fd_ != in_) ::close(out_fd_);
    if (err_fd_ >= 0) ::close(err_fd_);
}

void ReplProcess::send(const std::string& text) {
    std::size_t done = 0;
    while (done < text.size()) {
        const ssize_t n = ::write(in_, text.data() + done, text.size() - done);
        if (n <= 0) return;  // the program has gone: the output will tell
        done += static_cast<std::size_t>(n);
    }
}

bool ReplProcess::read_some(double seconds) {
    pollfd fds[2];
    nfds_t count = 0;
    if (out_fd_ >= 0) fds[count++] = pollfd{out_fd_, POLLIN, 0};
    if (err_fd_ >= 0) fds[count++] = pollfd{err_fd_, POLLIN, 0};
    if (count == 0) return false;
    const int ready = ::poll(fds, count, static_cast<int>(seconds * 1000));
    if (ready <= 0) return true;
    for (nfds_t k = 0; k < count; ++k) {
        if (!(fds[k].revents & (POLLIN | POLLHUP | POLLERR))) continue;
        char buffer[4096];
        const ssize_t n = ::read(fds[k].fd, buffer, sizeof buffer);
        if (n > 0) {
            (fds[k].fd == out_fd_ ? out_ : err_).append(buffer, static_cast<std::size_t>(n));
        } else {
            // End of this stream (a pty reports EIO once the program has closed it).
            if (fds[k].fd == out_fd_) {
                if (out_fd_ != in_) ::close(out_fd_);
                out_fd_ = -1;
            } else {
                ::close(err_fd_);
                err_fd_ = -1;
            }
        }
    }
    return out_fd_ >= 0 || err_fd_ >= 0;
}

bool ReplProcess::wait_for(const std::string& text, std::size_t from, double seconds) {
    const auto deadline = Clock::now() + std::chrono::duration<double>(seconds);
    while (out_.find(text, from) == std::string::npos) {
        if (Clock::now() > deadline) return false;
        if (!read_some(0.05) && out_.find(text, from) == std::string::npos) return false;
    }
    return true;
}

void ReplProcess::wait_quiet(std::size_t from, double quiet, double seconds) {
    const auto deadline = Clock::now() + std::chrono::duration<double>(seconds);
    auto last_change = Clock::now();
    std::size_t seen = out_.size();
    while (Clock::now() < deadline) {
        if (!read_some(0.05)) return;
        if (out_.size() != seen) {
            seen = out_.size();
            last_change = Clock::now();
        }
        if (out_.size() > from && Clock::now() - last_change > std::chrono::duration<double>(quiet)) return;
    }
}

int ReplProcess::finish(double seconds) {
    if (!terminal_ && in_ >= 0) {
        ::close(in_);
        in_ = -1;
    }
    const auto deadline = Clock::now() + std::chrono::duration<double>(seconds);
    while (Clock::now() < deadline && read_some(0.05)) {
    }
    int status = 0;
    for (;;) {
        const pid_t done = ::waitpid(pid_, &status, WNOHANG);
        if (done == pid_) break;
        if (Clock::now() > deadline) {
            ::kill(pid_, SIGKILL);
            ::waitpid(pid_, &status, 0);
            break;
        }
        ::usleep(10000);
    }
    pid_ = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TempDir::TempDir() {
    std::random_device seed;
    path = std::filesystem::temp_directory_path() / ("hatp-repl-test-" + std::to_string(::getpid()) + "-" +
                                                    std::to_string(seed()));
    std::filesystem::create_directories(path);
}

TempDir::~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path, ignored);
}

} // namespace repl_test
