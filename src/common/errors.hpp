// The library's exception types: one hierarchy, derived from std::exception, caught by type.
//
// Exceptions are how the library's internals unwind out of deep work (an expression nested in a
// refinement in a search); they never cross the public API. Each entry point turns them into the
// values the header promises: a run-time error of the domain ends one branch with failure ERROR,
// a limit ends the whole plan with status LIMIT, and running out of memory (std::bad_alloc, not
// ours) is reported as exactly that (`out_of_memory_message`). A handler names the type it means;
// a `catch (...)` that guesses what it caught is a bug.
#pragma once

#include <exception>
#include <string>
#include <utility>

namespace hatp {

// The base of every exception the library throws.
class Error : public std::exception {
public:
    explicit Error(std::string text) : message(std::move(text)) {}
    const char* what() const noexcept override { return message.c_str(); }

    std::string message;  // lowercase, for the user, code in backticks
};

// A run-time error of the domain being planned: a value outside a parameter's type, an arithmetic
// overflow, two assignments to one instance, an extern function without implementation, runaway
// recursion. The planner catches it where a branch is computed and ends that branch with ERROR.
class RuntimeError : public Error {
public:
    using Error::Error;
};

// A limit was reached: the caller's (nodes, time) or one of the library's own budgets (memory,
// evaluation steps of one expression, the size of a refinement or of a policy). It ends the whole
// plan (or stepper request) with status LIMIT, never just a branch.
class LimitReached : public Error {
public:
    using Error::Error;
};

// What to tell the user when std::bad_alloc stopped `what` (e.g. "planning `p`").
inline std::string out_of_memory_message(const std::string& what) {
    return "out of memory (std::bad_alloc) while " + what;
}

}  // namespace hatp
