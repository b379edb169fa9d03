// What a `hatp::Domain` holds behind the public header: the source, the compiled IR shared by
// every plan, and the host functions registered for `extern function`s.
#pragma once

#include "semantics/ir.hpp"

#include <hatp/hatp.hpp>

#include <memory>
#include <string>
#include <vector>

namespace hatp {

struct Domain::Impl {
    std::string text;
    std::shared_ptr<const ir::Domain> ir;
    std::vector<HostFunction> functions;  // parallel to ir->functions

    // The index of a problem / sweep by name, or -1.
    int problem_index(std::string_view name) const;
    int sweep_index(std::string_view name) const;
};

} // namespace hatp
