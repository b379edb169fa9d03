// The sequence interner (planner/interner.hpp) and the packed search states built on it
// (planner/state_space.hpp): equal sequences share one id, ids are dense and in order of first
// appearance, contents come back exactly however the pool and table grew, and a cleared interner
// is the empty one again.
#include "planner/interner.hpp"
#include "planner/state_space.hpp"

#include <catch2/catch.hpp>

#include <cstdint>
#include <vector>

using hatp::planner::SequenceInterner;

namespace {

// A sequence of `length` values that differs from every other (seed, length).
std::vector<std::int64_t> sequence(std::int64_t seed, std::size_t length) {
    std::vector<std::int64_t> values(length);
    for (std::size_t k = 0; k < length; ++k) values[k] = seed * 1'000'003 + static_cast<std::int64_t>(k * k) - 7;
    return values;
}

} // namespace

TEST_CASE("interned sequences get dense ids in order of first appearance and come back exactly",
          "[planner][interner]") {
    SequenceInterner interner;
    std::vector<std::vector<std::int64_t>> added;
    // Lengths 0 to 130 (longer than the pool's first block), many of them, so that the pool and
    // the table grow several times.
    for (std::int64_t seed = 0; seed < 3000; ++seed) {
        const auto values = sequence(seed, static_cast<std::size_t>(seed % 131));
        const std::uint32_t id = interner.intern(values.data(), values.size());
        if (seed % 131 == 0 && seed > 0) {
            CHECK(id == 0);  // every empty sequence is the first one
            continue;
        }
        CHECK(id == added.size());
        added.push_back(values);
    }
    REQUIRE(interner.size() == added.size());
    for (std::uint32_t id = 0; id < added.size(); ++id) {
        const auto stored = interner.get(id);
        REQUIRE(stored.size() == added[id].size());
        CHECK(std::vector<std::int64_t>(stored.begin(), stored.end()) == added[id]);
        CHECK(interner.intern(added[id].data(), added[id].size()) == id);  // found, not added again
    }
    CHECK(interner.size() == added.size());
}

TEST_CASE("sequences that differ in one value, or only in length, get different ids", "[planner][interner]") {
    SequenceInterner interner;
    const std::vector<std::int64_t> base{1, 2, 3, 4};
    const auto id = interner.intern(base.data(), base.size());
    for (std::size_t k = 0; k < base.size(); ++k) {
        auto changed = base;
        changed[k] ^= std::int64_t{1} << 40;  // a high bit only
        CHECK(interner.intern(changed.data(), changed.size()) != id);
    }
    CHECK(interner.intern(base.data(), 3) != id);
    const std::vector<std::int64_t> longer{1, 2, 3, 4, 0};
    CHECK(interner.intern(longer.data(), longer.size()) != id);
    CHECK(interner.intern(base.data(), base.size()) == id);
}

TEST_CASE("a cleared interner is empty and numbers from 0 again", "[planner][interner]") {
    SequenceInterner interner;
    for (std::int64_t seed = 0; seed < 5000; ++seed) {
        const auto values = sequence(seed, 3);
        interner.intern(values.data(), values.size());
    }
    // A table larger than the limit is given back; a smaller one is kept, emptied.
    for (const std::size_t max_table : {std::size_t{64}, std::size_t{1} << 20}) {
        interner.clear(max_table, std::size_t{1} << 20);
        CHECK(interner.size() == 0);
        const auto values = sequence(4999, 3);
        CHECK(interner.intern(values.data(), values.size()) == 0);
        const auto other = sequence(1, 3);
        CHECK(interner.intern(other.data(), other.size()) == 1);
        CHECK(interner.intern(values.data(), values.size()) == 0);
        for (std::int64_t seed = 0; seed < 5000; ++seed) {
            const auto more = sequence(seed, 3);
            interner.intern(more.data(), more.size());
        }
        CHECK(interner.size() == 5000);
    }
}

TEST_CASE("a search state packed into three words decodes to itself", "[planner][interner]") {
    const hatp::ir::Domain domain;  // states need no domain (only the texts of calls do)
    hatp::planner::StateSpace space(domain, nullptr);
    std::vector<hatp::planner::StateId> ids;
    std::vector<hatp::planner::StateKey> keys;
    for (std::uint32_t k = 0; k < 200; ++k) {
        hatp::planner::StateKey key{};
        key.truth = k * 7919u;
        key.belief = 0xfffffff0u - k;
        key.agenda[0] = hatp::planner::ListId{k};
        key.agenda[1] = hatp::planner::ListId{0xffffffffu - k};
        key.turn = static_cast<int>(k % 2);
        key.inactive[0] = static_cast<int>(k % 3);
        key.inactive[1] = static_cast<int>((k / 3) % 3);
        key.armed = k * 31u;
        ids.push_back(space.intern_state(key));
        keys.push_back(key);
    }
    for (std::size_t k = 0; k < keys.size(); ++k) {
        CHECK(ids[k].value == k);
        const auto decoded = space.decode(ids[k]);
        CHECK(decoded.truth == keys[k].truth);
        CHECK(decoded.belief == keys[k].belief);
        CHECK(decoded.agenda[0] == keys[k].agenda[0]);
        CHECK(decoded.agenda[1] == keys[k].agenda[1]);
        CHECK(decoded.turn == keys[k].turn);
        CHECK(decoded.inactive[0] == keys[k].inactive[0]);
        CHECK(decoded.inactive[1] == keys[k].inactive[1]);
        CHECK(decoded.armed == keys[k].armed);
        CHECK(space.intern_state(keys[k]).value == k);  // the same key is the same state
    }
}
