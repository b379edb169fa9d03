// Python classes for the planner's results: Policy and its nodes and steps, and sweep results.
// They wrap the C++ values as they are (no copy into Python objects until a field is read);
// words stand for the C++ enums (`solved`, `robot`, `communicate`, `NA`), as in the JSON output.
#include "convert.hpp"

#include <pybind11/stl.h>

#include <algorithm>

namespace hatp::python {

namespace {

std::string failure_text(const Failure& failure) {
    std::string text = to_string(failure.kind);
    if (!failure.step.empty()) text += " at " + failure.step;
    if (!failure.message.empty()) text += ": " + failure.message;
    return text;
}

py::object parse_json(const std::string& text) { return py::module_::import("json").attr("loads")(text); }

bool same_metrics(const std::optional<Metrics>& a, const std::optional<Metrics>& b) {
    if (a.has_value() != b.has_value()) return false;
    return !a || (a->com == b->com && a->human_wait == b->human_wait && a->length == b->length && a->delay == b->delay);
}

bool same_outcome(const SweepRow::Outcome& a, const SweepRow::Outcome& b) {
    return a.result == b.result && a.communicates == b.communicates && a.human_waits == b.human_waits &&
           a.delayed == b.delayed && a.non_rel_div == b.non_rel_div && same_metrics(a.metrics, b.metrics) &&
           a.plans == b.plans && a.cost == b.cost && a.communications == b.communications &&
           a.human_wait_steps == b.human_wait_steps && a.plans_truncated == b.plans_truncated &&
           a.failure.has_value() == b.failure.has_value() &&
           (!a.failure || (a.failure->kind == b.failure->kind && a.failure->step == b.failure->step &&
                           a.failure->message == b.failure->message));
}

bool same_row(const SweepRow& a, const SweepRow& b) {
    if (a.index != b.index || a.dimension_values != b.dimension_values || a.outcomes.size() != b.outcomes.size()) return false;
    for (std::size_t k = 0; k < a.outcomes.size(); ++k)
        if (!same_outcome(a.outcomes[k], b.outcomes[k])) return false;
    return true;
}

RenderOptions render_options(bool stats) {
    RenderOptions options;
    options.stats = stats;
    return options;
}

// Pickling (sweep shards travel between processes): plain tuples of the fields.
py::object metrics_state(const std::optional<Metrics>& m) {
    if (!m) return py::none();
    return py::make_tuple(m->com, m->human_wait, m->length, m->delay);
}
std::optional<Metrics> metrics_from(const py::handle& state) {
    if (state.is_none()) return std::nullopt;
    auto t = state.cast<py::tuple>();
    return Metrics{t[0].cast<double>(), t[1].cast<double>(), t[2].cast<double>(), t[3].cast<double>()};
}
py::tuple outcome_state(const SweepRow::Outcome& o) {
    py::object failure = py::none();
    if (o.failure) failure = py::make_tuple(static_cast<int>(o.failure->kind), o.failure->step, o.failure->message);
    return py::make_tuple(o.result, o.communicates, o.human_waits, o.delayed, o.non_rel_div, metrics_state(o.metrics), o.plans,
                          o.cost, o.communications, o.human_wait_steps, failure, o.plans_truncated);
}
SweepRow::Outcome outcome_from(const py::tuple& t) {
    SweepRow::Outcome o;
    o.result = t[0].cast<std::string>();
    o.communicates = t[1].cast<bool>();
    o.human_waits = t[2].cast<bool>();
    o.delayed = t[3].cast<bool>();
    o.non_rel_div = t[4].cast<bool>();
    o.metrics = metrics_from(t[5]);
    o.plans = t[6].cast<std::vector<std::string>>();
    o.cost = t[7].cast<double>();
    o.communications = t[8].cast<std::uint64_t>();
    o.human_wait_steps = t[9].cast<std::uint64_t>();
    if (!t[10].is_none()) {
        const auto f = t[10].cast<py::tuple>();
        o.failure = Failure{static_cast<FailureKind>(f[0].cast<int>()), f[1].cast<std::string>(), f[2].cast<std::string>()};
    }
    o.plans_truncated = t[11].cast<bool>();
    return o;
}
py::tuple row_state(const SweepRow& row) {
    py::list outcomes;
    for (const auto& o : row.outcomes) outcomes.append(outcome_state(o));
    return py::make_tuple(row.index, row.dimension_values, outcomes);
}
SweepRow row_from(const py::tuple& t) {
    SweepRow row;
    row.index = t[0].cast<std::uint64_t>();
    row.dimension_values = t[1].cast<std::vector<std::string>>();
    for (const py::handle o : t[2]) row.outcomes.push_back(outcome_from(o.cast<py::tuple>()));
    return row;
}

const SweepRow::Outcome& outcome_of(const SweepResult& result, const SweepRow& row, const std::string& model) {
    const BeliefModel wanted = belief_model(model);
    for (std::size_t m = 0; m < result.models.size() && m < row.outcomes.size(); ++m)
        if (result.models[m] == wanted) return row.outcomes[m];
    throw py::key_error("this sweep was not run with beliefs='" + model + "'");
}

}  // namespace

void bind_policy(py::module_& m) {
    py::class_<InstanceValue>(m, "InstanceValue", "An attribute instance and a value, as the domain writes them.")
        .def_readonly("instance", &InstanceValue::instance, "The instance, e.g. 'balls(box1)'.")
        .def_readonly("value", &InstanceValue::value, "The value, e.g. '2', 'true', 'kitchen'.")
        .def("__repr__", [](const InstanceValue& v) { return "<InstanceValue " + v.instance + " = " + v.value + ">"; });

    py::class_<Divergence>(m, "Divergence", "A false belief of the human: what it believes versus the truth.")
        .def_readonly("instance", &Divergence::instance, "The attribute instance.")
        .def_readonly("believed", &Divergence::believed, "The value the human believes.")
        .def_readonly("truth", &Divergence::truth, "The true value.")
        .def("__repr__", [](const Divergence& d) {
            return "<Divergence " + d.instance + ": believed " + d.believed + ", truth " + d.truth + ">";
        });

    py::class_<Metrics>(m, "Metrics",
                        "The 2023 rules' branch metrics: communications, human WAITs, length (steps that are not "
                        "communications) and DELAYs; means over a human choice's children.")
        .def_readonly("com", &Metrics::com, "Communications along the branch(es).")
        .def_readonly("human_wait", &Metrics::human_wait, "Human WAITs along the branch(es).")
        .def_readonly("length", &Metrics::length, "Steps that are not communications.")
        .def_readonly("delay", &Metrics::delay, "DELAYs along the branch(es).")
        .def("__repr__", [](const Metrics& x) {
            return py::str("<Metrics com={} human_wait={} length={} delay={}>").format(x.com, x.human_wait, x.length, x.delay);
        });

    py::class_<Failure>(m, "Failure", "Why a branch or a plan fails.")
        .def_property_readonly("kind", [](const Failure& f) { return to_string(f.kind); },
                               "'NA', 'IDL', 'UNRESOLVED', 'LOOP', 'ERROR' or 'LIMIT'.")
        .def_readonly("step", &Failure::step, "The failing step or task, e.g. 'H:pour_pasta()' (may be empty).")
        .def_readonly("message", &Failure::message, "For ERROR and LIMIT: what happened.")
        .def("__str__", &failure_text)
        .def("__repr__", [](const Failure& f) { return "<Failure " + failure_text(f) + ">"; });

    py::class_<Step>(m, "Step", "One step of a policy: an action, WAIT, IDLE, DELAY or a communication.")
        .def_property_readonly("agent", [](const Step& s) { return agent_word(s.agent); }, "'robot' or 'human'.")
        .def_property_readonly("kind", [](const Step& s) { return step_kind_word(s.kind); },
                               "'action', 'wait', 'idle', 'communicate' or 'delay'.")
        .def_readonly("name", &Step::name, "The action's name; empty for WAIT, IDLE, DELAY and communications.")
        .def_readonly("args", &Step::args, "The action's arguments as written.")
        .def_readonly("cost", &Step::cost, "The step's cost.")
        .def_readonly("payload", &Step::payload, "A communication: what the robot tells (list of InstanceValue).")
        .def_readonly("divergences", &Step::divergences, "The human's false beliefs after this step.")
        .def_property_readonly("text", &Step::text, "'R:move(kitchen)', 'H:WAIT', 'R:COM(stove=off)' …")
        .def("__str__", &Step::text)
        .def("__repr__", [](const Step& s) { return "<Step " + s.text() + ">"; });

    py::class_<PolicyNode>(m, "PolicyNode",
                           "A run of consecutive steps of a policy, ending in a leaf (success or failure) or in a "
                           "choice between children.")
        .def_readonly("steps", &PolicyNode::steps, "The steps (list of Step).")
        .def_property_readonly("choice", [](const PolicyNode& n) { return choice_word(n.choice); },
                               "'none' (a leaf), 'robot' or 'human': who chooses between the children.")
        .def_readonly("children", &PolicyNode::children, "Indices into Policy.nodes.")
        .def_readonly("methods", &PolicyNode::methods,
                      "An alternative of a choice: the methods that produced its first step, outermost first, as 'task.method'.")
        .def_readonly("selected_child", &PolicyNode::selected_child, "At a robot choice: the position in `children` of the alternative the robot takes (the node is nodes[children[selected_child]]), else None.")
        .def_readonly("failure", &PolicyNode::failure, "A failing leaf's Failure, else None.")
        .def_readonly("solved", &PolicyNode::solved, "Whether the policy from this node on is solved.")
        .def_readonly("value", &PolicyNode::value, "The cost of this node's steps plus the value of what follows.")
        .def_readonly("metrics", &PolicyNode::metrics, "2023 rules only: the Metrics through this node.")
        .def_readonly("weight", &PolicyNode::weight, "As an alternative of a human choice: the product of the weights of the methods that produced it (the choice is worth the weighted mean); 1 elsewhere.")
        .def("__repr__", [](const PolicyNode& n) {
            return py::str("<PolicyNode {} steps, choice {}, {} children>").format(n.steps.size(), choice_word(n.choice), n.children.size());
        });

    py::class_<PlanStats>(m, "PlanStats", "What the search did.")
        .def_readonly("nodes", &PlanStats::nodes, "Search nodes expanded.")
        .def_readonly("states", &PlanStats::states, "Distinct states interned.")
        .def_readonly("millis", &PlanStats::millis, "Planning time in milliseconds.")
        .def("__repr__", [](const PlanStats& s) { return py::str("<PlanStats nodes={} states={} millis={}>").format(s.nodes, s.states, s.millis); });

    py::class_<Policy>(m, "Policy",
                       "The robot's policy for one problem, as Domain.plan returns it. In Jupyter it draws itself "
                       "(needs Graphviz's `dot`).")
        .def_property_readonly("status", [](const Policy& p) { return status_word(p.status); }, "'solved', 'unsolved' or 'limit'.")
        .def_property_readonly("solved", [](const Policy& p) { return p.status == PlanStatus::solved; }, "status == 'solved'.")
        .def_readonly("failure", &Policy::failure, "The first failure met when not solved, else None.")
        .def_readonly("cost", &Policy::cost, "The root's value (expected cost).")
        .def_readonly("stats", &Policy::stats, "PlanStats of the search.")
        .def_readonly("nodes", &Policy::nodes, "Every node (list of PolicyNode); children refer to it by index.")
        .def_readonly("root", &Policy::root, "The index of the root node in nodes.")
        .def_readonly("initial_divergences", &Policy::initial_divergences,
                      "The human's false beliefs before the first step (list of Divergence).")
        .def_readonly("metrics", &Policy::metrics, "2023 rules: the root's Metrics; None under 2022.")
        .def_readonly("communicates", &Policy::communicates, "2023 rules: some branch has a communication.")
        .def_readonly("human_waits", &Policy::human_waits, "2023 rules: some branch has a human WAIT.")
        .def_readonly("delayed", &Policy::delayed, "2023 rules: some branch has a DELAY.")
        .def_readonly("non_rel_div", &Policy::non_rel_div, "2023 rules: some solved leaf ends with a divergence.")
        .def("plans", [](const Policy& p) { return p.plans(); },
             "One string per branch ('R:move(kitchen) H:grab_pasta() …'): at a solved robot choice only the "
             "selected child's branches, every branch elsewhere (at most Policy.max_plans).")
        .def("plans_truncated", [](const Policy& p) {
            bool truncated = false;
            p.plans(&truncated);
            return truncated;
        }, "Whether plans() was capped (some branches left out).")
        .def("to_json", [](const Policy& p, bool stats) { return render_policy(p, PolicyFormat::json, render_options(stats)); },
             py::arg("stats") = true, "The JSON text `hatp plan --format json` prints (stats=False: as with --no-stats).")
        .def("to_dict", [](const Policy& p, bool stats) { return parse_json(render_policy(p, PolicyFormat::json, render_options(stats))); },
             py::arg("stats") = true, "The structure `hatp plan --format json` prints, as dicts and lists.")
        .def("to_dot", [](const Policy& p, bool selected_only, const std::string& domain, const std::string& problem,
                          const std::string& rules) {
            RenderOptions options;
            options.selected_only = selected_only;
            options.domain = domain;
            options.problem = problem;
            options.rules = rules;
            return render_policy(p, PolicyFormat::dot, options);
        }, py::arg("selected_only") = false, py::arg("domain") = "", py::arg("problem") = "", py::arg("rules") = "",
             "The Graphviz DOT text of the policy (selected_only: the robot's policy alone; domain, problem and rules "
             "name it in the title, as `hatp plan` does: rules like 'observed beliefs, 2022 rules').")
        .def("to_tree", [](const Policy& p, bool stats) { return render_policy(p, PolicyFormat::tree, render_options(stats)); },
             py::arg("stats") = true, "The indented tree `hatp plan` prints.")
        .def("__str__", [](const Policy& p) { return render_policy(p, PolicyFormat::tree); })
        .def("__repr__", [](const Policy& p) {
            return py::str("<Policy {} cost={} nodes={}>").format(status_word(p.status), p.cost, p.nodes.size());
        });

    py::class_<SweepRow::Outcome>(m, "SweepOutcome", "One sweep problem's result in one belief model.")
        .def_readonly("result", &SweepRow::Outcome::result, "'S' (solved) or the failure kind ('NA', 'IDL', …).")
        .def_readonly("communicates", &SweepRow::Outcome::communicates, "Some printed branch has a communication.")
        .def_readonly("human_waits", &SweepRow::Outcome::human_waits, "Some printed branch has a human WAIT.")
        .def_readonly("delayed", &SweepRow::Outcome::delayed, "2023 rules: some branch has a DELAY.")
        .def_readonly("non_rel_div", &SweepRow::Outcome::non_rel_div, "2023 rules: a solved leaf ends with a divergence.")
        .def_readonly("metrics", &SweepRow::Outcome::metrics, "2023 rules: the root's Metrics.")
        .def_readonly("plans", &SweepRow::Outcome::plans, "The plans, as Policy.plans() gives them.")
        .def_readonly("cost", &SweepRow::Outcome::cost, "The policy's cost (the root's value).")
        .def_readonly("communications", &SweepRow::Outcome::communications,
                      "The communications in the printed policy (each shared node once).")
        .def_readonly("human_wait_steps", &SweepRow::Outcome::human_wait_steps,
                      "The human WAIT steps in the printed policy (each shared node once).")
        .def_readonly("failure", &SweepRow::Outcome::failure, "Not solved: the Failure met first, else None.")
        .def_readonly("plans_truncated", &SweepRow::Outcome::plans_truncated, "plans was capped (some branches left out).")
        .def("__eq__", [](const SweepRow::Outcome& a, const SweepRow::Outcome& b) { return same_outcome(a, b); })
        .def("__repr__", [](const SweepRow::Outcome& o) { return "<SweepOutcome " + o.result + ">"; })
        .def(py::pickle([](const SweepRow::Outcome& o) { return outcome_state(o); },
                        [](const py::tuple& t) { return outcome_from(t); }));

    py::class_<SweepRow>(m, "SweepRow", "One problem of a sweep: its number, dimension values and outcomes.")
        .def_readonly("index", &SweepRow::index, "The problem's number n in the sweep.")
        .def_readonly("values", &SweepRow::dimension_values, "The value of each dimension, in SweepResult.dimensions order.")
        .def_readonly("outcomes", &SweepRow::outcomes, "One SweepOutcome per belief model, in SweepResult.models order.")
        .def("__eq__", [](const SweepRow& a, const SweepRow& b) { return same_row(a, b); })
        .def("__repr__", [](const SweepRow& r) { return py::str("<SweepRow n={}>").format(r.index); })
        .def(py::pickle([](const SweepRow& r) { return row_state(r); }, [](const py::tuple& t) { return row_from(t); }));

    py::class_<SweepResult>(m, "SweepResult",
                            "Every problem of a sweep, planned (Domain.sweep). Iterating gives the SweepRows; "
                            "to_pandas() gives a DataFrame.")
        .def_readonly("name", &SweepResult::name, "The sweep's name.")
        .def_readonly("dimensions", &SweepResult::dimension_headers, "The dimension headers: 'at(robot)', 'belief human stove', 'first' …")
        .def_property_readonly("models", [](const SweepResult& r) {
            std::vector<std::string> words;
            for (BeliefModel model : r.models) words.emplace_back(to_string(model));
            return words;
        }, "The belief models run, in outcome order.")
        .def_readonly("rows", &SweepResult::rows, "The SweepRows, by problem number.")
        .def_readonly("millis", &SweepResult::millis, "Wall-clock time of the sweep in milliseconds.")
        .def_readonly("problems", &SweepResult::problems, "The problems planned (a shard's: only its own).")
        .def("outcome", [](const SweepResult& r, const SweepRow& row, const std::string& model) { return outcome_of(r, row, model); },
             py::arg("row"), py::arg("beliefs"), "The outcome of `row` in belief model `beliefs`.")
        .def("__len__", [](const SweepResult& r) { return r.rows.size(); })
        .def("__getitem__", [](const SweepResult& r, std::int64_t k) {
            const auto n = static_cast<std::int64_t>(r.rows.size());
            if (k < 0) k += n;
            if (k < 0 || k >= n) throw py::index_error("sweep row index out of range");
            return r.rows[static_cast<std::size_t>(k)];
        })
        .def("__iter__", [](const SweepResult& r) { return py::make_iterator(r.rows.begin(), r.rows.end()); }, py::keep_alive<0, 1>())
        .def("__eq__", [](const SweepResult& a, const SweepResult& b) {
            if (a.name != b.name || a.dimension_headers != b.dimension_headers || a.models != b.models ||
                a.problems != b.problems || a.rows.size() != b.rows.size())
                return false;
            for (std::size_t k = 0; k < a.rows.size(); ++k)
                if (!same_row(a.rows[k], b.rows[k])) return false;
            return true;
        }, "Same sweep, models and rows (the timing is not compared).")
        .def("to_table", [](const SweepResult& r) { return render_sweep(r, SweepFormat::table); }, "The Table-1 figures, as `hatp sweep` prints them.")
        .def("to_tsv", [](const SweepResult& r) { return render_sweep(r, SweepFormat::tsv); }, "One line per problem, as `hatp sweep --format tsv`.")
        .def("to_json", [](const SweepResult& r) { return render_sweep(r, SweepFormat::json); }, "The JSON text of `hatp sweep --format json`.")
        .def("to_dict", [](const SweepResult& r) { return parse_json(render_sweep(r, SweepFormat::json)); },
             "The structure of `hatp sweep --format json`, as dicts and lists.")
        .def("__repr__", [](const SweepResult& r) { return py::str("<SweepResult {}: {} problems>").format(r.name, r.rows.size()); })
        .def(py::pickle(
            [](const SweepResult& r) {
                py::list rows;
                for (const auto& row : r.rows) rows.append(row_state(row));
                std::vector<int> models;
                for (BeliefModel model : r.models) models.push_back(static_cast<int>(model));
                return py::make_tuple(r.name, r.dimension_headers, models, rows, r.millis, r.problems);
            },
            [](const py::tuple& t) {
                SweepResult r;
                r.name = t[0].cast<std::string>();
                r.dimension_headers = t[1].cast<std::vector<std::string>>();
                for (int model : t[2].cast<std::vector<int>>()) r.models.push_back(static_cast<BeliefModel>(model));
                for (const py::handle row : t[3]) r.rows.push_back(row_from(row.cast<py::tuple>()));
                r.millis = t[4].cast<double>();
                r.problems = t[5].cast<std::uint64_t>();
                return r;
            }));

    m.def("_merge_sweep_shards", [](const std::vector<SweepResult>& shards) {
        if (shards.empty()) throw py::value_error("no shards to merge");
        SweepResult merged;
        merged.name = shards[0].name;
        merged.dimension_headers = shards[0].dimension_headers;
        merged.models = shards[0].models;
        for (const SweepResult& shard : shards) {
            if (shard.name != merged.name || shard.models != merged.models)
                throw py::value_error("the shards come from different sweeps or belief models");
            merged.rows.insert(merged.rows.end(), shard.rows.begin(), shard.rows.end());
            merged.problems += shard.problems;
            merged.millis = std::max(merged.millis, shard.millis);
        }
        std::sort(merged.rows.begin(), merged.rows.end(), [](const SweepRow& a, const SweepRow& b) { return a.index < b.index; });
        for (std::size_t k = 1; k < merged.rows.size(); ++k)
            if (merged.rows[k].index == merged.rows[k - 1].index) throw py::value_error("the shards overlap");
        return merged;
    }, py::arg("shards"), "The rows of sweep shards in problem order, as one SweepResult (the slowest shard's time).");
}

}  // namespace hatp::python
