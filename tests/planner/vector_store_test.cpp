// The chunked vector store (planner/vector_store.hpp): ids identify contents whatever the hint,
// and the differences between two stored vectors are found exactly.
#include "planner/vector_store.hpp"

#include <catch2/catch.hpp>

#include <cstdint>
#include <vector>

using hatp::planner::VectorStore;

namespace {

std::vector<std::int64_t> counting(std::size_t size) {
    std::vector<std::int64_t> v(size);
    for (std::size_t k = 0; k < size; ++k) v[k] = static_cast<std::int64_t>(k * 7 % 13);
    return v;
}

} // namespace

TEST_CASE("equal vectors get one id, with or without a hint", "[planner][vector-store]") {
    VectorStore store;
    for (std::size_t size : {0u, 1u, 63u, 64u, 65u, 200u}) {
        const auto base = counting(size);
        const auto id = store.intern(base.data(), base.size());
        CHECK(store.intern(base.data(), base.size()) == id);
        auto changed = base;
        if (size > 0) changed[size - 1] += 1;
        const auto other = store.intern(changed.data(), changed.size(), id);  // hinted by the original
        CHECK((size == 0 ? other == id : other != id));
        CHECK(store.intern(changed.data(), changed.size()) == other);      // no hint, same id
        CHECK(store.intern(base.data(), base.size(), other) == id);         // back, hinted by the changed one
        std::vector<std::int64_t> loaded;
        store.load(other, loaded);
        CHECK(loaded == changed);
        REQUIRE(store.get(other).size() == size);
        for (std::size_t k = 0; k < size; ++k) CHECK(store.get(other)[k] == changed[k]);
    }
}

TEST_CASE("vectors of different sizes never share an id, even hinted", "[planner][vector-store]") {
    VectorStore store;
    const std::vector<std::int64_t> short_one(10, 0), long_one(11, 0);
    const auto a = store.intern(short_one.data(), short_one.size());
    const auto b = store.intern(long_one.data(), long_one.size(), a);
    CHECK(a != b);
    CHECK(store.get(b).size() == 11);
}

TEST_CASE("differences lists every position where two vectors differ, in order", "[planner][vector-store]") {
    VectorStore store;
    const auto base = counting(300);
    auto changed = base;
    for (std::size_t k : {0u, 5u, 64u, 127u, 128u, 299u}) changed[k] = -1;
    const auto a = store.intern(base.data(), base.size());
    const auto b = store.intern(changed.data(), changed.size(), a);
    std::vector<std::uint32_t> out;
    REQUIRE(store.differences(a, b, 100, out));
    CHECK(out == std::vector<std::uint32_t>{0, 5, 64, 127, 128, 299});
    CHECK_FALSE(store.differences(a, b, 3, out));  // more than the limit
    REQUIRE(store.differences(a, a, 0, out));
    CHECK(out.empty());
}

TEST_CASE("load_changed makes a buffer holding one vector hold another", "[planner][vector-store]") {
    VectorStore store;
    const auto base = counting(300);
    const auto a = store.intern(base.data(), base.size());
    auto changed = base;
    for (std::size_t k : {3u, 70u, 71u, 299u}) changed[k] += 100;
    const auto b = store.intern(changed.data(), changed.size(), a);
    std::vector<std::int64_t> buffer;
    store.load(a, buffer);
    store.load_changed(a, b, buffer);  // only the chunks that differ are copied
    CHECK(buffer == changed);
    store.load_changed(b, a, buffer);
    CHECK(buffer == base);
    // A vector of another size: loaded whole.
    const auto shorter = counting(100);
    const auto c = store.intern(shorter.data(), shorter.size());
    store.load_changed(a, c, buffer);
    CHECK(buffer == shorter);
}
