// The stepper from Python (Domain.stepper): the engine of `hatp repl`, for a robot that
// supervises execution — it feeds in the steps it observes and asks what to do next. A
// stepper's own calls are serialised by a mutex taken after the GIL is released (a call may
// replan, and a Python host function then needs the GIL).
#include "convert.hpp"

#include <pybind11/stl.h>

#include <mutex>
#include <stdexcept>

namespace hatp::python {

namespace {

struct StepperFailure : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct StepperHandle {
    std::unique_ptr<Stepper> stepper;
    std::mutex mutex;
};

// Runs `work(stepper)` without the GIL, one call at a time per stepper.
template <typename Work>
auto locked(StepperHandle& handle, Work&& work) {
    py::gil_scoped_release release;
    std::lock_guard lock(handle.mutex);
    return work(*handle.stepper);
}

void check(const StepperStatus& status) {
    if (!status.ok()) throw StepperFailure(status.message);
}

py::dict listing(const std::vector<InstanceValue>& values) {
    py::dict out;
    for (const InstanceValue& v : values) out[py::str(v.instance)] = v.value;
    return out;
}

// `H:grab_pasta()` or `grab_pasta()` (the actor implied) against an alternative's steps.
bool names_alternative(const StepperAlternative& alternative, const std::string& text) {
    for (const Step& step : alternative.steps) {
        const std::string full = step.text();
        const auto colon = full.find(':');
        if (full == text || (colon != std::string::npos && full.substr(colon + 1) == text)) return true;
    }
    return false;
}

}  // namespace

void bind_stepper(py::module_& m) {
    py::register_exception<StepperFailure>(m, "StepperError", PyExc_ValueError);
    m.attr("StepperError").attr("__doc__") = "A stepper could not do what was asked (the message says why).";

    py::class_<StepperAlternative>(m, "StepperAlternative", "One alternative of the next turn.")
        .def_readonly("steps", &StepperAlternative::steps, "Its steps: one, or a communication and the robot's action.")
        .def_readonly("methods", &StepperAlternative::methods, "The methods that produced it, outermost first, as 'task.method'.")
        .def_readonly("ends_in_success", &StepperAlternative::ends_in_success, "The branch ends right after it, solved.")
        .def_readonly("failure", &StepperAlternative::failure, "The branch ends right after it in this Failure, else None.")
        .def_readonly("solved", &StepperAlternative::solved, "The policy through this alternative is solved.")
        .def_readonly("value", &StepperAlternative::value, "Its cost (expected over later human choices).")
        .def_readonly("weight", &StepperAlternative::weight, "At a human turn: its weight (the product of its methods' weights); 1 at a robot turn.")
        .def_property_readonly("text", [](const StepperAlternative& a) {
            std::string text;
            for (const Step& s : a.steps) text += (text.empty() ? "" : " ") + s.text();
            return text;
        }, "Its steps' texts, space-separated.")
        .def("__repr__", [](const StepperAlternative& a) {
            std::string text;
            for (const Step& s : a.steps) text += (text.empty() ? "" : " ") + s.text();
            return "<StepperAlternative " + text + ">";
        });

    py::class_<StepperOptions>(m, "StepperOptions", "The next turn: who acts, the alternatives, the policy's pick.")
        .def_property_readonly("actor", [](const StepperOptions& o) -> py::object {
            return o.actor ? py::object(py::str(agent_word(*o.actor))) : py::object(py::none());
        }, "'robot' or 'human'; None at the end of a branch.")
        .def_readonly("communication", &StepperOptions::communication, "Human turn: what the robot tells first (a Step), else None.")
        .def_readonly("alternatives", &StepperOptions::alternatives, "The alternatives (list of StepperAlternative), 0-based.")
        .def_readonly("chosen", &StepperOptions::chosen, "Robot turn: the index of the policy's pick, else None.")
        .def_readonly("failure", &StepperOptions::failure, "The turn or branch ends in this Failure, else None.")
        .def_readonly("at_end", &StepperOptions::at_end, "The branch has ended.")
        .def_readonly("error", &StepperOptions::error, "A limit stopped the search: no alternatives are known.")
        .def_readonly("solved", &StepperOptions::solved, "The policy from here is solved.")
        .def_readonly("value", &StepperOptions::value, "The policy's value from here.")
        .def_readonly("first_failure", &StepperOptions::first_failure, "The policy's first failure from here, else None.")
        .def("__repr__", [](const StepperOptions& o) {
            return py::str("<StepperOptions actor={} alternatives={}>").format(o.actor ? agent_word(*o.actor) : "none", o.alternatives.size());
        });

    py::class_<StepperExplanation>(m, "StepperExplanation", "Why the last communication on the path was needed.")
        .def_readonly("communication", &StepperExplanation::communication, "The communication (a Step).")
        .def_readonly("step_number", &StepperExplanation::step_number, "Its 1-based position on the path.")
        .def_readonly("fixed", &StepperExplanation::fixed, "The false beliefs it corrected (list of Divergence).")
        .def_readonly("replanned_from", &StepperExplanation::replanned_from, "The step number replanned from without it.")
        .def_readonly("without", &StepperExplanation::without, "The Policy from there when the robot may not communicate.");

    py::class_<StepperHandle>(m, "Stepper",
                              "A position in a problem's joint tree (the engine of `hatp repl`): offers the next turn's "
                              "alternatives and the policy's pick, moves along them, goes back, follows the policy, "
                              "changes the truth or the belief (what-if) and explains communications. Failures raise "
                              "StepperError. Values are written as in the domain ('kitchen', 'true', '3').")
        .def_property_readonly("problem", [](StepperHandle& h) { return h.stepper->problem(); }, "The problem's name.")
        .def_property_readonly("step_number", [](StepperHandle& h) { return locked(h, [](Stepper& s) { return s.step_number(); }); },
                               "Steps taken from the start.")
        .def_property_readonly("next_actor", [](StepperHandle& h) -> py::object {
            const auto actor = locked(h, [](Stepper& s) { return s.next_actor(); });
            return actor ? py::object(py::str(agent_word(*actor))) : py::object(py::none());
        }, "'robot' or 'human'; None at the end of a branch.")
        .def_property_readonly("at_end", [](StepperHandle& h) { return locked(h, [](Stepper& s) { return s.at_end(); }); },
                               "The branch has ended (success or failure).")
        .def_property_readonly("end_failure", [](StepperHandle& h) { return locked(h, [](Stepper& s) { return s.end_failure(); }); },
                               "At the end of a failing branch: its Failure, else None.")
        .def_property_readonly("last_steps", [](StepperHandle& h) {
            return locked(h, [](Stepper& s) { return s.last_steps(); });
        }, "The steps that led to this position (none after a set).")
        .def("options", [](StepperHandle& h) { return locked(h, [](Stepper& s) { return s.options(); }); },
             "The next turn (StepperOptions): its alternatives, the policy's pick at a robot turn.")
        .def("default_alternative", [](StepperHandle& h) { return locked(h, [](Stepper& s) { return s.default_alternative(); }); },
             "The alternative run() takes here: the policy's pick at a robot turn, the first at a human turn; None at the end.")
        .def("suggestion", [](StepperHandle& h) {
            return locked(h, [](Stepper& s) {
                std::vector<Step> steps;
                StepperOptions options = s.options();
                if (options.actor == AgentRole::human && options.communication) steps.push_back(*options.communication);
                if (options.actor == AgentRole::robot) {
                    const auto pick = options.chosen ? options.chosen : s.default_alternative();
                    if (pick && *pick < options.alternatives.size()) steps = options.alternatives[*pick].steps;
                }
                return steps;
            });
        }, "What the robot should do now (list of Step): at a robot turn the policy's pick, at a human turn the "
           "communication to make before the human acts (or nothing), nothing at the end.")
        .def("step", [](StepperHandle& h, const py::object& alternative) {
            std::optional<std::size_t> index;
            std::optional<std::string> text;
            if (alternative.is_none()) {
            } else if (py::isinstance<py::str>(alternative)) {
                text = alternative.cast<std::string>();
            } else {
                const auto k = alternative.cast<std::int64_t>();
                if (k < 0) throw py::index_error("alternatives are numbered from 0");
                index = static_cast<std::size_t>(k);
            }
            return locked(h, [&](Stepper& s) {
                if (!index && !text) {
                    index = s.default_alternative();
                    if (!index) throw StepperFailure("the branch has ended here: nothing to step");
                }
                if (text) {
                    const StepperOptions options = s.options();
                    for (std::size_t k = 0; k < options.alternatives.size() && !index; ++k)
                        if (names_alternative(options.alternatives[k], *text)) index = k;
                    if (!index) {
                        std::string offered;
                        for (const auto& a : options.alternatives)
                            for (const Step& step : a.steps) offered += (offered.empty() ? "" : ", ") + step.text();
                        throw StepperFailure("no alternative of this turn is `" + *text + "`" +
                                             (offered.empty() ? std::string() : " (offered: " + offered + ")"));
                    }
                }
                check(s.step(*index));
                return s.last_steps();
            });
        }, py::arg("alternative") = py::none(),
           "Takes an alternative: its 0-based index, or the text of a step it has ('H:grab_pasta()' or "
           "'grab_pasta()': the action a robot saw the human do), or by default the policy's pick (the first at a "
           "human turn). Returns the steps taken.")
        .def("back", [](StepperHandle& h) { locked(h, [](Stepper& s) { check(s.back()); return 0; }); }, "Undoes the last step or set.")
        .def("run", [](StepperHandle& h) {
            return locked(h, [](Stepper& s) {
                std::vector<Step> taken;
                check(s.run(taken));
                return taken;
            });
        }, "Follows the default alternatives to the end of the branch; returns the steps taken.")
        .def("state", [](StepperHandle& h) { return listing(locked(h, [](Stepper& s) { return s.state(); })); },
             "The truth: dict of every attribute instance → value.")
        .def("belief", [](StepperHandle& h) { return listing(locked(h, [](Stepper& s) { return s.belief(); })); },
             "The human's belief: dict of every attribute instance → value.")
        .def("diff", [](StepperHandle& h) { return locked(h, [](Stepper& s) { return s.divergences(); }); },
             "The human's false beliefs (list of Divergence).")
        .def("agenda", [](StepperHandle& h) {
            const StepperAgendas agendas = locked(h, [](Stepper& s) { return s.agendas(); });
            py::dict out;
            out["robot"] = agendas.robot;
            out["human"] = agendas.human;
            return out;
        }, "What each agent still has to do: {'robot': [...], 'human': [...]}.")
        .def("policy", [](StepperHandle& h) { return locked(h, [](Stepper& s) { return s.policy(); }); },
             "The Policy from the current position.")
        .def("why", [](StepperHandle& h) {
            return locked(h, [](Stepper& s) {
                StepperExplanation explanation = s.why();
                check(explanation.status);
                return explanation;
            });
        }, "Why the last communication was needed: replans from before it without communication (StepperExplanation).")
        .def("set", [](StepperHandle& h, const std::string& instance, const py::object& value, bool belief) {
            const std::string text = value_text(value);
            locked(h, [&](Stepper& s) { check(s.set(instance, text, belief)); return 0; });
        }, py::arg("instance"), py::arg("value"), py::arg("belief") = false,
           "What-if: sets an attribute instance in the truth (or, belief=True, in the human's belief) as a new "
           "position; back() undoes it.")
        .def("instances", [](StepperHandle& h) { return h.stepper->instances(); }, "Every attribute instance's text.")
        .def("values", [](StepperHandle& h, const std::string& instance) { return h.stepper->values(instance); },
             py::arg("instance"), "The values an instance can take (empty for int).")
        .def("__repr__", [](StepperHandle& h) {
            const auto number = locked(h, [](Stepper& s) { return s.step_number(); });
            return "<hatp.Stepper " + h.stepper->problem() + " at step " + std::to_string(number) + ">";
        });

    auto domain_class = py::reinterpret_borrow<py::class_<DomainHandle>>(m.attr("Domain"));
    domain_class.def("stepper", [](const DomainHandle& d, const std::string& problem, const std::string& beliefs,
                                   const py::object& semantics_value, bool delay, std::uint64_t max_nodes, double timeout,
                                   py::object init, py::object belief, py::object agenda, py::object first) {
        if (!d.domain->has_problem(problem)) throw py::key_error("domain `" + d.domain->name() + "` has no problem `" + problem + "`");
        PlanOptions options = plan_options(beliefs, semantics_value, delay, max_nodes, timeout, true,
                                           problem_overrides(init, belief, agenda, first));
        auto handle = std::make_unique<StepperHandle>();
        std::string error;
        {
            py::gil_scoped_release release;
            handle->stepper = Stepper::create(d.domain, problem, options, error);
        }
        if (!handle->stepper) throw py::value_error(error);
        return handle;
    }, py::arg("problem"), py::kw_only(), py::arg("beliefs") = "observed", py::arg("semantics") = "2022",
       py::arg("delay") = false, py::arg("max_nodes") = 0, py::arg("timeout") = 0.0, py::arg("init") = py::none(),
       py::arg("belief") = py::none(), py::arg("agenda") = py::none(), py::arg("first") = py::none(),
       "A Stepper at the start of a problem (options and overrides as for plan(); the limits apply to each "
       "search the stepper makes).");
}

}  // namespace hatp::python
