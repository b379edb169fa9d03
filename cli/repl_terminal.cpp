#include "repl_terminal.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#ifdef HATP_HAVE_LIBEDIT
#include <dlfcn.h>
#include <editline/readline.h>
#endif

namespace hatp::cli::repl {

namespace {

// The terminal front end without line editing: the session's greeting and prompt over plain lines.
void run_plain_terminal(Session& session) {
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

#ifdef HATP_HAVE_LIBEDIT

// libedit's shared library, by the soname of the version whose headers we were built with
// (Debian's libedit2).
constexpr const char* libedit_soname = "libedit.so.2";

// libedit's readline interface, resolved in the loaded library: the functions and variables the
// terminal front end uses, typed as readline.h declares them (decltype names them without
// referring to them, so the program does not link libedit).
struct LineEditor {
    decltype(&::readline) readline = nullptr;
    decltype(&::using_history) using_history = nullptr;
    decltype(&::stifle_history) stifle_history = nullptr;
    decltype(&::read_history) read_history = nullptr;
    decltype(&::write_history) write_history = nullptr;
    decltype(&::add_history) add_history = nullptr;
    decltype(&::rl_completion_matches) completion_matches = nullptr;
    decltype(&::rl_readline_name) readline_name = nullptr;
    decltype(&::rl_attempted_completion_function) attempted_completion_function = nullptr;
    decltype(&::rl_completer_word_break_characters) completer_word_break_characters = nullptr;
    decltype(&::rl_attempted_completion_over) attempted_completion_over = nullptr;
    decltype(&::rl_line_buffer) line_buffer = nullptr;
};

// The line editor, or nothing when libedit cannot be loaded or lacks one of them. The library
// stays loaded until the program ends (readline may have set up the terminal and its handlers).
std::optional<LineEditor> load_line_editor() {
    void* library = ::dlopen(libedit_soname, RTLD_NOW | RTLD_LOCAL);
    if (!library) return std::nullopt;
    LineEditor editor;
    bool complete = true;
    auto resolve = [&](auto& pointer, const char* name) {
        void* symbol = ::dlsym(library, name);
        static_assert(sizeof pointer == sizeof symbol);
        std::memcpy(&pointer, &symbol, sizeof pointer);  // POSIX: a symbol's address as a function pointer
        if (!symbol) complete = false;
    };
    resolve(editor.readline, "readline");
    resolve(editor.using_history, "using_history");
    resolve(editor.stifle_history, "stifle_history");
    resolve(editor.read_history, "read_history");
    resolve(editor.write_history, "write_history");
    resolve(editor.add_history, "add_history");
    resolve(editor.completion_matches, "rl_completion_matches");
    resolve(editor.readline_name, "rl_readline_name");
    resolve(editor.attempted_completion_function, "rl_attempted_completion_function");
    resolve(editor.completer_word_break_characters, "rl_completer_word_break_characters");
    resolve(editor.attempted_completion_over, "rl_attempted_completion_over");
    resolve(editor.line_buffer, "rl_line_buffer");
    if (!complete) {
        ::dlclose(library);
        return std::nullopt;
    }
    return editor;
}

// readline's completion callbacks take no user data, so the session being completed for (and
// the editor completing) are reachable from here for the duration of `run_edited` only.
Session* completing = nullptr;
const LineEditor* completing_editor = nullptr;
std::vector<std::string> matches;

char* next_match(const char* /*text*/, int state) {
    static std::size_t next = 0;
    if (state == 0) next = 0;
    if (next >= matches.size()) return nullptr;
    return ::strdup(matches[next++].c_str());
}

char** complete(const char* text, int start, int /*end*/) {
    if (!completing || !completing_editor) return nullptr;
    *completing_editor->attempted_completion_over = 1;  // no file-name completion when nothing matches
    const std::string before(*completing_editor->line_buffer, static_cast<std::size_t>(start));
    matches = completing->completions(before, text);
    if (matches.empty()) return nullptr;
    return completing_editor->completion_matches(text, next_match);
}

std::string history_file() {
    const char* home = std::getenv("HOME");
    if (!home || !*home) return {};
    return std::string(home) + "/.hatp_history";
}

// Words end at spaces and `=`; parentheses and commas belong to instances like `balls(box1)`.
char word_breaks[] = " \t=";

void run_edited(Session& session, const LineEditor& editor) {
    *editor.readline_name = "hatp";
    *editor.attempted_completion_function = complete;
    *editor.completer_word_break_characters = word_breaks;
    completing = &session;
    completing_editor = &editor;
    editor.using_history();
    editor.stifle_history(1000);
    const std::string history = history_file();
    if (!history.empty()) editor.read_history(history.c_str());

    std::fputs(session.position().c_str(), stdout);
    std::fputs("Type `help` for the commands.\n", stdout);
    std::string last_added;
    for (;;) {
        const std::string prompt = session.prompt();
        char* raw = editor.readline(prompt.c_str());
        if (!raw) {
            std::fputs("\n", stdout);  // end of input (Ctrl-D): end the prompt's line
            break;
        }
        const std::string line(raw);
        std::free(raw);
        // Blank lines and a repeat of the line before are not worth a history entry.
        if (line.find_first_not_of(" \t") != std::string::npos && line != last_added) {
            editor.add_history(line.c_str());
            last_added = line;
        }
        const Response response = session.execute(line);
        std::fputs(response.text.c_str(), stdout);
        std::fflush(stdout);
        if (response.quit) break;
    }
    if (!history.empty()) editor.write_history(history.c_str());
    completing = nullptr;
    completing_editor = nullptr;
}

#endif

} // namespace

void run_terminal(Session& session) {
#ifdef HATP_HAVE_LIBEDIT
    // Without the library the terminal is read as in a build without libedit.
    static const std::optional<LineEditor> editor = load_line_editor();
    if (editor) {
        run_edited(session, *editor);
        return;
    }
#endif
    run_plain_terminal(session);
}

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
