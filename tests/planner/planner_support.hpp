// Helpers of the planner tests: load a domain from text through the public API and plan one of
// its problems, failing the test with the diagnostics when the text does not check.
#pragma once

#include <hatp/hatp.hpp>

#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace planner_test {

inline std::shared_ptr<hatp::Domain> load(const std::string& text) {
    auto result = hatp::load_string(text);
    std::string messages;
    for (const auto& d : result.diagnostics) messages += d.code + ": " + d.message + "\n";
    INFO(messages);
    REQUIRE_FALSE(result.has_errors());
    REQUIRE(result.domain);
    return result.domain;
}

inline std::string read_file(const std::string& path) {
    std::ifstream in(path);
    std::stringstream buffer;
    buffer << in.rdbuf();
    return buffer.str();
}

inline hatp::Policy plan(const std::string& text, const std::string& problem,
                         hatp::BeliefModel beliefs = hatp::BeliefModel::observed, std::uint64_t max_nodes = 0) {
    hatp::PlanOptions options;
    options.beliefs = beliefs;
    options.max_nodes = max_nodes;
    return load(text)->plan(problem, options);
}

// The branches, joined as the oracle joins them.
inline std::string joined(const hatp::Policy& policy) {
    std::string out;
    for (const auto& branch : policy.plans()) {
        if (!out.empty()) out += " / ";
        out += branch;
    }
    return out;
}

// Divergences as `instance: believed (truth)`, one string each.
inline std::vector<std::string> divergence_texts(const std::vector<hatp::Divergence>& divergences) {
    std::vector<std::string> out;
    for (const auto& d : divergences) out.push_back(d.instance + ": " + d.believed + " (" + d.truth + ")");
    return out;
}

// A two-agent skeleton: places `here` and `there`, agents `robot` and `human`, the position
// attribute `at`; `body` adds the rest of the domain and its problems.
inline std::string domain_with(const std::string& body) {
    return "domain test;\n"
           "place here, there;\n"
           "agent robot controllable;\n"
           "agent human uncontrollable;\n"
           "attribute at(a: agent) : place observable position;\n" +
           body;
}

} // namespace planner_test
