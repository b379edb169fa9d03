// Applying `ProblemOverrides` to a problem (api/overrides.hpp).
#include "api/overrides.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>

namespace hatp::overrides {

namespace {

std::string without_spaces(std::string_view text) {
    std::string out;
    for (const char c : text)
        if (c != ' ' && c != '\t') out += c;
    return out;
}

std::string trimmed(std::string_view text) {
    const auto begin = text.find_first_not_of(" \t");
    if (begin == std::string_view::npos) return {};
    const auto end = text.find_last_not_of(" \t");
    return std::string(text.substr(begin, end - begin + 1));
}

std::vector<std::string> value_names(const ir::Domain& domain, const ir::Type& type) {
    if (type.is_bool()) return {"false", "true"};
    std::vector<std::string> names;
    for (const ir::BaseTypeId base : type.bases)
        for (const ir::ConstId c : domain.base_types[static_cast<std::size_t>(base)].constants)
            names.push_back(domain.constants[static_cast<std::size_t>(c)].name);
    return names;
}

// The value `text` denotes in `type`; `what` names where it is written, for messages
// ("`stove`", "parameter `p` of `move`").
std::optional<ir::Value> parse_typed(const ir::Domain& domain, const ir::Type& type, std::string_view text,
                                     const std::string& what, std::string& error) {
    if (type.is_bool()) {
        if (text == "true") return 1;
        if (text == "false") return 0;
        error = fmt::format("`{}` is not a value of {} (bool: `true` or `false`)", text, what);
        return std::nullopt;
    }
    if (type.is_int()) {
        ir::Value value = 0;
        const auto [end, code] = std::from_chars(text.data(), text.data() + text.size(), value);
        if (code == std::errc{} && end == text.data() + text.size() && !text.empty()) return value;
        error = fmt::format("`{}` is not a value of {} (int: a whole number)", text, what);
        return std::nullopt;
    }
    for (const ir::BaseTypeId base : type.bases)
        for (const ir::ConstId c : domain.base_types[static_cast<std::size_t>(base)].constants)
            if (domain.constants[static_cast<std::size_t>(c)].name == text) return c;
    const std::vector<std::string> names = value_names(domain, type);
    const std::string choices = names.empty() ? std::string() : fmt::format("`{}`", fmt::join(names, "`, `"));
    error = fmt::format("`{}` is not a value of {} ({}: {})", text, what, domain.type_text(type), choices);
    return std::nullopt;
}

// `name(arg, …)` as agent `role`'s task or action with constant arguments.
std::optional<ir::GroundCall> parse_call(const ir::Domain& domain, int role, std::string_view text, std::string& error) {
    const std::string call = trimmed(text);
    const auto open = call.find('(');
    const std::string name = trimmed(call.substr(0, open));
    std::vector<std::string> args;
    if (open != std::string::npos) {
        if (call.back() != ')') {
            error = fmt::format("agenda entry `{}` is not a call `NAME(ARG, …)`", call);
            return std::nullopt;
        }
        const std::string inner = trimmed(std::string_view(call).substr(open + 1, call.size() - open - 2));
        std::size_t start = 0;
        while (!inner.empty() && start <= inner.size()) {
            const auto comma = inner.find(',', start);
            args.push_back(trimmed(std::string_view(inner).substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
            if (comma == std::string::npos) break;
            start = comma + 1;
        }
    }
    const char* agent = role == ir::robot ? "robot" : "human";
    ir::GroundCall ground;
    const std::vector<ir::Param>* params = nullptr;
    for (std::size_t t = 0; t < domain.tasks.size() && !params; ++t)
        if (domain.tasks[t].name == name && domain.tasks[t].agent == role) {
            ground.target = static_cast<std::int32_t>(t);
            params = &domain.tasks[t].params;
        }
    for (std::size_t a = 0; a < domain.actions.size() && !params; ++a)
        if (domain.actions[a].name == name && domain.actions[a].agent == role) {
            ground.is_action = true;
            ground.target = static_cast<std::int32_t>(a);
            params = &domain.actions[a].params;
        }
    if (!params) {
        error = fmt::format("the {} has no task or action `{}`", agent, name);
        return std::nullopt;
    }
    if (args.size() != params->size()) {
        error = fmt::format("`{}` takes {} arguments, agenda entry `{}` gives {}", name, params->size(), call, args.size());
        return std::nullopt;
    }
    for (std::size_t k = 0; k < args.size(); ++k) {
        const ir::Param& param = (*params)[k];
        const auto value =
            parse_typed(domain, param.type, args[k], fmt::format("parameter `{}` of `{}`", param.name, name), error);
        if (!value) return std::nullopt;
        if (!param.domain.empty() && std::find(param.domain.begin(), param.domain.end(), *value) == param.domain.end()) {
            error = fmt::format("`{}` is not a value of parameter `{}` of `{}`", args[k], param.name, name);
            return std::nullopt;
        }
        ground.args.push_back(*value);
    }
    return ground;
}

}  // namespace

std::optional<ir::InstanceId> find_instance(const ir::Domain& domain, std::string_view text) {
    const std::string wanted = without_spaces(text);
    for (std::size_t i = 0; i < domain.instances.size(); ++i)
        if (domain.instances[i].text == wanted) return static_cast<ir::InstanceId>(i);
    return std::nullopt;
}

std::optional<ir::Value> parse_value(const ir::Domain& domain, ir::InstanceId instance, std::string_view text,
                                     std::string& error) {
    return parse_typed(domain, domain.instance_type(instance), text,
                       fmt::format("`{}`", domain.instances[static_cast<std::size_t>(instance)].text), error);
}

std::optional<ir::Problem> apply(const ir::Domain& domain, const ir::Problem& base, const ProblemOverrides& changes,
                                 std::string& error) {
    ir::Problem problem = base;
    auto resolve = [&](const InstanceValue& entry, const char* where) -> std::optional<std::pair<ir::InstanceId, ir::Value>> {
        const auto instance = find_instance(domain, entry.instance);
        if (!instance) {
            error = fmt::format("{}: there is no attribute instance `{}`", where, without_spaces(entry.instance));
            return std::nullopt;
        }
        const auto value = parse_value(domain, *instance, trimmed(entry.value), error);
        if (!value) {
            error = fmt::format("{}: {}", where, error);
            return std::nullopt;
        }
        return std::pair{*instance, *value};
    };
    for (const InstanceValue& entry : changes.init) {
        const auto resolved = resolve(entry, "init");
        if (!resolved) return std::nullopt;
        problem.truth.at(static_cast<std::size_t>(resolved->first)) = resolved->second;
    }
    for (const InstanceValue& entry : changes.belief) {
        const auto resolved = resolve(entry, "belief");
        if (!resolved) return std::nullopt;
        auto existing = std::find_if(problem.human_belief.begin(), problem.human_belief.end(),
                                     [&](const auto& held) { return held.first == resolved->first; });
        if (existing != problem.human_belief.end())
            existing->second = resolved->second;
        else
            problem.human_belief.push_back(*resolved);
    }
    const std::optional<std::vector<std::string>>* agendas[2] = {&changes.robot_agenda, &changes.human_agenda};
    for (int role : {ir::robot, ir::human}) {
        if (!*agendas[role]) continue;
        std::vector<ir::GroundCall> calls;
        for (const std::string& text : **agendas[role]) {
            auto call = parse_call(domain, role, text, error);
            if (!call) {
                error = fmt::format("{} agenda: {}", role == ir::robot ? "robot" : "human", error);
                return std::nullopt;
            }
            calls.push_back(std::move(*call));
        }
        problem.agenda[role] = std::move(calls);
    }
    if (changes.first) problem.first = *changes.first == AgentRole::robot ? ir::robot : ir::human;
    return problem;
}

}  // namespace hatp::overrides
