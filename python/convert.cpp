// Python arguments to the C++ API's options (python/convert.hpp).
#include "convert.hpp"

#include <pybind11/stl.h>

namespace hatp::python {

const char* agent_word(AgentRole agent) { return agent == AgentRole::robot ? "robot" : "human"; }

const char* step_kind_word(StepKind kind) {
    switch (kind) {
    case StepKind::action: return "action";
    case StepKind::wait: return "wait";
    case StepKind::idle: return "idle";
    case StepKind::communicate: return "communicate";
    case StepKind::delay: return "delay";
    }
    return "action";
}

const char* choice_word(ChoiceKind kind) {
    switch (kind) {
    case ChoiceKind::none: return "none";
    case ChoiceKind::robot: return "robot";
    case ChoiceKind::human: return "human";
    }
    return "none";
}

const char* status_word(PlanStatus status) {
    switch (status) {
    case PlanStatus::solved: return "solved";
    case PlanStatus::unsolved: return "unsolved";
    case PlanStatus::limit: return "limit";
    }
    return "unsolved";
}

BeliefModel belief_model(const std::string& word) {
    if (word == "observed") return BeliefModel::observed;
    if (word == "omniscient") return BeliefModel::omniscient;
    throw py::value_error("beliefs must be 'observed' or 'omniscient', not '" + word + "'");
}

std::vector<BeliefModel> belief_models(const py::handle& value) {
    if (py::isinstance<py::str>(value)) {
        const auto word = value.cast<std::string>();
        if (word == "both") return {BeliefModel::omniscient, BeliefModel::observed};
        if (word == "observed" || word == "omniscient") return {belief_model(word)};
        throw py::value_error("beliefs must be 'both', 'observed' or 'omniscient' (or a list of them), not '" + word + "'");
    }
    std::vector<BeliefModel> models;
    for (const py::handle item : value) models.push_back(belief_model(py::str(item).cast<std::string>()));
    if (models.empty()) throw py::value_error("beliefs: at least one belief model");
    return models;
}

Semantics semantics(const py::handle& value) {
    const std::string word = py::str(value).cast<std::string>();
    if (word == "2022") return Semantics::v2022;
    if (word == "2023") return Semantics::v2023;
    throw py::value_error("semantics must be '2022' or '2023', not '" + word + "'");
}

AgentRole agent_role(const std::string& word) {
    if (word == "robot") return AgentRole::robot;
    if (word == "human") return AgentRole::human;
    throw py::value_error("an agent is 'robot' or 'human', not '" + word + "'");
}

std::string value_text(const py::handle& value) {
    if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
    if (py::isinstance<py::int_>(value)) return std::to_string(value.cast<std::int64_t>());
    if (py::isinstance<py::str>(value)) return value.cast<std::string>();
    throw py::type_error("a value is a bool, an int or a constant's name (str), not " +
                         py::str(py::type::of(value).attr("__name__")).cast<std::string>());
}

namespace {

std::vector<InstanceValue> assignments(const py::object& mapping, const char* what) {
    std::vector<InstanceValue> out;
    if (mapping.is_none()) return out;
    if (!py::isinstance<py::dict>(mapping)) throw py::type_error(std::string(what) + " must be a dict of instance → value");
    for (const auto& [instance, value] : mapping.cast<py::dict>()) {
        if (!py::isinstance<py::str>(instance))
            throw py::type_error(std::string(what) + ": an attribute instance is a str such as 'at(robot)'");
        out.push_back({instance.cast<std::string>(), value_text(value)});
    }
    return out;
}

}  // namespace

ProblemOverrides problem_overrides(const py::object& init, const py::object& belief, const py::object& agenda,
                                   const py::object& first) {
    ProblemOverrides overrides;
    overrides.init = assignments(init, "init");
    overrides.belief = assignments(belief, "belief");
    if (!agenda.is_none()) {
        if (!py::isinstance<py::dict>(agenda)) throw py::type_error("agenda must be a dict of agent → list of calls");
        for (const auto& [agent, calls] : agenda.cast<py::dict>()) {
            if (py::isinstance<py::str>(calls)) throw py::type_error("agenda: each agent's agenda is a list of calls such as ['cook()']");
            std::vector<std::string> texts;
            for (const py::handle call : calls) texts.push_back(py::str(call).cast<std::string>());
            if (agent_role(py::str(agent).cast<std::string>()) == AgentRole::robot)
                overrides.robot_agenda = std::move(texts);
            else
                overrides.human_agenda = std::move(texts);
        }
    }
    if (!first.is_none()) overrides.first = agent_role(py::str(first).cast<std::string>());
    return overrides;
}

PlanOptions plan_options(const std::string& beliefs, const py::handle& semantics_value, bool delay,
                         std::uint64_t max_nodes, double timeout, bool communicate, ProblemOverrides overrides) {
    PlanOptions options;
    options.beliefs = belief_model(beliefs);
    options.semantics = semantics(semantics_value);
    if (delay && options.semantics != Semantics::v2023) throw py::value_error("delay=True needs semantics='2023'");
    options.delay = delay;
    if (timeout < 0) throw py::value_error("timeout must be ≥ 0 seconds (0: no limit)");
    options.max_nodes = max_nodes;
    options.timeout_seconds = timeout;
    options.communicate = communicate;
    options.overrides = std::move(overrides);
    return options;
}

}  // namespace hatp::python
