// The concrete syntax tree, as a flat post-order array (private to src/parser/).
//
// The PEGTL pass (parse.cpp) does not allocate a node per rule: it appends a 16-byte `CstNode`
// for each *selected* rule that matched, after its children, and truncates the array again when
// a rule fails or a syntax error unwinds it. So what survives is exactly the tree of the text that
// parsed, including every declaration that recovery kept. `lower.cpp` then turns it into the AST
// (ast.hpp). Keeping the CST as plain data means no PEGTL type is visible here.
#pragma once

#include <parser/ast.hpp>

#include <cstdint>
#include <string_view>
#include <vector>

namespace hatp::syntax::cst {

enum class NodeKind : std::uint8_t {
    none,
    // leaves
    name,           // any identifier, or a type keyword (`bool`, `int`, `place`, `agent`)
    word,           // a keyword whose spelling matters: `controllable`, `wait`, `position`, ...
    integer,
    boolean,
    self,
    op,             // an operator token (binary, unary, assignment); its text says which
    // expressions
    call,           // name [argument_list]
    argument_list,  // ( exprs )
    parenthesised,  // ( expr )
    quantifier,     // exists|forall name : type ( expr )
    negated,        // op operand
    product,        // operand {op operand}; only recorded with at least one operator
    sum,
    comparison,
    conjunction,
    disjunction,
    // effects, statements, blocks
    lvalue,            // name [argument_list]
    assignment_effect, // lvalue op expr
    conditional_effect,// expr effect_block [effect_block]
    forall_effect,     // name name effect_block
    effect_block,      // effects
    assignment,        // lvalue op expr
    assignment_block,  // assignments
    subtask_call,      // name exprs
    subtask_block,     // subtask_calls
    type_ref,          // names
    param,             // name type_ref
    param_list,        // params
    agent_list,        // names
    observable_clause, // word(position) | expr
    inferable_clause,  // [expr]
    hidden_clause,
    pre_clause,
    done_clause,
    effect_clause,
    cost_clause,
    action_body,
    task_body,
    communicate_cost,
    communicate_about,
    init_block,
    belief_block,
    agenda_block,
    first_clause,
    goal_clause,       // expr
    method_weight,     // integer
    vary,              // vary_first | vary_belief | vary_truth
    vary_first,
    vary_belief,
    vary_truth,
    // declarations
    domain_decl,
    place_decl,
    type_decl,
    object_decl,
    enum_decl,
    agent_decl,
    attribute_decl,
    action_decl,
    task_decl,
    method_decl,
    trigger_decl,
    communicate_decl,
    cost_decl,
    extern_decl,
    problem_decl,
    sweep_decl,
};

struct CstNode {
    std::uint32_t begin = 0;  // byte offsets of the matched text
    std::uint32_t end = 0;
    std::uint32_t first = 0;  // index of this node's first descendant (== own index for a leaf)
    NodeKind kind = NodeKind::none;
};

// The nodes in post-order: a node's descendants are the entries [first, own index).
struct Cst {
    std::vector<CstNode> nodes;

    // The direct children of node `index`, in source order.
    void children(std::uint32_t index, std::vector<std::uint32_t>& out) const {
        out.clear();
        std::uint32_t i = index;
        while (i > nodes[index].first) {
            --i;
            out.push_back(i);
            i = nodes[i].first;
        }
        for (std::size_t a = 0, b = out.size(); a + 1 < b; ++a, --b) std::swap(out[a], out[b - 1]);
    }
    // The top-level nodes (declarations, and debris of an aborted parse), in source order.
    std::vector<std::uint32_t> roots() const {
        std::vector<std::uint32_t> out;
        std::uint32_t i = static_cast<std::uint32_t>(nodes.size());
        while (i > 0) {
            --i;
            out.push_back(i);
            i = nodes[i].first;
        }
        return {out.rbegin(), out.rend()};
    }
};

// Builds the AST from the CST. Diagnostics found while lowering (integers out of range,
// expressions nested too deeply) are appended.
Module lower(const Cst& cst, std::string_view text, std::vector<Diagnostic>& diagnostics);

} // namespace hatp::syntax::cst
