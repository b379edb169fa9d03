// Random domains for the differential test.
//
// `generate_domain(seed)` writes a small `.hatp` domain with its problems: two or three places,
// bool and int attributes that are observable (at a place or where an attribute says),
// inferable or hidden, one attribute with a place parameter, actions of both agents with
// `=`/`+=`/`-=`/`if`/`forall` effects, preconditions and `done` clauses, tasks with guarded,
// empty and recursive methods (so the human and the robot can cycle), a parameterised task,
// triggers (sometimes two of one agent), refutable observable attributes, method weights,
// state-dependent costs, problem goals, communication with and without `about`, and problems
// whose human belief diverges from the truth. The same seed always gives the same text (the generator has its own
// pseudo-random numbers, not the standard distributions, which differ between libraries).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace differential {

struct GeneratedDomain {
    std::string text;
    std::vector<std::string> problems;
};

GeneratedDomain generate_domain(std::uint64_t seed);

} // namespace differential
