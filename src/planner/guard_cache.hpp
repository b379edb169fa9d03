// Which methods of a task with many methods hold, kept up to date from state to state.
//
// A task like Preparing Box's `work` with one method per box (`when sent(b6) and not sent(b7)`)
// makes every refinement evaluate N guards, although consecutive states differ in a value or
// two. For such a task (at least `min_methods` methods), the cache keeps, per call, the truth
// value of each guard in the last state it was refined in and the sorted list of methods whose
// guard held. Refining the call in another stored state compares the two vectors (VectorStore
// compares chunk ids first), re-evaluates only the guards that read an instance that changed,
// and hands back the methods to try, in declaration order.
//
// Only guards whose reads are known statically are cached: attribute reads with constant
// arguments. A guard that reads through a parameter or a quantifier (`balls(b)`), calls an
// extern function (the host's function may change its answer) or failed to evaluate is
// *dynamic*: it stays in the list to try, and the refinement evaluates it every time, as it
// would without the cache. Guard values are pure functions of the state and the call, so a
// cached value is the value evaluation would give; the refinement's result is unchanged.
#pragma once

#include "common/errors.hpp"
#include "planner/vector_store.hpp"
#include "semantics/ir.hpp"

#include <algorithm>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

namespace hatp::planner {

class GuardCache {
public:
    static constexpr std::size_t min_methods = 16;

    explicit GuardCache(const ir::Domain& domain) : domain_(domain), tasks_(domain.tasks.size()) {}

    enum : std::uint8_t { fails = 0, holds = 1, dynamic = 2 };
    struct Selection {
        const std::vector<std::uint32_t>* methods;  // to try, in declaration order
        const std::vector<std::uint8_t>* known;      // per method: fails, holds or dynamic
    };

    // The methods of `call` (of task `task`) to try in stored vector `vector`; `evaluate(m)`
    // evaluates method m's guard in that vector's values (it may throw). Not applicable (methods
    // null): the task has too few methods.
    template <class Evaluate>
    Selection select(std::uint32_t call, std::int32_t task, std::uint32_t vector, const VectorStore& vectors,
                     Evaluate&& evaluate) {
        const auto& methods = domain_.tasks[static_cast<std::size_t>(task)].methods;
        if (methods.size() < min_methods) return {nullptr, nullptr};
        const TaskReads& reads = reads_of(task);
        Entry& entry = entries_[call];
        try {
            if (entry.vector < 0) {
                entry.known.assign(methods.size(), dynamic);
                for (std::size_t m = 0; m < methods.size(); ++m)
                    if (!reads.dynamic[m]) entry.known[m] = judge(evaluate, static_cast<std::uint32_t>(m));
                rebuild(entry);
            } else if (entry.vector != static_cast<std::int64_t>(vector)) {
                // Too many changes: judging every guard again is as cheap.
                if (!vectors.differences(static_cast<std::uint32_t>(entry.vector), vector, methods.size() / 4, changed_)) {
                    for (std::size_t m = 0; m < methods.size(); ++m)
                        if (!reads.dynamic[m]) entry.known[m] = judge(evaluate, static_cast<std::uint32_t>(m));
                    rebuild(entry);
                } else {
                    for (const auto instance : changed_) {
                        auto range = std::equal_range(reads.readers.begin(), reads.readers.end(),
                                                      std::pair<std::uint32_t, std::uint32_t>{instance, 0}, by_instance);
                        for (auto it = range.first; it != range.second; ++it) {
                            const std::uint32_t m = it->second;
                            if (entry.known[m] == dynamic) continue;
                            const std::uint8_t now = judge(evaluate, m);
                            if (now == entry.known[m]) continue;
                            // Keep `methods` sorted: a method enters it or leaves it.
                            const bool was_listed = entry.known[m] != fails, listed = now != fails;
                            entry.known[m] = now;
                            const auto at = std::lower_bound(entry.methods.begin(), entry.methods.end(), m);
                            if (listed && !was_listed) entry.methods.insert(at, m);
                            else if (!listed && was_listed) entry.methods.erase(at);
                        }
                    }
                }
            }
        } catch (...) {
            entry.vector = -1;  // half updated (a limit stopped an evaluation): start again next time
            throw;
        }
        entry.vector = vector;
        return {&entry.methods, &entry.known};
    }

    // Forgets every call's entry (another search's calls and vectors); what is known of the
    // domain's guards is kept.
    void clear() { entries_.clear(); }

    std::size_t bytes() const {
        std::size_t total = entries_.size() * (sizeof(Entry) + 32);
        for (const auto& [call, entry] : entries_) total += entry.known.capacity() + entry.methods.capacity() * 4;
        return total;
    }

private:
    struct Entry {
        std::int64_t vector = -1;  // the stored vector `known` describes
        std::vector<std::uint8_t> known;
        std::vector<std::uint32_t> methods;  // those that hold or are dynamic
    };
    struct TaskReads {
        bool computed = false;
        std::vector<std::uint8_t> dynamic;                            // per method
        std::vector<std::pair<std::uint32_t, std::uint32_t>> readers;  // (instance, method), sorted
    };
    static bool by_instance(const std::pair<std::uint32_t, std::uint32_t>& a, const std::pair<std::uint32_t, std::uint32_t>& b) {
        return a.first < b.first;
    }

    template <class Evaluate>
    static std::uint8_t judge(Evaluate& evaluate, std::uint32_t m) {
        try {
            return evaluate(m) ? holds : fails;
        } catch (const RuntimeError&) {
            return dynamic;  // the refinement evaluates it again and reports the error where it belongs
        }
    }

    static void rebuild(Entry& entry) {
        entry.methods.clear();
        for (std::size_t m = 0; m < entry.known.size(); ++m)
            if (entry.known[m] != fails) entry.methods.push_back(static_cast<std::uint32_t>(m));
    }

    const TaskReads& reads_of(std::int32_t task) {
        TaskReads& reads = tasks_[static_cast<std::size_t>(task)];
        if (reads.computed) return reads;
        reads.computed = true;
        const auto& methods = domain_.tasks[static_cast<std::size_t>(task)].methods;
        reads.dynamic.assign(methods.size(), 0);
        std::vector<ir::ExprId> pending;
        for (std::size_t m = 0; m < methods.size(); ++m) {
            if (methods[m].guard == ir::no_expr) continue;  // always holds: no read, never re-judged
            pending.assign(1, methods[m].guard);
            while (!pending.empty() && !reads.dynamic[m]) {
                const ir::Expr& e = domain_.exprs[static_cast<std::size_t>(pending.back())];
                pending.pop_back();
                if (e.op == ir::Expr::Op::read) reads.readers.emplace_back(static_cast<std::uint32_t>(e.value), static_cast<std::uint32_t>(m));
                if (e.op == ir::Expr::Op::read_indexed || e.op == ir::Expr::Op::call) reads.dynamic[m] = 1;
                for (std::int32_t k = 0; k < e.child_count; ++k)
                    pending.push_back(domain_.expr_children[static_cast<std::size_t>(e.first_child + k)]);
            }
        }
        std::sort(reads.readers.begin(), reads.readers.end());
        return reads;
    }

    const ir::Domain& domain_;
    std::vector<TaskReads> tasks_;
    std::unordered_map<std::uint32_t, Entry> entries_;  // by call
    std::vector<std::uint32_t> changed_;
};

} // namespace hatp::planner
