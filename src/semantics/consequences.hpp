// One mistake, one message: which of the checker's diagnostics follow from a syntax error.
//
// A declaration that failed to parse is missing from the module, so the checker may report what
// it would have declared as unknown ("unknown agent `robot`"), or its absence as a structural
// mistake ("not exactly one controllable agent"). Those are consequences of the syntax error, not
// new mistakes, and are dropped; every other diagnostic is kept, so a file with five independent
// mistakes still gets five messages. When the text is incomplete (a syntax error at its very end,
// or a block comment that runs to it), whatever is missing may be in the part not yet written:
// then every diagnostic that can be a consequence is one. Otherwise a diagnostic is a consequence only when its code
// can be one (the registry's `can_follow_missing_declaration`) and the skipped text could have caused it:
//   - an unknown name: the name is a word of a skipped declaration;
//   - an unused declaration (W0001): the name is a word of any skipped text (a use was lost);
//   - the agent count (E0401/E0402), the position attribute (E0405), the `domain` (E0411): a
//     skipped declaration starts with `agent`, `attribute` or `domain`;
//   - instances left without a value (E0501): text was skipped inside a problem;
//   - a task without a method (E0404), a sweep without a dimension (E0511): text was skipped
//     inside the task or the sweep (a broken method or `vary`);
//   - the other warnings, which weigh the whole domain: any text was skipped.
#pragma once

#include "parser/ast.hpp"

#include <hatp/hatp.hpp>

#include <string_view>
#include <vector>

namespace hatp::sema {

// Removes from diagnostics[first...] those that follow from the module's skipped text.
void drop_consequences_of_skipped_text(const syntax::Module& module, std::string_view text,
                                       std::vector<Diagnostic>& diagnostics, std::size_t first);

} // namespace hatp::sema
