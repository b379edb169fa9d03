// The checker and IR lowering (see check.hpp): the order of its stages. Each stage lives in its
// own file, over the state declared in checker.hpp.
#include "semantics/check.hpp"

#include "semantics/checker.hpp"

namespace hatp::sema {

const char* to_string(SymbolKind kind) {
    switch (kind) {
    case SymbolKind::domain: return "domain";
    case SymbolKind::place: return "place";
    case SymbolKind::type: return "type";
    case SymbolKind::object: return "object";
    case SymbolKind::enum_type: return "enum";
    case SymbolKind::enum_literal: return "enum literal";
    case SymbolKind::agent: return "agent";
    case SymbolKind::attribute: return "attribute";
    case SymbolKind::action: return "action";
    case SymbolKind::task: return "task";
    case SymbolKind::method: return "method";
    case SymbolKind::trigger: return "trigger";
    case SymbolKind::function: return "extern function";
    case SymbolKind::problem: return "problem";
    case SymbolKind::sweep: return "sweep";
    case SymbolKind::parameter: return "parameter";
    }
    return "symbol";
}

namespace detail {

CompileResult Checker::run() {
    collect();
    lower_functions();
    lower_attributes();
    lower_actions();
    lower_tasks();
    lower_triggers();
    lower_problems();
    lower_sweeps();
    warnings();
    CompileResult result;
    result.symbols = std::move(index_);
    if (!errors_) result.domain = ir_;
    return result;
}

} // namespace detail

CompileResult compile(const syntax::Module& module, std::vector<Diagnostic>& diagnostics) {
    detail::Checker checker(module, diagnostics);
    return checker.run();
}

} // namespace hatp::sema
