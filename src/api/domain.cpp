// The public API's loading and planning entry points: text → parse → check → IR, wrapped in a
// `hatp::Domain`.
#include "api/domain_impl.hpp"
#include "api/pipeline.hpp"
#include "parser/ast.hpp"
#include "planner/planner.hpp"
#include "semantics/check.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

namespace hatp {

bool LoadResult::has_errors() const {
    if (unreadable) return true;
    for (const auto& d : diagnostics)
        if (d.severity == Severity::error) return true;
    return false;
}

namespace {

// After a syntax error, declarations that failed to parse are missing from the module; checker
// diagnostics that only say something is missing or unknown would then be consequences of the
// syntax error, not new mistakes, so they are left out (one mistake, one message).
bool is_consequence_of_missing_declarations(const Diagnostic& d) {
    static const char* const codes[] = {"E0201", "E0202", "E0203", "E0204", "E0206", "E0207", "E0401",
                                        "E0402", "E0403", "E0405", "E0411", "E0501"};
    if (d.severity == Severity::warning) return true;
    for (const char* c : codes)
        if (d.code == c) return true;
    return false;
}

} // namespace

sema::CompileResult parse_and_check(std::string_view text, std::vector<Diagnostic>& diagnostics) {
    syntax::Module module = syntax::parse(text, diagnostics);
    bool syntax_errors = std::any_of(diagnostics.begin(), diagnostics.end(),
                                     [](const Diagnostic& d) { return d.severity == Severity::error; });
    std::size_t first_checker_diagnostic = diagnostics.size();
    sema::CompileResult compiled = sema::compile(module, diagnostics);
    if (syntax_errors) {
        compiled.domain.reset();
        diagnostics.erase(std::remove_if(diagnostics.begin() + static_cast<std::ptrdiff_t>(first_checker_diagnostic),
                                         diagnostics.end(), is_consequence_of_missing_declarations),
                          diagnostics.end());
    }
    sort_diagnostics(diagnostics);
    return compiled;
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
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        LoadResult result;
        result.unreadable = true;
        result.io_error = "cannot read `" + path + "`: no such file or not readable";
        return result;
    }
    std::ostringstream buffer;
    buffer << in.rdbuf();
    if (in.bad()) {
        LoadResult result;
        result.unreadable = true;
        result.io_error = "cannot read `" + path + "`: read error";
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
    return "no `extern function " + std::string(name) + "` is declared in domain `" + impl_->ir->name + "`";
}

std::optional<std::int64_t> Domain::constant_id(std::string_view name) const {
    const auto& constants = impl_->ir->constants;
    for (std::size_t i = 0; i < constants.size(); ++i)
        if (constants[i].name == name) return static_cast<std::int64_t>(i);
    return std::nullopt;
}

Policy Domain::plan(std::string_view problem, const PlanOptions& options) const {
    int index = impl_->problem_index(problem);
    if (index < 0) {
        Policy policy;
        policy.status = PlanStatus::unsolved;
        policy.failure = Failure{FailureKind::ERROR, {}, "no problem named `" + std::string(problem) + "`"};
        return policy;
    }
    return planner::plan(*impl_->ir, impl_->ir->problems[static_cast<std::size_t>(index)], options,
                         impl_->functions);
}

std::string Domain::dump_ir() const { return ir::dump(*impl_->ir); }


} // namespace hatp
