// The search's exploration interface (search.hpp, "exploration interface"), used by the stepper.
//
// The planner proper evaluates the whole joint tree from the problem's root in one depth-first
// pass. The stepper instead stands at one state at a time: it needs that state's alternatives as
// the planner generates them (`Successors::expand`), and what the policy does there (the chain `search_from`
// leaves in its StateInfo). Both come from the same functions the planner uses, so what the stepper
// shows is the plan, not a re-implementation of it. Searching from a new state reuses every state
// already evaluated as path-independent (`Status::shared`), so stepping costs little after the
// first search.
#include "planner/search.hpp"

#include <limits>
#include <new>

namespace hatp::planner {

using ir::Value;

StateId Search::explore_root(std::optional<Failure>& error) {
    // The root state: the problem's truth and belief after the initial situation assessment.
    // `run` starts from it too.
    const ir::Problem& problem = *ctx_.problem;
    StateSpace& space = ctx_.space;
    std::vector<Value> truth = problem.truth;
    truth.resize(ctx_.domain.instances.size(), 0);
    std::vector<Value> belief = truth;
    for (const auto& [instance, value] : problem.human_belief) belief[static_cast<std::size_t>(instance)] = value;
    error.reset();
    if (ctx_.observed) {
        try {
            beliefs_.situation_assessment(truth, belief);
        } catch (const RuntimeError& e) {
            error = Failure{FailureKind::error, "", e.message};
        } catch (const LimitReached& e) {
            error = Failure{FailureKind::limit, "", e.message};
        }
    }
    Key key{};
    for (int agent : {ir::robot, ir::human}) {
        ListId list = space.empty_list();
        const auto& agenda = problem.agenda[agent];
        for (std::size_t k = agenda.size(); k-- > 0;)
            list = space.cons(
                space.intern_call(agenda[k].is_action, agenda[k].target, agenda[k].args.data(), agenda[k].args.size()), list);
        key.agenda[agent] = list;
    }
    // X2: every trigger starts armed and is checked once before the first step (after the
    // initial situation assessment).
    std::vector<Value> armed(ctx_.domain.triggers.size(), 1);
    if (!error && !ctx_.domain.triggers.empty()) {
        try {
            successors_.check_triggers(truth, belief, armed, key.agenda);
        } catch (const RuntimeError& e) {
            error = Failure{FailureKind::error, "", "checking the triggers before the first step: " + e.message};
        } catch (const LimitReached& e) {
            error = Failure{FailureKind::limit, "", e.message};
        }
    }
    key.armed = space.intern_vector(armed);
    key.truth = space.intern_vector(truth);
    key.belief = space.intern_vector(belief);
    key.turn = problem.first;
    root_key_2023_ = key;
    return intern_state(key);
}

StateId Search::explore_replace(StateId state, const std::vector<Value>& truth, std::vector<Value> belief, bool assess,
                                std::optional<Failure>& error) {
    error.reset();
    if (assess && ctx_.observed) {
        try {
            beliefs_.situation_assessment(truth, belief);
        } catch (const RuntimeError& e) {
            error = Failure{FailureKind::error, "", e.message};
            return state;
        } catch (const LimitReached& e) {
            error = Failure{FailureKind::limit, "", e.message};
            return state;
        }
    }
    Key key = decode(state);
    key.truth = ctx_.space.intern_vector(truth);
    key.belief = ctx_.space.intern_vector(belief);
    return intern_state(key);
}

StateId Search::explore_import(const Search& other, StateId state) {
    const StateSpace& their_space = other.ctx_.space;
    StateSpace& space = ctx_.space;
    const Key theirs = their_space.decode(state);
    Key key = theirs;
    std::vector<Value> values;
    their_space.load_vector(theirs.truth, values);
    key.truth = space.intern_vector(values);
    their_space.load_vector(theirs.belief, values);
    key.belief = space.intern_vector(values);
    their_space.load_vector(theirs.armed, values);
    key.armed = space.intern_vector(values);
    for (int agent : {ir::robot, ir::human}) {
        std::vector<CallId> calls;
        for (ListId list = theirs.agenda[agent]; list != their_space.empty_list(); list = their_space.tail(list))
            calls.push_back(space.intern_call(their_space.call(their_space.head(list))));
        ListId list = space.empty_list();
        for (std::size_t k = calls.size(); k-- > 0;) list = space.cons(calls[k], list);
        key.agenda[agent] = list;
    }
    return intern_state(key);
}

std::vector<std::string> Search::explore_agenda(StateId state, int agent) const {
    std::vector<std::string> calls;
    const StateSpace& space = ctx_.space;
    for (ListId list = decode(state).agenda[agent]; list != space.empty_list(); list = space.tail(list))
        calls.push_back(space.call_text(space.head(list)));
    return calls;
}

Search::ExploreAlternative Search::explore_alternative(const Edge& edge, std::vector<Step> steps_before,
                                                       VectorId truth_before, VectorId belief_before) const {
    ExploreAlternative alternative;
    alternative.steps = std::move(steps_before);
    alternative.methods = refiner_.trail_names(edge.methods);
    alternative.weight = edge.weight;
    for (std::size_t s = 0; s < edge.step_count; ++s) alternative.steps.push_back(make_step(ctx_, edge.steps[s]));
    alternative.truth = edge.step_count ? VectorId{edge.steps[edge.step_count - 1].truth} : truth_before;
    alternative.belief = edge.step_count ? VectorId{edge.steps[edge.step_count - 1].belief} : belief_before;
    switch (edge.outcome) {
    case Outcome::child:
        alternative.end = ExploreAlternative::End::state;
        alternative.state = edge.child;
        break;
    case Outcome::success: alternative.end = ExploreAlternative::End::success; break;
    case Outcome::failure:
        alternative.end = ExploreAlternative::End::failure;
        alternative.failure = ctx_.failures[edge.failure];
        break;
    }
    return alternative;
}

bool Search::explore_turn(StateId state, ExploreTurn& out, std::string& error, bool delaying) {
    if (ctx_.options.semantics == Semantics::v2023) return explore_turn_2023(state, out, error, delaying);
    out = ExploreTurn{};
    const Key key = decode(state);
    out.actor = key.turn;
    out.truth = VectorId{key.truth};
    out.belief = VectorId{key.belief};
    // Every limit counts from this request, not from the stepper's creation.
    ctx_.limits.restart();
    ctx_.eval.reset_steps();
    std::vector<Edge>& edge_stack = successors_.edges();
    const std::size_t edges_before = edge_stack.size();
    try {
        grow_info();
        if (info(state).status != Status::shared) search_from(state);
        Expansion expansion;
        successors_.expand(key, expansion);
        grow_info();
        const std::vector<Edge> edges(edge_stack.begin() + expansion.edges_begin,
                                      edge_stack.begin() + expansion.edges_end);
        edge_stack.resize(edges_before);

        std::uint32_t link = info(state).result;
        out.solved = results_.link(link).solved;
        out.value = results_.link(link).value.to_double();
        if (results_.link(link).first_failure >= 0)
            out.first_failure = ctx_.failures[static_cast<std::size_t>(results_.link(link).first_failure)];
        if (expansion.pre_failure >= 0) {
            out.failure = ctx_.failures[static_cast<std::size_t>(expansion.pre_failure)];
            return true;
        }
        if (expansion.has_pre_step) {
            out.communication = make_step(ctx_, expansion.pre_step);
            out.truth = VectorId{expansion.pre_step.truth};
            out.belief = VectorId{expansion.pre_step.belief};
            link = results_.link(link).next;  // the chain starts with the communication
        }
        if (edges.empty()) {
            out.failure = Failure{FailureKind::error, "", "no alternative to refine"};
            return true;
        }
        // The alternatives' chains, in the order of the edges (as `finish_frame` collected them).
        std::vector<std::uint32_t> heads;
        if (edges.size() == 1) {
            heads.push_back(link);
            out.selected = results_.link(link).solved ? 0 : -1;
        } else {
            const ChoiceRec& choice = results_.choice(results_.link(link).ref);
            heads = choice.heads;
            out.selected = choice.selected;
        }
        for (std::size_t k = 0; k < edges.size(); ++k) {
            const Edge& edge = edges[k];
            ExploreAlternative alternative = explore_alternative(edge, {}, out.truth, out.belief);
            if (k < heads.size()) {
                alternative.solved = results_.link(heads[k]).solved;
                alternative.value = results_.link(heads[k]).value.to_double();
            }
            out.alternatives.push_back(std::move(alternative));
        }
        return true;
    } catch (const LimitReached& limit) {
        // Run-time errors never escape a search; a limit does. Leave the search reusable.
        abandon_turn(edges_before);
        error = limit.message;
        return false;
    } catch (const std::bad_alloc&) {
        abandon_turn(edges_before);
        error = out_of_memory_message("searching from this state");
        return false;
    }
}

void Search::abandon_turn(std::size_t edges_before) {
    // The states that were on the depth-first path are unevaluated again.
    for (const Frame& frame : frames_) info(frame.state).status = Status::fresh;
    frames_.clear();
    successors_.edges().resize(edges_before);
    head_stack_.clear();
}

namespace {

Policy limit_policy(const std::string& message) {
    Policy policy;
    policy.status = PlanStatus::limit;
    policy.failure = Failure{FailureKind::limit, "", message};
    PolicyNode node;
    node.failure = policy.failure;
    policy.nodes.push_back(std::move(node));
    return policy;
}

} // namespace

Policy Search::explore_policy(StateId state, bool delaying) {
    ExploreTurn turn;
    std::string error;
    if (!explore_turn(state, turn, error, delaying)) return limit_policy(error);
    Policy policy;
    try {
        if (ctx_.options.semantics == Semantics::v2023) {
            policy = results_.build_policy(root_turn_2023_.link, decode(state));
            PolicyBuilder::summarise_2023(policy);
        } else {
            policy = results_.build_policy(info(state).result, decode(state));
        }
    } catch (const LimitReached& limit) {
        return limit_policy(limit.message);
    } catch (const std::bad_alloc&) {
        return limit_policy(out_of_memory_message("building the policy"));
    }
    policy.stats.nodes = ctx_.limits.nodes();
    policy.stats.states = ctx_.space.state_count();
    policy.stats.millis =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - ctx_.limits.started()).count();
    return policy;
}

} // namespace hatp::planner
