// The checker: from a parsed module to a compiled IR domain, with every static diagnostic.
//
// `compile` resolves names, checks types, arity and agents (language.md §3), reports problems
// and sweeps that are ill-formed, and — when no error was found — lowers the module into the
// dense `ir::Domain` the planner runs on. It also records, for editors, where each symbol is
// declared and every place it is used (`SymbolIndex`). It never touches the AST's text.
#pragma once

#include "parser/ast.hpp"
#include "semantics/ir.hpp"

#include <hatp/hatp.hpp>

#include <memory>
#include <string>
#include <vector>

namespace hatp::sema {

enum class SymbolKind : std::uint8_t {
    domain, place, type, object, enum_type, enum_literal, agent, attribute, action, task, method,
    trigger, function, problem, sweep, parameter
};
const char* to_string(SymbolKind kind);

struct Symbol {
    SymbolKind kind = SymbolKind::place;
    std::string name;
    Span name_span;     // the declaring identifier
    Span decl_span;     // the whole declaration
    std::string detail; // a one-line signature, e.g. `attribute salt_in_pot : bool inferable at kitchen`
    std::string doc;    // its doc comment
    Span location_span; // attributes with `at EXPR`: the location expression
};

struct SymbolIndex {
    std::vector<Symbol> symbols;
    struct Reference {
        Span span;
        std::int32_t symbol;
    };
    std::vector<Reference> references;  // every use of a declared name, in source order
};

struct CompileResult {
    std::shared_ptr<const ir::Domain> domain;  // null when there are errors
    SymbolIndex symbols;
};

CompileResult compile(const syntax::Module& module, std::vector<Diagnostic>& diagnostics);

} // namespace hatp::sema
