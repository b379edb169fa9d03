#include "planner/successors.hpp"

#include <algorithm>
#include <string>
#include <vector>

namespace hatp::planner {

using ir::Value;

Successors::Successors(SearchContext& context, Refiner& refiner, Beliefs& beliefs)
    : ctx_(context),
      domain_(context.domain),
      eval_(context.eval),
      space_(context.space),
      slots_(context.slots),
      refiner_(refiner),
      beliefs_(beliefs),
      edge_stack_(SearchWorkspace::take(context.workspace, &SearchWorkspace::edges)) {
    if (SearchWorkspace* workspace = context.workspace) {
        std::vector<Value>* buffers[4] = {&next_truth_, &next_belief_, &turn_truth_, &turn_belief_};
        for (std::size_t k = 0; k < 4; ++k) {
            *buffers[k] = std::move(workspace->values[k]);
            buffers[k]->clear();  // held by no stored vector: the first load copies everything
        }
    }
}

void Successors::release_to(SearchWorkspace& workspace) {
    SearchWorkspace::keep(workspace.edges, std::move(edge_stack_));
    std::vector<Value>* buffers[4] = {&next_truth_, &next_belief_, &turn_truth_, &turn_belief_};
    for (std::size_t k = 0; k < 4; ++k) SearchWorkspace::keep(workspace.values[k], std::move(*buffers[k]));
}

void Successors::check_triggers(const std::vector<Value>& truth, const std::vector<Value>& belief,
                                std::vector<Value>& armed, ListId agenda[2]) {
    for (int agent : {ir::robot, ir::human}) {
        const auto& triggers = ctx_.index.triggers_of(agent);
        if (triggers.empty()) continue;
        const std::vector<Value>& view = agent == ir::robot ? truth : belief;
        const ir::ConstId self = domain_.agent_constant[agent];
        std::int32_t fired[64];
        std::vector<std::int32_t> many;
        std::size_t count = 0;
        for (const auto t : triggers) {
            const auto& trigger = domain_.triggers[static_cast<std::size_t>(t)];
            const bool holds = eval_.holds(trigger.condition, view.data(), slots_.data(), self);
            Value& bit = armed[static_cast<std::size_t>(t)];
            if (bit != 0 && holds) {
                bit = 0;
                if (count < 64) fired[count] = t;
                else many.push_back(t);
                ++count;
            } else if (bit == 0 && !holds) {
                bit = 1;
            }
        }
        // The first firing trigger's subtasks end up first: push from the last.
        for (std::size_t k = count; k-- > 0;) {
            const auto t = k < 64 ? fired[k] : many[k - 64];
            agenda[agent] = refiner_.push_subtasks(domain_.triggers[static_cast<std::size_t>(t)].body, view, self, agenda[agent]);
        }
    }
}

void Successors::expand(const StateKey& key, Expansion& out) {
    out.has_pre_step = false;
    out.pre_failure = -1;
    out.edges_begin = out.edges_end = static_cast<std::uint32_t>(edge_stack_.size());
    if (key.turn == ir::human) human_turn(key, out);
    else robot_turn(key, out);
}

void Successors::human_turn(const StateKey& key, Expansion& out) {
    space_.load_into(key.truth, turn_truth_, &turn_truth_held_);
    space_.load_into(key.belief, turn_belief_, &turn_belief_held_);
    StateKey current = key;
    const bool other_empty = key.agenda[ir::robot] == space_.empty_list();
    try {
        refiner_.refine(ir::human, turn_belief_, key.agenda[ir::human], other_empty, alts_believed_, key.belief);
        if (ctx_.observed && ctx_.options.communicate) {  // PlanOptions::communicate: the stepper's counterfactuals
            // Equal ids are equal vectors: refining in the truth gives the belief's alternatives.
            const bool same = key.truth == key.belief;
            if (!same) refiner_.refine(ir::human, turn_truth_, key.agenda[ir::human], other_empty, alts_truthful_, key.truth);
            const std::vector<Alt>& truthful = same ? alts_believed_ : alts_truthful_;
            if (beliefs_.refinements_differ(alts_believed_, truthful, turn_truth_, turn_belief_, same)) {
                const bool found = beliefs_.minimal_alignment(
                    turn_truth_, turn_belief_,
                    [&](const std::vector<Value>& aligned) {
                        refiner_.refine(ir::human, aligned, key.agenda[ir::human], other_empty, alts_trial_);
                        return beliefs_.refinements_differ(alts_trial_, truthful, turn_truth_, aligned);
                    },
                    chosen_);
                if (!found) {
                    const Alt& first = alts_believed_.front();
                    out.pre_failure = static_cast<std::int32_t>(ctx_.add_failure(
                        FailureKind::unresolved,
                        first.kind == AltKind::action ? space_.step_text(ir::human, space_.head(first.list))
                                                      : std::string("H:WAIT"),
                        "the human's relevant belief divergence cannot be communicated: " +
                            beliefs_.unresolved_reason(turn_truth_, turn_belief_)));
                    return;
                }
                out.has_pre_step = true;
                turn_belief_held_ = -1;
                out.pre_step = beliefs_.communication(chosen_, turn_truth_, turn_belief_, key.truth, key.belief);
                turn_belief_held_ = out.pre_step.belief;
                current.belief = out.pre_step.belief;
                current.inactive[ir::robot] = 0;  // a communication is a robot step that is neither WAIT nor IDLE
                refiner_.refine(ir::human, turn_belief_, key.agenda[ir::human], other_empty, alts_believed_, out.pre_step.belief);
            }
        }
    } catch (const RuntimeError& e) {
        out.pre_failure = static_cast<std::int32_t>(ctx_.add_failure(FailureKind::error, "H", e.message));
        return;
    } catch (const Beliefs::ActionError& e) {
        out.pre_failure = static_cast<std::int32_t>(ctx_.add_failure(FailureKind::error, space_.step_text(ir::human, e.call), e.message));
        return;
    }
    // Taking an alternative never refines, so the buffer stays valid; the edges are reserved
    // first so that references into the stack stay valid too.
    edge_stack_.resize(out.edges_begin + alts_believed_.size());
    out.edges_end = static_cast<std::uint32_t>(edge_stack_.size());
    for (std::size_t k = 0; k < alts_believed_.size(); ++k)
        take_human_alternative(current, alts_believed_[k], edge_stack_[out.edges_begin + k]);
}

bool Successors::take_non_action(int agent, const StateKey& key, const Alt& alt, Edge& edge) {
    edge.methods = alt.methods;
    // The buffers are about to change: until finish_step interns them, they hold no stored vector.
    space_.load_into(key.truth, next_truth_, &next_truth_held_);
    space_.load_into(key.belief, next_belief_, &next_belief_held_);
    next_truth_held_ = next_belief_held_ = -1;
    edge.weight = alt.weight;
    StepRec step;
    step.agent = static_cast<std::uint8_t>(agent);
    switch (alt.kind) {
    case AltKind::both_empty:
        finish_both_empty(key, agent, edge);
        return true;
    case AltKind::error:
        fail_edge(edge, FailureKind::error, space_.step_text(agent, space_.head(alt.list)), refiner_.message(alt.error));
        return true;
    case AltKind::empty:
        step.kind = StepKind::idle;
        step.cost = domain_.idle_cost[agent];
        finish_step(key, agent, step, true, next_truth_, next_belief_, alt.list, false, edge, Known::unchanged);
        return true;
    case AltKind::no_method:
        step.kind = StepKind::wait;
        step.cost = domain_.wait_cost[agent];
        finish_step(key, agent, step, true, next_truth_, next_belief_, alt.list, false, edge, Known::unchanged);
        return true;
    case AltKind::action: break;
    }
    return false;
}

void Successors::take_human_alternative(const StateKey& key, const Alt& alt, Edge& edge) {
    if (take_non_action(ir::human, key, alt, edge)) return;
    StepRec step;
    step.agent = ir::human;
    const CallId call = space_.head(alt.list);
    try {
        const auto [is_action, target] = ctx_.load_call(call);
        const auto& action = domain_.actions[static_cast<std::size_t>(target)];
        const ir::ConstId self = domain_.agent_constant[ir::human];
        if (!eval_.holds(action.pre, next_belief_.data(), slots_.data(), self)) {
            step.kind = StepKind::wait;
            step.cost = domain_.wait_cost[ir::human];
            finish_step(key, ir::human, step, true, next_truth_, next_belief_, alt.list, false, edge, Known::unchanged);
            return;
        }
        // Equal ids are equal vectors: what holds in the belief holds in the truth, and the
        // action writes the same in both (the same first run-time error too).
        const bool same = key.truth == key.belief;
        if (!same) {
            ctx_.load_call(call);
            if (!eval_.holds(action.pre, next_truth_.data(), slots_.data(), self)) {
                fail_edge(edge, FailureKind::na, space_.step_text(ir::human, call),
                          "`" + space_.call_text(call) + "` is not applicable in the true state");
                return;
            }
        }
        const std::int64_t cost = beliefs_.action_cost(call, next_belief_);  // X6: in the actor's own state
        std::vector<Write>& writes_truth = beliefs_.writes.truth;
        std::vector<Write>& writes_belief = beliefs_.writes.belief;
        ctx_.load_call(call);
        eval_.collect_writes(action, next_belief_.data(), slots_.data(), self, writes_belief);
        if (same) {
            writes_truth = writes_belief;
        } else {
            ctx_.load_call(call);
            eval_.collect_writes(action, next_truth_.data(), slots_.data(), self, writes_truth);
        }
        eval_.perform(writes_belief, next_belief_);
        eval_.perform(writes_truth, next_truth_);
        if (ctx_.observed) beliefs_.situation_assessment(next_truth_, next_belief_, beliefs_.assessment_candidates(key));
        step.kind = StepKind::action;
        step.call = call;
        step.cost = cost;
        // Equal vectors with the same writes, then the human sees the truth where it is: equal still.
        finish_step(key, ir::human, step, false, next_truth_, next_belief_, space_.tail(alt.list), false, edge,
                    same ? Known::belief_is_truth : Known::truth_written);
    } catch (const RuntimeError& e) {
        fail_edge(edge, FailureKind::error, space_.step_text(ir::human, call), e.message);
    }
}

void Successors::robot_turn(const StateKey& key, Expansion& out) {
    space_.load_into(key.truth, turn_truth_, &turn_truth_held_);
    try {
        refiner_.refine(ir::robot, turn_truth_, key.agenda[ir::robot], key.agenda[ir::human] == space_.empty_list(),
                        alts_believed_, key.truth);
    } catch (const RuntimeError& e) {
        out.pre_failure = static_cast<std::int32_t>(ctx_.add_failure(FailureKind::error, "R", e.message));
        return;
    }
    edge_stack_.resize(out.edges_begin + alts_believed_.size());
    out.edges_end = static_cast<std::uint32_t>(edge_stack_.size());
    for (std::size_t k = 0; k < alts_believed_.size(); ++k)
        take_robot_alternative(key, alts_believed_[k], edge_stack_[out.edges_begin + k]);
}

void Successors::take_robot_alternative(const StateKey& key, const Alt& alt, Edge& edge) {
    if (take_non_action(ir::robot, key, alt, edge)) return;
    StepRec step;
    step.agent = ir::robot;
    const CallId call = space_.head(alt.list);
    std::vector<Write>& writes_truth = beliefs_.writes.truth;
    std::vector<Write>& writes_belief = beliefs_.writes.belief;
    try {
        bool communicated = false;
        // Effects compared and found equal with the action applicable in both states: the
        // writes in the truth and in the belief are already collected.
        bool differs = false, compared_equal = false;
        if (ctx_.observed && ctx_.options.communicate) {
            differs = beliefs_.effects_differ(call, next_truth_, next_belief_, key.truth == key.belief);
            compared_equal = !differs && beliefs_.writes.ready;
        }
        if (differs) {
            const std::vector<Value> truth = next_truth_;
            const bool found = beliefs_.minimal_alignment(
                truth, next_belief_,
                [&](const std::vector<Value>& aligned) { return beliefs_.effects_differ(call, truth, aligned); }, chosen_);
            if (!found) {
                fail_edge(edge, FailureKind::unresolved, space_.step_text(ir::robot, call),
                          "the effects of `" + space_.call_text(call) +
                              "` differ in the human's belief, and no communication can align them: " +
                              beliefs_.unresolved_reason(truth, next_belief_));
                return;
            }
            edge.steps[0] = beliefs_.communication(chosen_, next_truth_, next_belief_, key.truth, key.belief);
            edge.step_count = 1;
            communicated = true;
        }
        const auto [is_action, target] = ctx_.load_call(call);
        const auto& action = domain_.actions[static_cast<std::size_t>(target)];
        const ir::ConstId self = domain_.agent_constant[ir::robot];
        if (!compared_equal) {
            if (!eval_.holds(action.pre, next_truth_.data(), slots_.data(), self)) {
                step.kind = StepKind::wait;
                step.cost = domain_.wait_cost[ir::robot];
                finish_step(key, ir::robot, step, true, next_truth_, next_belief_, alt.list, communicated, edge,
                            communicated ? Known::nothing : Known::unchanged);
                return;
            }
            ctx_.load_call(call);
            if (!eval_.holds(action.pre, next_belief_.data(), slots_.data(), self)) {
                fail_edge(edge, FailureKind::na, space_.step_text(ir::robot, call),
                          "`" + space_.call_text(call) + "` is not applicable in the human's belief");
                return;
            }
        }
        const std::int64_t cost = beliefs_.action_cost(call, next_truth_);  // X6: in the robot's state, the truth
        if (!compared_equal) {
            ctx_.load_call(call);
            eval_.collect_writes(action, next_truth_.data(), slots_.data(), self, writes_truth);
            // The human's update is computed from its belief before the action.
            ctx_.load_call(call);
            eval_.collect_writes(action, next_belief_.data(), slots_.data(), self, writes_belief);
        }
        eval_.perform(writes_truth, next_truth_);
        bool belief_follows = false;  // the belief received every write the truth did
        // Co-presence is judged after the action: the human never sees the robot leave.
        if (!ctx_.observed || beliefs_.copresent(next_truth_)) {
            const std::size_t collected = writes_belief.size();
            // X1: watching never reveals a hidden instance.
            if (ctx_.observed)
                writes_belief.erase(std::remove_if(writes_belief.begin(), writes_belief.end(),
                                                   [&](const Write& w) { return beliefs_.hidden(w.instance); }),
                                    writes_belief.end());
            belief_follows = writes_belief.size() == collected;
            eval_.perform(writes_belief, next_belief_);
        }
        if (ctx_.observed) beliefs_.situation_assessment(next_truth_, next_belief_, beliefs_.assessment_candidates(key));
        step.kind = StepKind::action;
        step.call = call;
        step.cost = cost;
        // Equal vectors (then nothing was communicated) given the same writes stay equal.
        const bool equal = key.truth == key.belief && belief_follows;
        finish_step(key, ir::robot, step, false, next_truth_, next_belief_, space_.tail(alt.list), communicated, edge,
                    equal ? Known::belief_is_truth : Known::truth_written);
    } catch (const RuntimeError& e) {
        edge.step_count = 0;
        fail_edge(edge, FailureKind::error, space_.step_text(ir::robot, call), e.message);
    } catch (const Beliefs::ActionError& e) {
        edge.step_count = 0;
        fail_edge(edge, FailureKind::error, space_.step_text(ir::robot, call), e.message);
    }
}

void Successors::finish_step(const StateKey& key, int actor, StepRec step, bool inactive, std::vector<Value>& truth,
                             std::vector<Value>& belief, ListId actor_agenda, bool robot_communicated, Edge& edge,
                             Known known) {
    StateKey next = key;
    next.agenda[actor] = actor_agenda;
    if (known == Known::truth_written || known == Known::belief_is_truth) {
        // The truth holds key.truth's values but where the action wrote: only those chunks change.
        written_chunks_.clear();
        for (const Write& w : beliefs_.writes.truth)
            written_chunks_.push_back(static_cast<std::uint32_t>(w.instance) / static_cast<std::uint32_t>(VectorStore::chunk_size));
        std::sort(written_chunks_.begin(), written_chunks_.end());
        written_chunks_.erase(std::unique(written_chunks_.begin(), written_chunks_.end()), written_chunks_.end());
    }
    step.truth = known == Known::unchanged ? key.truth
                 : known == Known::nothing ? space_.intern_vector(truth, key.truth)
                                           : space_.intern_vector(truth, key.truth, &written_chunks_);
    step.belief = known == Known::unchanged ? key.belief
                  : known == Known::belief_is_truth ? step.truth
                                                    : space_.intern_vector(belief, key.belief);
    if (&truth == &next_truth_) next_truth_held_ = step.truth;
    if (&belief == &next_belief_) next_belief_held_ = step.belief;
    edge.steps[edge.step_count++] = step;
    if (robot_communicated) next.inactive[ir::robot] = 0;
    next.inactive[actor] = inactive ? std::min(next.inactive[actor] + 1, 2) : 0;
    // X2: triggers fire on the rising edge of their condition.
    try {
        if (!domain_.triggers.empty()) {
            space_.load_vector(key.armed, armed_scratch_);
            check_triggers(truth, belief, armed_scratch_, next.agenda);
            next.armed = space_.intern_vector(armed_scratch_);
        }
    } catch (const RuntimeError& e) {
        fail_edge(edge, FailureKind::error, make_step(ctx_, step).text(), e.message);
        return;
    }
    if (next.inactive[ir::robot] >= 2 && next.inactive[ir::human] >= 2) {
        fail_edge(edge, FailureKind::idl, make_step(ctx_, step).text(),
                  "both agents are inactive: the robot " + refiner_.inactivity_reason(ir::robot, next, truth, belief) +
                      "; the human " + refiner_.inactivity_reason(ir::human, next, truth, belief));
        return;
    }
    next.truth = step.truth;
    next.belief = step.belief;
    next.turn = 1 - actor;
    edge.outcome = Outcome::child;
    edge.child = space_.intern_state(next);
}

void Successors::fail_edge(Edge& edge, FailureKind kind, std::string step, std::string message) {
    edge.outcome = Outcome::failure;
    edge.failure = ctx_.add_failure(kind, std::move(step), std::move(message));
}

void Successors::finish_both_empty(const StateKey& key, int actor, Edge& edge) {
    edge.outcome = Outcome::success;
    if (ctx_.problem->goal == ir::no_expr) return;
    const char* agent = actor == ir::robot ? "R" : "H";
    try {
        space_.load_vector(key.truth, goal_state_);
        if (eval_.holds(ctx_.problem->goal, goal_state_.data(), slots_.data(), domain_.agent_constant[ir::robot])) return;
        fail_edge(edge, FailureKind::goal, "",
                  "the agendas are done but the goal `" + ctx_.problem->goal_text + "` does not hold");
    } catch (const RuntimeError& e) {
        fail_edge(edge, FailureKind::error, agent, "evaluating the goal: " + e.message);
    }
}

// §9.1: the robot refines in the truth; while the action of some alternative has effects that
// differ in the human's belief, the first such alternative's smallest communication is made, as
// a step shared by every alternative of the turn. The truth, and with it the robot's refinement,
// does not change with a communication, so "starting the turn again" re-checks the same
// alternatives against the aligned belief.
void Successors::robot_turn_2023(const StateKey& key, std::vector<StepRec>& communications, StateKey& turn_key,
                                 std::int32_t& pre_failure, std::uint32_t edges_begin) {
    std::vector<Value>& truth = truth_2023_;
    std::vector<Value>& belief = belief_2023_;
    space_.load_vector(key.truth, truth);
    space_.load_vector(key.belief, belief);
    StateKey current = key;
    turn_key = key;
    try {
        // The truth is stored vector key.truth (communications change the belief only): the
        // guard cache applies.
        refiner_.refine(ir::robot, truth, key.agenda[ir::robot], key.agenda[ir::human] == space_.empty_list(), alts_believed_,
                        key.truth);
        if (ctx_.observed && ctx_.options.communicate) {
            for (;;) {
                const Alt* differing = nullptr;
                for (const Alt& alt : alts_believed_)
                    if (alt.kind == AltKind::action && beliefs_.effects_differ(space_.head(alt.list), truth, belief)) {
                        differing = &alt;
                        break;
                    }
                if (!differing) break;
                const CallId call = space_.head(differing->list);
                const bool found = beliefs_.action_alignment(call, truth, belief, chosen_);
                if (!found) {
                    pre_failure = static_cast<std::int32_t>(ctx_.add_failure(
                        FailureKind::unresolved, space_.step_text(ir::robot, call),
                        "the effects of `" + space_.call_text(call) +
                            "` differ in the human's belief, and no communication can "
                            "align them: " + beliefs_.unresolved_reason(truth, belief)));
                    return;
                }
                communications.push_back(beliefs_.communication(chosen_, truth, belief));
                current.belief = communications.back().belief;
                current.inactive[ir::robot] = 0;  // a communication is a robot step that is neither WAIT nor IDLE
            }
        }
    } catch (const RuntimeError& e) {
        pre_failure = static_cast<std::int32_t>(ctx_.add_failure(FailureKind::error, "R", e.message));
        return;
    } catch (const Beliefs::ActionError& e) {
        // X8.8: an error while comparing an action's effects is that action's (its step is named).
        pre_failure = static_cast<std::int32_t>(ctx_.add_failure(FailureKind::error, space_.step_text(ir::robot, e.call), e.message));
        return;
    }
    turn_key = current;
    // No alternative's effects differ any more: taking one never communicates.
    edge_stack_.resize(edges_begin + alts_believed_.size());
    for (std::size_t k = 0; k < alts_believed_.size(); ++k)
        take_robot_alternative(current, alts_believed_[k], edge_stack_[edges_begin + k]);
}

} // namespace hatp::planner
