// Running the real `hatp` program from tests: its stdout and stderr captured separately, its exit
// code, an optional stdin text and environment changes, and optionally a pseudo-terminal on
// stderr (to test what the program does "on a terminal": human diagnostics, colour, progress).
// A program that runs longer than the timeout is killed and reported as such, so a hang fails a
// test instead of stalling the suite.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace hatp_test {

struct RunOptions {
    std::string stdin_text;
    // Variables to set (a value) or remove (std::nullopt) in the child's environment.
    std::map<std::string, std::optional<std::string>> environment;
    bool stderr_on_terminal = false;  // stderr is a pseudo-terminal; "\r\n" is read back as "\n"
    double timeout_seconds = 120;
};

struct RunResult {
    int exit_code = -1;    // the exit status, or -1 when killed by a signal
    int signal = 0;        // the signal that ended it, if any
    bool timed_out = false;
    std::string out;
    std::string err;
};

// Whether this machine can open a pseudo-terminal (some containers have no /dev/pts).
bool pseudo_terminals_available();

// Runs HATP_BINARY with `args` (the program name is added).
RunResult run_hatp(const std::vector<std::string>& args, const RunOptions& options = {});

// A fresh directory under the system's temporary directory, removed with everything in it when
// the object goes.
class TempDir {
public:
    TempDir();
    ~TempDir();
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    const std::filesystem::path& path() const { return path_; }
    // Writes `text` to `name` inside the directory and returns the file's path.
    std::string write(const std::string& name, const std::string& text) const;

private:
    std::filesystem::path path_;
};

} // namespace hatp_test
