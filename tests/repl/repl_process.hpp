// Driving a running `hatp repl` from the tests: over pipes (scripted sessions, where the test
// may change a file between two commands) or over a pseudo-terminal (line editing, history,
// completion). Reads wait with a deadline, so a hang fails a test instead of stalling the suite.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace repl_test {

class ReplProcess {
public:
    // Starts HATP_BINARY with `args` in HATP_SOURCE_DIR, with `environment` added. On a terminal:
    // stdin, stdout and stderr are one pseudo-terminal; otherwise three pipes.
    ReplProcess(const std::vector<std::string>& args, bool terminal,
                const std::map<std::string, std::string>& environment = {});
    ~ReplProcess();
    ReplProcess(const ReplProcess&) = delete;
    ReplProcess& operator=(const ReplProcess&) = delete;

    void send(const std::string& text);
    // Reads until the output so far contains `text` (after `from`); false at the deadline or
    // when the program ends first.
    bool wait_for(const std::string& text, std::size_t from = 0, double seconds = 30);
    // Reads until nothing arrives for `quiet` seconds (at least one byte must have arrived since
    // `from`, or the deadline passes).
    void wait_quiet(std::size_t from, double quiet = 0.3, double seconds = 30);
    // Closes stdin (pipes only) and reads everything until the program exits; its exit status.
    int finish(double seconds = 60);

    const std::string& out() const { return out_; }
    const std::string& err() const { return err_; }

private:
    bool read_some(double seconds);  // false when the program's output ended
    int pid_ = -1;
    int in_ = -1, out_fd_ = -1, err_fd_ = -1;
    bool terminal_ = false;
    std::string out_, err_;
};

bool pseudo_terminals_available();

// A fresh temporary directory, removed with its contents at the end.
struct TempDir {
    TempDir();
    ~TempDir();
    std::filesystem::path path;
};

} // namespace repl_test
