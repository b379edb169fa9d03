// Storage of the search's truth and belief vectors, shared between states chunk by chunk.
//
// A state's truth and belief hold one value per attribute instance (3N+4 values for N boxes),
// but consecutive states differ in one to three of them. Storing and hashing whole vectors made
// every step cost O(N) memory and hashing, and a plan O(N²). Here a vector is cut into fixed
// chunks of `chunk_size` values; each chunk is hash-consed on its own, and a vector is the
// interned sequence of its chunk ids. A vector interned `like` an earlier one (the state it was
// computed from) compares its chunks with that one's and re-hashes only the chunks that changed,
// so a step costs one new chunk per changed region plus a short sequence of ids, and equal
// vectors still get equal ids (the id identifies the contents, whatever the hint was).
#pragma once

#include "planner/interner.hpp"

#include <cstddef>
#include <cstdint>
#include <algorithm>
#include <cstring>
#include <span>
#include <utility>
#include <vector>

namespace hatp::planner {

class VectorStore {
public:
    static constexpr std::size_t chunk_size = 64;

    VectorStore() = default;
    // Empty, in the memory of two interners (SearchWorkspace).
    VectorStore(InternerStorage&& chunks, InternerStorage&& vectors) : chunks_(std::move(chunks)), vectors_(std::move(vectors)) {}
    // Empties the store (SequenceInterner::clear).
    void clear(std::size_t max_table, std::size_t max_bytes) {
        chunks_.clear(max_table, max_bytes);
        vectors_.clear(max_table, max_bytes);
    }
    // Hands the interners' memory over (the store must not be used again).
    std::pair<InternerStorage, InternerStorage> release() { return {chunks_.release(), vectors_.release()}; }

    // A read-only view of one stored vector (valid until the next `intern`).
    class View {
    public:
        std::size_t size() const { return size_; }
        std::int64_t operator[](std::size_t k) const {
            return store_->chunks_.at(static_cast<std::uint32_t>(store_->vectors_.at(id_, k / chunk_size + 1)),
                                      k % chunk_size);
        }

    private:
        friend class VectorStore;
        View(const VectorStore* store, std::uint32_t id, std::size_t size) : store_(store), id_(id), size_(size) {}
        const VectorStore* store_;
        std::uint32_t id_;
        std::size_t size_;
    };

    // The id of the vector `[data, data + size)`; `like` (optional) is a stored vector of the same
    // size to compare chunks with, so that unchanged chunks are not hashed again.
    // `changed` (optional, with `like`): the sorted chunk indices outside which the vector is
    // known to hold `like`'s values; the other chunks are taken from `like` without comparing.
    std::uint32_t intern(const std::int64_t* data, std::size_t size, std::int64_t like = -1,
                         const std::vector<std::uint32_t>* changed = nullptr) {
        const std::size_t chunks = (size + chunk_size - 1) / chunk_size;
        ids_.resize(chunks + 1);
        ids_[0] = static_cast<std::int64_t>(size);  // vectors of different sizes never share an id
        const bool hinted = like >= 0 && vectors_.at(static_cast<std::uint32_t>(like), 0) == static_cast<std::int64_t>(size);
        if (hinted && changed) {
            const auto previous = vectors_.get(static_cast<std::uint32_t>(like));
            for (std::size_t c = 1; c <= chunks; ++c) ids_[c] = previous[c];
            for (const std::uint32_t c : *changed) {
                const std::int64_t* begin = data + c * chunk_size;
                const std::size_t length = std::min(chunk_size, size - c * chunk_size);
                if (!same_values(chunks_.get(static_cast<std::uint32_t>(ids_[c + 1])), begin, length))
                    ids_[c + 1] = chunks_.intern(begin, length);
            }
            return vectors_.intern(ids_.data(), ids_.size());
        }
        for (std::size_t c = 0; c < chunks; ++c) {
            const std::int64_t* begin = data + c * chunk_size;
            const std::size_t length = std::min(chunk_size, size - c * chunk_size);
            if (hinted) {
                const auto old = static_cast<std::uint32_t>(vectors_.at(static_cast<std::uint32_t>(like), c + 1));
                if (same_values(chunks_.get(old), begin, length)) {
                    ids_[c + 1] = old;
                    continue;
                }
            }
            ids_[c + 1] = chunks_.intern(begin, length);
        }
        return vectors_.intern(ids_.data(), ids_.size());
    }

    View get(std::uint32_t id) const {
        return View(this, id, static_cast<std::size_t>(vectors_.at(id, 0)));
    }
    std::int64_t at(std::uint32_t id, std::size_t k) const { return get(id)[k]; }

    // Copies the vector into `out` (resized to its size).
    void load(std::uint32_t id, std::vector<std::int64_t>& out) const {
        const auto size = static_cast<std::size_t>(vectors_.at(id, 0));
        out.resize(size);
        for (std::size_t c = 0, chunks = (size + chunk_size - 1) / chunk_size; c < chunks; ++c) {
            const auto chunk = chunks_.get(static_cast<std::uint32_t>(vectors_.at(id, c + 1)));
            std::memcpy(out.data() + c * chunk_size, chunk.data(), chunk.size() * sizeof(std::int64_t));
        }
    }

    // Makes `out`, which holds stored vector `held`'s values, hold vector `id`'s (of the same
    // size as `held`, else everything is copied): only the chunks whose ids differ are copied.
    void load_changed(std::uint32_t held, std::uint32_t id, std::vector<std::int64_t>& out) const {
        const auto from = vectors_.get(held);
        const auto to = vectors_.get(id);
        if (from.size() != to.size() || from[0] != to[0] || out.size() != static_cast<std::size_t>(to[0])) {
            load(id, out);
            return;
        }
        for (std::size_t c = 1; c < to.size(); ++c) {
            if (from[c] == to[c]) continue;
            const auto chunk = chunks_.get(static_cast<std::uint32_t>(to[c]));
            std::int64_t* target = out.data() + (c - 1) * chunk_size;
            for (std::size_t k = 0; k < chunk.size(); ++k) target[k] = chunk[k];
        }
    }

    // The positions where vectors `a` and `b` (of one size) differ, in increasing order, into
    // `out`; false (out incomplete) as soon as there are more than `limit`. Chunks with equal ids
    // are equal, so only the chunks that differ are compared value by value.
    bool differences(std::uint32_t a, std::uint32_t b, std::size_t limit, std::vector<std::uint32_t>& out) const {
        out.clear();
        if (a == b) return true;
        const auto x = vectors_.get(a);
        const auto y = vectors_.get(b);
        if (x.size() != y.size() || x[0] != y[0]) return false;
        for (std::size_t c = 1; c < x.size(); ++c) {
            if (x[c] == y[c]) continue;
            const auto first = chunks_.get(static_cast<std::uint32_t>(x[c]));
            const auto second = chunks_.get(static_cast<std::uint32_t>(y[c]));
            for (std::size_t k = 0; k < first.size(); ++k)
                if (first[k] != second[k]) {
                    if (out.size() >= limit) return false;
                    out.push_back(static_cast<std::uint32_t>((c - 1) * chunk_size + k));
                }
        }
        return true;
    }

    std::size_t size() const { return vectors_.size(); }
    std::size_t bytes() const { return chunks_.bytes() + vectors_.bytes() + ids_.capacity() * sizeof(std::int64_t); }

private:
    static bool same_values(std::span<const std::int64_t> stored, const std::int64_t* data, std::size_t length) {
        for (std::size_t k = 0; k < length; ++k)
            if (stored[k] != data[k]) return false;
        return true;
    }

    SequenceInterner chunks_;   // chunk contents
    SequenceInterner vectors_;  // per vector: its size, then its chunk ids
    std::vector<std::int64_t> ids_;  // scratch
};

} // namespace hatp::planner
