// Sharded and streamed sweeps: the shards' rows together are exactly the unsharded rows, invalid
// shard options are a clear error, streamed rows come in index order whatever the number of jobs,
// and a streamed sweep keeps no rows.
#include "sweep_support.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <stdexcept>

namespace {

// 24 problems, cheap to plan.
const char* const small_sweep = R"(
domain tiny;
place a, b, c;
agent r controllable;
agent h uncontrollable;
attribute at(x: agent) : place observable position;
attribute flag : bool inferable;
action go(p: place) by r, h { done at(self) == p; effect at(self) = p; }
task visit(p: place) by h { method walk { go(p); } }
problem base {
  init { at(r) = a; at(h) = a; flag = false; }
  agenda h { visit(c); }
}
sweep mixed of base {
  vary at(r) : a, b, c;
  vary belief h at(r) : c, a;
  vary first : r, h;
  vary flag : true, false;
}
)";

std::shared_ptr<hatp::Domain> load_small() {
    hatp::LoadResult loaded = hatp::load_string(small_sweep);
    REQUIRE(loaded.domain);
    return loaded.domain;
}

std::vector<std::uint64_t> indices(const std::vector<hatp::SweepRow>& rows) {
    std::vector<std::uint64_t> result;
    for (const hatp::SweepRow& row : rows) result.push_back(row.index);
    return result;
}

bool same_row(const hatp::SweepRow& a, const hatp::SweepRow& b) {
    if (a.index != b.index || a.dimension_values != b.dimension_values || a.outcomes.size() != b.outcomes.size())
        return false;
    for (std::size_t m = 0; m < a.outcomes.size(); ++m) {
        const auto& x = a.outcomes[m];
        const auto& y = b.outcomes[m];
        if (x.result != y.result || x.communicates != y.communicates || x.human_waits != y.human_waits ||
            x.plans != y.plans)
            return false;
    }
    return true;
}

}  // namespace

TEST_CASE("the shards of a sweep together are exactly the unsharded rows", "[sweep][shard]") {
    const auto domain = load_small();
    const hatp::SweepResult whole = domain->sweep("mixed");
    REQUIRE(whole.error.empty());
    REQUIRE(whole.rows.size() == 24);
    CHECK(whole.problems == 24);
    for (std::uint64_t shard_count : {1u, 5u, 24u, 30u}) {
        std::vector<const hatp::SweepRow*> seen(24, nullptr);
        for (std::uint64_t shard_index = 0; shard_index < shard_count; ++shard_index) {
            hatp::SweepOptions options;
            options.shard_index = shard_index;
            options.shard_count = shard_count;
            options.jobs = shard_index % 2 ? 2 : 1;
            const hatp::SweepResult shard = domain->sweep("mixed", options);
            INFO("shard " << shard_index << "/" << shard_count);
            REQUIRE(shard.error.empty());
            CHECK(shard.problems == shard.rows.size());
            for (const hatp::SweepRow& row : shard.rows) {
                CHECK(row.index % shard_count == shard_index);
                REQUIRE(row.index < 24);
                CHECK(seen[row.index] == nullptr);
                CHECK(same_row(row, whole.rows[row.index]));
                seen[row.index] = &row;
            }
            // In index order.
            const std::vector<std::uint64_t> order = indices(shard.rows);
            CHECK(std::is_sorted(order.begin(), order.end()));
        }
        std::size_t covered = 0;
        for (const auto* row : seen) covered += row != nullptr;
        CHECK(covered == 24);
    }
}

TEST_CASE("a shard beyond the last problem is empty, not an error", "[sweep][shard]") {
    const auto domain = load_small();
    hatp::SweepOptions options;
    options.shard_index = 29;
    options.shard_count = 30;
    const hatp::SweepResult shard = domain->sweep("mixed", options);
    CHECK(shard.error.empty());
    CHECK(shard.rows.empty());
    CHECK(shard.problems == 0);
    CHECK(shard.name == "mixed");
}

TEST_CASE("invalid shard options are a clear error, and nothing is planned", "[sweep][shard]") {
    const auto domain = load_small();
    hatp::SweepOptions zero;
    zero.shard_count = 0;
    const hatp::SweepResult no_count = domain->sweep("mixed", zero);
    CHECK(no_count.error == "invalid shard: the shard count must be at least 1");
    CHECK(no_count.rows.empty());

    hatp::SweepOptions beyond;
    beyond.shard_index = 3;
    beyond.shard_count = 3;
    bool planned = false;
    beyond.on_row = [&](const hatp::SweepRow&) { planned = true; };
    const hatp::SweepResult bad_index = domain->sweep("mixed", beyond);
    CHECK(bad_index.error == "invalid shard: the shard index (3) must be below the shard count (3)");
    CHECK_FALSE(planned);
}

TEST_CASE("streamed rows come in index order, keep nothing, and equal the kept rows", "[sweep][stream]") {
    const auto domain = load_small();
    const hatp::SweepResult whole = domain->sweep("mixed");
    for (unsigned jobs : {1u, 2u, 7u}) {
        for (std::uint64_t shard_count : {1u, 4u}) {
            INFO("jobs " << jobs << ", shard count " << shard_count);
            hatp::SweepOptions options;
            options.jobs = jobs;
            options.shard_index = shard_count - 1;
            options.shard_count = shard_count;
            std::vector<hatp::SweepRow> streamed;
            std::vector<std::uint64_t> progress;
            options.on_row = [&](const hatp::SweepRow& row) { streamed.push_back(row); };
            options.progress = [&](std::uint64_t done, std::uint64_t) { progress.push_back(done); };
            const hatp::SweepResult result = domain->sweep("mixed", options);
            CHECK(result.error.empty());
            CHECK(result.rows.empty());
            CHECK(result.problems == 24 / shard_count);
            REQUIRE(streamed.size() == 24 / shard_count);
            for (std::size_t k = 0; k < streamed.size(); ++k) {
                CHECK(streamed[k].index == shard_count - 1 + k * shard_count);
                CHECK(same_row(streamed[k], whole.rows[streamed[k].index]));
                CHECK(progress[k] == k + 1);
            }
        }
    }
}

TEST_CASE("an exception thrown by on_row stops the sweep and reaches the caller", "[sweep][stream]") {
    const auto domain = load_small();
    for (unsigned jobs : {1u, 3u}) {
        hatp::SweepOptions options;
        options.jobs = jobs;
        std::uint64_t rows = 0;
        options.on_row = [&](const hatp::SweepRow&) {
            if (++rows == 5) throw std::runtime_error("enough");
        };
        CHECK_THROWS_WITH(domain->sweep("mixed", options), "enough");
        CHECK(rows == 5);
    }
}

// ---------------------------------------------------------------------------------------------
// Streamed renderings equal the renderings of the whole result.

namespace {

// What `hatp sweep` writes: the heading, each row as it comes, the end.
std::string streamed(const hatp::Domain& domain, const std::string& sweep, hatp::SweepFormat format, unsigned jobs,
                     double& millis) {
    hatp::SweepOptions options;
    options.jobs = jobs;
    const hatp::SweepResult heading = domain.sweep_heading(sweep, options);
    REQUIRE(heading.error.empty());
    hatp::SweepWriter writer(format, heading);
    std::string out = writer.begin();
    options.on_row = [&](const hatp::SweepRow& row) { out += writer.row(row); };
    const hatp::SweepResult result = domain.sweep(sweep, options);
    REQUIRE(result.error.empty());
    CHECK(result.rows.empty());
    out += writer.end(millis);
    return out;
}

}  // namespace

TEST_CASE("a streamed sweep writes exactly what the whole result renders to, in every format", "[sweep][stream]") {
    const sweep_test::LoadedExample loaded = sweep_test::load_example("cooking.hatp");
    INFO(loaded.errors);
    REQUIRE(loaded.domain);
    hatp::SweepOptions whole_options;
    const hatp::SweepResult whole = loaded.domain->sweep("paper", whole_options);
    REQUIRE(whole.rows.size() == 512);
    for (hatp::SweepFormat format : {hatp::SweepFormat::table, hatp::SweepFormat::tsv, hatp::SweepFormat::json}) {
        for (unsigned jobs : {1u, 3u}) {
            INFO("format " << static_cast<int>(format) << ", jobs " << jobs);
            double millis = whole.millis;  // the one figure that differs between two runs
            CHECK(streamed(*loaded.domain, "paper", format, jobs, millis) == hatp::render_sweep(whole, format));
        }
    }
    // The TSV is also the one the golden file holds (written before sweeps were streamed).
    double millis = 0;
    const auto golden = sweep_test::read_text(sweep_test::golden_path("cooking_paper.tsv"));
    REQUIRE(golden);
    CHECK(streamed(*loaded.domain, "paper", hatp::SweepFormat::tsv, 2, millis) == *golden);
}

TEST_CASE("the streamed JSON is one valid object with every row and the summary", "[sweep][stream]") {
    const auto domain = load_small();
    double millis = 1.5;
    const auto json = nlohmann::json::parse(streamed(*domain, "mixed", hatp::SweepFormat::json, 2, millis));
    CHECK(json["problems"] == 24);
    CHECK(json["rows"].size() == 24);
    CHECK(json["summary"]["observed"]["S"]["of"] == 24);
    CHECK(json["stats"]["millis"] == 1.5);

    hatp::SweepOptions empty_shard;
    empty_shard.shard_index = 25;
    empty_shard.shard_count = 26;
    hatp::SweepWriter writer(hatp::SweepFormat::json, domain->sweep_heading("mixed", empty_shard));
    const auto none = nlohmann::json::parse(writer.begin() + writer.end(0));
    CHECK(none["rows"].empty());
    CHECK(none["problems"] == 0);
}

// ---------------------------------------------------------------------------------------------
// A sweep of 2^29 problems (the checker allows up to 10^9) starts planning at once: nothing is
// allocated per problem in advance, streamed or not.

namespace {

std::string huge_sweep() {
    std::string text = R"(
domain wide;
place a, b;
type thing;
agent r controllable;
agent h uncontrollable;
attribute at(x: agent) : place observable position;
attribute flag(t: thing) : bool hidden = false;
action go(p: place) by h { done at(self) == p; effect at(self) = p; }
problem base { init { at(r) = a; at(h) = a; } agenda h { go(b); } }
)";
    std::string objects, dimensions;
    for (int i = 0; i < 29; ++i) {
        objects += (i ? ", t" : "t") + std::to_string(i);
        dimensions += "  vary flag(t" + std::to_string(i) + ") : false, true;\n";
    }
    return text + "object " + objects + " : thing;\nsweep all of base {\n" + dimensions + "}\n";
}

}  // namespace

TEST_CASE("a sweep of 2^29 problems plans its first rows without allocating the others", "[sweep][stream]") {
    hatp::LoadResult loaded = hatp::load_string(huge_sweep());
    REQUIRE(loaded.domain);
    REQUIRE(loaded.domain->sweep_heading("all").problems == (std::uint64_t{1} << 29));
    for (unsigned jobs : {1u, 2u}) {
        INFO("jobs " << jobs);
        hatp::SweepOptions streamed_options;
        streamed_options.jobs = jobs;
        std::uint64_t rows = 0;
        streamed_options.on_row = [&](const hatp::SweepRow& row) {
            CHECK(row.index == rows);
            if (++rows == 20) throw std::runtime_error("enough");
        };
        CHECK_THROWS_WITH(loaded.domain->sweep("all", streamed_options), "enough");
        CHECK(rows == 20);

        hatp::SweepOptions kept_options;  // rows kept: they grow one by one, not all at once
        kept_options.jobs = jobs;
        kept_options.progress = [](std::uint64_t done, std::uint64_t total) {
            CHECK(total == (std::uint64_t{1} << 29));
            if (done == 20) throw std::runtime_error("enough");
        };
        CHECK_THROWS_WITH(loaded.domain->sweep("all", kept_options), "enough");
    }
}

TEST_CASE("with several jobs, at most four rows per job are planned ahead of the next row handed over",
          "[sweep][stream]") {
    // Every problem calls a host function a fixed number of times, so the calls made so far tell
    // how many problems were started.
    std::string text = R"(
domain counted;
place a, b;
type thing;
object t0, t1, t2, t3, t4, t5 : thing;
agent r controllable;
agent h uncontrollable;
attribute at(x: agent) : place observable position;
attribute flag(t: thing) : bool hidden = false;
extern function count() : bool;
action go(p: place) by h { pre count(); done at(self) == p; effect at(self) = p; }
problem base { init { at(r) = a; at(h) = a; } agenda h { go(b); } }
sweep all of base {
)";
    for (int t = 0; t < 6; ++t) text += "  vary flag(t" + std::to_string(t) + ") : false, true;\n";
    text += "}\n";
    hatp::LoadResult loaded = hatp::load_string(text);
    REQUIRE(loaded.domain);
    std::atomic<std::uint64_t> calls{0};
    REQUIRE(loaded.domain->register_function("count", [&](const std::vector<std::int64_t>&) -> std::int64_t {
                ++calls;
                return 1;
            }).empty());

    // Serially: the calls made by the first n problems.
    std::vector<std::uint64_t> calls_after{0};
    hatp::SweepOptions serial;
    serial.on_row = [&](const hatp::SweepRow&) { calls_after.push_back(calls.load()); };
    REQUIRE(loaded.domain->sweep("all", serial).error.empty());
    REQUIRE(calls_after.size() == 65);
    REQUIRE(calls_after.back() > 64);

    const unsigned jobs = 2;
    const std::size_t window = 4 * jobs;
    calls = 0;
    hatp::SweepOptions parallel;
    parallel.jobs = jobs;
    std::uint64_t delivered = 0;
    parallel.on_row = [&](const hatp::SweepRow& row) {
        CHECK(row.index == delivered);
        // Problems started so far are below delivered + window.
        CHECK(calls.load() <= calls_after[std::min<std::size_t>(delivered + window, 64)]);
        ++delivered;
    };
    REQUIRE(loaded.domain->sweep("all", parallel).error.empty());
    CHECK(delivered == 64);
}
