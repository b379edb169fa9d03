// The `dot` rendering of a policy (tools.md): a Graphviz digraph with one vertex per step, robot
// and human steps in two colours, communications as notes, DELAY steps dashed, choices as
// diamonds, and leaves as success or failure; under the 2023 rules choices and the edges to
// their alternatives carry the metrics. Shared policy nodes are drawn once, so the graph stays
// as small as the DAG.
#include "planner/render.hpp"

#include <string>
#include <vector>

namespace hatp::render {

namespace {

std::string escaped(const std::string& text) {
    std::string out;
    for (const char c : text) {
        if (c == '"' || c == '\\') out += '\\';
        if (c == '\n') {
            out += "\\n";
            continue;
        }
        out += c;
    }
    return out;
}

} // namespace

std::string dot(const Policy& policy) {
    std::string out = "digraph policy {\n  rankdir=TB;\n  node [fontname=\"Helvetica\", style=filled];\n";
    if (policy.nodes.empty()) return out + "}\n";
    // Vertex names: `n<node>_<step>` for steps, `n<node>_end` for the node's leaf or choice.
    auto first_vertex = [&](std::uint32_t index) {
        const PolicyNode& node = policy.nodes[index];
        return "n" + std::to_string(index) + (node.steps.empty() ? std::string("_end") : std::string("_0"));
    };
    std::vector<bool> drawn(policy.nodes.size(), false);
    std::vector<std::uint32_t> stack{policy.root};
    std::size_t written = 0;
    while (!stack.empty()) {
        const std::uint32_t index = stack.back();
        stack.pop_back();
        if (drawn[index]) continue;
        drawn[index] = true;
        if (written > max_lines) {
            out += "  truncated [label=\"... (graph truncated)\", shape=plaintext];\n";
            break;
        }
        const PolicyNode& node = policy.nodes[index];
        const std::string prefix = "n" + std::to_string(index) + "_";
        for (std::size_t k = 0; k < node.steps.size(); ++k, ++written) {
            const Step& step = node.steps[k];
            std::string style;
            if (step.kind == StepKind::communicate) style = "shape=note, fillcolor=\"#ffe08a\"";
            else if (step.kind == StepKind::delay) style = "shape=box, style=\"dashed,filled\", fillcolor=\"#e2d4f5\"";
            else if (step.agent == AgentRole::robot) style = "shape=box, fillcolor=\"#cfe2ff\"";
            else style = "shape=box, style=\"rounded,filled\", fillcolor=\"#d1f0d1\"";
            out += "  " + prefix + std::to_string(k) + " [label=\"" + escaped(step.text()) + "\\ncost " +
                   std::to_string(step.cost) + "\", " + style + "];\n";
            const std::string next = k + 1 < node.steps.size() ? prefix + std::to_string(k + 1) : prefix + "end";
            out += "  " + prefix + std::to_string(k) + " -> " + next + ";\n";
        }
        if (node.choice != ChoiceKind::none) {
            out += "  " + prefix + "end [label=\"" + std::string(node.choice == ChoiceKind::robot ? "robot" : "human") +
                   " choice\\nvalue " + number(node.choice_value) +
                   (node.metrics ? "\\nmetrics " + metrics_tuple(*node.metrics) : std::string()) +
                   "\", shape=diamond, fillcolor=\"" +
                   (node.choice == ChoiceKind::robot ? "#9ec5fe" : "#a3d9a5") + "\"];\n";
            for (std::size_t k = 0; k < node.children.size(); ++k) {
                const std::uint32_t child = node.children[k];
                const bool selected = node.selected_child && node.children[*node.selected_child] == child;
                // Under 2023 each alternative's metrics label its edge: they decide a robot choice.
                const auto& metrics = policy.nodes[child].metrics;
                out += "  " + prefix + "end -> " + first_vertex(child) + " [label=\"" + std::to_string(k + 1) +
                       (shows_weights(policy, node) ? " weight " + std::to_string(policy.nodes[child].weight) : std::string()) +
                       (metrics ? " " + metrics_tuple(*metrics) : std::string()) + "\"" +
                       (selected ? ", penwidth=2.5" : "") + "];\n";
                stack.push_back(child);
            }
        } else if (node.failure) {
            out += "  " + prefix + "end [label=\"FAIL:" + std::string(to_string(node.failure->kind)) +
                   (node.failure->step.empty() ? std::string() : "\\n" + escaped(node.failure->step)) +
                   "\", shape=octagon, fillcolor=\"#f5a3a3\"];\n";
        } else {
            out += "  " + prefix + "end [label=\"success\", shape=doublecircle, fillcolor=\"#c8f7c5\"];\n";
        }
    }
    return out + "}\n";
}

} // namespace hatp::render
