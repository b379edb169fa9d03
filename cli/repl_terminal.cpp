#include "repl_terminal.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>

#ifdef HATP_HAVE_LIBEDIT
#include <editline/readline.h>
#endif

namespace hatp::cli::repl {

#ifdef HATP_HAVE_LIBEDIT

namespace {

// readline's completion callbacks take no user data, so the session being completed for is
// reachable from here for the duration of `run_terminal` only.
Session* completing = nullptr;
std::vector<std::string> matches;

char* next_match(const char* /*text*/, int state) {
    static std::size_t next = 0;
    if (state == 0) next = 0;
    if (next >= matches.size()) return nullptr;
    return ::strdup(matches[next++].c_str());
}

char** complete(const char* text, int start, int /*end*/) {
    rl_attempted_completion_over = 1;  // no file-name completion when nothing matches
    if (!completing) return nullptr;
    const std::string before(rl_line_buffer, static_cast<std::size_t>(start));
    matches = completing->completions(before, text);
    if (matches.empty()) return nullptr;
    return rl_completion_matches(text, next_match);
}

std::string history_file() {
    const char* home = std::getenv("HOME");
    if (!home || !*home) return {};
    return std::string(home) + "/.hatp_history";
}

// Words end at spaces and `=`; parentheses and commas belong to instances like `balls(box1)`.
char word_breaks[] = " \t=";

} // namespace

void run_terminal(Session& session) {
    rl_readline_name = "hatp";
    rl_attempted_completion_function = complete;
    rl_completer_word_break_characters = word_breaks;
    completing = &session;
    using_history();
    stifle_history(1000);
    const std::string history = history_file();
    if (!history.empty()) read_history(history.c_str());

    std::fputs(session.position().c_str(), stdout);
    std::fputs("Type `help` for the commands.\n", stdout);
    std::string last_added;
    for (;;) {
        const std::string prompt = session.prompt();
        char* raw = readline(prompt.c_str());
        if (!raw) {
            std::fputs("\n", stdout);  // end of input (Ctrl-D): end the prompt's line
            break;
        }
        const std::string line(raw);
        std::free(raw);
        // Blank lines and a repeat of the line before are not worth a history entry.
        if (line.find_first_not_of(" \t") != std::string::npos && line != last_added) {
            add_history(line.c_str());
            last_added = line;
        }
        const Response response = session.execute(line);
        std::fputs(response.text.c_str(), stdout);
        std::fflush(stdout);
        if (response.quit) break;
    }
    if (!history.empty()) write_history(history.c_str());
    completing = nullptr;
}

#else

// Built without libedit: the same session on a terminal, with its prompt, over plain lines.
void run_terminal(Session& session) {
    std::fputs(session.position().c_str(), stdout);
    std::fputs("Type `help` for the commands.\n", stdout);
    std::string line;
    for (;;) {
        std::fputs(session.prompt().c_str(), stdout);
        std::fflush(stdout);
        if (!std::getline(std::cin, line)) {
            std::fputs("\n", stdout);
            break;
        }
        const Response response = session.execute(line);
        std::fputs(response.text.c_str(), stdout);
        std::fflush(stdout);
        if (response.quit) break;
    }
}

#endif

void run_plain(Session& session) {
    std::string line;
    while (std::getline(std::cin, line)) {
        const Response response = session.execute(line);
        std::fputs(response.text.c_str(), stdout);
        std::fflush(stdout);
        if (response.quit) break;
    }
}

} // namespace hatp::cli::repl
