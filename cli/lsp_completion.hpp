// Completion for `.hatp` documents: which names and keywords fit at a cursor position.
//
// The analysis knows every declaration, but not what the user is in the middle of typing — the
// text is usually unfinished there. So the context comes from the text before the cursor, read
// with a small lexer that skips comments and tracks the open `{` blocks with the statement that
// opened each: at the start of a statement in an action the clauses (`pre`, `done`, …) fit; in a
// method, trigger or agenda the tasks and actions of that agent; after `by` the agents; after a
// `:` in a parameter list the types; in an expression the constants, attributes, functions and
// the parameters of the enclosing declaration. The client filters by the word being typed.
#pragma once

#include "lsp_jsonrpc.hpp"

#include <hatp/hatp.hpp>

#include <cstdint>
#include <string_view>

namespace hatp::lsp {

// `CompletionItem[]` for the cursor at byte `offset` of `text`, whose analysis is `analysis`.
Json completion_items(std::string_view text, const Analysis& analysis, std::uint32_t offset);

} // namespace hatp::lsp
