// The search's typed ids: dense 32-bit numbers of interned things (state_space.hpp), each its own
// type so that a state cannot be passed where an agenda or a call is meant.
#pragma once

#include <cstdint>

namespace hatp::planner {

// A strong typedef over a dense 32-bit id: compared and hashed by value, converted explicitly.
template <class Tag>
struct Id {
    std::uint32_t value = 0;
    friend bool operator==(Id a, Id b) { return a.value == b.value; }
    friend bool operator!=(Id a, Id b) { return a.value != b.value; }
};
using StateId = Id<struct StateTag>;  // an interned search state
using ListId = Id<struct ListTag>;    // an interned agenda list cell (or the empty list)
using CallId = Id<struct CallTag>;    // an interned call: an action or a task with its arguments

} // namespace hatp::planner
