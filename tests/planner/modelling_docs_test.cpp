// docs/modelling.md shows what `hatp plan` prints for each of its example domains: every
// ```hatp block is planned as the `$ hatp plan …` blocks after it say, and the output must be
// the text the page shows.
#include "planner_support.hpp"

#include <hatp/hatp.hpp>

#include <catch2/catch.hpp>

#include <sstream>
#include <string>
#include <vector>

namespace {

struct Block {
    std::string info;  // what follows the opening fence: `hatp`, or empty
    std::vector<std::string> lines;
};

std::vector<Block> fenced_blocks(const std::string& text) {
    std::vector<Block> blocks;
    std::istringstream in(text);
    std::string line;
    bool inside = false;
    while (std::getline(in, line)) {
        if (line.rfind("```", 0) == 0) {
            if (!inside) blocks.push_back(Block{line.substr(3), {}});
            inside = !inside;
            continue;
        }
        if (inside) blocks.back().lines.push_back(line);
    }
    return blocks;
}

std::vector<std::string> words(const std::string& line) {
    std::vector<std::string> out;
    std::istringstream in(line);
    std::string word;
    while (in >> word) out.push_back(word);
    return out;
}

} // namespace

TEST_CASE("docs/modelling.md: every example's plan is what the planner gives") {
    const auto blocks = fenced_blocks(planner_test::read_file(std::string(HATP_SOURCE_DIR) + "/docs/modelling.md"));
    std::string domain;
    std::size_t commands = 0;
    for (const Block& block : blocks) {
        if (block.info == "hatp") {
            domain.clear();
            for (const auto& line : block.lines) domain += line + "\n";
            continue;
        }
        if (block.lines.empty() || block.lines[0].rfind("$ hatp plan ", 0) != 0) continue;
        INFO("command: " << block.lines[0]);
        REQUIRE_FALSE(domain.empty());
        const auto args = words(block.lines[0].substr(std::string("$ hatp plan ").size()));
        std::string problem;
        hatp::PlanOptions options;
        hatp::PolicyFormat format = hatp::PolicyFormat::tree;
        for (std::size_t k = 1; k + 1 < args.size(); k += 2) {
            if (args[k] == "--problem") problem = args[k + 1];
            else if (args[k] == "--beliefs") options.beliefs = args[k + 1] == "omniscient" ? hatp::BeliefModel::omniscient : hatp::BeliefModel::observed;
            else if (args[k] == "--format") format = args[k + 1] == "plans" ? hatp::PolicyFormat::plans : hatp::PolicyFormat::tree;
            else FAIL("an option the test does not know: " << args[k]);
        }
        const auto loaded = planner_test::load(domain);
        if (problem.empty()) {
            REQUIRE(loaded->problems().size() == 1);
            problem = loaded->problems()[0];
        }
        std::string shown;
        for (std::size_t k = 1; k < block.lines.size(); ++k) shown += block.lines[k] + "\n";
        CHECK(hatp::render_policy(loaded->plan(problem, options), format) == shown);
        ++commands;
    }
    CHECK(commands >= 10);
}
