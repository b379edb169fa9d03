// `hatp sweep` streams every format: its output equals the rendering of the whole result (the
// TSV equals the golden file written before sweeps were streamed), whatever --jobs, and the
// shards' rows together are the whole sweep's.
#include "run_program.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <hatp/hatp.hpp>

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

using hatp_test::run_hatp;

namespace {

const std::string cooking = std::string(HATP_SOURCE_DIR) + "/examples/cooking.hatp";

std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
}

}  // namespace

TEST_CASE("sweep: the streamed TSV is the golden file, with any --jobs") {
    const std::string golden = read_text(std::string(HATP_SOURCE_DIR) + "/tests/sweep/golden/cooking_paper.tsv");
    REQUIRE_FALSE(golden.empty());
    for (const char* jobs : {"1", "3"}) {
        const auto r = run_hatp({"sweep", cooking, "--format", "tsv", "--jobs", jobs});
        CHECK(r.exit_code == 0);
        CHECK(r.out == golden);
    }
}

TEST_CASE("sweep: the streamed table and JSON equal the rendering of the whole result") {
    const hatp::LoadResult loaded = hatp::load_file(cooking);
    REQUIRE(loaded.domain);
    const hatp::SweepResult whole = loaded.domain->sweep("paper");
    const auto table = run_hatp({"sweep", cooking, "--jobs", "2"});
    CHECK(table.exit_code == 0);
    CHECK(table.out == hatp::render_sweep(whole, hatp::SweepFormat::table));

    const auto json = run_hatp({"sweep", cooking, "--format", "json"});
    CHECK(json.exit_code == 0);
    auto streamed = nlohmann::json::parse(json.out);
    auto expected = nlohmann::json::parse(hatp::render_sweep(whole, hatp::SweepFormat::json));
    streamed.erase("stats");  // the one figure that differs between two runs
    expected.erase("stats");
    CHECK(streamed == expected);
}

TEST_CASE("sweep --shard: the shards' rows together are the whole sweep's rows") {
    const auto whole = run_hatp({"sweep", cooking, "--format", "tsv"});
    REQUIRE(whole.exit_code == 0);
    const auto expected = lines(whole.out);
    std::map<int, std::string> rows;
    for (const char* shard : {"0/3", "1/3", "2/3"}) {
        const auto r = run_hatp({"sweep", cooking, "--format", "tsv", "--shard", shard, "--jobs", "2"});
        REQUIRE(r.exit_code == 0);
        const auto part = lines(r.out);
        REQUIRE_FALSE(part.empty());
        CHECK(part[0] == expected[0]);  // the same header
        for (std::size_t k = 1; k < part.size(); ++k) {
            const int n = std::stoi(part[k].substr(0, part[k].find('\t')));
            CHECK(n % 3 == shard[0] - '0');
            CHECK(rows.emplace(n, part[k]).second);
        }
    }
    REQUIRE(rows.size() == expected.size() - 1);
    for (const auto& [n, row] : rows) CHECK(row == expected[static_cast<std::size_t>(n) + 1]);
}

TEST_CASE("sweep --shard: an invalid shard is a usage error") {
    for (const char* shard : {"3/3", "0/0", "1", "a/b", "-1/2", "1/99999999999999999999999"}) {
        const auto r = run_hatp({"sweep", cooking, "--shard", shard});
        INFO(shard);
        CHECK(r.exit_code == 2);
        CHECK(r.out.empty());
        CHECK(r.err.find("--shard") != std::string::npos);
    }
}

TEST_CASE("sweep: a problem stopped at a limit makes the sweep exit 4, after every row is written") {
    const auto r = run_hatp({"sweep", cooking, "--format", "tsv", "--max-nodes", "2"});
    CHECK(r.exit_code == 4);
    CHECK(r.err.find("a limit stopped at least one problem of sweep `paper`") != std::string::npos);
    const auto written = lines(r.out);
    CHECK(written.size() == 513);  // the header and all 512 rows
    CHECK(r.out.find("\tLIMIT\t") != std::string::npos);
}
