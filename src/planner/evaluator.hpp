// Expression evaluation and action effects over the domain's compiled code (planner/program.hpp).
//
// The planner evaluates guards, preconditions, `done` conditions, subtask arguments, locations and
// effects thousands of times per plan, always against a flat state (`const Value*` indexed by
// instance) and a binding array of variable slots. Nothing here allocates on the hot path except
// the effect write list, which the caller owns and reuses. An expression is named by its IR id;
// the evaluator runs the `Code` at that index, taking leaves, reads through one-parameter tables
// and comparisons of leaves inline, so that a usual guard costs one call.
//
// Run-time errors of the domain (a value outside a parameter's type, an arithmetic overflow, two
// assignments to one instance, an extern function without implementation, nesting too deep) are
// thrown as `RuntimeError`; the planner catches them where a branch is computed and ends that
// branch with failure ERROR.
//
// Every expression node evaluated and every effect collected is one evaluation step. One
// expression can take very many (nested quantifiers multiply their domains), so the evaluator
// counts them and calls the planner's limit check every `steps_per_check` steps: the planner's
// node, time and memory limits hold inside a single evaluation too (the check throws
// `LimitReached`, which nothing here catches).
#pragma once

#include "common/errors.hpp"
#include "planner/program.hpp"
#include "semantics/ir.hpp"

#include <hatp/hatp.hpp>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace hatp::planner {

// One assignment an action makes, computed from the state the action is computed *from*.
struct Write {
    ir::InstanceId instance = 0;
    ir::Effect::Kind kind = ir::Effect::Kind::assign;  // assign, add or subtract
    ir::Value value = 0;                              // the right-hand side's value
};

class Evaluator {
public:
    // `program` is the domain's (it outlives the evaluator).
    Evaluator(const Program& program, const std::vector<HostFunction>& functions);

    ir::Value eval(ir::ExprId expr, const ir::Value* state, ir::Value* slots, ir::ConstId self);
    // `no_expr` holds (absent `pre`/guards are true); callers handle absent `done` themselves.
    bool holds(ir::ExprId expr, const ir::Value* state, ir::Value* slots, ir::ConstId self) {
        return expr == ir::no_expr || eval(expr, state, slots, self) != 0;
    }

    // The writes of `action` computed from `from`, appended to `out` (cleared first). Throws on
    // two writes to one instance.
    void collect_writes(const ir::Action& action, const ir::Value* from, ir::Value* slots, ir::ConstId self,
                        std::vector<Write>& out);
    // Performs `writes` on `target` (`+=`/`-=` relative to the target's own value).
    void perform(const std::vector<Write>& writes, std::vector<ir::Value>& target) const;
    // The value `w` gives an instance whose value is `current` (throws as `perform` does).
    ir::Value result_of(const Write& w, ir::Value current) const {
        ir::Value result = w.value;
        bool overflow = false;
        if (w.kind == ir::Effect::Kind::add) overflow = __builtin_add_overflow(current, w.value, &result);
        else if (w.kind == ir::Effect::Kind::subtract) overflow = __builtin_sub_overflow(current, w.value, &result);
        if (overflow || !program_.fits(w.instance, result)) fail_result(w, current);
        return result;
    }

    // The instance of attribute `attribute` with argument values `args` (throws when a value is
    // outside its parameter's type).
    ir::InstanceId instance_of(ir::AttrId attribute, const ir::Value* args, std::size_t count) const;

    // Evaluation steps since construction or the last `reset_steps`; `on_steps` is called every
    // `steps_per_check` steps (it may throw to stop the evaluation).
    static constexpr std::uint64_t steps_per_check = 4096;
    void set_step_check(std::function<void()> on_steps) { on_steps_ = std::move(on_steps); }
    std::uint64_t steps() const { return steps_; }
    void reset_steps() { steps_ = 0; }

    bool value_in_type(const ir::Type& type, ir::Value value) const;
    std::string type_text(const ir::Type& type) const;
    std::string value_text(ir::Value value) const;  // best effort, for messages

private:
    // The general path: any code at nesting `depth` (the IR tree's depth, bounded as before).
    ir::Value run(ir::ExprId id, const ir::Value* state, ir::Value* slots, ir::ConstId self, int depth);
    // `run`, with a leaf taken inline (the same checks, steps and value).
    ir::Value operand(ir::ExprId id, const ir::Value* state, ir::Value* slots, ir::ConstId self, int depth);
    // A leaf's value, without its steps (the caller counts them and has checked its nesting).
    ir::Value leaf_value(const Code& code, const ir::Value* state, const ir::Value* slots, ir::ConstId self) const;
    // ... with its steps.
    ir::Value leaf(const Code& code, const ir::Value* state, const ir::Value* slots, ir::ConstId self) {
        count_steps(static_cast<std::uint64_t>(leaf_steps(code.kind)));
        return leaf_value(code, state, slots, self);
    }
    // A compare_leaves node (the caller has checked the nesting of its operands).
    bool compare_leaves(const Code& code, const ir::Value* state, const ir::Value* slots, ir::ConstId self);
    // An arithmetic_leaves node (the caller has checked the nesting of its operands).
    ir::Value arithmetic_leaves(ir::ExprId id, const ir::Value* state, const ir::Value* slots, ir::ConstId self);
    // An and/or chain at nesting `depth`.
    ir::Value chain(const Code& code, const ir::Value* state, ir::Value* slots, ir::ConstId self, int depth);
    ir::Value read_many(ir::ExprId id, const ir::Value* state, ir::Value* slots, ir::ConstId self, int depth);
    ir::Value call(ir::ExprId id, const ir::Value* state, ir::Value* slots, ir::ConstId self, int depth);
    // The instance a table gives argument `arg` (throws as instance_of when it is outside the type).
    ir::InstanceId table_instance(std::int32_t table, std::int32_t size, ir::AttrId attribute, ir::Value arg) const {
        if (arg >= 0 && arg < size) {
            const std::int32_t instance = tables_[table + arg];
            if (instance >= 0) return instance;
        }
        return instance_of(attribute, &arg, 1);
    }
    void collect_effect(std::int32_t effect, const ir::Value* from, ir::Value* slots, ir::ConstId self,
                        std::vector<Write>& out, int depth);
    [[noreturn]] void fail_at(ir::ExprId id, const std::string& what) const;
    // result_of's error: the overflow or the value outside the instance's type.
    [[noreturn, gnu::cold]] void fail_result(const Write& w, ir::Value current) const;
    void count_step() {
        if ((++steps_ % steps_per_check) == 0 && on_steps_) on_steps_();
    }
    // `n` steps at once, with `on_steps_` called at every multiple of `steps_per_check` passed,
    // the count then standing at that multiple, exactly as n count_step() calls would.
    void count_steps(std::uint64_t n) {
        const std::uint64_t before = steps_;
        steps_ += n;
        if (before % steps_per_check + n >= steps_per_check) pass_checks(before);
    }
    void pass_checks(std::uint64_t before);

    const Program& program_;
    const ir::Domain& domain_;
    const Code* code_;              // program_'s arrays
    const std::int32_t* children_;
    const std::int32_t* tables_;
    const std::vector<HostFunction>& functions_;
    std::vector<std::uint32_t> write_stamp_;  // per instance: the collect_writes call that wrote it
    std::uint32_t write_generation_ = 0;
    std::uint64_t steps_ = 0;
    std::function<void()> on_steps_;
};

} // namespace hatp::planner
