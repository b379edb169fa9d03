// The search's exploration interface (search.hpp, "exploration interface"), used by the stepper.
//
// The planner proper evaluates the whole joint tree from the problem's root in one depth-first
// pass. The stepper instead stands at one state at a time: it needs that state's alternatives as
// the planner generates them (`expand`), and what the policy does there (the chain `search_from`
// leaves in `result_`). Both come from the same functions the planner uses, so what the stepper
// shows is the plan, not a re-implementation of it. Searching from a new state reuses every state
// already evaluated as path-independent (`Status::shared`), so stepping costs little after the
// first search.
#include "planner/search.hpp"

#include <limits>
#include <new>

namespace hatp::planner {

using ir::Value;

std::uint32_t Search::explore_root(std::optional<Failure>& error) {
    // The root state: the problem's truth and belief after the initial situation assessment.
    // `run` starts from it too.
    std::vector<Value> truth = problem_.truth;
    truth.resize(domain_.instances.size(), 0);
    std::vector<Value> belief = truth;
    for (const auto& [instance, value] : problem_.human_belief) belief[static_cast<std::size_t>(instance)] = value;
    error.reset();
    if (observed_) {
        try {
            situation_assessment(truth, belief);
        } catch (const RuntimeError& e) {
            error = Failure{FailureKind::error, "", e.message};
        } catch (const LimitReached& e) {
            error = Failure{FailureKind::limit, "", e.message};
        }
    }
    Key key{};
    for (int agent : {ir::robot, ir::human}) {
        std::uint32_t list = empty_list_;
        const auto& agenda = problem_.agenda[agent];
        for (std::size_t k = agenda.size(); k-- > 0;)
            list = cons(intern_call(agenda[k].is_action, agenda[k].target, agenda[k].args.data(), agenda[k].args.size()),
                        list);
        key.agenda[agent] = list;
    }
    // X2: every trigger starts armed and is checked once before the first step (after the
    // initial situation assessment).
    std::vector<Value> armed(domain_.triggers.size(), 1);
    if (!error && !domain_.triggers.empty()) {
        try {
            check_triggers(truth, belief, armed, key.agenda);
        } catch (const RuntimeError& e) {
            error = Failure{FailureKind::error, "", "checking the triggers before the first step: " + e.message};
        } catch (const LimitReached& e) {
            error = Failure{FailureKind::limit, "", e.message};
        }
    }
    key.armed = intern_vector(armed);
    key.truth = intern_vector(truth);
    key.belief = intern_vector(belief);
    key.turn = problem_.first;
    root_key_2023_ = key;
    return intern_state(key);
}

std::uint32_t Search::explore_replace(std::uint32_t state, const std::vector<Value>& truth,
                                      std::vector<Value> belief, bool assess, std::optional<Failure>& error) {
    error.reset();
    if (assess && observed_) {
        try {
            situation_assessment(truth, belief);
        } catch (const RuntimeError& e) {
            error = Failure{FailureKind::error, "", e.message};
            return state;
        } catch (const LimitReached& e) {
            error = Failure{FailureKind::limit, "", e.message};
            return state;
        }
    }
    Key key = decode(state);
    key.truth = intern_vector(truth);
    key.belief = intern_vector(belief);
    return intern_state(key);
}

std::uint32_t Search::explore_import(const Search& other, std::uint32_t state) {
    const Key theirs = other.decode(state);
    Key key = theirs;
    std::vector<Value> values;
    other.load_vector(theirs.truth, values);
    key.truth = intern_vector(values);
    other.load_vector(theirs.belief, values);
    key.belief = intern_vector(values);
    other.load_vector(theirs.armed, values);
    key.armed = intern_vector(values);
    for (int agent : {ir::robot, ir::human}) {
        std::vector<std::uint32_t> calls;
        for (std::uint32_t list = theirs.agenda[agent]; list != other.empty_list_; list = other.tail(list)) {
            const auto call = other.calls_.get(other.head(list));
            calls.push_back(calls_.intern(call.data(), call.size()));
        }
        std::uint32_t list = empty_list_;
        for (std::size_t k = calls.size(); k-- > 0;) list = cons(calls[k], list);
        key.agenda[agent] = list;
    }
    return intern_state(key);
}

std::vector<std::string> Search::explore_agenda(std::uint32_t state, int agent) const {
    std::vector<std::string> calls;
    for (std::uint32_t list = decode(state).agenda[agent]; list != empty_list_; list = tail(list))
        calls.push_back(call_text(head(list)));
    return calls;
}

Search::ExploreAlternative Search::explore_alternative(const Edge& edge, std::vector<Step> steps_before,
                                                       std::uint32_t truth_before, std::uint32_t belief_before) const {
    ExploreAlternative alternative;
    alternative.steps = std::move(steps_before);
    alternative.methods = trail_names(edge.methods);
    alternative.weight = edge.weight;
    for (std::size_t s = 0; s < edge.step_count; ++s) alternative.steps.push_back(make_step(edge.steps[s]));
    alternative.truth = edge.step_count ? edge.steps[edge.step_count - 1].truth : truth_before;
    alternative.belief = edge.step_count ? edge.steps[edge.step_count - 1].belief : belief_before;
    switch (edge.outcome) {
    case Outcome::child:
        alternative.end = ExploreAlternative::End::state;
        alternative.state = edge.target;
        break;
    case Outcome::success: alternative.end = ExploreAlternative::End::success; break;
    case Outcome::failure: {
        alternative.end = ExploreAlternative::End::failure;
        const FailureRec& f = failures_[edge.target];
        alternative.failure = Failure{f.kind, f.step, f.message};
        break;
    }
    }
    return alternative;
}

bool Search::explore_turn(std::uint32_t state, ExploreTurn& out, std::string& error, bool delaying) {
    if (options_.semantics == Semantics::v2023) return explore_turn_2023(state, out, error, delaying);
    out = ExploreTurn{};
    const Key key = decode(state);
    out.actor = key.turn;
    out.truth = key.truth;
    out.belief = key.belief;
    // Every limit counts from this request, not from the stepper's creation.
    started_ = std::chrono::steady_clock::now();
    nodes_ = 0;
    work_ = 0;
    eval_.reset_steps();
    const std::size_t edges_before = edge_stack_.size();
    try {
        if (status_[state] != Status::shared) search_from(state);
        Expansion expansion;
        expand(state, expansion);
        const std::vector<Edge> edges(edge_stack_.begin() + expansion.edges_begin,
                                      edge_stack_.begin() + expansion.edges_end);
        edge_stack_.resize(edges_before);

        std::uint32_t link = result_[state];
        out.solved = links_[link].solved;
        out.value = links_[link].value.to_double();
        if (links_[link].first_failure >= 0) {
            const FailureRec& f = failures_[static_cast<std::size_t>(links_[link].first_failure)];
            out.first_failure = Failure{f.kind, f.step, f.message};
        }
        if (expansion.pre_failure >= 0) {
            const FailureRec& f = failures_[static_cast<std::size_t>(expansion.pre_failure)];
            out.failure = Failure{f.kind, f.step, f.message};
            return true;
        }
        if (expansion.has_pre_step) {
            out.communication = make_step(expansion.pre_step);
            out.truth = expansion.pre_step.truth;
            out.belief = expansion.pre_step.belief;
            link = links_[link].next;  // the chain starts with the communication
        }
        if (edges.empty()) {
            out.failure = Failure{FailureKind::error, "", "no alternative to refine"};
            return true;
        }
        // The alternatives' chains, in the order of the edges (as `finish_frame` collected them).
        std::vector<std::uint32_t> heads;
        if (edges.size() == 1) {
            heads.push_back(link);
            out.selected = links_[link].solved ? 0 : -1;
        } else {
            const ChoiceRec& choice = choices_[links_[link].ref];
            heads = choice.heads;
            out.selected = choice.selected;
        }
        for (std::size_t k = 0; k < edges.size(); ++k) {
            const Edge& edge = edges[k];
            ExploreAlternative alternative = explore_alternative(edge, {}, out.truth, out.belief);
            if (k < heads.size()) {
                alternative.solved = links_[heads[k]].solved;
                alternative.value = links_[heads[k]].value.to_double();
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
    for (const Frame& frame : frames_) status_[frame.state] = Status::fresh;
    frames_.clear();
    edge_stack_.resize(edges_before);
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

Policy Search::explore_policy(std::uint32_t state, bool delaying) {
    ExploreTurn turn;
    std::string error;
    if (!explore_turn(state, turn, error, delaying)) return limit_policy(error);
    Policy policy;
    try {
        if (options_.semantics == Semantics::v2023) {
            policy = build_policy(root_turn_2023_.link, state);
            summarise_2023(policy);
        } else {
            policy = build_policy(result_[state], state);
        }
    } catch (const LimitReached& limit) {
        return limit_policy(limit.message);
    } catch (const std::bad_alloc&) {
        return limit_policy(out_of_memory_message("building the policy"));
    }
    policy.stats.nodes = nodes_;
    policy.stats.states = states_.size();
    policy.stats.millis =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started_).count();
    return policy;
}

} // namespace hatp::planner
