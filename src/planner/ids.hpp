// The search's typed ids: dense 32-bit numbers of interned things (state_space.hpp), each its own
// type so that a state cannot be passed where an agenda, a call or a vector is meant.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>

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
// An interned vector of instance values (a truth, a belief, the triggers' armed bits). The search
// core still keeps these as bare numbers in its keys and steps (StateKey, StepRec); the stepper's
// interface (Search::explore_*) hands them out typed.
using VectorId = Id<struct VectorTag>;

// Hashing by value, for the callers' sets and maps of ids.
struct IdHash {
    template <class Tag>
    std::size_t operator()(Id<Tag> id) const noexcept { return std::hash<std::uint32_t>{}(id.value); }
};

} // namespace hatp::planner
