// Textual views of a policy: `Step::text`, `Policy::plans`, the `tree` and `plans` renderings,
// and the names of failure kinds and belief models (docs/planning.md). Every walk over the policy uses an
// explicit stack: a policy can be deep (long chains of choices) and must never exhaust the stack.
#include "planner/render.hpp"

#include "common/plural.hpp"

#include <hatp/hatp.hpp>

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace hatp {

const char* to_string(FailureKind kind) {
    switch (kind) {
    case FailureKind::na: return "NA";
    case FailureKind::idl: return "IDL";
    case FailureKind::unresolved: return "UNRESOLVED";
    case FailureKind::loop: return "LOOP";
    case FailureKind::error: return "ERROR";
    case FailureKind::limit: return "LIMIT";
    case FailureKind::goal: return "GOAL";
    }
    return "ERROR";
}

const char* to_string(BeliefModel model) {
    switch (model) {
    case BeliefModel::observed: return "observed";
    case BeliefModel::omniscient: return "omniscient";
    }
    return "observed";
}

std::string Step::text() const {
    std::string out = agent == AgentRole::robot ? "R:" : "H:";
    switch (kind) {
    case StepKind::wait: return out + "WAIT";
    case StepKind::idle: return out + "IDLE";
    case StepKind::delay: return out + "DELAY";
    case StepKind::communicate:
        out += "COM(";
        for (std::size_t k = 0; k < payload.size(); ++k) {
            if (k) out += ',';
            out += payload[k].instance;
            out += '=';
            out += payload[k].value;
        }
        return out + ")";
    case StepKind::action: break;
    }
    out += name;
    out += '(';
    for (std::size_t k = 0; k < args.size(); ++k) {
        if (k) out += ',';
        out += args[k];
    }
    return out + ")";
}

namespace {

// Calls `emit(line)` for each branch of the `plans` rendering, in order, at most
// render::max_branches of them; only the current branch's text is held. Returns whether some
// branches were left out.
template <class Emit>
bool each_plan(const Policy& policy, Emit&& emit) {
    if (policy.nodes.empty()) return false;
    struct Item {
        std::uint32_t node;
        std::size_t prefix;
    };
    std::vector<Item> stack{{policy.root, 0}};
    std::string current;
    std::size_t emitted = 0;
    while (!stack.empty()) {
        const Item item = stack.back();
        stack.pop_back();
        if (emitted >= render::max_branches) return true;
        current.resize(item.prefix);
        const PolicyNode& node = policy.nodes[item.node];
        for (const auto& step : node.steps) {
            if (!current.empty()) current += ' ';
            current += step.text();
        }
        if (node.choice == ChoiceKind::none || node.children.empty()) {
            if (node.failure) {
                if (!current.empty()) current += ' ';
                current += "FAIL:";
                current += to_string(node.failure->kind);
            }
            emit(current);
            ++emitted;
            continue;
        }
        // At a solved robot choice only the selected child's branches; every child elsewhere.
        if (node.choice == ChoiceKind::robot && node.selected_child) {
            stack.push_back(Item{node.children[*node.selected_child], current.size()});
            continue;
        }
        for (std::size_t k = node.children.size(); k-- > 0;) stack.push_back(Item{node.children[k], current.size()});
    }
    return false;
}

// The line that ends a `plans` rendering whose branches were capped.
std::string truncation_line() {
    return "... (more than " + std::to_string(render::max_branches) + " branches; the rest are left out)\n";
}

} // namespace

std::vector<std::string> Policy::plans(bool* truncated) const {
    std::vector<std::string> out;
    const bool capped = each_plan(*this, [&](const std::string& line) { out.push_back(line); });
    if (truncated) *truncated = capped;
    return out;
}

void render_policy_plans(const Policy& policy, const std::function<void(std::string_view)>& write) {
    std::string line;
    const bool capped = each_plan(policy, [&](const std::string& branch) {
        line.assign(branch);
        line += '\n';
        write(line);
    });
    if (capped) write(truncation_line());
}

namespace render {

bool shows_weights(const Policy& policy, const PolicyNode& node) {
    if (node.choice != ChoiceKind::human) return false;
    for (const auto child : node.children)
        if (policy.nodes[child].weight != 1) return true;
    return false;
}

// X7: the shortest text that reads back as the same double, with no exponent below 10^15
// (fmt's shortest round-trip form; whole numbers print without a fraction).
std::string number(double value) {
    if (std::isfinite(value) && value == std::floor(value) && std::fabs(value) < 1e15)
        return std::to_string(static_cast<long long>(value));
    return fmt::format("{}", value);
}

std::string metrics_tuple(const Metrics& metrics) {
    return "(" + number(metrics.com) + ", " + number(metrics.human_wait) + ", " + number(metrics.length) + ", " +
           number(metrics.delay) + ")";
}

const char* status_name(PlanStatus status) {
    switch (status) {
    case PlanStatus::solved: return "solved";
    case PlanStatus::unsolved: return "unsolved";
    case PlanStatus::limit: return "limit";
    }
    return "unsolved";
}

std::string divergence_text(const std::vector<Divergence>& divergences) {
    std::string out;
    for (std::size_t k = 0; k < divergences.size(); ++k) {
        if (k) out += ", ";
        out += divergences[k].instance + " = " + divergences[k].believed + " (truth " + divergences[k].truth + ")";
    }
    return out;
}

std::string methods_text(const std::vector<std::string>& methods) {
    std::string out;
    for (std::size_t k = 0; k < methods.size(); ++k) out += (k ? " > " : "") + methods[k];
    return out;
}

const char* selection_rule(const PolicyNode& choice) { return choice.metrics ? "metrics" : "value"; }

namespace {

std::string failure_text(const Failure& failure) {
    std::string out = std::string("FAIL:") + to_string(failure.kind);
    if (!failure.step.empty()) out += " at " + failure.step;
    if (!failure.message.empty()) out += " — " + failure.message;
    return out;
}

} // namespace

std::string tree(const Policy& policy, const RenderOptions& options) {
    std::string out = status_name(policy.status);
    out += ", cost " + number(policy.cost);
    if (options.stats)
        out += " (" + counted(policy.stats.nodes, "node") + ", " + counted(policy.stats.states, "state") + ")";
    out += "\n";
    if (policy.failure) out += "failure: " + failure_text(*policy.failure) + "\n";
    if (policy.metrics) {
        // The 2023 rules' figures (planning.md §9.5); absent under 2022, so those trees are unchanged.
        out += "metrics (com, human_wait, length, delay): " + metrics_tuple(*policy.metrics) + "\n";
        out += std::string("com ") + (policy.communicates ? "1" : "0") + ", human_wait " +
               (policy.human_waits ? "1" : "0") + ", delayed " + (policy.delayed ? "1" : "0") + ", non_rel_div " +
               (policy.non_rel_div ? "1" : "0") + "\n";
    }
    out += "initial divergences: ";
    if (policy.initial_divergences.empty()) out += "none";
    for (std::size_t k = 0; k < policy.initial_divergences.size(); ++k) {
        if (k) out += "; ";
        const Divergence& d = policy.initial_divergences[k];
        out += d.instance + ": " + d.believed + " (" + d.truth + ")";
    }
    out += "\n";
    if (policy.nodes.empty()) return out;

    struct Item {
        std::uint32_t node;
        std::size_t depth;
        std::string heading;  // the alternative's heading line, empty for the root
    };
    std::vector<Item> stack{{policy.root, 0, {}}};
    std::size_t lines = 0;
    while (!stack.empty()) {
        Item item = std::move(stack.back());
        stack.pop_back();
        if (lines > max_lines) {
            out += "... (output truncated)\n";
            break;
        }
        const PolicyNode& node = policy.nodes[item.node];
        const std::string indent(item.depth * 2, ' ');
        const std::size_t body_depth = item.heading.empty() ? item.depth : item.depth + 1;
        const std::string body(body_depth * 2, ' ');
        if (!item.heading.empty()) {
            out += indent + item.heading + "\n";
            ++lines;
        }
        for (const auto& step : node.steps) {
            out += body + step.text() + "  [cost " + std::to_string(step.cost) + "]";
            if (!step.divergences.empty()) out += "  human believes " + divergence_text(step.divergences);
            out += "\n";
            ++lines;
        }
        if (node.choice == ChoiceKind::none) {
            out += body + (node.failure ? failure_text(*node.failure) : std::string("success")) + "\n";
            ++lines;
            continue;
        }
        // The node's value includes its own steps; the choice is worth what follows them.
        // A robot choice says how it picks: the cheapest solved alternative (2022), or the best
        // metrics (2023, planning.md §9.3).
        const std::string rule = node.choice != ChoiceKind::robot ? std::string()
                                 : node.metrics ? std::string(", picks by metrics")
                                                : std::string(", picks the cheapest solved");
        out += body + (node.choice == ChoiceKind::robot ? "robot choice" : "human choice") + ", value " +
               number(node.choice_value) + (node.metrics ? ", metrics " + metrics_tuple(*node.metrics) : "") + rule +
               (node.solved ? "" : ", unsolved") + ":\n";
        ++lines;
        const bool weights = shows_weights(policy, node);  // once per node: it reads every child
        for (std::size_t k = node.children.size(); k-- > 0;) {
            const PolicyNode& child = policy.nodes[node.children[k]];
            std::string heading = "alternative " + std::to_string(k + 1);
            if (node.selected_child == k) heading += " (selected)";
            heading += ", value " + number(child.value);
            if (weights) heading += ", weight " + std::to_string(child.weight);
            // Under 2023 the metrics decide a robot choice (planning.md §9.3): show what each alternative had.
            if (child.metrics) heading += ", metrics " + metrics_tuple(*child.metrics);
            if (!child.methods.empty()) heading += ", by " + methods_text(child.methods);
            heading += std::string(child.solved ? "" : ", unsolved") + ":";
            stack.push_back(Item{node.children[k], body_depth + 1, std::move(heading)});
        }
    }
    return out;
}

std::string plans(const Policy& policy) {
    std::string out;
    const bool capped = each_plan(policy, [&](const std::string& line) {
        out += line;
        out += '\n';
    });
    if (capped) out += truncation_line();
    return out;
}

} // namespace render

std::string render_policy(const Policy& policy, PolicyFormat format) { return render_policy(policy, format, RenderOptions{}); }

std::string render_policy(const Policy& policy, PolicyFormat format, const RenderOptions& options) {
    switch (format) {
    case PolicyFormat::tree: return render::tree(policy, options);
    case PolicyFormat::plans: return render::plans(policy);
    case PolicyFormat::json: return render::json(policy, options);
    case PolicyFormat::dot: return render::dot(policy, options);
    }
    return render::tree(policy, options);
}

} // namespace hatp
