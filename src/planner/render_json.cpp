// The `json` rendering of a policy (docs/planning.md, docs/schema/plan.schema.json): one object
// with status, failure, cost, stats (unless left out), initial_divergences, root, plans and
// plans_truncated; under the 2023 rules also the root's metrics and the reported flags (com,
// human_wait, delayed, non_rel_div), and each node's metrics. Nodes are runs of steps (each with
// the fields of the C++ `Step`); a run that ends in a choice carries `choice`, `choice_value`,
// `selected_by` (robot), `selected_child` and `children`, each child naming its `methods`. Written by hand with an explicit stack (nlohmann's serialiser recurses, and a
// policy may nest choices deeply); nlohmann is used for string escaping only.
#include "planner/render.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace hatp::render {

namespace {

std::string quoted(const std::string& text) { return nlohmann::json(text).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace); }

const char* agent_name(AgentRole agent) { return agent == AgentRole::robot ? "robot" : "human"; }

const char* kind_name(StepKind kind) {
    switch (kind) {
    case StepKind::action: return "action";
    case StepKind::wait: return "wait";
    case StepKind::idle: return "idle";
    case StepKind::delay: return "delay";
    case StepKind::communicate: return "communicate";
    }
    return "action";
}

std::string failure_object(const Failure& failure) {
    return std::string("{\"kind\":") + quoted(to_string(failure.kind)) + ",\"step\":" + quoted(failure.step) +
           ",\"message\":" + quoted(failure.message) + "}";
}

std::string string_array(const std::vector<std::string>& texts) {
    std::string out = "[";
    for (std::size_t k = 0; k < texts.size(); ++k) out += (k ? "," : "") + quoted(texts[k]);
    return out + "]";
}

void append_divergences(std::string& out, const std::vector<Divergence>& divergences) {
    out += '[';
    for (std::size_t k = 0; k < divergences.size(); ++k) {
        if (k) out += ',';
        out += "{\"instance\":" + quoted(divergences[k].instance) + ",\"believed\":" + quoted(divergences[k].believed) +
               ",\"truth\":" + quoted(divergences[k].truth) + "}";
    }
    out += ']';
}

void append_step(std::string& out, const Step& step) {
    out += "{\"agent\":\"";
    out += agent_name(step.agent);
    out += "\",\"kind\":\"";
    out += kind_name(step.kind);
    out += "\",\"name\":" + quoted(step.name) + ",\"args\":" + string_array(step.args);
    out += ",\"step\":" + quoted(step.text()) + ",\"cost\":" + std::to_string(step.cost) + ",\"payload\":[";
    for (std::size_t k = 0; k < step.payload.size(); ++k) {
        if (k) out += ',';
        out += "{\"instance\":" + quoted(step.payload[k].instance) + ",\"value\":" + quoted(step.payload[k].value) + "}";
    }
    out += "],\"divergences\":";
    append_divergences(out, step.divergences);
    out += '}';
}

const char* choice_name(ChoiceKind kind) { return kind == ChoiceKind::robot ? "robot" : "human"; }

std::string metrics_object(const Metrics& metrics) {
    return "{\"com\":" + number(metrics.com) + ",\"human_wait\":" + number(metrics.human_wait) +
           ",\"length\":" + number(metrics.length) + ",\"delay\":" + number(metrics.delay) + "}";
}

const char* boolean(bool value) { return value ? "true" : "false"; }

} // namespace

std::string json(const Policy& policy, const RenderOptions& options) {
    std::string out = "{\"status\":\"";
    out += status_name(policy.status);
    out += "\",\"failure\":" + (policy.failure ? failure_object(*policy.failure) : std::string("null"));
    out += ",\"cost\":" + number(policy.cost);
    if (policy.metrics) {
        // The 2023 rules' reported results (planning.md §9.5); absent under 2022.
        out += ",\"metrics\":" + metrics_object(*policy.metrics);
        out += std::string(",\"com\":") + boolean(policy.communicates) + ",\"human_wait\":" +
               boolean(policy.human_waits) + ",\"delayed\":" + boolean(policy.delayed) +
               ",\"non_rel_div\":" + boolean(policy.non_rel_div);
    }
    // Timing varies from run to run: with `stats` off, two runs print the same bytes.
    if (options.stats)
        out += ",\"stats\":{\"nodes\":" + std::to_string(policy.stats.nodes) +
               ",\"states\":" + std::to_string(policy.stats.states) + ",\"millis\":" + number(policy.stats.millis) + "}";
    out += ",\"initial_divergences\":";
    append_divergences(out, policy.initial_divergences);
    out += ",\"root\":";
    if (policy.nodes.empty()) {
        out += "null";
    } else {
        // Each item either opens a node, or closes the children array of one.
        struct Item {
            std::uint32_t node;
            bool close;
            bool comma;
        };
        std::vector<Item> stack{{policy.root, false, false}};
        std::size_t written = 0;
        bool truncated = false;
        while (!stack.empty()) {
            const Item item = stack.back();
            stack.pop_back();
            if (item.close) {
                out += "]}";
                continue;
            }
            if (item.comma) out += ',';
            const PolicyNode& node = policy.nodes[item.node];
            if (truncated) {
                out += "{\"steps\":[],\"truncated\":true}";
                continue;
            }
            out += "{\"steps\":[";
            for (std::size_t k = 0; k < node.steps.size(); ++k) {
                if (k) out += ',';
                append_step(out, node.steps[k]);
            }
            written += node.steps.size() + 1;
            truncated = written > max_lines;
            out += "],\"solved\":";
            out += node.solved ? "true" : "false";
            out += ",\"value\":" + number(node.value);
            out += ",\"methods\":" + string_array(node.methods);
            if (node.weight != 1) out += ",\"weight\":" + std::to_string(node.weight);  // X5: omitted when 1
            if (node.metrics) out += ",\"metrics\":" + metrics_object(*node.metrics);
            if (node.failure) out += ",\"failure\":" + failure_object(*node.failure);
            if (node.choice == ChoiceKind::none) {
                out += '}';
                continue;
            }
            out += ",\"choice\":\"";
            out += choice_name(node.choice);
            out += "\",\"choice_value\":" + number(node.choice_value);
            if (node.choice == ChoiceKind::robot) out += std::string(",\"selected_by\":\"") + selection_rule(node) + '"';
            if (node.selected_child) out += ",\"selected_child\":" + std::to_string(*node.selected_child);
            out += ",\"children\":[";
            stack.push_back(Item{0, true, false});
            for (std::size_t k = node.children.size(); k-- > 0;) stack.push_back(Item{node.children[k], false, k > 0});
        }
    }
    bool truncated = false;
    out += ",\"plans\":" + string_array(policy.plans(&truncated));
    out += std::string(",\"plans_truncated\":") + boolean(truncated) + "}\n";
    return out;
}

} // namespace hatp::render
