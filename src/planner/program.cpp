#include "planner/program.hpp"

#include <map>

namespace hatp::planner {

using ir::Expr;

std::int32_t Program::table_of(ir::AttrId attribute) {
    auto& offset = table_offset_[static_cast<std::size_t>(attribute)];
    if (offset < 0) {
        const auto& attr = domain_.attributes[static_cast<std::size_t>(attribute)];
        offset = static_cast<std::int32_t>(instance_tables_.size());
        for (const std::int32_t position : attr.domain_position[0])
            instance_tables_.push_back(position < 0 ? -1 : attr.first_instance + position);
    }
    return offset;
}

Program::Program(const ir::Domain& domain)
    : domain_(domain),
      code_(domain.exprs.size()),
      effects_(domain.effects.size()),
      table_offset_(domain.attributes.size(), -1),
      constant_count_(domain.constants.size()) {
    const auto one_parameter = [&](ir::AttrId attribute) {
        return domain.attributes[static_cast<std::size_t>(attribute)].params.size() == 1;
    };
    // A leaf a read1 may take as its argument (not a read1 itself: one level of tables inline).
    const auto plain_leaf = [&](ir::ExprId id) {
        const auto op = domain.exprs[static_cast<std::size_t>(id)].op;
        return op == Expr::Op::constant || op == Expr::Op::variable || op == Expr::Op::self || op == Expr::Op::read;
    };
    // Whether expression `id` compiles to a leaf (as the loop below decides for it).
    const auto leaf_at = [&](ir::ExprId id) {
        const Expr& e = domain.exprs[static_cast<std::size_t>(id)];
        return plain_leaf(id) || (e.op == Expr::Op::read_indexed && e.child_count == 1 &&
                                  one_parameter(static_cast<ir::AttrId>(e.value)) &&
                                  plain_leaf(domain.expr_children[static_cast<std::size_t>(e.first_child)]));
    };
    const auto copy_children = [&](const Expr& e) {
        const auto first = static_cast<std::int32_t>(children_.size());
        for (std::int32_t k = 0; k < e.child_count; ++k)
            children_.push_back(domain.expr_children[static_cast<std::size_t>(e.first_child + k)]);
        return first;
    };
    const auto child = [&](const Expr& e, std::int32_t k) {
        return domain.expr_children[static_cast<std::size_t>(e.first_child + k)];
    };

    for (std::size_t i = 0; i < domain.exprs.size(); ++i) {
        const Expr& e = domain.exprs[i];
        Code& c = code_[i];
        c.op = e.op;
        switch (e.op) {
        case Expr::Op::constant: c.kind = Code::Kind::constant; c.value = e.value; break;
        case Expr::Op::variable: c.kind = Code::Kind::slot; c.a = e.slot; break;
        case Expr::Op::self: c.kind = Code::Kind::self; break;
        case Expr::Op::read: c.kind = Code::Kind::read; c.value = e.value; break;
        case Expr::Op::read_indexed:
            c.d = static_cast<std::int32_t>(e.value);
            if (leaf_at(static_cast<ir::ExprId>(i))) {
                c.kind = Code::Kind::read1;
                c.a = child(e, 0);
                c.b = table_of(c.d);
                c.c = static_cast<std::int32_t>(domain.attributes[static_cast<std::size_t>(c.d)].domain_position[0].size());
            } else {
                c.kind = Code::Kind::read_n;
                c.a = copy_children(e);
                c.b = e.child_count;
            }
            break;
        case Expr::Op::call:
            c.kind = Code::Kind::call;
            c.d = static_cast<std::int32_t>(e.value);
            c.a = copy_children(e);
            c.b = e.child_count;
            break;
        case Expr::Op::logical_not:
            c.a = child(e, 0);
            c.kind = Code::Kind::logical_not;
            if (domain.exprs[static_cast<std::size_t>(c.a)].op == Expr::Op::read) {
                c.kind = Code::Kind::not_read;
                c.value = domain.exprs[static_cast<std::size_t>(c.a)].value;
            }
            break;
        case Expr::Op::negate: c.kind = Code::Kind::negate; c.a = child(e, 0); break;
        case Expr::Op::add:
        case Expr::Op::sub:
        case Expr::Op::mul:
            c.a = child(e, 0);
            c.b = child(e, 1);
            c.kind = leaf_at(c.a) && leaf_at(c.b) ? Code::Kind::arithmetic_leaves : Code::Kind::arithmetic;
            break;
        case Expr::Op::eq:
        case Expr::Op::ne:
        case Expr::Op::lt:
        case Expr::Op::le:
        case Expr::Op::gt:
        case Expr::Op::ge:
            c.a = child(e, 0);
            c.b = child(e, 1);
            c.kind = Code::Kind::compare;
            if (leaf_at(c.a) && leaf_at(c.b)) {
                // Only a read through a table can fail (after counting its steps).
                const bool first_may_fail = !plain_leaf(c.a);
                const int first = plain_leaf(c.a) ? 1 : 2, second = plain_leaf(c.b) ? 1 : 2;
                c.kind = Code::Kind::compare_leaves;
                c.c = 1 + first + (first_may_fail ? 0 : second);
                c.d = first_may_fail ? second : 0;
                c.value = first_may_fail || !plain_leaf(c.b) ? 1 : 0;
            }
            break;
        case Expr::Op::logical_and:
        case Expr::Op::logical_or:
            c.kind = e.op == Expr::Op::logical_and ? Code::Kind::logical_and : Code::Kind::logical_or;
            c.a = copy_children(e);
            c.b = e.child_count;
            break;
        case Expr::Op::exists:
        case Expr::Op::forall:
            c.kind = e.op == Expr::Op::exists ? Code::Kind::exists : Code::Kind::forall;
            c.a = child(e, 0);
            c.b = e.slot;
            c.c = e.quantifier_domain;
            break;
        }
    }

    for (std::size_t i = 0; i < domain.effects.size(); ++i) {
        const ir::Effect& effect = domain.effects[i];
        EffectCode& code = effects_[i];
        code.kind = effect.kind;
        if (effect.kind != ir::Effect::Kind::assign && effect.kind != ir::Effect::Kind::add &&
            effect.kind != ir::Effect::Kind::subtract)
            continue;  // if/forall: the evaluator walks the IR effect's lists
        code.attribute = effect.attribute;
        code.value = effect.value;
        const auto& attr = domain.attributes[static_cast<std::size_t>(effect.attribute)];
        if (attr.params.empty() && effect.args.empty()) {
            code.target = EffectCode::Target::fixed;
            code.instance = attr.first_instance;
        } else if (attr.params.size() == 1 && effect.args.size() == 1 && plain_leaf(effect.args[0])) {
            code.target = EffectCode::Target::table1;
            code.arg = effect.args[0];
            code.table = table_of(effect.attribute);
            code.table_size = static_cast<std::int32_t>(attr.domain_position[0].size());
        } else {
            code.target = EffectCode::Target::general;
            code.args = static_cast<std::int32_t>(children_.size());
            code.arg_count = static_cast<std::int32_t>(effect.args.size());
            children_.insert(children_.end(), effect.args.begin(), effect.args.end());
        }
    }

    std::vector<Fit> per_attribute(domain.attributes.size());
    std::map<std::vector<ir::BaseTypeId>, std::int32_t> rows;  // one row per distinct type
    for (std::size_t a = 0; a < domain.attributes.size(); ++a) {
        const ir::Type& type = domain.attributes[a].type;
        Fit& fit = per_attribute[a];
        if (type.is_int()) {
            fit.kind = Fit::Kind::any;
        } else if (type.is_bool()) {
            fit.kind = Fit::Kind::boolean;
        } else {
            fit.kind = Fit::Kind::constants;
            const auto [row, added] = rows.emplace(type.bases, static_cast<std::int32_t>(admitted_.size()));
            fit.admitted = row->second;
            if (added)
                for (const auto& constant : domain.constants) admitted_.push_back(type.contains(constant.type) ? 1 : 0);
        }
    }
    fit_.reserve(domain.instances.size());
    for (const auto& instance : domain.instances) fit_.push_back(per_attribute[static_cast<std::size_t>(instance.attribute)]);
}

} // namespace hatp::planner
