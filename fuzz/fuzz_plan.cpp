// Fuzzes the planner: a mutated domain that checks clean is planned for each of its problems
// (at most four) in both belief models and, in the observed model, under the 2023 rules with
// delay, with small limits, and the policy is rendered in every format. A limit is an answer;
// a crash, a hang past the limits or an exception escaping the API is a finding.
#include "token_mutator.hpp"

#include <hatp/hatp.hpp>

#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const hatp::LoadResult loaded = hatp::load_string(std::string(reinterpret_cast<const char*>(data), size));
    if (!loaded.domain) return -1;  // not a useful input for this harness: keep it out of the corpus
    const std::vector<std::string> problems = loaded.domain->problems();
    for (std::size_t p = 0; p < problems.size() && p < 4; ++p) {
        for (int variant = 0; variant < 3; ++variant) {
            hatp::PlanOptions options;
            options.max_nodes = 2000;
            options.timeout_seconds = 0.5;
            options.beliefs = variant == 1 ? hatp::BeliefModel::omniscient : hatp::BeliefModel::observed;
            if (variant == 2) {
                options.semantics = hatp::Semantics::v2023;
                options.delay = true;
            }
            const hatp::Policy policy = loaded.domain->plan(problems[p], options);
            (void)policy.plans();
            for (auto format : {hatp::PolicyFormat::tree, hatp::PolicyFormat::plans, hatp::PolicyFormat::json,
                                hatp::PolicyFormat::dot})
                (void)hatp::render_policy(policy, format);
        }
    }
    return 0;
}

extern "C" std::size_t LLVMFuzzerCustomMutator(std::uint8_t* data, std::size_t size, std::size_t max_size,
                                               unsigned seed) {
    return hatp::fuzz::mutate_tokens(data, size, max_size, seed);
}
