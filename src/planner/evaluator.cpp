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

Evaluator::Evaluator(const ir::Domain& domain, const std::vector<HostFunction>& functions)
    : domain_(domain), functions_(functions), write_stamp_(domain.instances.size(), 0) {}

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

void Evaluator::fail_at(const Expr& expr, const std::string& what) const {
    throw RuntimeError{what + " (at byte " + std::to_string(expr.source_begin) + ")"};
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

// The same checks, steps and value as eval_at.
inline Value Evaluator::operand(ir::ExprId id, const Value* state, Value* slots, ir::ConstId self, int depth) {
    const Expr& e = domain_.exprs[static_cast<std::size_t>(id)];
    if (depth <= max_nesting) {
        switch (e.op) {
        case Expr::Op::constant: count_step(); return e.value;
        case Expr::Op::variable: count_step(); return slots[e.slot];
        case Expr::Op::self: count_step(); return self;
        case Expr::Op::read: count_step(); return state[e.value];
        default: break;
        }
    }
    return eval_at(id, state, slots, self, depth);
}

Value Evaluator::eval(ir::ExprId expr, const Value* state, Value* slots, ir::ConstId self) {
    return operand(expr, state, slots, self, 0);
}

Value Evaluator::eval_at(ir::ExprId id, const Value* state, Value* slots, ir::ConstId self, int depth) {
    const Expr& e = domain_.exprs[static_cast<std::size_t>(id)];
    if (depth > max_nesting) fail_at(e, "expression nested too deeply");
    count_step();
    auto child = [&](std::int32_t k) {
        return domain_.expr_children[static_cast<std::size_t>(e.first_child + k)];
    };
    auto sub = [&](std::int32_t k) { return operand(child(k), state, slots, self, depth + 1); };
    switch (e.op) {
    case Expr::Op::constant: return e.value;
    case Expr::Op::variable: return slots[e.slot];
    case Expr::Op::self: return self;
    case Expr::Op::read: return state[e.value];
    case Expr::Op::read_indexed: {
        Value args[16];
        std::vector<Value> many;
        Value* buffer = args;
        if (e.child_count > 16) {
            many.resize(static_cast<std::size_t>(e.child_count));
            buffer = many.data();
        }
        for (std::int32_t k = 0; k < e.child_count; ++k) buffer[k] = sub(k);
        const auto count = static_cast<std::size_t>(e.child_count);
        const std::int64_t instance =
            instance_or_none(domain_.attributes[static_cast<std::size_t>(e.value)], buffer, count);
        return state[instance >= 0 ? instance : instance_of(static_cast<ir::AttrId>(e.value), buffer, count)];
    }
    case Expr::Op::call: {
        const auto index = static_cast<std::size_t>(e.value);
        const auto& fn = domain_.functions[index];
        if (index >= functions_.size() || !functions_[index])
            fail_at(e, "extern function `" + fn.name + "` has no implementation");
        std::vector<std::int64_t> args(static_cast<std::size_t>(e.child_count));
        for (std::int32_t k = 0; k < e.child_count; ++k) {
            args[static_cast<std::size_t>(k)] = sub(k);
            if (static_cast<std::size_t>(k) < fn.params.size() &&
                !value_in_type(fn.params[static_cast<std::size_t>(k)].type, args[static_cast<std::size_t>(k)]))
                fail_at(e, "argument " + std::to_string(k + 1) + " of `" + fn.name + "` is " +
                               value_text(args[static_cast<std::size_t>(k)]) + ", outside its type `" +
                               type_text(fn.params[static_cast<std::size_t>(k)].type) + "`");
        }
        Value result = 0;
        try {
            result = functions_[index](args);
        } catch (const std::bad_alloc&) {
            throw;
        } catch (const std::exception& host_error) {
            // The host's function failed: a run-time error of this branch, not of the planner.
            fail_at(e, "extern function `" + fn.name + "` failed: " + host_error.what());
        } catch (...) {
            fail_at(e, "extern function `" + fn.name + "` failed with an exception that is not a std::exception");
        }
        if (!value_in_type(fn.result, result))
            fail_at(e, "extern function `" + fn.name + "` returned " + value_text(result) + ", outside its type `" +
                           type_text(fn.result) + "`");
        return result;
    }
    case Expr::Op::logical_not: return sub(0) == 0 ? 1 : 0;
    case Expr::Op::negate: {
        const Value v = sub(0);
        Value r = 0;
        if (__builtin_sub_overflow(Value{0}, v, &r)) fail_at(e, "arithmetic overflow in negation");
        return r;
    }
    case Expr::Op::add:
    case Expr::Op::sub:
    case Expr::Op::mul: {
        const Value a = sub(0);
        const Value b = sub(1);
        Value r = 0;
        bool overflow = false;
        if (e.op == Expr::Op::add) overflow = __builtin_add_overflow(a, b, &r);
        else if (e.op == Expr::Op::sub) overflow = __builtin_sub_overflow(a, b, &r);
        else overflow = __builtin_mul_overflow(a, b, &r);
        if (overflow) fail_at(e, "arithmetic overflow");
        return r;
    }
    case Expr::Op::eq: return sub(0) == sub(1);
    case Expr::Op::ne: return sub(0) != sub(1);
    case Expr::Op::lt: return sub(0) < sub(1);
    case Expr::Op::le: return sub(0) <= sub(1);
    case Expr::Op::gt: return sub(0) > sub(1);
    case Expr::Op::ge: return sub(0) >= sub(1);
    case Expr::Op::logical_and:
    case Expr::Op::logical_or: {
        // A flat chain, left to right, stopping at the first operand that decides it. Reads of a
        // fixed instance (and their negations), the usual guard literals, are taken inline.
        const bool is_and = e.op == Expr::Op::logical_and;
        for (std::int32_t k = 0; k < e.child_count; ++k) {
            const Expr& operand = domain_.exprs[static_cast<std::size_t>(child(k))];
            bool value;
            if (operand.op == Expr::Op::read) {
                count_step();
                value = state[operand.value] != 0;
            } else if (operand.op == Expr::Op::logical_not &&
                       domain_.exprs[static_cast<std::size_t>(domain_.expr_children[static_cast<std::size_t>(operand.first_child)])].op ==
                           Expr::Op::read) {
                count_step();
                count_step();
                value = state[domain_.exprs[static_cast<std::size_t>(domain_.expr_children[static_cast<std::size_t>(operand.first_child)])].value] == 0;
            } else {
                value = sub(k) != 0;
            }
            if (value != is_and) return is_and ? 0 : 1;
        }
        return is_and ? 1 : 0;
    }
    case Expr::Op::exists:
    case Expr::Op::forall: {
        const bool want = e.op == Expr::Op::exists;
        for (const auto c : domain_.domains[static_cast<std::size_t>(e.quantifier_domain)]) {
            slots[e.slot] = c;
            if ((sub(0) != 0) == want) return want ? 1 : 0;
        }
        return want ? 0 : 1;
    }
    }
    fail_at(e, "unknown expression");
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
    const ir::Effect& effect = domain_.effects[static_cast<std::size_t>(index)];
    if (depth > max_nesting) throw RuntimeError{"effects nested too deeply"};
    count_step();
    switch (effect.kind) {
    case ir::Effect::Kind::assign:
    case ir::Effect::Kind::add:
    case ir::Effect::Kind::subtract: {
        Value args[16];
        std::vector<Value> many;
        Value* buffer = args;
        if (effect.args.size() > 16) {
            many.resize(effect.args.size());
            buffer = many.data();
        }
        for (std::size_t k = 0; k < effect.args.size(); ++k)
            buffer[k] = operand(effect.args[k], from, slots, self, depth + 1);
        const auto& attr = domain_.attributes[static_cast<std::size_t>(effect.attribute)];
        const std::int64_t found = instance_or_none(attr, buffer, effect.args.size());
        const ir::InstanceId instance = attr.params.empty() ? attr.first_instance
                                        : found >= 0        ? static_cast<ir::InstanceId>(found)
                                                            : instance_of(effect.attribute, buffer, effect.args.size());
        const Value value = operand(effect.value, from, slots, self, depth + 1);
        auto& stamp = write_stamp_[static_cast<std::size_t>(instance)];
        if (stamp == write_generation_)
            throw RuntimeError{"two assignments to `" + domain_.instances[static_cast<std::size_t>(instance)].text +
                               "` in one action"};
        stamp = write_generation_;
        out.push_back(Write{instance, effect.kind, value});
        return;
    }
    case ir::Effect::Kind::if_else: {
        const bool condition = eval_at(effect.condition, from, slots, self, depth + 1) != 0;
        for (const auto e : condition ? effect.then_effects : effect.else_effects)
            collect_effect(e, from, slots, self, out, depth + 1);
        return;
    }
    case ir::Effect::Kind::forall:
        for (const auto c : domain_.domains[static_cast<std::size_t>(effect.quantifier_domain)]) {
            slots[effect.slot] = c;
            for (const auto e : effect.then_effects) collect_effect(e, from, slots, self, out, depth + 1);
        }
        return;
    }
}

void Evaluator::perform(const std::vector<Write>& writes, std::vector<Value>& target) const {
    for (const auto& w : writes) {
        auto& slot = target[static_cast<std::size_t>(w.instance)];
        slot = result_of(w, slot);
    }
}

Value Evaluator::result_of(const Write& w, Value slot) const {
    {
        Value result = w.value;
        if (w.kind == ir::Effect::Kind::add && __builtin_add_overflow(slot, w.value, &result))
            throw RuntimeError{"arithmetic overflow in `" + domain_.instances[static_cast<std::size_t>(w.instance)].text +
                               " += " + std::to_string(w.value) + "`"};
        if (w.kind == ir::Effect::Kind::subtract && __builtin_sub_overflow(slot, w.value, &result))
            throw RuntimeError{"arithmetic overflow in `" + domain_.instances[static_cast<std::size_t>(w.instance)].text +
                               " -= " + std::to_string(w.value) + "`"};
        if (!value_in_type(domain_.instance_type(w.instance), result))
            throw RuntimeError{"`" + domain_.instances[static_cast<std::size_t>(w.instance)].text + "` cannot be " +
                               domain_.value_text(w.instance, result) + ", outside its type `" +
                               type_text(domain_.instance_type(w.instance)) + "`"};
        return result;
    }
}

} // namespace hatp::planner
