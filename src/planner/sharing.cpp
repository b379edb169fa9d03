// Sharing that never changes an answer (extensions.md X8.1; docs/planning.md §6).
//
// The depth-first search in search.cpp stores each state's result and reuses it where the state
// comes up again. The plain tree search decides every LOOP by whether a state it meets is on the
// path above, so a stored result is its answer exactly where the states the result went through
// that are on the path are the ones that were there when it was computed. Only *cyclic* states
// (whose own search met a LOOP) are recorded: a state whose search met none cannot lie on a cycle
// with anything above it. In a domain without cycles nothing is ever recorded and sharing is as
// cheap as before.
#include "planner/search.hpp"

#include <algorithm>
#include <limits>

namespace hatp::planner {

// Called when `state` is finished at stack depth `depth`; its frame collected, from
// `visited_begin` on `visited_stack_`, the cyclic states its search went through.
void Search::store_record(StateId state, std::uint32_t visited_begin, std::uint32_t depth) {
    // A state searched again overwrites its record in place when it fits, so repeated
    // searches of the same cyclic states do not grow the pool.
    StateInfo& record = info(state);
    const std::uint32_t old_begin = record.visited.first;
    const std::uint32_t old_capacity = record.above.second - old_begin;
    record.visited = record.above = {0, 0};
    if (visited_stack_.size() > visited_begin) {
        // A LOOP was met below: this state is cyclic. Its cyclic states stay on the stack for
        // the parent's set; the result keeps its own copy, and the subset that was above it
        // on this path, to be checked where it is reused.
        visited_stack_.push_back(state.value);
        const auto first = visited_stack_.begin() + visited_begin;
        std::sort(first, visited_stack_.end());
        visited_stack_.erase(std::unique(first, visited_stack_.end()), visited_stack_.end());
        record_.assign(first, visited_stack_.end());
        const auto visited_count = static_cast<std::uint32_t>(record_.size());
        for (std::uint32_t k = 0; k < visited_count; ++k) {
            const std::uint32_t v = record_[k];
            if (info_[v].status == Status::on_stack && info_[v].depth < depth) record_.push_back(v);
        }
        std::uint32_t begin = old_begin;
        if (record_.size() <= old_capacity) {
            std::copy(record_.begin(), record_.end(), visited_pool_.begin() + begin);
        } else {
            begin = static_cast<std::uint32_t>(visited_pool_.size());
            visited_pool_.insert(visited_pool_.end(), record_.begin(), record_.end());
        }
        record.visited = {begin, begin + visited_count};
        record.above = {begin + visited_count, begin + static_cast<std::uint32_t>(record_.size())};
    }
}

// The tree search from `state` decides every LOOP by whether a state it meets is on the path
// above. Of the states it meets, only the recorded cyclic ones can be there; so the stored result
// is the tree search's exactly when the recorded states on the path now are the ones that were
// on the path when it was computed (none, for a shared result).
bool Search::reusable_here(StateId state) const {
    const auto [begin, end] = info(state).visited;
    auto above = info(state).above.first;
    const auto above_end = info(state).above.second;
    for (auto k = begin; k < end; ++k) {
        const std::uint32_t v = visited_pool_[k];
        const bool was_above = above < above_end && visited_pool_[above] == v;
        if (was_above) ++above;
        if ((info_[v].status == Status::on_stack) != was_above) return false;
    }
    return true;
}

// Reusing `child`'s result here: its cyclic states become part of the reusing frame's set, and
// the result's dependence on states above it carries over. Returns the shallowest depth among
// those states (the maximum depth when there is none).
std::uint32_t Search::reuse_record(StateId child) {
    const auto [begin, end] = info(child).visited;
    visited_stack_.insert(visited_stack_.end(), visited_pool_.begin() + begin, visited_pool_.begin() + end);
    std::uint32_t shallowest = std::numeric_limits<std::uint32_t>::max();
    for (auto k = info(child).above.first; k < info(child).above.second; ++k)
        shallowest = std::min(shallowest, info_[visited_pool_[k]].depth);
    return shallowest;
}

} // namespace hatp::planner
