// Loading and planning from Python: hatp._load_file/_load_string (the package's load/loads wrap
// them to raise CheckError), Domain.plan and Domain.sweep with the GIL released, and Python
// host functions for `extern function`s, which take the GIL only while they run.
#include "convert.hpp"

#include <pybind11/stl.h>

#include <stdexcept>

namespace hatp::python {

namespace {

// A diagnostic with its positions as lines and columns (1-based; columns in bytes).
struct DiagnosticView {
    Diagnostic diagnostic;
    std::string file;
    LineColumn begin, end;
    std::vector<std::optional<LineColumn>> note_positions;
};

// What loading gave: the domain (or none) and every diagnostic, renderable like `hatp check`.
struct LoadReport {
    std::optional<DomainHandle> domain;
    std::vector<DiagnosticView> diagnostics;
    std::optional<std::string> io_error;
    std::string file_name;
    std::string text;
};

LoadReport report_of(LoadResult loaded, const std::string& path, const std::string& file_name) {
    LoadReport report;
    report.file_name = file_name;
    if (loaded.unreadable) report.io_error = loaded.io_error;
    for (const Diagnostic& d : loaded.diagnostics) {
        DiagnosticView view{d, file_name, line_column(loaded.text, d.span.begin), line_column(loaded.text, d.span.end), {}};
        for (const Note& note : d.notes)
            view.note_positions.push_back(note.span ? std::optional(line_column(loaded.text, note.span->begin)) : std::nullopt);
        report.diagnostics.push_back(std::move(view));
    }
    if (loaded.domain) {
        DomainHandle handle;
        handle.domain = loaded.domain;
        handle.path = path;
        handle.file_name = file_name;
        for (const DiagnosticView& view : report.diagnostics)
            if (view.diagnostic.severity == Severity::warning) handle.warnings.append(py::cast(view));
        report.domain = std::move(handle);
    }
    report.text = std::move(loaded.text);
    return report;
}

const char* severity_word(Severity severity) {
    switch (severity) {
    case Severity::error: return "error";
    case Severity::warning: return "warning";
    case Severity::note: return "note";
    }
    return "error";
}

// Pickling (a CheckError raised on a Dask worker travels to the client): the fields Python
// sees; the byte spans are not among them and come back empty.
py::tuple diagnostic_state(const DiagnosticView& v) {
    py::list notes;
    for (std::size_t k = 0; k < v.diagnostic.notes.size(); ++k) {
        const auto& at = v.note_positions[k];
        notes.append(py::make_tuple(v.diagnostic.notes[k].message, at ? py::cast(at->line) : py::none(),
                                    at ? py::cast(at->column) : py::none()));
    }
    return py::make_tuple(static_cast<int>(v.diagnostic.severity), v.diagnostic.code, v.diagnostic.message, v.file,
                          py::make_tuple(v.begin.line, v.begin.column, v.end.line, v.end.column), notes,
                          v.diagnostic.at_end_of_input);
}

DiagnosticView diagnostic_from(const py::tuple& t) {
    DiagnosticView v;
    v.diagnostic.severity = static_cast<Severity>(t[0].cast<int>());
    v.diagnostic.code = t[1].cast<std::string>();
    v.diagnostic.message = t[2].cast<std::string>();
    v.file = t[3].cast<std::string>();
    const auto at = t[4].cast<py::tuple>();
    v.begin = {at[0].cast<std::uint32_t>(), at[1].cast<std::uint32_t>()};
    v.end = {at[2].cast<std::uint32_t>(), at[3].cast<std::uint32_t>()};
    for (const py::handle note : t[5]) {
        const auto n = note.cast<py::tuple>();
        v.diagnostic.notes.push_back({n[0].cast<std::string>(), std::nullopt});
        v.note_positions.push_back(n[1].is_none() ? std::nullopt
                                                  : std::optional(LineColumn{n[1].cast<std::uint32_t>(), n[2].cast<std::uint32_t>()}));
    }
    v.diagnostic.at_end_of_input = t[6].cast<bool>();
    return v;
}

DiagnosticStyle diagnostic_style(const std::string& word) {
    if (word == "human") return DiagnosticStyle::human;
    if (word == "gnu") return DiagnosticStyle::gnu;
    if (word == "json") return DiagnosticStyle::json;
    throw py::value_error("style must be 'human', 'gnu' or 'json', not '" + word + "'");
}

// A Python callable kept by a C++ HostFunction: released with the GIL held, whichever thread
// drops the last copy (and leaked at interpreter exit rather than touched without one).
struct PythonCallable {
    py::object function;
    explicit PythonCallable(py::object f) : function(std::move(f)) {}
    PythonCallable(const PythonCallable&) = delete;
    PythonCallable& operator=(const PythonCallable&) = delete;
    ~PythonCallable() {
        if (!Py_IsInitialized()) {
            function.release();
            return;
        }
        py::gil_scoped_acquire gil;
        function = py::object();
    }
};

enum class ValueKind : std::uint8_t { boolean, integer, constant };

ValueKind value_kind(const std::string& type_text) {
    if (type_text == "bool") return ValueKind::boolean;
    if (type_text == "int") return ValueKind::integer;
    return ValueKind::constant;
}

// The HostFunction that calls `callable` with Python values (constants by name) and turns its
// result back. A Python exception becomes a C++ one, which ends the branch with ERROR.
HostFunction python_host_function(const Domain& domain, const FunctionSignature& signature, py::object callable) {
    auto held = std::make_shared<PythonCallable>(std::move(callable));
    std::vector<ValueKind> parameters;
    for (const std::string& type : signature.parameter_types) parameters.push_back(value_kind(type));
    const ValueKind result = value_kind(signature.result_type);
    const Domain* owner = &domain;  // the domain owns this function: it outlives every call
    return [held, parameters, result, owner, name = signature.name](const std::vector<std::int64_t>& args) -> std::int64_t {
        std::string failure;
        std::int64_t value = 0;
        {
            py::gil_scoped_acquire gil;
            try {
                py::tuple call_args(args.size());
                for (std::size_t k = 0; k < args.size(); ++k) {
                    const ValueKind kind = k < parameters.size() ? parameters[k] : ValueKind::integer;
                    const auto constant = kind == ValueKind::constant ? owner->constant_name(args[k]) : std::nullopt;
                    if (kind == ValueKind::boolean)
                        call_args[k] = py::bool_(args[k] != 0);
                    else if (constant)
                        call_args[k] = py::str(*constant);
                    else
                        call_args[k] = py::int_(args[k]);
                }
                const py::object returned = held->function(*call_args);
                if (result == ValueKind::constant && py::isinstance<py::str>(returned)) {
                    const auto text = returned.cast<std::string>();
                    const auto id = owner->constant_id(text);
                    if (!id) failure = "returned '" + text + "', which is not a constant of the domain";
                    else value = *id;
                } else if (py::isinstance<py::bool_>(returned) || py::isinstance<py::int_>(returned)) {
                    value = returned.cast<std::int64_t>();
                } else if (result == ValueKind::boolean) {
                    value = returned.cast<bool>() ? 1 : 0;
                } else {
                    failure = "returned a " + py::str(py::type::of(returned).attr("__name__")).cast<std::string>() +
                              (result == ValueKind::constant ? ", not a constant's name (str)" : ", not an int");
                }
            } catch (py::error_already_set& error) {
                failure = py::str(error.type().attr("__name__")).cast<std::string>() + ": " +
                          py::str(error.value()).cast<std::string>();
            } catch (const std::exception& error) {
                failure = error.what();
            }
        }
        if (!failure.empty()) throw std::runtime_error(failure);
        return value;
    };
}

// How a progress or on_row callback's exception gets out of a sweep: kept here (it is a Python object)
// while a plain C++ exception stops the sweep, then raised again once the GIL is back.
struct ProgressStopped {};

void register_python_function(DomainHandle& self, const std::string& name, py::object callable,
                              const std::optional<std::vector<std::string>>& parameter_types,
                              const std::optional<std::string>& result_type) {
    if (!PyCallable_Check(callable.ptr())) throw py::type_error("register_function: the implementation must be callable");
    std::optional<FunctionSignature> signature;
    for (const FunctionSignature& candidate : self.domain->extern_functions())
        if (candidate.name == name) signature = candidate;
    if (!signature) throw py::key_error("no `extern function " + name + "` is declared in domain `" + self.domain->name() + "`");
    // The declaration's arity against the callable's, when Python can tell it.
    const py::object inspect = py::module_::import("inspect");
    py::object parameters = py::none();
    try {
        parameters = inspect.attr("signature")(callable).attr("parameters").attr("values")();
    } catch (py::error_already_set&) {
        // builtins without a signature: nothing to check here
    }
    if (!parameters.is_none()) {
        std::size_t required = 0, positional = 0;
        bool variadic = false;
        const py::object kind_enum = inspect.attr("Parameter");
        for (const py::handle p : parameters) {
            const py::object kind = p.attr("kind");
            if (kind.equal(kind_enum.attr("VAR_POSITIONAL"))) variadic = true;
            else if (kind.equal(kind_enum.attr("POSITIONAL_ONLY")) || kind.equal(kind_enum.attr("POSITIONAL_OR_KEYWORD"))) {
                ++positional;
                if (p.attr("default").is(kind_enum.attr("empty"))) ++required;
            }
        }
        const std::size_t declared = signature->parameter_types.size();
        if (required > declared || (!variadic && positional < declared))
            throw py::type_error("`" + name + "` is declared with " + std::to_string(declared) + " parameters, the Python function takes " +
                                 (required == positional ? std::to_string(positional)
                                                         : std::to_string(required) + " to " + std::to_string(positional)));
    }
    HostFunction host = python_host_function(*self.domain, *signature, callable);
    std::string error;
    if (parameter_types || result_type)
        error = self.domain->register_function(name, parameter_types ? *parameter_types : signature->parameter_types,
                                               result_type ? *result_type : signature->result_type, std::move(host));
    else
        error = self.domain->register_function(name, std::move(host));
    if (!error.empty()) throw py::type_error(error);
}

}  // namespace

void bind_domain(py::module_& m) {
    py::class_<DiagnosticView>(m, "Diagnostic", "An error or warning of a domain, with its position (1-based lines and byte columns).")
        .def_property_readonly("severity", [](const DiagnosticView& v) { return severity_word(v.diagnostic.severity); }, "'error' or 'warning'.")
        .def_property_readonly("code", [](const DiagnosticView& v) { return v.diagnostic.code; }, "The stable code, e.g. 'E0201' (docs/diagnostics.md).")
        .def_property_readonly("message", [](const DiagnosticView& v) { return v.diagnostic.message; }, "What is wrong.")
        .def_readonly("file", &DiagnosticView::file, "The file's path, or '<string>'.")
        .def_property_readonly("line", [](const DiagnosticView& v) { return v.begin.line; }, "The line where it starts (1-based).")
        .def_property_readonly("column", [](const DiagnosticView& v) { return v.begin.column; }, "The column where it starts (1-based, in bytes).")
        .def_property_readonly("end_line", [](const DiagnosticView& v) { return v.end.line; }, "The line where it ends.")
        .def_property_readonly("end_column", [](const DiagnosticView& v) { return v.end.column; }, "The column just past its end.")
        .def_property_readonly("notes", [](const DiagnosticView& v) { return py::object(diagnostic_state(v)[5]); }, "(message, line, column) per note; line and column are None for a note without a position.")
        .def("__str__", [](const DiagnosticView& v) {
            return v.file + ":" + std::to_string(v.begin.line) + ":" + std::to_string(v.begin.column) + ": " +
                   severity_word(v.diagnostic.severity) + ": " + v.diagnostic.message + " [" + v.diagnostic.code + "]";
        })
        .def("__repr__", [](const DiagnosticView& v) {
            return "<Diagnostic " + v.diagnostic.code + " at " + v.file + ":" + std::to_string(v.begin.line) + ":" +
                   std::to_string(v.begin.column) + ">";
        })
        .def("__eq__", [](const DiagnosticView& a, const DiagnosticView& b) {
            return diagnostic_state(a).equal(diagnostic_state(b));
        })
        .def(py::pickle(&diagnostic_state, &diagnostic_from));

    py::class_<LoadReport>(m, "_LoadReport")
        .def_readonly("domain", &LoadReport::domain)
        .def_readonly("diagnostics", &LoadReport::diagnostics)
        .def_readonly("io_error", &LoadReport::io_error)
        .def("render", [](const LoadReport& r, const std::string& style) {
            std::vector<Diagnostic> diagnostics;
            for (const auto& view : r.diagnostics) diagnostics.push_back(view.diagnostic);
            return render_diagnostics(diagnostics, r.file_name, r.text, diagnostic_style(style));
        }, py::arg("style") = "gnu");

    m.def("_load_file", [](const std::string& path) {
        LoadResult loaded;
        {
            py::gil_scoped_release release;
            loaded = load_file(path);
        }
        return report_of(std::move(loaded), path, path);
    }, py::arg("path"));
    m.def("_load_string", [](std::string text, const std::string& name) {
        LoadResult loaded;
        {
            py::gil_scoped_release release;
            loaded = load_string(std::move(text));
        }
        return report_of(std::move(loaded), "", name);
    }, py::arg("text"), py::arg("name") = "<string>");

    py::class_<FunctionSignature>(m, "FunctionSignature", "An `extern function` declaration, types written as in the language.")
        .def_readonly("name", &FunctionSignature::name, "The function's name.")
        .def_readonly("parameter_names", &FunctionSignature::parameter_names, "Its parameters' names.")
        .def_readonly("parameter_types", &FunctionSignature::parameter_types, "Its parameters' types: 'place', 'int', 'place | agent' …")
        .def_readonly("result_type", &FunctionSignature::result_type, "Its result's type.")
        .def("__repr__", [](const FunctionSignature& f) {
            std::string text = "<FunctionSignature " + f.name + "(";
            for (std::size_t k = 0; k < f.parameter_types.size(); ++k)
                text += (k ? ", " : "") + f.parameter_names[k] + ": " + f.parameter_types[k];
            return text + ") : " + f.result_type + ">";
        });

    py::class_<DomainHandle>(m, "Domain",
                             "A checked, compiled domain with its problems and sweeps (hatp.load, hatp.loads). Plans "
                             "and sweeps release the GIL: several threads may plan one domain at once.")
        .def_property_readonly("name", [](const DomainHandle& d) { return d.domain->name(); }, "The domain's name.")
        .def_property_readonly("problems", [](const DomainHandle& d) { return d.domain->problems(); }, "The problems' names, in declaration order.")
        .def_property_readonly("sweeps", [](const DomainHandle& d) { return d.domain->sweeps(); }, "The sweeps' names, in declaration order.")
        .def_readonly("path", &DomainHandle::path, "The file it was loaded from ('' for hatp.loads).")
        .def_readonly("warnings", &DomainHandle::warnings, "The warnings of loading (list of Diagnostic).")
        .def_property_readonly("extern_functions", [](const DomainHandle& d) { return d.domain->extern_functions(); },
                               "The `extern function` declarations (list of FunctionSignature).")
        .def("constant_id", [](const DomainHandle& d, const std::string& name) { return d.domain->constant_id(name); },
             py::arg("name"), "The integer id of a constant (what a C++ host function sees), or None.")
        .def("constant_name", [](const DomainHandle& d, std::int64_t id) { return d.domain->constant_name(id); },
             py::arg("id"), "The name of the constant with that id, or None.")
        .def("dump_ir", [](const DomainHandle& d) { return d.domain->dump_ir(); }, "The compiled IR, as `hatp dump --stage ir` prints it.")
        .def("register_function", &register_python_function, py::arg("name"), py::arg("function"),
             py::arg("parameter_types") = py::none(), py::arg("result_type") = py::none(),
             "Implements `extern function NAME` with a Python callable. It is called with bools, ints and "
             "constants' names (str) and returns one of them. Its arity is checked against the declaration, and "
             "so are `parameter_types`/`result_type` when given (types as written in the language: 'place', "
             "'int', 'place | agent'). It must be pure; an exception it raises ends the branch with ERROR and its "
             "message. Raises KeyError for an undeclared name, TypeError for a mismatch.")
        .def("check_overrides", [](const DomainHandle& d, const std::string& problem, py::object init, py::object belief,
                                   py::object agenda, py::object first) {
            return d.domain->check_overrides(problem, problem_overrides(init, belief, agenda, first));
        }, py::arg("problem"), py::arg("init") = py::none(), py::arg("belief") = py::none(), py::arg("agenda") = py::none(),
           py::arg("first") = py::none(), "'' when these overrides fit the problem, else what is wrong.")
        .def("sweep_problem", [](const DomainHandle& d, const std::string& sweep, std::uint64_t n) {
            if (!d.domain->has_sweep(sweep)) throw py::key_error("domain `" + d.domain->name() + "` has no sweep `" + sweep + "`");
            const Domain::SweepProblem row = d.domain->sweep_problem(sweep, n);
            if (!row.error.empty()) throw py::index_error(row.error);
            py::dict init, belief, out;
            for (const auto& iv : row.overrides.init) init[py::str(iv.instance)] = iv.value;
            for (const auto& iv : row.overrides.belief) belief[py::str(iv.instance)] = iv.value;
            out["problem"] = row.problem;
            out["init"] = init;
            out["belief"] = belief;
            out["first"] = row.overrides.first ? py::object(py::str(*row.overrides.first == AgentRole::robot ? "robot" : "human"))
                                               : py::object(py::none());
            return out;
        }, py::arg("sweep"), py::arg("n"),
           "Problem n of a sweep as plan()'s arguments: {'problem', 'init', 'belief', 'first'}, so that "
           "domain.plan(**domain.sweep_problem('paper', 7)) plans row 7 exactly. Raises KeyError for an unknown "
           "sweep, IndexError for n out of range.")
        .def("plan", [](const DomainHandle& d, const std::string& problem, const std::string& beliefs, const py::object& semantics_value,
                        bool delay, std::uint64_t max_nodes, double timeout, bool communicate, py::object init,
                        py::object belief, py::object agenda, py::object first) {
            if (!d.domain->has_problem(problem))
                throw py::key_error("domain `" + d.domain->name() + "` has no problem `" + problem + "`");
            PlanOptions options = plan_options(beliefs, semantics_value, delay, max_nodes, timeout, communicate,
                                               problem_overrides(init, belief, agenda, first));
            if (!options.overrides.empty()) {
                const std::string error = d.domain->check_overrides(problem, options.overrides);
                if (!error.empty()) throw py::value_error(error);
            }
            Policy policy;
            {
                py::gil_scoped_release release;
                policy = d.domain->plan(problem, options);
            }
            return policy;
        }, py::arg("problem"), py::kw_only(), py::arg("beliefs") = "observed", py::arg("semantics") = "2022",
           py::arg("delay") = false, py::arg("max_nodes") = 0, py::arg("timeout") = 0.0, py::arg("communicate") = true,
           py::arg("init") = py::none(), py::arg("belief") = py::none(), py::arg("agenda") = py::none(),
           py::arg("first") = py::none(),
           "Plans a problem and returns its Policy. beliefs: 'observed' or 'omniscient'; semantics: '2022' or "
           "'2023' (delay=True only with '2023'); max_nodes/timeout (seconds): limits, 0 for none (a limit gives "
           "status 'limit'); communicate=False forbids communication. init/belief (dict instance → value), agenda "
           "(dict agent → list of calls such as 'move(kitchen)') and first ('robot'/'human') change the problem "
           "without writing .hatp text. Raises KeyError for an unknown problem, ValueError for bad options.")
        .def("sweep", [](const DomainHandle& d, const std::string& name, const py::object& beliefs, unsigned jobs,
                         const py::object& semantics_value, bool delay, std::uint64_t max_nodes, double timeout,
                         const std::optional<std::pair<std::uint64_t, std::uint64_t>>& shard, py::object progress,
                         py::object on_row) {
            if (!d.domain->has_sweep(name)) throw py::key_error("domain `" + d.domain->name() + "` has no sweep `" + name + "`");
            SweepOptions options;
            options.models = belief_models(beliefs);
            options.semantics = semantics(semantics_value);
            if (delay && options.semantics != Semantics::v2023) throw py::value_error("delay=True needs semantics='2023'");
            options.delay = delay;
            options.jobs = jobs;
            options.max_nodes = max_nodes;
            if (timeout < 0) throw py::value_error("timeout must be ≥ 0 seconds (0: no limit)");
            options.timeout_seconds = timeout;
            if (shard) {
                if (shard->second == 0 || shard->first >= shard->second)
                    throw py::value_error("shard=(k, n) needs 0 ≤ k < n");
                options.shard_index = shard->first;
                options.shard_count = shard->second;
            }
            std::optional<py::error_already_set> progress_error;
            if (!progress.is_none()) {
                options.progress = [&progress, &progress_error](std::uint64_t done, std::uint64_t total) {
                    py::gil_scoped_acquire gil;
                    try {
                        progress(done, total);
                    } catch (py::error_already_set& error) {
                        progress_error = error;
                        throw ProgressStopped{};
                    }
                };
            }
            if (!on_row.is_none()) {
                options.on_row = [&on_row, &progress_error](const SweepRow& row) {
                    py::gil_scoped_acquire gil;
                    try {
                        on_row(row);
                    } catch (py::error_already_set& error) {
                        progress_error = error;
                        throw ProgressStopped{};
                    }
                };
            }
            SweepResult result;
            try {
                py::gil_scoped_release release;
                result = d.domain->sweep(name, options);
            } catch (const ProgressStopped&) {
                throw *progress_error;
            }
            if (!result.error.empty()) throw std::runtime_error("sweep `" + name + "`: " + result.error);
            return result;
        }, py::arg("name"), py::kw_only(), py::arg("beliefs") = "both", py::arg("jobs") = 0u, py::arg("semantics") = "2022",
           py::arg("delay") = false, py::arg("max_nodes") = 0, py::arg("timeout") = 0.0, py::arg("shard") = py::none(),
           py::arg("progress") = py::none(), py::arg("on_row") = py::none(),
           "Plans every problem of a sweep; returns a SweepResult (iterate for its rows, to_pandas() for a "
           "DataFrame). beliefs: 'both' (omniscient then observed), 'observed', 'omniscient' or a list; jobs: "
           "problems planned in parallel (0: one per hardware thread; results do not depend on it); max_nodes/"
           "timeout: per problem; shard=(k, n): only the problems whose number is k modulo n; progress: called "
           "with (done, total) after each problem; on_row: called with each SweepRow in problem order as soon as "
           "it is planned, the result then keeping no rows (memory stays bounded however large the sweep). An "
           "exception raised by progress or on_row stops the sweep and is raised again.")
        .def("__repr__", [](const DomainHandle& d) {
            return "<hatp.Domain " + d.domain->name() + (d.path.empty() ? "" : " from " + d.path) + ">";
        });
}

}  // namespace hatp::python
