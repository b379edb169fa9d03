#include "planner/evaluator.hpp"

#include <algorithm>
#include <exception>
#include <new>
#include <string>

namespace hatp::planner {

using ir::Expr;
using ir::Value;

namespace {
// Source nesting deeper than this is refused rather than risking the stack (the parser accepts
// far less in practice).
constexpr int max_nesting = 1000;

// Evaluator::instance_of without its error, taken inline on the hot paths: -1 when an argument
// is outside its parameter's type (instance_of then says which).
inline std::int64_t instance_or_none(const ir::Attribute& attr, const Value* args, std::size_t count) {
    std::int64_t index = 0;
    for (std::size_t p = 0; p < count && p < attr.params.size(); ++p) {
        const auto& positions = attr.domain_position[p];
        const Value v = args[p];
        if (v < 0 || v >= static_cast<Value>(positions.size())) return -1;
        const std::int32_t position = positions[static_cast<std::size_t>(v)];
        if (position < 0) return -1;
        index = index * static_cast<std::int64_t>(attr.params[p].domain.size()) + position;
    }
    return attr.first_instance + index;
}
} // namespace

Evaluator::Evaluator(const Program& program, const std::vector<HostFunction>& functions)
    : program_(program),
      domain_(program.domain()),
      code_(program.codes()),
      children_(program.children()),
      tables_(program.instance_tables()),
      functions_(functions),
      write_stamp_(program.domain().instances.size(), 0) {}

void Evaluator::pass_checks(std::uint64_t before) {
    const std::uint64_t after = steps_;
    for (std::uint64_t mark = (before / steps_per_check + 1) * steps_per_check; mark <= after; mark += steps_per_check) {
        steps_ = mark;
        if (on_steps_) on_steps_();
    }
    steps_ = after;
}

bool Evaluator::value_in_type(const ir::Type& type, Value value) const {
    if (type.is_int()) return true;
    if (type.is_bool()) return value == 0 || value == 1;
    if (value < 0 || value >= static_cast<Value>(domain_.constants.size())) return false;
    return type.contains(domain_.constants[static_cast<std::size_t>(value)].type);
}

std::string Evaluator::type_text(const ir::Type& type) const { return domain_.type_text(type); }

std::string Evaluator::value_text(Value value) const {
    if (value >= 0 && value < static_cast<Value>(domain_.constants.size()))
        return std::to_string(value) + " (" + domain_.constants[static_cast<std::size_t>(value)].name + ")";
    return std::to_string(value);
}

void Evaluator::fail_at(ir::ExprId id, const std::string& what) const {
    throw RuntimeError{what + " (at byte " + std::to_string(domain_.exprs[static_cast<std::size_t>(id)].source_begin) + ")"};
}

ir::InstanceId Evaluator::instance_of(ir::AttrId attribute, const Value* args, std::size_t count) const {
    const auto& attr = domain_.attributes[static_cast<std::size_t>(attribute)];
    std::int64_t index = 0;
    for (std::size_t p = 0; p < count && p < attr.params.size(); ++p) {
        const auto& positions = attr.domain_position[p];
        const Value v = args[p];
        const std::int32_t position =
            (v >= 0 && v < static_cast<Value>(positions.size())) ? positions[static_cast<std::size_t>(v)] : -1;
        if (position < 0)
            throw RuntimeError{"argument " + std::to_string(p + 1) + " of `" + attr.name + "` is " + value_text(v) +
                               ", outside its type `" + type_text(attr.params[p].type) + "`"};
        // Mixed radix: the first parameter is the most significant digit.
        index = index * static_cast<std::int64_t>(attr.params[p].domain.size()) + position;
    }
    return attr.first_instance + static_cast<ir::InstanceId>(index);
}

inline Value Evaluator::leaf_value(const Code& code, const Value* state, const Value* slots, ir::ConstId self) const {
    switch (code.kind) {
    case Code::Kind::constant: return code.value;
    case Code::Kind::slot: return slots[code.a];
    case Code::Kind::self: return self;
    case Code::Kind::read: return state[code.value];
    default: break;
    }
    // read1: its argument is a plain leaf.
    const Code& arg = code_[code.a];
    const Value v = arg.kind == Code::Kind::constant ? arg.value
                    : arg.kind == Code::Kind::slot   ? slots[arg.a]
                    : arg.kind == Code::Kind::self   ? self
                                                     : state[arg.value];
    return state[table_instance(code.b, code.c, code.d, v)];
}

// The same checks, steps and value as run: a leaf at nesting `depth` (a read1's argument one
// deeper) is within the bound, and evaluating it can fail only the way run's would.
[[gnu::always_inline]] inline Value Evaluator::operand(ir::ExprId id, const Value* state, Value* slots, ir::ConstId self, int depth) {
    const Code& code = code_[id];
    if (is_leaf(code.kind) && depth + leaf_steps(code.kind) - 1 <= max_nesting) return leaf(code, state, slots, self);
    return run(id, state, slots, self, depth);
}

namespace {
// `a op b` for `+`, `-` and `*` into `result`; false when it overflows.
inline bool arithmetic_fits(Expr::Op op, Value a, Value b, Value& result) {
    if (op == Expr::Op::add) return !__builtin_add_overflow(a, b, &result);
    if (op == Expr::Op::sub) return !__builtin_sub_overflow(a, b, &result);
    return !__builtin_mul_overflow(a, b, &result);
}

inline bool compare(Expr::Op op, Value a, Value b) {
    switch (op) {
    case Expr::Op::eq: return a == b;
    case Expr::Op::ne: return a != b;
    case Expr::Op::lt: return a < b;
    case Expr::Op::le: return a <= b;
    case Expr::Op::gt: return a > b;
    default: return a >= b;
    }
}
} // namespace

inline bool Evaluator::compare_leaves(const Code& code, const Value* state, const Value* slots, ir::ConstId self) {
    count_steps(static_cast<std::uint64_t>(code.c));
    const Value a = leaf_value(code_[code.a], state, slots, self);
    if (code.d != 0) count_steps(static_cast<std::uint64_t>(code.d));
    return compare(code.op, a, leaf_value(code_[code.b], state, slots, self));
}

inline Value Evaluator::arithmetic_leaves(ir::ExprId id, const Value* state, const Value* slots, ir::ConstId self) {
    const Code& code = code_[id];
    count_step();
    const Value a = leaf(code_[code.a], state, slots, self);
    const Value b = leaf(code_[code.b], state, slots, self);
    Value r = 0;
    if (!arithmetic_fits(code.op, a, b, r)) fail_at(id, "arithmetic overflow");
    return r;
}

Value Evaluator::eval(ir::ExprId expr, const Value* state, Value* slots, ir::ConstId self) {
    // At nesting 0 every operand below is within the bound.
    const Code& code = code_[expr];
    if (is_leaf(code.kind)) return leaf(code, state, slots, self);
    switch (code.kind) {
    case Code::Kind::compare_leaves: return compare_leaves(code, state, slots, self) ? 1 : 0;
    case Code::Kind::logical_and:
    case Code::Kind::logical_or: return chain(code, state, slots, self, 0);
    default: return run(expr, state, slots, self, 0);
    }
}

Value Evaluator::chain(const Code& code, const Value* state, Value* slots, ir::ConstId self, int depth) {
    // A flat chain, left to right, stopping at the first operand that decides it. The usual
    // guard literals are taken inline: reads of a fixed instance and their negations (as the IR
    // evaluator always did, without a nesting check), and comparisons of two leaves when their
    // nesting is within the bound. The steps of operands that cannot fail are counted together,
    // before anything that may fail or call out and when the chain ends: a check then runs
    // where single steps would have run it, with nothing but reads done in between.
    std::uint64_t pending = 1;  // the chain's own step
    const bool is_and = code.kind == Code::Kind::logical_and;
    const std::int32_t* operands = children_ + code.a;
    for (std::int32_t k = 0; k < code.b; ++k) {
        const Code& o = code_[operands[k]];
        bool value;
        if (o.kind == Code::Kind::read) {
            pending += 1;
            value = state[o.value] != 0;
        } else if (o.kind == Code::Kind::not_read) {
            pending += 2;
            value = state[o.value] == 0;
        } else if (o.kind == Code::Kind::compare_leaves && o.value == 0 && depth + 2 <= max_nesting) {
            pending += static_cast<std::uint64_t>(o.c);
            const Value a = leaf_value(code_[o.a], state, slots, self);
            value = compare(o.op, a, leaf_value(code_[o.b], state, slots, self));
        } else {
            count_steps(pending);
            pending = 0;
            if (o.kind == Code::Kind::compare_leaves && depth + 3 <= max_nesting)
                value = compare_leaves(o, state, slots, self);
            else
                value = operand(operands[k], state, slots, self, depth + 1) != 0;
        }
        if (value != is_and) {
            count_steps(pending);
            return is_and ? 0 : 1;
        }
    }
    count_steps(pending);
    return is_and ? 1 : 0;
}

Value Evaluator::run(ir::ExprId id, const Value* state, Value* slots, ir::ConstId self, int depth) {
    const Code& code = code_[id];
    if (depth > max_nesting) fail_at(id, "expression nested too deeply");
    switch (code.kind) {
    case Code::Kind::compare_leaves:
        if (depth + 2 <= max_nesting) return compare_leaves(code, state, slots, self) ? 1 : 0;
        break;
    case Code::Kind::logical_and:
    case Code::Kind::logical_or: return chain(code, state, slots, self, depth);
    default: break;
    }
    count_step();
    auto sub = [&](ir::ExprId child) __attribute__((always_inline)) { return operand(child, state, slots, self, depth + 1); };
    switch (code.kind) {
    case Code::Kind::constant: return code.value;
    case Code::Kind::slot: return slots[code.a];
    case Code::Kind::self: return self;
    case Code::Kind::read: return state[code.value];
    case Code::Kind::read1: {
        const Value arg = sub(code.a);
        return state[table_instance(code.b, code.c, code.d, arg)];
    }
    case Code::Kind::read_n: return read_many(id, state, slots, self, depth);
    case Code::Kind::call: return call(id, state, slots, self, depth);
    case Code::Kind::logical_not:
    case Code::Kind::not_read: return sub(code.a) == 0 ? 1 : 0;
    case Code::Kind::negate: {
        const Value v = sub(code.a);
        Value r = 0;
        if (__builtin_sub_overflow(Value{0}, v, &r)) fail_at(id, "arithmetic overflow in negation");
        return r;
    }
    case Code::Kind::arithmetic:
    case Code::Kind::arithmetic_leaves: {
        const Value a = sub(code.a);
        const Value b = sub(code.b);
        Value r = 0;
        if (!arithmetic_fits(code.op, a, b, r)) fail_at(id, "arithmetic overflow");
        return r;
    }
    case Code::Kind::compare:
    case Code::Kind::compare_leaves: {
        const Value a = sub(code.a);
        return compare(code.op, a, sub(code.b)) ? 1 : 0;
    }
    case Code::Kind::logical_and:
    case Code::Kind::logical_or: break;  // taken above
    case Code::Kind::exists:
    case Code::Kind::forall: {
        const bool want = code.kind == Code::Kind::exists;
        for (const auto c : domain_.domains[static_cast<std::size_t>(code.c)]) {
            slots[code.b] = c;
            if ((sub(code.a) != 0) == want) return want ? 1 : 0;
        }
        return want ? 0 : 1;
    }
    }
    fail_at(id, "unknown expression");
}

Value Evaluator::read_many(ir::ExprId id, const Value* state, Value* slots, ir::ConstId self, int depth) {
    const Code& code = program_.code(id);
    Value args[16];
    std::vector<Value> many;
    Value* buffer = args;
    if (code.b > 16) {
        many.resize(static_cast<std::size_t>(code.b));
        buffer = many.data();
    }
    const std::int32_t* operands = children_ + code.a;
    for (std::int32_t k = 0; k < code.b; ++k) buffer[k] = operand(operands[k], state, slots, self, depth + 1);
    const auto count = static_cast<std::size_t>(code.b);
    const std::int64_t instance = instance_or_none(domain_.attributes[static_cast<std::size_t>(code.d)], buffer, count);
    return state[instance >= 0 ? instance : instance_of(code.d, buffer, count)];
}

Value Evaluator::call(ir::ExprId id, const Value* state, Value* slots, ir::ConstId self, int depth) {
    const Code& code = program_.code(id);
    const auto index = static_cast<std::size_t>(code.d);
    const auto& fn = domain_.functions[index];
    if (index >= functions_.size() || !functions_[index])
        fail_at(id, "extern function `" + fn.name + "` has no implementation");
    std::vector<std::int64_t> args(static_cast<std::size_t>(code.b));
    const std::int32_t* operands = children_ + code.a;
    for (std::int32_t k = 0; k < code.b; ++k) {
        const auto at = static_cast<std::size_t>(k);
        args[at] = operand(operands[k], state, slots, self, depth + 1);
        if (at < fn.params.size() && !value_in_type(fn.params[at].type, args[at]))
            fail_at(id, "argument " + std::to_string(k + 1) + " of `" + fn.name + "` is " + value_text(args[at]) +
                            ", outside its type `" + type_text(fn.params[at].type) + "`");
    }
    Value result = 0;
    try {
        result = functions_[index](args);
    } catch (const std::bad_alloc&) {
        throw;
    } catch (const std::exception& host_error) {
        // The host's function failed: a run-time error of this branch, not of the planner.
        fail_at(id, "extern function `" + fn.name + "` failed: " + host_error.what());
    } catch (...) {
        fail_at(id, "extern function `" + fn.name + "` failed with an exception that is not a std::exception");
    }
    if (!value_in_type(fn.result, result))
        fail_at(id, "extern function `" + fn.name + "` returned " + value_text(result) + ", outside its type `" +
                        type_text(fn.result) + "`");
    return result;
}

void Evaluator::collect_writes(const ir::Action& action, const Value* from, Value* slots, ir::ConstId self,
                               std::vector<Write>& out) {
    out.clear();
    if (++write_generation_ == 0) {  // wrapped: forget every old stamp
        std::fill(write_stamp_.begin(), write_stamp_.end(), 0);
        write_generation_ = 1;
    }
    for (const auto effect : action.effects) collect_effect(effect, from, slots, self, out, 0);
}

void Evaluator::collect_effect(std::int32_t index, const Value* from, Value* slots, ir::ConstId self,
                               std::vector<Write>& out, int depth) {
    const EffectCode& code = program_.effect(index);
    if (depth > max_nesting) throw RuntimeError{"effects nested too deeply"};
    count_step();
    switch (code.kind) {
    case ir::Effect::Kind::assign:
    case ir::Effect::Kind::add:
    case ir::Effect::Kind::subtract: {
        ir::InstanceId instance = code.instance;
        if (code.target == EffectCode::Target::table1) {
            instance = table_instance(code.table, code.table_size, code.attribute, operand(code.arg, from, slots, self, depth + 1));
        } else if (code.target == EffectCode::Target::general) {
            Value args[16];
            std::vector<Value> many;
            Value* buffer = args;
            const auto count = static_cast<std::size_t>(code.arg_count);
            if (count > 16) {
                many.resize(count);
                buffer = many.data();
            }
            const std::int32_t* operands = children_ + code.args;
            for (std::size_t k = 0; k < count; ++k) buffer[k] = operand(operands[k], from, slots, self, depth + 1);
            const auto& attr = domain_.attributes[static_cast<std::size_t>(code.attribute)];
            const std::int64_t found = instance_or_none(attr, buffer, count);
            instance = attr.params.empty() ? attr.first_instance
                       : found >= 0        ? static_cast<ir::InstanceId>(found)
                                           : instance_of(code.attribute, buffer, count);
        }
        // The value at nesting depth + 1; an arithmetic_leaves node's operands one and two deeper.
        const Value value = code_[code.value].kind == Code::Kind::arithmetic_leaves && depth + 3 <= max_nesting
                                ? arithmetic_leaves(code.value, from, slots, self)
                                : operand(code.value, from, slots, self, depth + 1);
        auto& stamp = write_stamp_[static_cast<std::size_t>(instance)];
        if (stamp == write_generation_)
            throw RuntimeError{"two assignments to `" + domain_.instances[static_cast<std::size_t>(instance)].text +
                               "` in one action"};
        stamp = write_generation_;
        out.push_back(Write{instance, code.kind, value});
        return;
    }
    case ir::Effect::Kind::if_else: {
        const ir::Effect& effect = domain_.effects[static_cast<std::size_t>(index)];
        const bool condition = run(effect.condition, from, slots, self, depth + 1) != 0;
        for (const auto e : condition ? effect.then_effects : effect.else_effects)
            collect_effect(e, from, slots, self, out, depth + 1);
        return;
    }
    case ir::Effect::Kind::forall: {
        const ir::Effect& effect = domain_.effects[static_cast<std::size_t>(index)];
        for (const auto c : domain_.domains[static_cast<std::size_t>(effect.quantifier_domain)]) {
            slots[effect.slot] = c;
            for (const auto e : effect.then_effects) collect_effect(e, from, slots, self, out, depth + 1);
        }
        return;
    }
    }
}

void Evaluator::perform(const std::vector<Write>& writes, std::vector<Value>& target) const {
    for (const auto& w : writes) {
        auto& slot = target[static_cast<std::size_t>(w.instance)];
        slot = result_of(w, slot);
    }
}

void Evaluator::fail_result(const Write& w, Value slot) const {
    Value result = w.value;
    if (w.kind == ir::Effect::Kind::add && __builtin_add_overflow(slot, w.value, &result))
        throw RuntimeError{"arithmetic overflow in `" + domain_.instances[static_cast<std::size_t>(w.instance)].text +
                           " += " + std::to_string(w.value) + "`"};
    if (w.kind == ir::Effect::Kind::subtract && __builtin_sub_overflow(slot, w.value, &result))
        throw RuntimeError{"arithmetic overflow in `" + domain_.instances[static_cast<std::size_t>(w.instance)].text +
                           " -= " + std::to_string(w.value) + "`"};
    throw RuntimeError{"`" + domain_.instances[static_cast<std::size_t>(w.instance)].text + "` cannot be " +
                       domain_.value_text(w.instance, result) + ", outside its type `" +
                       type_text(domain_.instance_type(w.instance)) + "`"};
}

} // namespace hatp::planner
