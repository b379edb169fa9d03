// The domain's expressions and effects lowered once into the form the evaluator runs.
//
// The IR keeps expressions as it checked them: nodes whose children sit in a side array, every
// attribute read as a general mixed-radix lookup. Evaluating that tree costs a call, a switch
// and an indirection per node, and guards are evaluated several times per search node. A
// `Program` is built once per domain (DomainIndex holds it, so a sweep builds it once) and has
// one `Code` per IR expression, at the same index (an `ExprId` is also a code index), with:
//   - the children's code indices in the node itself (one or two) or in one contiguous array;
//   - the leaves (constants, variables, `self`, reads of a fixed instance) told apart from the
//     rest, so that a parent evaluates them inline instead of calling for them;
//   - a read of a one-parameter attribute (`balls(b)`) whose argument is a leaf as a leaf too,
//     its instance found through one flat table (ConstId -> instance, -1 outside the type);
//   - per attribute, the check that a value fits its type (any int, 0/1, or a table of the
//     constants it admits), so that performing a write tests a byte instead of a type's bases.
// Effects get the same treatment (`EffectCode`, one per IR effect, at the same index).
//
// Nothing here changes what an expression means: the evaluator runs the code with the same
// left-to-right order, short-circuits, evaluation steps and run-time errors as the IR describes.
#pragma once

#include "semantics/ir.hpp"

#include <cstdint>
#include <vector>

namespace hatp::planner {

struct Code {
    // The leaves come first (`is_leaf`); read1 is a leaf whose one argument is a leaf itself.
    enum class Kind : std::uint8_t {
        constant,  // value
        slot,      // a = the variable's slot
        self,
        read,      // value = the instance
        read1,     // a = the argument's code (a leaf, not read1), b = offset of its table in
                   // Program::instance_tables (size c), d = the attribute
        read_n,    // any other attribute read: a = first argument in Program::children, b = count, d = attribute
        call,      // a = first argument in Program::children, b = count, d = the function
        logical_not,  // a = operand
        not_read,     // logical_not of a read: a = operand, value = its instance
        negate,       // a = operand
        arithmetic,   // op = add/sub/mul, a and b = operands
        arithmetic_leaves,  // arithmetic whose two operands are leaves (`balls(b) + 1`)
        compare,      // op = eq .. ge, a and b = operands
        compare_leaves,  // compare whose two operands are leaves: c = the steps counted before the first
                         // operand's value (its own and that operand's; the second's too when the first
                         // cannot fail), d = the steps left to count before the second's, value = 1
                         // when an operand may fail (a read through a table), else 0
        logical_and,  // a = first operand in Program::children, b = count (two or more)
        logical_or,
        exists,  // a = body, b = the variable's slot, c = the quantifier domain
        forall,
    };
    Kind kind = Kind::constant;
    ir::Expr::Op op = ir::Expr::Op::constant;
    std::int32_t a = 0, b = 0, c = 0, d = 0;
    ir::Value value = 0;
};

inline bool is_leaf(Code::Kind kind) { return kind <= Code::Kind::read1; }
// The evaluation steps a leaf takes (a read1 counts its argument's too).
inline int leaf_steps(Code::Kind kind) { return kind == Code::Kind::read1 ? 2 : 1; }

// One IR effect, with its target's instance found the cheapest way the attribute allows.
struct EffectCode {
    enum class Target : std::uint8_t {
        fixed,   // the attribute has no parameters: `instance`
        table1,  // one parameter whose argument is a leaf: arg = its code, table/table_size as Code::read1
        general, // anything else: the arguments in Program::children[args, args + arg_count)
    };
    ir::Effect::Kind kind = ir::Effect::Kind::assign;
    Target target = Target::general;
    ir::AttrId attribute = 0;
    ir::InstanceId instance = 0;
    std::int32_t arg = 0;
    std::int32_t table = 0, table_size = 0;
    std::int32_t args = 0, arg_count = 0;
    ir::ExprId value = ir::no_expr;
};

class Program {
public:
    explicit Program(const ir::Domain& domain);

    const ir::Domain& domain() const { return domain_; }
    const Code& code(ir::ExprId id) const { return code_[static_cast<std::size_t>(id)]; }
    const Code* codes() const { return code_.data(); }  // the array `code` indexes (may be empty)
    const EffectCode& effect(std::int32_t index) const { return effects_[static_cast<std::size_t>(index)]; }
    const std::int32_t* children() const { return children_.data(); }
    const std::int32_t* instance_tables() const { return instance_tables_.data(); }

    // Whether `value` fits the type of instance `instance` (Evaluator::value_in_type of its
    // attribute's type, without walking the type's bases).
    bool fits(ir::InstanceId instance, ir::Value value) const {
        const Fit& fit = fit_[static_cast<std::size_t>(instance)];
        switch (fit.kind) {
        case Fit::Kind::any: return true;
        case Fit::Kind::boolean: return value == 0 || value == 1;
        case Fit::Kind::constants: break;
        }
        return value >= 0 && value < static_cast<ir::Value>(constant_count_) &&
               admitted_[static_cast<std::size_t>(fit.admitted) + static_cast<std::size_t>(value)] != 0;
    }

private:
    struct Fit {
        enum class Kind : std::uint8_t { any, boolean, constants };
        Kind kind = Kind::any;
        std::int32_t admitted = 0;  // constants: offset of the attribute's row in admitted_
    };
    std::int32_t table_of(ir::AttrId attribute);

    const ir::Domain& domain_;
    std::vector<Code> code_;            // one per IR expression
    std::vector<EffectCode> effects_;   // one per IR effect
    std::vector<std::int32_t> children_;
    // Per one-parameter attribute read or written through a table: ConstId -> instance, or -1
    // when the constant is outside the parameter's type.
    std::vector<std::int32_t> instance_tables_;
    std::vector<std::int32_t> table_offset_;  // per attribute: its table in instance_tables_, or -1
    std::vector<Fit> fit_;                // per instance (its attribute's)
    std::vector<std::uint8_t> admitted_;            // rows of constant_count_ bytes
    std::size_t constant_count_ = 0;
};

} // namespace hatp::planner
