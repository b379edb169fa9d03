// The search's state registry: every truth, belief, call, agenda cell and search state as a
// dense interned id (Fast Downward's StateRegistry, for the HATP joint state).
//
// A search state is (truth, human belief, both agendas, who acts next, how many of each agent's
// last steps were WAIT/IDLE, the triggers' armed bits). Truths, beliefs and armed bits are
// interned vectors (VectorStore: shared chunks); an agenda is a persistent linked list of
// interned cells, each holding an interned call (an action or task with its argument values).
// The ids are strong types (`StateId`, `ListId`, `CallId`) so that a state cannot be passed where
// an agenda is meant. Equal things get equal ids, so comparing ids compares contents.
#pragma once

#include "planner/ids.hpp"
#include "planner/interner.hpp"
#include "planner/vector_store.hpp"
#include "planner/workspace.hpp"
#include "semantics/ir.hpp"

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace hatp::planner {

// A search state's contents (truth, belief and armed are VectorStore ids).
struct StateKey {
    std::uint32_t truth, belief;
    ListId agenda[2];
    int turn;
    int inactive[2];
    std::uint32_t armed;  // X2: vector id of the triggers' armed bits (1 armed), in declaration order
};

class StateSpace {
public:
    // `workspace`: memory left by an earlier search (SearchWorkspace), or null.
    StateSpace(const ir::Domain& domain, SearchWorkspace* workspace);
    // Gives the interners' memory to `workspace` (the space must not be used again).
    void release_to(SearchWorkspace& workspace);
    // Empty again, as constructed (Search::reset), keeping what a workspace would keep.
    void clear();

    // ---- states
    StateKey decode(StateId state) const;
    // The state's id (a new one when the state is new: side tables indexed by StateId grow to
    // state_count()).
    StateId intern_state(const StateKey& key);
    std::size_t state_count() const { return states_.size(); }

    // ---- calls and agendas
    CallId intern_call(bool is_action, std::int32_t target, const ir::Value* args, std::size_t count);
    CallId intern_call(std::span<const std::int64_t> sequence) { return CallId{calls_.intern(sequence)}; }
    std::span<const std::int64_t> call(CallId call) const { return calls_.get(call.value); }
    // Loads the call's arguments into `slots[0..n-1]`; returns (is_action, target).
    std::pair<bool, std::int32_t> load_call(CallId call, std::vector<ir::Value>& slots) const {
        const auto seq = calls_.get(call.value);
        for (std::size_t k = 1; k < seq.size(); ++k) slots[k - 1] = seq[k];
        return {(seq[0] & 1) != 0, static_cast<std::int32_t>(seq[0] >> 1)};
    }
    ListId cons(CallId call, ListId rest);
    CallId head(ListId list) const { return CallId{static_cast<std::uint32_t>(lists_.at(list.value, 0))}; }
    ListId tail(ListId list) const { return ListId{static_cast<std::uint32_t>(lists_.at(list.value, 1))}; }
    std::uint32_t length(ListId list) const { return list_length_[list.value]; }
    ListId empty_list() const { return empty_list_; }
    // `name(arg,…)` and `R:name(arg,…)` / `H:name(arg,…)`.
    std::string call_text(CallId call) const;
    std::string step_text(int agent, CallId call) const;

    // ---- truth, belief and armed vectors
    // `like`: a stored vector `v` was computed from, so that only the chunks that changed are hashed.
    // `changed`: see VectorStore::intern.
    std::uint32_t intern_vector(const std::vector<ir::Value>& v, std::int64_t like = -1,
                                const std::vector<std::uint32_t>* changed = nullptr) {
        return vectors_.intern(v.data(), v.size(), like, changed);
    }
    void load_vector(std::uint32_t id, std::vector<ir::Value>& out) const { vectors_.load(id, out); }
    // Loads stored vector `id` into `buffer`, which holds stored vector `*held` (or -1: unknown):
    // only the positions where the two differ are copied. `*held` becomes `id`.
    void load_into(std::uint32_t id, std::vector<ir::Value>& buffer, std::int64_t* held);
    const VectorStore& vectors() const { return vectors_; }

    std::size_t bytes() const { return vectors_.bytes() + calls_.bytes() + lists_.bytes() + states_.bytes(); }

private:
    const ir::Domain& domain_;
    VectorStore vectors_;  // truths, beliefs, armed bits
    SequenceInterner calls_, lists_, states_;
    std::vector<std::uint32_t> list_length_;
    ListId empty_list_{};
};

} // namespace hatp::planner
