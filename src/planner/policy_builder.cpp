#include "planner/policy_builder.hpp"

#include "common/errors.hpp"

#include <algorithm>
#include <optional>
#include <unordered_map>
#include <utility>
#include <vector>

namespace hatp::planner {

namespace {

// Steps, divergences and payload entries the returned policy may hold (each one costs about a
// hundred bytes of strings): beyond this the policy is not materialised and the result is LIMIT.
constexpr std::size_t policy_budget = 8'000'000;
// Policy nodes built between two checks of the time and memory limits.
constexpr std::size_t policy_nodes_per_check = 1024;

} // namespace

std::uint32_t PolicyBuilder::step_link(const StepRec& step, std::uint32_t next) {
    steps_.push_back(step);
    Link link;
    link.kind = Link::Kind::step;
    link.next = next;
    link.ref = static_cast<std::uint32_t>(steps_.size() - 1);
    link.value = Rational(step.cost) + links_[next].value;
    link.solved = links_[next].solved;
    link.first_failure = links_[next].first_failure;
    links_.push_back(link);
    return static_cast<std::uint32_t>(links_.size() - 1);
}

std::uint32_t PolicyBuilder::terminal_link(Link::Kind kind, std::uint32_t ref, bool solved) {
    Link link;
    link.kind = kind;
    link.ref = ref;
    link.solved = solved;
    if (kind == Link::Kind::failure) link.first_failure = static_cast<std::int32_t>(ref);
    links_.push_back(link);
    return static_cast<std::uint32_t>(links_.size() - 1);
}

std::uint32_t PolicyBuilder::choice_link(ChoiceRec choice, Link link) {
    choices_.push_back(std::move(choice));
    link.kind = Link::Kind::choice;
    link.ref = static_cast<std::uint32_t>(choices_.size() - 1);
    links_.push_back(link);
    return static_cast<std::uint32_t>(links_.size() - 1);
}

std::uint32_t PolicyBuilder::edge_chain(const Edge& edge, std::uint32_t rest) {
    for (std::size_t k = edge.step_count; k-- > 0;) rest = step_link(edge.steps[k], rest);
    return rest;
}

void PolicyBuilder::set_extra(std::uint32_t link, const TerminalExtra& extra) {
    if (terminal_extra_.size() <= link) terminal_extra_.resize(link + 1);
    terminal_extra_[link] = extra;
}

Policy PolicyBuilder::build_policy(std::uint32_t root_link, const StateKey& root_key) {
    Policy policy;
    std::unordered_map<std::uint32_t, std::uint32_t> node_of_link;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pending;  // (chain head, node)
    auto node_for = [&](std::uint32_t head_link) {
        const auto found = node_of_link.find(head_link);
        if (found != node_of_link.end()) return found->second;
        const auto index = static_cast<std::uint32_t>(policy.nodes.size());
        policy.nodes.emplace_back();
        node_of_link.emplace(head_link, index);
        pending.emplace_back(head_link, index);
        return index;
    };
    policy.root = node_for(root_link);
    StepMaker step_maker(ctx_);
    std::size_t materialised = 0;
    std::size_t built = 0;
    while (!pending.empty()) {
        if (++built % policy_nodes_per_check == 0) ctx_.limits.check();
        const auto [head_link, index] = pending.back();
        pending.pop_back();
        std::uint32_t l = head_link;
        std::size_t length = 0;
        for (std::uint32_t k = head_link; links_[k].kind == Link::Kind::step; k = links_[k].next) ++length;
        std::vector<Step> steps;
        steps.reserve(length);
        while (links_[l].kind == Link::Kind::step) {
            steps.push_back(step_maker.make(steps_[links_[l].ref]));
            materialised += 1 + steps.back().divergences.size() + steps.back().payload.size();
            if (materialised > policy_budget)
                throw LimitReached{"the policy is too large to return (more than " + std::to_string(policy_budget) +
                                   " steps, divergences and payload entries)"};
            l = links_[l].next;
        }
        const Link terminal = links_[l];
        std::vector<std::uint32_t> children;
        std::optional<std::uint32_t> selected;
        std::optional<Failure> failure;
        ChoiceKind kind = ChoiceKind::none;
        if (terminal.kind == Link::Kind::failure) {
            failure = ctx_.failures[terminal.ref];
        } else if (terminal.kind == Link::Kind::choice) {
            const ChoiceRec& choice = choices_[terminal.ref];
            kind = choice.kind;
            for (std::size_t k = 0; k < choice.heads.size(); ++k) {
                const std::uint32_t child = node_for(choice.heads[k]);
                children.push_back(child);
                if (k < choice.weights.size()) policy.nodes[child].weight = static_cast<std::uint64_t>(choice.weights[k]);
                if (k < choice.methods.size() && choice.methods[k] != 0)
                    policy.nodes[child].methods = refiner_.trail_names(choice.methods[k]);
            }
            if (choice.selected >= 0) selected = static_cast<std::uint32_t>(choice.selected);
        }
        PolicyNode& node = policy.nodes[index];
        node.steps = std::move(steps);
        node.choice = kind;
        node.children = std::move(children);
        node.selected_child = selected;
        node.failure = std::move(failure);
        node.solved = links_[head_link].solved;
        node.value = links_[head_link].value.to_double();
        if (kind != ChoiceKind::none) node.choice_value = terminal.value.to_double();
        if (l < terminal_extra_.size() && terminal_extra_[l].set) {  // the 2023 rules (search_2023.cpp)
            node.metrics = terminal_extra_[l].metrics;
            if (terminal.kind == Link::Kind::success && terminal_extra_[l].diverges) policy.non_rel_div = true;
        }
    }
    const Link& root = links_[root_link];
    policy.cost = root.value.to_double();
    policy.status = root.solved ? PlanStatus::solved : PlanStatus::unsolved;
    if (!root.solved && root.first_failure >= 0) policy.failure = ctx_.failures[static_cast<std::size_t>(root.first_failure)];
    policy.initial_divergences = divergences_between(ctx_, root_key.truth, root_key.belief);
    return policy;
}

PlanOutline PolicyBuilder::outline(std::uint32_t root_link, bool plans) const {
    // The policy's nodes are the chains that start at the root and at the choices' alternatives
    // (a node per chain head, as build_policy makes them); a node's steps run to the next
    // non-step link, so two heads that share a tail each count its steps, like the two nodes
    // build_policy would make. `each_chain` visits every chain head once, from the root;
    // `printed_only` follows only what Policy::plans prints (at a solved robot choice, the
    // selected alternative).
    std::vector<char> seen(links_.size(), 0);
    std::vector<std::uint32_t> pending;
    auto each_chain = [&](bool printed_only, auto&& visit) {
        std::fill(seen.begin(), seen.end(), 0);
        pending.assign(1, root_link);
        while (!pending.empty()) {
            const std::uint32_t head = pending.back();
            pending.pop_back();
            if (seen[head]) continue;
            seen[head] = 1;
            visit(head);
            std::uint32_t l = head;
            while (links_[l].kind == Link::Kind::step) l = links_[l].next;
            if (links_[l].kind != Link::Kind::choice) continue;
            const ChoiceRec& choice = choices_[links_[l].ref];
            if (printed_only && choice.kind == ChoiceKind::robot && links_[head].solved && choice.selected >= 0)
                pending.push_back(choice.heads[static_cast<std::size_t>(choice.selected)]);
            else
                pending.insert(pending.end(), choice.heads.begin(), choice.heads.end());
        }
    };
    auto each_step = [&](std::uint32_t head, auto&& visit) {
        for (std::uint32_t l = head; links_[l].kind == Link::Kind::step; l = links_[l].next) visit(steps_[links_[l].ref]);
    };

    // build_policy's budget: every node's steps, their divergences and payload entries. A step
    // whose truth and belief differ has at most one divergence per instance; they are counted
    // only when that bound passes the budget.
    std::size_t bound = 0;
    std::size_t built = 0;
    const std::size_t instances = ctx_.domain.instances.size();
    each_chain(false, [&](std::uint32_t head) {
        if (++built % policy_nodes_per_check == 0) ctx_.limits.check();
        each_step(head, [&](const StepRec& step) {
            bound += 1 + (step.payload_end - step.payload_begin) + (step.truth != step.belief ? instances : 0);
        });
    });
    if (bound > policy_budget) {
        std::size_t materialised = 0;
        std::vector<std::uint32_t> differences;
        each_chain(false, [&](std::uint32_t head) {
            each_step(head, [&](const StepRec& step) {
                if (step.truth != step.belief) ctx_.space.vectors().differences(step.truth, step.belief, instances, differences);
                materialised += 1 + (step.payload_end - step.payload_begin) + (step.truth != step.belief ? differences.size() : 0);
                if (materialised > policy_budget)
                    throw LimitReached{"the policy is too large to return (more than " + std::to_string(policy_budget) +
                                       " steps, divergences and payload entries)"};
            });
        });
    }

    PlanOutline result;
    const Link& root = links_[root_link];
    result.cost = root.value.to_double();
    result.status = root.solved ? PlanStatus::solved : PlanStatus::unsolved;
    if (!root.solved && root.first_failure >= 0) result.failure = ctx_.failures[static_cast<std::size_t>(root.first_failure)];
    each_chain(true, [&](std::uint32_t head) {
        each_step(head, [&](const StepRec& step) {
            if (step.kind == StepKind::communicate) ++result.communications;
            if (step.kind == StepKind::wait && step.agent != ir::robot) ++result.human_wait_steps;
        });
    });
    // The 2023 rules: the policy's metrics (summarise_2023: its root node's, which build_policy
    // takes from the root chain's first other link), and whether some node's success leaves the
    // human's belief diverging (build_policy's non_rel_div, over every node).
    if (ctx_.options.semantics == Semantics::v2023) {
        std::uint32_t l = root_link;
        while (links_[l].kind == Link::Kind::step) l = links_[l].next;
        if (l < terminal_extra_.size() && terminal_extra_[l].set) result.metrics = terminal_extra_[l].metrics;
    }
    if (!terminal_extra_.empty()) {  // only the 2023 search sets them
        each_chain(false, [&](std::uint32_t head) {
            std::uint32_t l = head;
            while (links_[l].kind == Link::Kind::step) l = links_[l].next;
            if (links_[l].kind == Link::Kind::success && l < terminal_extra_.size() && terminal_extra_[l].set &&
                terminal_extra_[l].diverges)
                result.non_rel_div = true;
        });
    }
    if (plans) result.plans_truncated = plan_texts(root_link, result.plans);
    return result;
}

void PolicyBuilder::summarise_2023(Policy& policy) {
    if (policy.nodes.empty()) return;
    policy.metrics = policy.nodes[policy.root].metrics;
    if (!policy.metrics) return;
    policy.communicates = policy.metrics->com > 0;
    policy.human_waits = policy.metrics->human_wait > 0;
    policy.delayed = policy.metrics->delay > 0;
}

} // namespace hatp::planner
