// "Did you mean `action`?" for a misspelt keyword: the parser records where it expected one of a
// few keywords and met a word instead (`actoin`, `uncontrolable`, `effects`); this adds to that
// syntax error a help note naming the closest keyword, with the same rule as the checker's name
// suggestions (suggest.hpp), and a replacement editors offer as a fix.
#pragma once

#include "parser/ast.hpp"

#include <hatp/hatp.hpp>

#include <string_view>
#include <vector>

namespace hatp::sema {

void suggest_misspelt_keywords(const syntax::Module& module, std::string_view text, std::vector<Diagnostic>& diagnostics);

} // namespace hatp::sema
