// Stage 4 of the checker (see checker.hpp): communication, costs, problems and sweeps.
#include "semantics/checker.hpp"

#include "semantics/limits.hpp"

#include <fmt/ranges.h>

#include <algorithm>

namespace hatp::sema::detail {

void Checker::lower_problems() {
    // Communication channel and costs.
    ir_->channel.about_instance.assign(ir_->instances.size(), false);
    const syntax::Decl* channel_decl = nullptr;
    for (const auto& decl : module_.decls) {
        if (const auto* c = std::get_if<syntax::CommunicateDecl>(&decl.body)) {
            int from = resolve_agent(c->from);
            int to = resolve_agent(c->to);
            // X8.4: the human-to-robot direction is accepted and checked, but the planner has no
            // use for it (the robot knows the truth); it is not the channel.
            const bool to_robot = from == ir::human && to == ir::robot;
            ir::Channel unused_channel;
            unused_channel.about_instance.assign(ir_->instances.size(), false);
            ir::Channel& channel = to_robot ? unused_channel : ir_->channel;
            if (to_robot) {
                report(Severity::warning, code::unused_channel, "the planner only uses the robot-to-human channel: `communicate human -> robot` has no effect", decl.span);
            } else {
                if (channel_decl) {
                    auto& d = error(code::second_communicate, "a second `communicate` declaration: one channel, from the robot to the human, is supported", decl.keyword_span);
                    d.notes.push_back({"the channel is declared here", channel_decl->span});
                    continue;
                }
                channel_decl = &decl;
                if (from >= 0 && to >= 0 && !(from == ir::robot && to == ir::human))
                    error(code::communicate_with_itself, "communication goes from the controllable agent to the uncontrollable one (`communicate ROBOT -> HUMAN`)", decl.span);
                channel.exists = true;
            }
            if (c->cost.size() > 1) error(code::clause_twice, "`cost` is given twice in `communicate`", c->cost[1].span);
            if (!c->cost.empty()) {
                if (c->cost[0].value < 0) error(code::negative_cost, fmt::format("a cost must be 0 or more, found {}", c->cost[0].value), c->cost[0].span);
                else channel.cost = c->cost[0].value;
            }
            if (!c->has_about) {
                channel.about_instance.assign(ir_->instances.size(), true);
            } else {
                for (const auto& name : c->about) {
                    auto a = attributes_.find(name.text);
                    if (a == attributes_.end()) {
                        auto& d = error(code::unknown_attribute, fmt::format("`communicate … about` an unknown attribute `{}`", name.text), name.span);
                        suggest_from(d, name.text, NameSet::attributes);
                        continue;
                    }
                    reference(name.span, a->second.symbol);
                    const ir::Attribute& attr = ir_->attributes[static_cast<std::size_t>(a->second.id)];
                    for (std::int32_t n = 0; n < attr.instance_count; ++n)
                        channel.about_instance[static_cast<std::size_t>(attr.first_instance + n)] = true;
                }
            }
        } else if (const auto* c = std::get_if<syntax::CostDecl>(&decl.body)) {
            int role = resolve_agent(c->agent);
            if (role < 0) continue;
            if (c->value.value < 0) {
                error(code::negative_cost, fmt::format("a cost must be 0 or more, found {}", c->value.value), c->value.span);
                continue;
            }
            if (c->kind == syntax::CostDecl::Kind::delay) {
                // Only the controllable agent delays (planning.md §9.4): a human DELAY cost would be dead text.
                if (role != ir::robot) {
                    error(code::delay_for_uncontrollable,
                          fmt::format("`cost delay` is for the controllable agent: `{}` is uncontrollable and never delays", c->agent.text),
                          c->agent.span);
                    continue;
                }
                ir_->delay_cost = c->value.value;
                continue;
            }
            (c->kind == syntax::CostDecl::Kind::wait ? ir_->wait_cost : ir_->idle_cost)[role] = c->value.value;
        }
    }

    for (const auto* p : problem_decls_) {
        ir::Problem problem;
        problem.name = p->name.text;
        const std::size_t n = ir_->instances.size();
        std::vector<bool> set(n, false);
        std::vector<Span> set_at(n);
        problem.truth.assign(n, 0);
        // Defaults.
        std::vector<bool> has_default(n, false);
        for (auto& [_, info] : attributes_) {
            if (!info.decl->default_value) continue;
            const ir::Attribute& attr = ir_->attributes[static_cast<std::size_t>(info.id)];
            // An invalid default is reported once; its instances count as given so the mistake
            // is not reported again as missing values.
            for (std::int32_t k = 0; k < attr.instance_count; ++k) has_default[static_cast<std::size_t>(attr.first_instance + k)] = true;
            auto v = constant_value(*info.decl->default_value);
            if (!v) continue;
            if (!value_in_type(attr.type, v->second, v->first)) {
                if (p == problem_decls_.front())
                    error(code::value_outside_type, fmt::format("the default of `{}` is not {}", attr.name, a_type(attr.type)),
                          info.decl->default_value->span);
                continue;
            }
            for (std::int32_t k = 0; k < attr.instance_count; ++k) {
                problem.truth[static_cast<std::size_t>(attr.first_instance + k)] = v->first;
                has_default[static_cast<std::size_t>(attr.first_instance + k)] = true;
            }
        }
        auto assign = [&](const syntax::Assignment& as, std::vector<ir::Value>& values, std::vector<bool>& seen,
                          std::vector<Span>& seen_at, const char* where) -> std::optional<ir::InstanceId> {
            auto inst = constant_instance(as.target);
            auto v = constant_value(as.value);
            if (inst && !v) seen[static_cast<std::size_t>(*inst)] = true;  // diagnosed: not also "missing"
            if (!inst || !v) return std::nullopt;
            const ir::Type& type = ir_->instance_type(*inst);
            if (!value_in_type(type, v->second, v->first)) {
                error(code::value_outside_type,
                      fmt::format("`{}` is {}; this value is {}", ir_->instances[static_cast<std::size_t>(*inst)].text, a_type(type), a_type(v->second)),
                      as.value.span);
                seen[static_cast<std::size_t>(*inst)] = true;
                return std::nullopt;
            }
            auto i = static_cast<std::size_t>(*inst);
            if (seen[i]) {
                auto& d = error(code::instance_set_twice, fmt::format("`{}` is set twice in {}", ir_->instances[i].text, where), as.target.span);
                d.notes.push_back({"first set here", seen_at[i]});
                return std::nullopt;
            }
            seen[i] = true;
            seen_at[i] = as.target.span;
            values[i] = v->first;
            return inst;
        };
        auto clause_twice = [&](const char* what, Span second, Span first) {
            auto& d = error(code::problem_clause_twice, fmt::format("`{}` is given twice in problem `{}`", what, p->name.text), second);
            d.notes.push_back({"first given here", first});
        };
        for (std::size_t k = 0; k < p->inits.size(); ++k) {
            if (k > 0) {
                clause_twice("init", p->inits[k].span, p->inits[0].span);
                continue;
            }
            for (const auto& as : p->inits[k].assignments) assign(as, problem.truth, set, set_at, "`init`");
        }
        std::vector<std::string> missing;
        for (std::size_t i = 0; i < n; ++i)
            if (!set[i] && !has_default[i] && !ir_->instance_type(static_cast<ir::InstanceId>(i)).bases.empty()) missing.push_back(fmt::format("`{}`", ir_->instances[i].text));
        if (!missing.empty()) {
            const std::size_t shown = std::min<std::size_t>(missing.size(), 8);
            std::string list = fmt::format("{}", fmt::join(missing.begin(), missing.begin() + static_cast<std::ptrdiff_t>(shown), ", "));
            if (missing.size() > shown) list += fmt::format(" and {} more", missing.size() - shown);
            // At the `init` keyword, where the values go (at the problem's name when it has none).
            const Span where = p->inits.empty() ? p->name.span : Span{p->inits[0].span.begin, p->inits[0].span.begin + 4};
            auto& d = error(code::instances_without_value, fmt::format("problem `{}` leaves {} without a value", p->name.text, list), where);
            d.notes.push_back({p->inits.empty() ? "set them in an `init { … }` block, or give their attributes a default (`= VALUE`)"
                                                : "set them here, or give their attributes a default (`= VALUE`)",
                               std::nullopt, NoteKind::help});
        }
        for (std::size_t k = 0; k < p->beliefs.size(); ++k) {
            const auto& b = p->beliefs[k];
            int role = resolve_agent(b.agent);
            if (role < 0) continue;
            if (role == ir::robot) {
                error(code::controllable_belief, "the controllable agent's belief is the ground truth: `belief` is only for the uncontrollable agent", b.agent.span);
                continue;
            }
            bool again = false;
            for (std::size_t j = 0; j < k; ++j)
                if (p->beliefs[j].agent.text == b.agent.text) {
                    clause_twice("belief", b.span, p->beliefs[j].span);
                    again = true;
                    break;
                }
            if (again) continue;
            std::vector<ir::Value> values(n, 0);
            std::vector<bool> seen(n, false);
            std::vector<Span> seen_at(n);
            for (const auto& as : b.assignments)
                if (auto inst = assign(as, values, seen, seen_at, "this `belief`"))
                    problem.human_belief.push_back({*inst, values[static_cast<std::size_t>(*inst)]});
        }
        for (std::size_t k = 0; k < p->agendas.size(); ++k) {
            const auto& a = p->agendas[k];
            int role = resolve_agent(a.agent);
            if (role < 0) continue;
            bool again = false;
            for (std::size_t j = 0; j < k; ++j)
                if (p->agendas[j].agent.text == a.agent.text) {
                    clause_twice("agenda", a.span, p->agendas[j].span);
                    again = true;
                    break;
                }
            if (again) continue;
            Scope scope;
            scope.self_context = "a problem";
            for (const auto& call : a.subtasks) {
                auto st = compile_subtask(call, role, scope, "this agenda");
                if (!st) continue;
                ir::GroundCall g;
                g.is_action = st->is_action;
                g.target = st->target;
                bool ok = true;
                for (std::size_t j = 0; j < st->args.size(); ++j) {
                    const ir::Expr& arg = ir_->exprs[static_cast<std::size_t>(st->args[j])];
                    if (arg.op != ir::Expr::Op::constant) {
                        error(code::not_constant, "an agenda's arguments must be constants (no attribute reads or functions)", call.args[j].span);
                        ok = false;
                        continue;
                    }
                    g.args.push_back(arg.value);
                }
                if (ok) problem.agenda[role].push_back(std::move(g));
            }
        }
        for (std::size_t k = 0; k < p->firsts.size(); ++k) {
            if (k > 0) {
                clause_twice("first", p->firsts[k].span, p->firsts[0].span);
                continue;
            }
            int role = resolve_agent(p->firsts[k].agent);
            if (role >= 0) problem.first = role;
        }
        lower_goal(*p, problem);
        ir_->problems.push_back(std::move(problem));
    }
}

void Checker::lower_sweeps() {
    for (const auto& decl : module_.decls) {
        const auto* s = std::get_if<syntax::SweepDecl>(&decl.body);
        if (!s) continue;
        ir::Sweep sweep;
        sweep.name = s->name.text;
        auto base = problems_.find(s->base.text);
        if (base == problems_.end()) {
            std::vector<std::string> candidates;
            for (auto& [n, _] : problems_) candidates.push_back(n);
            auto& d = error(code::unknown_problem, fmt::format("unknown problem `{}`", s->base.text), s->base.span);
            suggest(d, s->base.text, candidates);
            continue;
        }
        reference(s->base.span, base->second);
        for (std::size_t k = 0; k < problem_decls_.size(); ++k)
            if (problem_decls_[k]->name.text == s->base.text) sweep.base_problem = static_cast<std::int32_t>(k);
        if (s->dimensions.empty()) error(code::sweep_size, fmt::format("sweep `{}` has no `vary` dimension", s->name.text), s->name.span);
        std::map<std::pair<int, ir::InstanceId>, Span> seen;
        double total = 1;
        for (const auto& v : s->dimensions) {
            ir::Dimension dim;
            dim.header = v.header;
            dim.kind = static_cast<ir::Dimension::Kind>(v.kind);
            if (v.kind == syntax::Vary::Kind::first) {
                for (const auto& a : v.agents) {
                    int role = resolve_agent(a);
                    if (role < 0) continue;
                    dim.values.push_back(role);
                    dim.value_texts.push_back(a.text);
                }
            } else {
                if (v.kind == syntax::Vary::Kind::belief) {
                    int role = resolve_agent(v.agent);
                    if (role == ir::robot) {
                        error(code::controllable_belief, "the controllable agent's belief is the ground truth: vary the uncontrollable agent's belief", v.agent.span);
                        continue;
                    }
                }
                auto inst = constant_instance(v.target);
                if (!inst) continue;
                dim.instance = *inst;
                const ir::Type& type = ir_->instance_type(*inst);
                for (const auto& e : v.values) {
                    auto val = constant_value(e);
                    if (!val) continue;
                    if (!value_in_type(type, val->second, val->first)) {
                        error(code::sweep_value_outside_type,
                              fmt::format("sweep value outside the type of `{}`, which is `{}`", ir_->instances[static_cast<std::size_t>(*inst)].text,
                                          type_text(type)),
                              e.span);
                        continue;
                    }
                    dim.values.push_back(val->first);
                    dim.value_texts.push_back(ir_->value_text(type, val->first));
                }
            }
            auto key = std::make_pair(static_cast<int>(dim.kind), dim.kind == ir::Dimension::Kind::first ? -1 : dim.instance);
            if (auto it = seen.find(key); it != seen.end()) {
                auto& d = error(code::sweep_dimension_twice, fmt::format("sweep `{}` varies `{}` twice", s->name.text, dim.header), v.span);
                d.notes.push_back({"first varied here", it->second});
                continue;
            }
            seen[key] = v.span;
            if (dim.values.empty()) continue;
            total *= static_cast<double>(dim.values.size());
            sweep.dimensions.push_back(std::move(dim));
        }
        if (total > 1e9) error(code::sweep_size, fmt::format("sweep `{}` has more than 10^9 problems", s->name.text), s->name.span);
        ir_->sweeps.push_back(std::move(sweep));
    }
}

} // namespace hatp::sema::detail
