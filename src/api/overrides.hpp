// Problems changed by the host: a problem of the domain with `ProblemOverrides` (hatp.hpp)
// applied, turned from the texts an embedder writes (`at(robot)`, `kitchen`, `move(kitchen)`)
// into the IR's numbers, so that a robot can plan from what it perceives without generating
// `.hatp` text. Also the one place that reads a value written for an attribute instance, shared
// with the stepper's what-if `set`.
#pragma once

#include "semantics/ir.hpp"

#include <hatp/hatp.hpp>

#include <optional>
#include <string>
#include <string_view>

namespace hatp::overrides {

// The instance written `text` (spaces ignored), if there is one.
std::optional<ir::InstanceId> find_instance(const ir::Domain& domain, std::string_view text);

// The value `text` denotes for `instance` (`true`, `3`, `kitchen`), or nullopt with `error` set.
std::optional<ir::Value> parse_value(const ir::Domain& domain, ir::InstanceId instance, std::string_view text,
                                     std::string& error);

// `base` with `changes` applied, or nullopt with `error` saying what does not fit the domain.
std::optional<ir::Problem> apply(const ir::Domain& domain, const ir::Problem& base, const ProblemOverrides& changes,
                                 std::string& error);

}  // namespace hatp::overrides
