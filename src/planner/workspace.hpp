// Memory one search hands to the next, so that a sweep's many small searches do not each grow
// their tables from empty and free them again.
//
// A sweep plans hundreds of problems of one domain; most of a small search's allocations were its
// interners' tables and pools growing from nothing (about half of the allocations of a cooking
// plan). A SearchWorkspace keeps that memory between the searches of one thread: a Search given
// one takes its storage (emptied, capacity kept) and gives it back when it ends. A sweep's
// workspaces (WorkspacePool) go further and keep the Search itself, reset for each problem
// (Search::reset), so that its parts are not built and destroyed again for every problem. Only
// what a search's memory budget would hardly notice is kept (`max_kept_bytes` per buffer), so a
// sweep never holds on to one large problem's memory. Nothing but capacity passes from one
// search to the next: every table starts empty, so the answers are the same.
#pragma once

#include "planner/interner.hpp"
#include "planner/steps.hpp"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <utility>
#include <vector>

namespace hatp::planner {

class Search;
struct SearchDeleter {
    void operator()(Search* search) const;  // search.cpp
};

struct SearchWorkspace {
    // Buffers larger than this are freed rather than kept.
    static constexpr std::size_t max_kept_bytes = std::size_t{1} << 20;
    // A kept table is cleared for every search: this many entries at most.
    static constexpr std::size_t max_kept_table = std::size_t{1} << 14;

    InternerStorage calls, lists, states, chunks, vectors, trails, bodies;
    std::vector<std::uint32_t> body_lists;
    std::vector<std::uint32_t> list_lengths;
    std::vector<Edge> edges;
    std::vector<StepRec> steps;
    std::vector<std::int64_t> values[4];  // the successors' truth and belief buffers
    // With `keep_search` (a WorkspacePool's workspaces, which live no longer than their sweep's
    // domain), the last search made in this workspace is kept and reset for the next problem of
    // the same domain (Search::reset) instead of being destroyed and built again. A search refers
    // to its domain, so a workspace that may outlive the domain must not keep one. Declared
    // last: destroyed first, the search gives its memory back to the members above.
    bool keep_search = false;
    std::unique_ptr<Search, SearchDeleter> search;

    // `workspace->*slot`, emptied (capacity kept), or an empty vector without a workspace.
    template <class T>
    static std::vector<T> take(SearchWorkspace* workspace, std::vector<T> SearchWorkspace::*slot) {
        if (!workspace) return {};
        std::vector<T> taken = std::move(workspace->*slot);
        taken.clear();
        return taken;
    }
    // Stores `buffer` in `slot` when it is small enough (else lets it go).
    template <class T>
    static void keep(std::vector<T>& slot, std::vector<T>&& buffer) {
        slot = buffer.capacity() * sizeof(T) <= max_kept_bytes ? std::move(buffer) : std::vector<T>{};
    }

    // Stores `storage` in `slot` when it is small enough (else lets it go).
    static void keep(InternerStorage& slot, InternerStorage&& storage) {
        const bool small = storage.pool.capacity() * sizeof(std::int64_t) <= max_kept_bytes &&
                           storage.offsets.capacity() * sizeof(std::size_t) <= max_kept_bytes &&
                           storage.hashes.capacity() * sizeof(std::uint64_t) <= max_kept_bytes &&
                           storage.table.size() <= max_kept_table;
        slot = small ? std::move(storage) : InternerStorage{};
    }
};

// Workspaces for the threads of one sweep: each problem takes one and puts it back.
class WorkspacePool {
public:
    std::unique_ptr<SearchWorkspace> acquire() {
        std::lock_guard lock(mutex_);
        if (free_.empty()) {
            auto fresh = std::make_unique<SearchWorkspace>();
            fresh->keep_search = true;  // the pool lives for one sweep, within its domain's life
            return fresh;
        }
        std::unique_ptr<SearchWorkspace> workspace = std::move(free_.back());
        free_.pop_back();
        return workspace;
    }
    void release(std::unique_ptr<SearchWorkspace> workspace) {
        std::lock_guard lock(mutex_);
        free_.push_back(std::move(workspace));
    }

private:
    std::mutex mutex_;
    std::vector<std::unique_ptr<SearchWorkspace>> free_;
};

} // namespace hatp::planner
