// The `dot` rendering of a policy (docs/planning.md): a Graphviz digraph that explains itself.
//
// A title names the domain, the problem, the belief model and rules, the outcome and the cost; a
// legend shows what each shape and colour means. Robot and human steps are boxes of two
// colours, communications notes, DELAY steps dashed, choices diamonds labelled with their value
// (the same value the tree prints), and leaves success or failure. Each edge out of a choice says
// which alternative it is, its value (and metrics under the 2023 rules) and the methods it came
// from; at a robot choice the selected alternative is drawn bold as the way the robot goes, and
// what only the other alternatives lead to is greyed. A step after which the human comes to
// believe something false says so ("human now believes …", red border), and a communication says
// which divergences it removes: the picture shows why the robot speaks. With `selected_only` only
// the robot's policy is drawn. Shared policy nodes are drawn once, so the graph stays as small as
// the DAG.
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

// Whether `node` is a robot choice whose selected alternative is the only one the robot takes.
bool takes_one(const PolicyNode& node) { return node.choice == ChoiceKind::robot && node.selected_child.has_value(); }

// The nodes on the robot's policy: from the root, only the selected alternative of a solved
// robot choice, every alternative elsewhere (what `plans` lists).
std::vector<bool> on_policy(const Policy& policy) {
    std::vector<bool> reached(policy.nodes.size(), false);
    if (policy.nodes.empty()) return reached;
    std::vector<std::uint32_t> stack{policy.root};
    while (!stack.empty()) {
        const std::uint32_t index = stack.back();
        stack.pop_back();
        if (index >= policy.nodes.size() || reached[index]) continue;
        reached[index] = true;
        const PolicyNode& node = policy.nodes[index];
        if (takes_one(node)) stack.push_back(node.children[*node.selected_child]);
        else stack.insert(stack.end(), node.children.begin(), node.children.end());
    }
    return reached;
}

// What changed between the human's divergences before and after a step: divergences that arise
// (or change value), and instances whose divergence is gone.
struct DivergenceChange {
    std::vector<Divergence> arisen;
    std::vector<std::string> removed;
};

DivergenceChange change(const std::vector<Divergence>& before, const std::vector<Divergence>& after) {
    DivergenceChange out;
    for (const Divergence& d : after) {
        bool same = false;
        for (const Divergence& b : before)
            if (b.instance == d.instance && b.believed == d.believed && b.truth == d.truth) same = true;
        if (!same) out.arisen.push_back(d);
    }
    for (const Divergence& b : before) {
        bool still = false;
        for (const Divergence& d : after)
            if (d.instance == b.instance) still = true;
        if (!still) out.removed.push_back(b.instance);
    }
    return out;
}

std::string title(const Policy& policy, const RenderOptions& options) {
    std::string out;
    if (!options.domain.empty()) out += "domain " + options.domain;
    if (!options.problem.empty()) out += (out.empty() ? "" : ", ") + std::string("problem ") + options.problem;
    if (!options.rules.empty()) out += (out.empty() ? "" : ", ") + options.rules;
    if (!out.empty()) out += "\n";
    out += std::string(status_name(policy.status)) + ", cost " + number(policy.cost);
    if (policy.failure) {
        out += ", " + std::string(to_string(policy.failure->kind));
        if (!policy.failure->step.empty()) out += " at " + policy.failure->step;
    }
    if (!policy.initial_divergences.empty()) out += "\ninitially the human believes " + divergence_text(policy.initial_divergences);
    if (options.selected_only) out += "\n(the robot's policy only)";
    return out;
}

const char* legend =
    "  subgraph cluster_legend {\n"
    "    label=\"legend\"; fontname=\"Helvetica\"; fontsize=10; style=dashed; color=\"#999999\";\n"
    "    node [fontsize=9, width=0.3, height=0.2];\n"
    "    legend_robot [label=\"robot action\", shape=box, fillcolor=\"#cfe2ff\"];\n"
    "    legend_human [label=\"human action\", shape=box, style=\"rounded,filled\", fillcolor=\"#d1f0d1\"];\n"
    "    legend_com [label=\"communication\", shape=note, fillcolor=\"#ffe08a\"];\n"
    "    legend_diverges [label=\"human now believes\\nsomething false\", shape=box, fillcolor=\"#ffffff\", "
    "color=\"#c00000\", penwidth=2];\n"
    "    legend_robot_choice [label=\"robot choice\\nvalue\", shape=diamond, fillcolor=\"#9ec5fe\"];\n"
    "    legend_human_choice [label=\"human choice\\nvalue\", shape=diamond, fillcolor=\"#a3d9a5\"];\n"
    "    legend_success [label=\"success\", shape=doublecircle, fillcolor=\"#c8f7c5\"];\n"
    "    legend_failure [label=\"FAIL\", shape=octagon, fillcolor=\"#f5a3a3\"];\n"
    "    legend_grey [label=\"not taken\\nby the robot\", shape=box, fillcolor=\"#eeeeee\", fontcolor=\"#888888\", "
    "color=\"#bbbbbb\"];\n"
    "    legend_robot -> legend_human -> legend_com -> legend_diverges [style=invis];\n"
    "    legend_robot_choice -> legend_human_choice -> legend_success -> legend_failure -> legend_grey [style=invis];\n"
    "  }\n";

constexpr const char* grey_style = ", fillcolor=\"#eeeeee\", fontcolor=\"#888888\", color=\"#bbbbbb\"";

} // namespace

std::size_t dot_vertex_count_of(const Policy& policy, bool selected_only) {
    if (policy.nodes.empty()) return 0;
    std::vector<bool> seen(policy.nodes.size(), false);
    std::vector<std::uint32_t> stack{policy.root};
    std::size_t count = 0;
    while (!stack.empty()) {
        const std::uint32_t index = stack.back();
        stack.pop_back();
        if (index >= policy.nodes.size() || seen[index]) continue;
        seen[index] = true;
        const PolicyNode& node = policy.nodes[index];
        count += node.steps.size() + 1;
        if (selected_only && takes_one(node)) stack.push_back(node.children[*node.selected_child]);
        else stack.insert(stack.end(), node.children.begin(), node.children.end());
    }
    return count;
}

std::string dot(const Policy& policy, const RenderOptions& options) {
    std::string out = "digraph policy {\n  rankdir=TB;\n  labelloc=t;\n  fontname=\"Helvetica\";\n  label=\"" +
                      escaped(title(policy, options)) + "\";\n  node [fontname=\"Helvetica\", style=filled];\n" +
                      "  edge [fontname=\"Helvetica\", fontsize=10];\n";
    out += legend;
    if (policy.nodes.empty()) return out + "}\n";
    const std::vector<bool> taken = on_policy(policy);
    // Vertex names: `n<node>_<step>` for steps, `n<node>_end` for the node's leaf or choice.
    auto first_vertex = [&](std::uint32_t index) {
        const PolicyNode& node = policy.nodes[index];
        return "n" + std::to_string(index) + (node.steps.empty() ? std::string("_end") : std::string("_0"));
    };
    // The human's divergences before a node's first step: its parent's after the last step (the
    // same for every parent: a node is one state), the initial ones at the root.
    std::vector<std::vector<Divergence>> before(policy.nodes.size());
    before[policy.root] = policy.initial_divergences;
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
        const bool grey = !taken[index];
        const std::string prefix = "n" + std::to_string(index) + "_";
        std::vector<Divergence> divergences = before[index];
        for (std::size_t k = 0; k < node.steps.size(); ++k, ++written) {
            const Step& step = node.steps[k];
            const DivergenceChange changed = change(divergences, step.divergences);
            divergences = step.divergences;
            std::string style;
            if (step.kind == StepKind::communicate) style = "shape=note, fillcolor=\"#ffe08a\"";
            else if (step.kind == StepKind::delay) style = "shape=box, style=\"dashed,filled\", fillcolor=\"#e2d4f5\"";
            else if (step.agent == AgentRole::robot) style = "shape=box, fillcolor=\"#cfe2ff\"";
            else style = "shape=box, style=\"rounded,filled\", fillcolor=\"#d1f0d1\"";
            std::string label = step.text() + "\ncost " + std::to_string(step.cost);
            if (!changed.arisen.empty()) {
                label += "\nhuman now believes " + divergence_text(changed.arisen);
                style += ", color=\"#c00000\", penwidth=2";
            }
            if (!changed.removed.empty()) {
                std::string names;
                for (const auto& name : changed.removed) names += (names.empty() ? "" : ", ") + name;
                label += step.kind == StepKind::communicate ? "\nremoves the divergence of " + names
                                                            : "\nthe human observes the truth of " + names;
            }
            if (grey) style += grey_style;
            out += "  " + prefix + std::to_string(k) + " [label=\"" + escaped(label) + "\", " + style + "];\n";
            const std::string next = k + 1 < node.steps.size() ? prefix + std::to_string(k + 1) : prefix + "end";
            out += "  " + prefix + std::to_string(k) + " -> " + next + (grey ? " [color=\"#bbbbbb\"]" : "") + ";\n";
        }
        if (node.choice != ChoiceKind::none) {
            const bool robot = node.choice == ChoiceKind::robot;
            std::string label = std::string(robot ? "robot" : "human") + " choice\nvalue " + number(node.choice_value);
            if (node.metrics) label += "\nmetrics " + metrics_tuple(*node.metrics);
            if (robot) label += std::string("\npicks by ") + selection_rule(node);
            if (!node.solved) label += "\nunsolved";
            out += "  " + prefix + "end [label=\"" + escaped(label) + "\", shape=diamond, fillcolor=\"" +
                   (robot ? "#9ec5fe" : "#a3d9a5") + "\"" + (grey ? grey_style : "") + "];\n";
            const bool weights = shows_weights(policy, node);  // once per node: it reads every child
            for (std::size_t k = 0; k < node.children.size(); ++k) {
                const std::uint32_t child_index = node.children[k];
                const PolicyNode& child = policy.nodes[child_index];
                const bool selected = takes_one(node) && *node.selected_child == k;
                if (options.selected_only && takes_one(node) && !selected) continue;
                // Each edge says which alternative it is and what it is worth (what the robot
                // compares): its value, its metrics under 2023, and the methods it came from.
                std::string edge_label = std::to_string(k + 1) + ": value " + number(child.value);
                if (child.metrics) edge_label += "\nmetrics " + metrics_tuple(*child.metrics);
                if (weights) edge_label += "\nweight " + std::to_string(child.weight);
                if (!child.methods.empty()) edge_label += "\nby " + methods_text(child.methods);
                if (selected) edge_label += "\n(selected)";
                std::string attributes = "label=\"" + escaped(edge_label) + "\"";
                if (selected && !grey) attributes += ", penwidth=3, color=\"#1f5fbf\", fontcolor=\"#1f5fbf\"";
                else if (grey || (takes_one(node) && !selected))
                    attributes += ", color=\"#bbbbbb\", fontcolor=\"#888888\", style=dashed";
                out += "  " + prefix + "end -> " + first_vertex(child_index) + " [" + attributes + "];\n";
                if (!drawn[child_index]) before[child_index] = divergences;
                stack.push_back(child_index);
            }
        } else if (node.failure) {
            std::string label = "FAIL:" + std::string(to_string(node.failure->kind));
            if (!node.failure->step.empty()) label += "\n" + node.failure->step;
            out += "  " + prefix + "end [label=\"" + escaped(label) + "\", tooltip=\"" + escaped(node.failure->message) +
                   "\", shape=octagon, fillcolor=\"#f5a3a3\"" + (grey ? grey_style : "") + "];\n";
        } else {
            out += "  " + prefix + "end [label=\"success\", shape=doublecircle, fillcolor=\"#c8f7c5\"" +
                   (grey ? grey_style : "") + "];\n";
        }
    }
    return out + "}\n";
}

} // namespace hatp::render

namespace hatp {

std::size_t dot_vertex_count(const Policy& policy, bool selected_only) {
    return render::dot_vertex_count_of(policy, selected_only);
}

} // namespace hatp
