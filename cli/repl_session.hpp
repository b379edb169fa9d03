// The REPL's session: one command line in, one response out (docs/repl.md).
//
// A session holds the loaded file and a `hatp::Stepper` for the current problem. It parses a
// command (unambiguous prefixes accepted), asks the stepper, and formats the answer as text; the
// planning itself is all in the library. Terminal handling (line editing, history, completion)
// lives in repl_terminal, which calls `execute`, `prompt` and `completions`; a scripted session
// reads plain lines and prints each response as it is.
#pragma once

#include <hatp/hatp.hpp>

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace hatp::cli::repl {

struct Response {
    std::string text;   // what to print (ends with a newline unless empty)
    bool quit = false;  // the session is over
};

class Session {
public:
    // `domain` was loaded from `path`; `problem` is the problem to start with (empty: the first).
    Session(std::string path, std::shared_ptr<Domain> domain, const std::string& problem, const PlanOptions& options);

    Response execute(std::string_view line);
    // `[3 human]> `, `[9 end]> `, or `[no problem]> `.
    std::string prompt() const;
    // Words that may replace `word` (the word being typed) after `before` (the line up to it).
    std::vector<std::string> completions(std::string_view before, std::string_view word) const;
    // One line on where the session stands (the terminal's greeting).
    std::string position() const;

    static const std::vector<std::string>& command_names();

private:
    std::string cmd_help() const;
    std::string cmd_problems() const;
    std::string cmd_problem(std::string_view name);
    std::string cmd_state() const;
    std::string cmd_belief() const;
    std::string cmd_diff() const;
    std::string cmd_agenda() const;
    std::string cmd_options();
    std::string cmd_step(std::string_view argument);
    std::string cmd_back();
    std::string cmd_run();
    std::string cmd_tree();
    std::string cmd_why();
    std::string why_delay(const StepperExplanation& why) const;
    std::string cmd_set(std::string_view arguments);
    std::string cmd_reload();

    std::string path_;
    std::shared_ptr<Domain> domain_;
    PlanOptions options_;
    std::unique_ptr<Stepper> stepper_;  // null when the file has no problem
};

} // namespace hatp::cli::repl
