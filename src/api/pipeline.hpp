// The front half of the pipeline shared by loading and editor analysis: parse, check, and keep
// one message per mistake.
#pragma once

#include "semantics/check.hpp"

#include <hatp/hatp.hpp>

#include <string_view>
#include <vector>

namespace hatp {

// Parses and checks `text`, appending sorted diagnostics. The domain is null when there are
// errors; after syntax errors, checker diagnostics that merely follow from declarations that
// failed to parse are dropped.
sema::CompileResult parse_and_check(std::string_view text, std::vector<Diagnostic>& diagnostics);

} // namespace hatp
