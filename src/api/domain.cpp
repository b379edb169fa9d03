// The public API's loading and planning entry points: text → parse → check → IR, wrapped in a
// `hatp::Domain`.
#include "api/domain_impl.hpp"
#include "api/locate.hpp"
#include "api/overrides.hpp"
#include "api/pipeline.hpp"
#include "common/diagnostic_codes.hpp"
#include "common/errors.hpp"
#include "parser/ast.hpp"
#include "planner/planner.hpp"
#include "semantics/check.hpp"
#include "semantics/consequences.hpp"
#include "semantics/keyword_suggestions.hpp"

#include <hatp/hatp.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <new>
#include <sstream>

namespace hatp {

bool LoadResult::has_errors() const {
    if (unreadable) return true;
    for (const auto& d : diagnostics)
        if (d.severity == Severity::error) return true;
    return false;
}

namespace {

sema::CompileResult parse_and_check_unguarded(std::string_view text, std::vector<Diagnostic>& diagnostics) {
    syntax::Module module = syntax::parse(text, diagnostics);
    sema::suggest_misspelt_keywords(module, text, diagnostics);
    bool syntax_errors = std::any_of(diagnostics.begin(), diagnostics.end(),
                                     [](const Diagnostic& d) { return d.severity == Severity::error; });
    std::size_t first_checker_diagnostic = diagnostics.size();
    sema::CompileResult compiled = sema::compile(module, diagnostics);
    if (syntax_errors) {
        compiled.domain.reset();
        sema::drop_consequences_of_skipped_text(module, text, diagnostics, first_checker_diagnostic);
    }
    sort_diagnostics(diagnostics);
    return compiled;
}

} // namespace

sema::CompileResult parse_and_check(std::string_view text, std::vector<Diagnostic>& diagnostics) {
    try {
        return parse_and_check_unguarded(text, diagnostics);
    } catch (const std::bad_alloc&) {
        // The checker's limits (docs/limits.md) keep ordinary and hostile files far from this;
        // what was built is gone by now, so there is room to say it.
        sema::CompileResult failed;
        Diagnostic d;
        d.code = std::string(diag::code::out_of_memory.text());
        d.message = out_of_memory_message("checking the file");
        diagnostics.push_back(std::move(d));
        sort_diagnostics(diagnostics);
        return failed;
    }
}

LoadResult load_string(std::string text) {
    LoadResult result;
    sema::CompileResult compiled = parse_and_check(text, result.diagnostics);
    result.text = std::move(text);
    if (compiled.domain && !result.has_errors()) {
        auto impl = std::make_unique<Domain::Impl>();
        impl->text = result.text;
        impl->ir = compiled.domain;
        impl->functions.resize(compiled.domain->functions.size());
        result.domain = std::make_shared<Domain>(std::move(impl));
    }
    return result;
}

LoadResult load_file(const std::string& path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {
        LoadResult result;
        result.unreadable = true;
        result.io_error = fmt::format("cannot read `{}`: it is a directory", path);
        return result;
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        LoadResult result;
        result.unreadable = true;
        result.io_error = fmt::format("cannot read `{}`: no such file or not readable", path);
        return result;
    }
    std::ostringstream buffer;
    buffer << in.rdbuf();
    if (in.bad()) {
        LoadResult result;
        result.unreadable = true;
        result.io_error = fmt::format("cannot read `{}`: read error", path);
        return result;
    }
    return load_string(std::move(buffer).str());
}

Domain::Domain(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Domain::~Domain() = default;

int Domain::Impl::problem_index(std::string_view name) const {
    for (std::size_t i = 0; i < ir->problems.size(); ++i)
        if (ir->problems[i].name == name) return static_cast<int>(i);
    return -1;
}

int Domain::Impl::sweep_index(std::string_view name) const {
    for (std::size_t i = 0; i < ir->sweeps.size(); ++i)
        if (ir->sweeps[i].name == name) return static_cast<int>(i);
    return -1;
}

namespace {
std::string suggestion_text(std::string_view name, const std::vector<std::string>& known) {
    const auto closest = closest_name(name, known);
    return closest ? fmt::format("; did you mean `{}`?", *closest) : std::string();
}
} // namespace

std::string Domain::Impl::problem_suggestion(std::string_view name) const {
    std::vector<std::string> known;
    for (const auto& problem : ir->problems) known.push_back(problem.name);
    return suggestion_text(name, known);
}

std::string Domain::Impl::sweep_suggestion(std::string_view name) const {
    std::vector<std::string> known;
    for (const auto& sweep : ir->sweeps) known.push_back(sweep.name);
    return suggestion_text(name, known);
}

const std::string& Domain::name() const { return impl_->ir->name; }

std::vector<std::string> Domain::problems() const {
    std::vector<std::string> names;
    for (const auto& p : impl_->ir->problems) names.push_back(p.name);
    return names;
}

std::vector<std::string> Domain::sweeps() const {
    std::vector<std::string> names;
    for (const auto& s : impl_->ir->sweeps) names.push_back(s.name);
    return names;
}

bool Domain::has_problem(std::string_view name) const { return impl_->problem_index(name) >= 0; }
bool Domain::has_sweep(std::string_view name) const { return impl_->sweep_index(name) >= 0; }

std::string Domain::register_function(std::string_view name, HostFunction function) {
    const auto& functions = impl_->ir->functions;
    for (std::size_t i = 0; i < functions.size(); ++i) {
        if (functions[i].name == name) {
            impl_->functions[i] = std::move(function);
            return {};
        }
    }
    return fmt::format("no `extern function {}` is declared in domain `{}`", name, impl_->ir->name);
}

namespace {

// `a | b` → the sorted base type ids, or nullopt when a name is not a type of the domain.
std::optional<std::vector<ir::BaseTypeId>> parse_type_text(const ir::Domain& d, std::string_view text) {
    std::vector<ir::BaseTypeId> bases;
    std::size_t start = 0;
    while (start <= text.size()) {
        std::size_t bar = text.find('|', start);
        std::string_view part = text.substr(start, bar == std::string_view::npos ? std::string_view::npos : bar - start);
        while (!part.empty() && part.front() == ' ') part.remove_prefix(1);
        while (!part.empty() && part.back() == ' ') part.remove_suffix(1);
        bool found = false;
        for (std::size_t b = 0; b < d.base_types.size(); ++b)
            if (d.base_types[b].name == part) {
                bases.push_back(static_cast<ir::BaseTypeId>(b));
                found = true;
            }
        if (!found) return std::nullopt;
        if (bar == std::string_view::npos) break;
        start = bar + 1;
    }
    std::sort(bases.begin(), bases.end());
    bases.erase(std::unique(bases.begin(), bases.end()), bases.end());
    return bases;
}

} // namespace

std::string Domain::register_function(std::string_view name, const std::vector<std::string>& parameter_types,
                                      std::string_view result_type, HostFunction function) {
    const ir::Domain& d = *impl_->ir;
    for (const auto& f : d.functions) {
        if (f.name != name) continue;
        std::vector<std::string> declared_params;
        for (const auto& param : f.params) declared_params.push_back(d.type_text(param.type));
        const std::string declared =
            fmt::format("extern function {}({}) : {}", f.name, fmt::join(declared_params, ", "), d.type_text(f.result));
        if (parameter_types.size() != f.params.size())
            return fmt::format("`{}` is declared with {} parameters ({}), the host function has {}", name, f.params.size(),
                               declared, parameter_types.size());
        for (std::size_t k = 0; k < parameter_types.size(); ++k) {
            auto bases = parse_type_text(d, parameter_types[k]);
            if (!bases || *bases != f.params[k].type.bases)
                return fmt::format("parameter {} of `{}` is `{}` in the declaration ({}), the host function says `{}`", k + 1,
                                   name, d.type_text(f.params[k].type), declared, parameter_types[k]);
        }
        auto result = parse_type_text(d, result_type);
        if (!result || *result != f.result.bases)
            return fmt::format("`{}` returns `{}` in the declaration ({}), the host function says `{}`", name,
                               d.type_text(f.result), declared, result_type);
        return register_function(name, std::move(function));
    }
    return fmt::format("no `extern function {}` is declared in domain `{}`", name, d.name);
}

std::optional<std::int64_t> Domain::constant_id(std::string_view name) const {
    const auto& constants = impl_->ir->constants;
    for (std::size_t i = 0; i < constants.size(); ++i)
        if (constants[i].name == name) return static_cast<std::int64_t>(i);
    return std::nullopt;
}

std::optional<std::string> Domain::constant_name(std::int64_t id) const {
    const auto& constants = impl_->ir->constants;
    if (id < 0 || static_cast<std::uint64_t>(id) >= constants.size()) return std::nullopt;
    return constants[static_cast<std::size_t>(id)].name;
}

std::vector<FunctionSignature> Domain::extern_functions() const {
    const ir::Domain& d = *impl_->ir;
    std::vector<FunctionSignature> signatures;
    for (const auto& f : d.functions) {
        FunctionSignature signature;
        signature.name = f.name;
        for (const auto& param : f.params) {
            signature.parameter_names.push_back(param.name);
            signature.parameter_types.push_back(d.type_text(param.type));
        }
        signature.result_type = d.type_text(f.result);
        signatures.push_back(std::move(signature));
    }
    return signatures;
}

std::string Domain::check_overrides(std::string_view problem, const ProblemOverrides& overrides) const {
    const int index = impl_->problem_index(problem);
    if (index < 0) return fmt::format("no problem named `{}`{}", problem, impl_->problem_suggestion(problem));
    std::string error;
    overrides::apply(*impl_->ir, impl_->ir->problems[static_cast<std::size_t>(index)], overrides, error);
    return error;
}

Policy Domain::plan(std::string_view problem, const PlanOptions& options) const {
    auto error_policy = [](std::string message) {
        Policy policy;
        policy.status = PlanStatus::unsolved;
        policy.failure = Failure{FailureKind::error, {}, std::move(message)};
        return policy;
    };
    int index = impl_->problem_index(problem);
    if (index < 0)
        return error_policy(fmt::format("no problem named `{}`{}", problem, impl_->problem_suggestion(problem)));
    const ir::Problem& base = impl_->ir->problems[static_cast<std::size_t>(index)];
    std::optional<ir::Problem> changed;
    if (!options.overrides.empty()) {
        std::string error;
        changed = overrides::apply(*impl_->ir, base, options.overrides, error);
        if (!changed) return error_policy(error);
    }
    Policy policy = planner::plan(*impl_->ir, changed ? *changed : base, options, impl_->functions);
    locate::policy(policy, impl_->text);
    return policy;
}

std::string Domain::dump_ir() const { return ir::dump(*impl_->ir); }


} // namespace hatp
