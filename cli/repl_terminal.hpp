// The REPL's two front ends: line editing on a terminal, plain lines otherwise.
//
// On a terminal (stdin is a tty) the session reads lines with libedit: a prompt with the step
// number and who acts next, history kept in ~/.hatp_history, and tab completion of commands,
// problem names, attribute instances and values (asked of the session). Otherwise it reads plain
// lines and prints each response as it is, with no prompt, so a session can be scripted and its
// output compared. Both end at `quit` or at the end of input. libedit is not linked: the terminal
// front end loads it (dlopen) when it starts, so that no other command pays for loading it and
// what it needs. Built without libedit (CMake option HATP_LIBEDIT, or its headers missing), or
// when the library cannot be loaded, the terminal front end keeps the prompt and reads plain
// lines.
#pragma once

#include "repl_session.hpp"

namespace hatp::cli::repl {

void run_terminal(Session& session);
void run_plain(Session& session);

} // namespace hatp::cli::repl
