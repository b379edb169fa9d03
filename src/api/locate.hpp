// Source positions in run-time failures: the evaluator knows only the byte offset of the
// expression that failed (the IR keeps no text), so the API, which holds the domain's text,
// turns every `(at byte N)` of a failure message into `(at line L, column C)` before a policy
// or a stepper's answer reaches the caller.
#pragma once

#include <hatp/hatp.hpp>

#include <string>
#include <string_view>

namespace hatp::locate {

// `message` with each `(at byte N)` replaced by `(at line L, column C)` of `text`.
std::string message(std::string message, std::string_view text);
void failure(Failure& failure, std::string_view text);
// Every failure of the policy (its own and its nodes').
void policy(Policy& policy, std::string_view text);

} // namespace hatp::locate
