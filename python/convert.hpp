// Shared by the Python bindings (python/*.cpp): Python arguments turned into the C++ API's
// options and back. Option words are the CLI's (`observed`, `omniscient`, `2022`, `2023`), and
// every bad argument raises ValueError/TypeError with a message naming it.
#pragma once

#include <hatp/hatp.hpp>

#include <pybind11/pybind11.h>

#include <memory>
#include <string>
#include <vector>

namespace hatp::python {

namespace py = pybind11;

// A loaded domain as Python holds it: the C++ domain (shared with steppers), where it came from,
// and its warnings.
struct DomainHandle {
    std::shared_ptr<Domain> domain;
    std::string path;       // the file it was loaded from; empty for hatp.loads
    std::string file_name;  // as diagnostics name it: the path, or '<string>'
    py::list warnings;      // hatp.Diagnostic objects
};

// The words the API prints for its enums.
const char* agent_word(AgentRole agent);
const char* step_kind_word(StepKind kind);
const char* choice_word(ChoiceKind kind);
const char* status_word(PlanStatus status);

BeliefModel belief_model(const std::string& word);  // observed | omniscient
// `both` (omniscient then observed, as `hatp sweep`), `observed`, `omniscient`, or a list of them.
std::vector<BeliefModel> belief_models(const py::handle& value);
Semantics semantics(const py::handle& value);          // "2022" | "2023" (or the ints)
AgentRole agent_role(const std::string& word);          // robot | human

// A Python value as the domain writes it: True → `true`, 3 → `3`, "kitchen" → `kitchen`.
std::string value_text(const py::handle& value);

// The overrides of a problem from the keyword arguments `init`, `belief` (dicts instance →
// value), `agenda` (dict agent → list of calls) and `first` (agent word); None leaves a part as
// the problem has it.
ProblemOverrides problem_overrides(const py::object& init, const py::object& belief, const py::object& agenda,
                                   const py::object& first);

// The plan options shared by Domain.plan and Domain.stepper.
PlanOptions plan_options(const std::string& beliefs, const py::handle& semantics_value, bool delay,
                         std::uint64_t max_nodes, double timeout, bool communicate, ProblemOverrides overrides);

void bind_policy(py::module_& m);
void bind_domain(py::module_& m);
void bind_stepper(py::module_& m);

}  // namespace hatp::python
