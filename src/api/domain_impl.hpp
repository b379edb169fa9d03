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
    // "; did you mean `base`?" for an unknown problem / sweep name close to a known one, else "".
    std::string problem_suggestion(std::string_view name) const;
    std::string sweep_suggestion(std::string_view name) const;
};

// The way into a `Domain`'s internals, for the library's own modules and its tests: the public
// header declares only that it exists.
struct DomainAccess {
    static const Domain::Impl& impl(const Domain& domain) { return *domain.impl_; }
};
inline const Domain::Impl& impl_of(const Domain& domain) { return DomainAccess::impl(domain); }

} // namespace hatp
