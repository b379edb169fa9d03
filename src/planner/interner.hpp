// Hash-consing of integer sequences: the planner's one storage primitive.
//
// World states, beliefs, calls (an action or task with argument values), agenda list cells and
// whole search states are all short sequences of integers. Interning each gives it a dense id, so
// equal things share storage and compare by id: agendas become persistent linked lists whose
// cells are shared between every search state that holds them, and a search state costs a few
// words no matter how large its agendas are. Open addressing over a flat pool keeps lookups free
// of allocation.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <new>
#include <span>
#include <utility>
#include <vector>

namespace hatp::planner {

// An allocator whose `resize` leaves new integers uninitialised: the interner's pool grows by
// resizing and is then written, so zero-filling it first would be wasted work.
template <class T>
struct UninitialisedAllocator : std::allocator<T> {
    template <class U>
    struct rebind {
        using other = UninitialisedAllocator<U>;
    };
    UninitialisedAllocator() = default;
    template <class U>
    UninitialisedAllocator(const UninitialisedAllocator<U>&) noexcept {}
    template <class U>
    void construct(U* at) noexcept {
        ::new (static_cast<void*>(at)) U;
    }
    template <class U, class... Args>
    void construct(U* at, Args&&... args) {
        ::new (static_cast<void*>(at)) U(std::forward<Args>(args)...);
    }
};
using SequencePool = std::vector<std::int64_t, UninitialisedAllocator<std::int64_t>>;

// An interner's memory, handed from one search to the next (SearchWorkspace) so that a sweep's
// searches do not grow their tables from empty again and again.
struct InternerStorage {
    SequencePool pool;
    std::vector<std::size_t> offsets;
    std::vector<std::uint64_t> hashes;
    std::vector<std::uint64_t> table;
};

class SequenceInterner {
public:
    SequenceInterner() : table_(64, 0) { offsets_.push_back(0); }
    // Empty, in `storage`'s memory: its contents are dropped, its capacity is kept (an empty
    // table keeps its size, so it need not grow again to it).
    explicit SequenceInterner(InternerStorage&& storage)
        : pool_(std::move(storage.pool)), offsets_(std::move(storage.offsets)), hashes_(std::move(storage.hashes)),
          table_(std::move(storage.table)) {
        pool_.clear();
        offsets_.assign(1, 0);
        hashes_.clear();
        if (table_.size() < 64) table_.assign(64, 0);
        else std::fill(table_.begin(), table_.end(), 0);
    }
    // Empties the interner for another search (SearchWorkspace, Search::reset): its capacity is
    // kept up to `max_table` table entries and `max_bytes` per buffer, larger buffers are freed.
    void clear(std::size_t max_table, std::size_t max_bytes) {
        if (pool_.capacity() * sizeof(std::int64_t) > max_bytes) SequencePool().swap(pool_);
        if (offsets_.capacity() * sizeof(std::size_t) > max_bytes) std::vector<std::size_t>().swap(offsets_);
        if (hashes_.capacity() * sizeof(std::uint64_t) > max_bytes) std::vector<std::uint64_t>().swap(hashes_);
        pool_.clear();
        offsets_.assign(1, 0);
        hashes_.clear();
        if (table_.size() > max_table || table_.size() < 64) std::vector<std::uint64_t>(64, 0).swap(table_);
        else std::fill(table_.begin(), table_.end(), 0);
    }
    // Hands the memory over (the interner is empty afterwards and must not be used again).
    InternerStorage release() { return InternerStorage{std::move(pool_), std::move(offsets_), std::move(hashes_), std::move(table_)}; }

    // The id of the sequence `[data, data + size)`, adding it if new.
    std::uint32_t intern(const std::int64_t* data, std::size_t size) {
        const std::uint64_t h = hash(data, size);
        const std::size_t mask = table_.size() - 1;
        std::size_t at = static_cast<std::size_t>(h) & mask;
        // An entry keeps the hash's high half beside the id, so that a probe past another
        // sequence costs no look-up of that sequence (the table is the only memory touched).
        const std::uint64_t tag = h & 0xffffffff00000000ull;
        while (const std::uint64_t entry = table_[at]) {
            if ((entry & 0xffffffff00000000ull) == tag) {
                const auto id = static_cast<std::uint32_t>(entry) - 1;
                if (equal(id, data, size)) return id;
            }
            at = (at + 1) & mask;
        }
        const auto id = static_cast<std::uint32_t>(hashes_.size());
        append(data, size);
        hashes_.push_back(h);
        table_[at] = tag | (id + 1);
        if (hashes_.size() * 2 > table_.size()) grow();
        return id;
    }
    std::uint32_t intern(std::span<const std::int64_t> values) { return intern(values.data(), values.size()); }

    // Valid until the next `intern`.
    std::span<const std::int64_t> get(std::uint32_t id) const {
        return {pool_.data() + offsets_[id], offsets_[id + 1] - offsets_[id]};
    }
    std::int64_t at(std::uint32_t id, std::size_t k) const { return pool_[offsets_[id] + k]; }
    std::size_t size() const { return hashes_.size(); }
    std::size_t bytes() const {
        return pool_.capacity() * sizeof(std::int64_t) + offsets_.capacity() * sizeof(std::size_t) +
               hashes_.capacity() * sizeof(std::uint64_t) + table_.capacity() * sizeof(std::uint64_t);
    }

private:
    // One multiply per value, then a final mix so that the low bits (the table index) and the
    // high half (the tag) both depend on every value.
    static std::uint64_t hash(const std::int64_t* data, std::size_t size) {
        std::uint64_t h = 0x9e3779b97f4a7c15ull ^ size;
        for (std::size_t k = 0; k < size; ++k) h = (h ^ static_cast<std::uint64_t>(data[k])) * 0xff51afd7ed558ccdull;
        h ^= h >> 32;
        h *= 0xc4ceb9fe1a85ec53ull;
        return h ^ (h >> 29);
    }
    bool equal(std::uint32_t id, const std::int64_t* data, std::size_t size) const {
        const std::size_t begin = offsets_[id];
        if (offsets_[id + 1] - begin != size) return false;
        const std::int64_t* stored = pool_.data() + begin;
        for (std::size_t k = 0; k < size; ++k)
            if (stored[k] != data[k]) return false;
        return true;
    }
    // Appends a sequence to the pool. The pool's elements past offsets_.back() are spare room
    // (the vector's size is its capacity), so that a short sequence is copied by a plain loop.
    void append(const std::int64_t* data, std::size_t size) {
        const std::size_t begin = offsets_.back();
        if (begin + size > pool_.size()) pool_.resize(std::max<std::size_t>({64, 2 * pool_.size(), begin + size}));
        std::int64_t* out = pool_.data() + begin;
        for (std::size_t k = 0; k < size; ++k) out[k] = data[k];
        offsets_.push_back(begin + size);
    }
    void grow() {
        std::vector<std::uint64_t> bigger(table_.size() * 2, 0);
        const std::size_t mask = bigger.size() - 1;
        for (std::uint32_t id = 0; id < hashes_.size(); ++id) {
            std::size_t at = static_cast<std::size_t>(hashes_[id]) & mask;
            while (bigger[at]) at = (at + 1) & mask;
            bigger[at] = (hashes_[id] & 0xffffffff00000000ull) | (id + 1);
        }
        table_.swap(bigger);
    }

    SequencePool pool_;  // sequences end to end; past offsets_.back(), spare room
    std::vector<std::size_t> offsets_;
    std::vector<std::uint64_t> hashes_;
    std::vector<std::uint64_t> table_;  // high half of the hash | (id + 1); 0 is empty
};

} // namespace hatp::planner
