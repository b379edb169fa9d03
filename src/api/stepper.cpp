// The public stepper (hatp.hpp, "The stepper"): a path through the joint tree of one problem.
//
// The path is a list of positions, the first the problem's start. Each position past the first
// was reached by taking one alternative of the previous position's turn (its steps are kept) or
// by a what-if `set` (no step). The planner's search (planner/search.hpp, exploration interface)
// provides the turns, the policy's picks and the policies; this file keeps the path and turns
// instance and value texts into the IR's numbers and back.
#include "api/domain_impl.hpp"
#include "api/locate.hpp"
#include "api/overrides.hpp"
#include "common/errors.hpp"
#include "planner/planner.hpp"
#include "planner/search.hpp"

#include <hatp/hatp.hpp>

#include <fmt/format.h>

#include <new>
#include <unordered_set>

namespace hatp {

namespace {

using Search = planner::Search;
using StateId = planner::StateId;
using VectorId = planner::VectorId;

// A `run` that would take more alternatives than this stops (a plan this long is better read
// with `tree`).
constexpr std::size_t max_run_alternatives = 100'000;

std::string without_spaces(std::string_view text) {
    std::string out;
    for (const char c : text)
        if (c != ' ' && c != '\t') out += c;
    return out;
}

} // namespace

struct Stepper::Impl {
    std::shared_ptr<const Domain> domain;  // keeps the IR and the host functions alive
    const ir::Domain& ir;
    const ir::Problem problem;  // a copy: the host's overrides may have changed it
    PlanOptions options;
    std::unique_ptr<Search> search;

    struct Position {
        enum class Kind : std::uint8_t { state, success, failure } kind = Kind::state;
        StateId state{};  // Kind::state: here; at an end: the state the last turn started from
        VectorId truth{}, belief{};
        std::optional<Failure> failure;
        std::vector<Step> steps;  // taken to arrive here from the previous position
        std::size_t step_number = 0;
        StepperMove move;
        bool delaying = false;  // 2023 rules with delay: inside a DELAY alternative, still delaying
    };
    std::vector<Position> path;

    // The turn at the last position, computed once.
    std::optional<Search::ExploreTurn> turn;
    std::string turn_error;

    Impl(std::shared_ptr<const Domain> d, ir::Problem p, const PlanOptions& o)
        : domain(std::move(d)), ir(*impl_of(*domain).ir), problem(std::move(p)), options(o),
          search(std::make_unique<Search>(ir, problem, options, impl_of(*domain).functions)) {}

    const Position& here() const { return path.back(); }

    void push(Position position) {
        path.push_back(std::move(position));
        turn.reset();
    }

    // The current turn; null when at an end, or when a limit stopped the search (`turn_error`).
    const Search::ExploreTurn* current_turn() {
        if (here().kind != Position::Kind::state) return nullptr;
        if (!turn) {
            Search::ExploreTurn computed;
            turn_error.clear();
            if (!search->explore_turn(here().state, computed, turn_error, here().delaying)) return nullptr;
            turn = std::move(computed);
        }
        return &*turn;
    }

    std::vector<ir::Value> values(VectorId vector) const {
        std::vector<ir::Value> out;
        search->explore_values(vector, out);
        return out;
    }

    std::optional<ir::InstanceId> find_instance(std::string_view text) const {
        return overrides::find_instance(ir, text);
    }

    std::vector<std::string> value_names(ir::InstanceId instance) const {
        const ir::Type& type = ir.instance_type(instance);
        if (type.is_bool()) return {"false", "true"};
        std::vector<std::string> names;
        if (type.is_int()) return names;
        for (const ir::BaseTypeId base : type.bases)
            for (const ir::ConstId c : ir.base_types[static_cast<std::size_t>(base)].constants)
                names.push_back(ir.constants[static_cast<std::size_t>(c)].name);
        return names;
    }

    // The value `text` denotes for `instance`, or a message.
    std::optional<ir::Value> parse_value(ir::InstanceId instance, std::string_view text, std::string& error) const {
        return overrides::parse_value(ir, instance, text, error);
    }

    std::vector<InstanceValue> listing(VectorId vector) const {
        const auto v = values(vector);
        std::vector<InstanceValue> out;
        for (std::size_t i = 0; i < ir.instances.size(); ++i)
            out.push_back(InstanceValue{ir.instances[i].text, ir.value_text(static_cast<ir::InstanceId>(i), v[i])});
        return out;
    }

    std::optional<std::size_t> default_alternative() {
        const Search::ExploreTurn* t = current_turn();
        if (!t || t->failure || t->alternatives.empty()) return std::nullopt;
        if (t->actor == ir::human || t->choice == ChoiceKind::human) return 0;  // the first, as the policy lists them
        if (t->selected >= 0) return static_cast<std::size_t>(t->selected);
        std::size_t cheapest = 0;
        for (std::size_t k = 1; k < t->alternatives.size(); ++k)
            if (t->alternatives[k].value < t->alternatives[cheapest].value) cheapest = k;
        return cheapest;
    }

    StepperStatus step(std::size_t index) {
        if (here().kind != Position::Kind::state) return {"the branch has ended: there is no next step (`back` goes back)"};
        const Search::ExploreTurn* t = current_turn();
        if (!t) return {turn_error};
        if (t->failure) return {fmt::format("this turn fails before any alternative (FAIL:{})", to_string(t->failure->kind))};
        if (index >= t->alternatives.size())
            return {fmt::format("there is no alternative {} (there {} {})", index + 1,
                                t->alternatives.size() == 1 ? "is" : "are", t->alternatives.size())};
        const Search::ExploreAlternative& alternative = t->alternatives[index];
        Position next;
        next.state = here().state;
        if (t->communication) next.steps.push_back(*t->communication);
        next.steps.insert(next.steps.end(), alternative.steps.begin(), alternative.steps.end());
        next.step_number = here().step_number + next.steps.size();
        next.truth = alternative.truth;
        next.belief = alternative.belief;
        next.move.kind = StepperMove::Kind::step;
        next.move.alternative = index;
        switch (alternative.end) {
        case Search::ExploreAlternative::End::state:
            next.kind = Position::Kind::state;
            next.state = alternative.state;
            next.delaying = alternative.delaying;
            break;
        case Search::ExploreAlternative::End::success: next.kind = Position::Kind::success; break;
        case Search::ExploreAlternative::End::failure:
            next.kind = Position::Kind::failure;
            next.failure = alternative.failure;
            break;
        }
        push(std::move(next));
        return {};
    }

    StepperStatus set(std::string_view instance_text, std::string_view value_text, bool in_belief) {
        // An invalid instance or value is named wherever the stepper stands, the end of a branch too.
        const auto instance = find_instance(instance_text);
        if (!instance) return {fmt::format("there is no attribute instance `{}`", without_spaces(instance_text))};
        std::string error;
        const auto value = parse_value(*instance, value_text, error);
        if (!value) return {error};
        if (here().kind != Position::Kind::state) return {"the branch has ended here: `back` first, then `set`"};
        auto truth = values(here().truth);
        auto belief = values(here().belief);
        (in_belief ? belief : truth)[static_cast<std::size_t>(*instance)] = *value;
        Position next;
        // A change of the truth is seen by the human where it can see it; a change of the
        // belief is exactly what was asked.
        std::optional<Failure> assessment_error;
        next.state = search->explore_replace(here().state, truth, belief, !in_belief, assessment_error);
        if (assessment_error) return {fmt::format("the human's observation of the change fails: {}", assessment_error->message)};
        next.truth = search->explore_truth(next.state);
        next.belief = search->explore_belief(next.state);
        next.step_number = here().step_number;
        next.delaying = here().delaying;
        next.move.kind = StepperMove::Kind::set;
        next.move.instance = ir.instances[static_cast<std::size_t>(*instance)].text;
        next.move.value = std::string(value_text);
        next.move.belief = in_belief;
        push(std::move(next));
        return {};
    }
};

Stepper::Stepper(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Stepper::~Stepper() = default;

std::unique_ptr<Stepper> Stepper::create(std::shared_ptr<const Domain> domain, std::string_view problem,
                                         const PlanOptions& options, std::string& error) {
    if (!domain) {
        error = "no domain";
        return nullptr;
    }
    const int index = impl_of(*domain).problem_index(problem);
    if (index < 0) {
        error = fmt::format("there is no problem `{}`{}", problem, impl_of(*domain).problem_suggestion(problem));
        return nullptr;
    }
    if (const std::string invalid = planner::invalid_options(options); !invalid.empty()) {
        error = invalid;
        return nullptr;
    }
    const ir::Problem& base = impl_of(*domain).ir->problems[static_cast<std::size_t>(index)];
    try {
        std::optional<ir::Problem> ir_problem = overrides::apply(*impl_of(*domain).ir, base, options.overrides, error);
        if (!ir_problem) return nullptr;
        auto impl = std::make_unique<Impl>(std::move(domain), std::move(*ir_problem), options);
        Impl::Position start;
        std::optional<Failure> assessment_error;
        start.state = impl->search->explore_root(assessment_error);
        start.truth = impl->search->explore_truth(start.state);
        start.belief = impl->search->explore_belief(start.state);
        if (assessment_error) {
            start.kind = Impl::Position::Kind::failure;
            start.failure = assessment_error;
        }
        impl->push(std::move(start));
        return std::unique_ptr<Stepper>(new Stepper(std::move(impl)));
    } catch (const std::bad_alloc&) {
        error = out_of_memory_message(fmt::format("starting problem `{}`", problem));
        return nullptr;
    }
}

const std::string& Stepper::problem() const { return impl_->problem.name; }
std::size_t Stepper::step_number() const { return impl_->here().step_number; }

std::optional<AgentRole> Stepper::next_actor() const {
    if (at_end()) return std::nullopt;
    return impl_->search->explore_actor(impl_->here().state) == ir::robot ? AgentRole::robot : AgentRole::human;
}

bool Stepper::at_end() const { return impl_->here().kind != Impl::Position::Kind::state; }
std::optional<Failure> Stepper::end_failure() const {
    std::optional<Failure> failure = impl_->here().failure;
    if (failure) locate::failure(*failure, impl_of(*impl_->domain).text);
    return failure;
}

std::vector<InstanceValue> Stepper::state() const { return impl_->listing(impl_->here().truth); }
std::vector<InstanceValue> Stepper::belief() const { return impl_->listing(impl_->here().belief); }

std::vector<Divergence> Stepper::divergences() const {
    const auto truth = impl_->values(impl_->here().truth);
    const auto belief = impl_->values(impl_->here().belief);
    std::vector<Divergence> out;
    for (std::size_t i = 0; i < truth.size(); ++i)
        if (truth[i] != belief[i]) {
            const auto id = static_cast<ir::InstanceId>(i);
            out.push_back(Divergence{impl_->ir.instances[i].text, impl_->ir.value_text(id, belief[i]),
                                     impl_->ir.value_text(id, truth[i])});
        }
    return out;
}

StepperAgendas Stepper::agendas() const {
    const StateId state = impl_->here().state;
    if (impl_->here().kind == Impl::Position::Kind::success) return {};  // a success empties both
    return StepperAgendas{impl_->search->explore_agenda(state, ir::robot),
                          impl_->search->explore_agenda(state, ir::human)};
}

namespace {

// Run-time failures name source lines and columns, not byte offsets (locate.hpp).
void locate_options(StepperOptions& options, std::string_view text) {
    if (options.failure) locate::failure(*options.failure, text);
    if (options.first_failure) locate::failure(*options.first_failure, text);
    for (StepperAlternative& alternative : options.alternatives)
        if (alternative.failure) locate::failure(*alternative.failure, text);
}

} // namespace

StepperOptions Stepper::options() {
    StepperOptions out = options_here();
    locate_options(out, impl_of(*impl_->domain).text);
    return out;
}

StepperOptions Stepper::options_here() {
    StepperOptions out;
    if (at_end()) {
        out.at_end = true;
        out.failure = impl_->here().failure;
        out.solved = !out.failure;
        out.first_failure = out.failure;
        return out;
    }
    out.actor = next_actor();
    const Search::ExploreTurn* turn = impl_->current_turn();
    if (!turn) {
        out.error = impl_->turn_error;
        return out;
    }
    out.communication = turn->communication;
    out.solved = turn->solved;
    out.value = turn->value;
    out.first_failure = turn->first_failure;
    out.failure = turn->failure;
    for (const auto& alternative : turn->alternatives) {
        StepperAlternative a;
        a.steps = alternative.steps;
        a.methods = alternative.methods;
        a.ends_in_success = alternative.end == Search::ExploreAlternative::End::success;
        a.failure = alternative.failure;
        a.solved = alternative.solved;
        a.value = alternative.value;
        a.metrics = alternative.metrics;
        if (turn->actor == ir::human) a.weight = static_cast<std::uint64_t>(alternative.weight);  // robots ignore weights
        out.alternatives.push_back(std::move(a));
    }
    if (turn->actor == ir::robot && turn->choice != ChoiceKind::human) out.chosen = impl_->default_alternative();
    return out;
}

std::optional<std::size_t> Stepper::default_alternative() { return impl_->default_alternative(); }

StepperStatus Stepper::step(std::size_t alternative) {
    try {
        return impl_->step(alternative);
    } catch (const std::bad_alloc&) {
        return {out_of_memory_message("taking the step")};
    }
}
const std::vector<Step>& Stepper::last_steps() const { return impl_->here().steps; }

StepperStatus Stepper::back() {
    if (impl_->path.size() <= 1) return {"already at the start"};
    impl_->path.pop_back();
    impl_->turn.reset();
    return {};
}

StepperStatus Stepper::run(std::vector<Step>& taken) {
    std::unordered_set<StateId, planner::IdHash> visited;
    for (const auto& position : impl_->path)
        if (position.kind == Impl::Position::Kind::state) visited.insert(position.state);
    for (std::size_t count = 0; !at_end(); ++count) {
        if (count == max_run_alternatives)
            return {fmt::format("stopped after {} turns (the branch goes on)", max_run_alternatives)};
        const auto choice = impl_->default_alternative();
        if (!choice) {
            const Search::ExploreTurn* turn = impl_->current_turn();
            if (!turn) return {impl_->turn_error};
            return {};  // the turn fails before any alternative: `options` shows how
        }
        const auto& alternative = impl_->turn->alternatives[*choice];
        if (alternative.end == Search::ExploreAlternative::End::state && visited.count(alternative.state))
            return {"stopped: the next step comes back to a state already on the path (a LOOP)"};
        const StepperStatus status = impl_->step(*choice);
        if (!status.ok()) return status;
        const auto& steps = impl_->here().steps;
        taken.insert(taken.end(), steps.begin(), steps.end());
        if (!at_end()) visited.insert(impl_->here().state);
    }
    return {};
}

Policy Stepper::policy() {
    if (!at_end()) {
        Policy policy = impl_->search->explore_policy(impl_->here().state, impl_->here().delaying);
        locate::policy(policy, impl_of(*impl_->domain).text);
        return policy;
    }
    Policy policy;
    PolicyNode node;
    node.failure = end_failure();
    node.solved = !node.failure;
    policy.status = node.solved ? PlanStatus::solved : PlanStatus::unsolved;
    policy.failure = node.failure;
    policy.nodes.push_back(std::move(node));
    return policy;
}

// The position a run of DELAYs started from: walking back from position `i` (whose steps hold
// a DELAY), over positions whose robot steps are all DELAYs, to the one before the first DELAY.
// That is the robot turn at which the postponed action could have been done (planning.md §9.4
// D3–D4); a `set` ends the walk, as it starts a new situation.
namespace {
std::size_t delay_origin(const std::vector<Stepper::Impl::Position>& path, std::size_t i) {
    std::size_t first = i;
    for (std::size_t j = i; j-- > 1;) {
        if (path[j].move.kind == StepperMove::Kind::set) break;
        bool robot_acted = false, delayed = false;
        for (const Step& step : path[j].steps) {
            if (step.agent != AgentRole::robot || step.kind == StepKind::communicate) continue;
            (step.kind == StepKind::delay ? delayed : robot_acted) = true;
        }
        if (robot_acted) break;
        if (delayed) first = j;
    }
    return first - 1;
}
} // namespace

StepperExplanation Stepper::why() {
    StepperExplanation out;
    const auto& path = impl_->path;
    for (std::size_t i = path.size(); i-- > 1;) {
        const auto& steps = path[i].steps;
        for (std::size_t s = steps.size(); s-- > 0;) {
            if (steps[s].kind == StepKind::delay) {
                // What the delay avoided: the plan from where the robot first delayed, with delay off.
                const std::size_t origin = delay_origin(path, i);
                const Impl::Position& before = path[origin];
                out.communication = steps[s];
                out.step_number = path[i - 1].step_number + s + 1;
                out.replanned_from = before.step_number;
                PlanOptions acting_now = impl_->options;
                acting_now.delay = false;
                Search counterfactual(impl_->ir, impl_->problem, acting_now, impl_of(*impl_->domain).functions);
                out.without = counterfactual.explore_policy(counterfactual.explore_import(*impl_->search, before.state));
                locate::policy(out.without, impl_of(*impl_->domain).text);
                return out;
            }
            if (steps[s].kind != StepKind::communicate) continue;
            const Impl::Position& before = path[i - 1];
            out.communication = steps[s];
            out.step_number = before.step_number + s + 1;
            out.replanned_from = before.step_number;
            const auto truth = impl_->values(before.truth);
            const auto belief = impl_->values(before.belief);
            for (const InstanceValue& told : steps[s].payload) {
                const auto id = impl_->find_instance(told.instance);
                if (!id) continue;
                const auto k = static_cast<std::size_t>(*id);
                out.fixed.push_back(Divergence{told.instance, impl_->ir.value_text(*id, belief[k]),
                                               impl_->ir.value_text(*id, truth[k])});
            }
            PlanOptions silent = impl_->options;
            silent.communicate = false;
            try {
                Search counterfactual(impl_->ir, impl_->problem, silent, impl_of(*impl_->domain).functions);
                out.without = counterfactual.explore_policy(
                    counterfactual.explore_import(*impl_->search, before.state), before.delaying);
                locate::policy(out.without, impl_of(*impl_->domain).text);
            } catch (const std::bad_alloc&) {
                out.status.message = out_of_memory_message("replanning without the communication");
            }
            return out;
        }
    }
    out.status.message = impl_->options.delay ? "no communication or DELAY on the path so far"
                                              : "no communication on the path so far";
    return out;
}

StepperStatus Stepper::set(std::string_view instance, std::string_view value, bool in_belief) {
    try {
        return impl_->set(instance, value, in_belief);
    } catch (const std::bad_alloc&) {
        return {out_of_memory_message(fmt::format("setting `{}`", instance))};
    }
}

std::vector<StepperMove> Stepper::moves() const {
    std::vector<StepperMove> out;
    for (std::size_t i = 1; i < impl_->path.size(); ++i) out.push_back(impl_->path[i].move);
    return out;
}

StepperStatus Stepper::apply(const StepperMove& move) {
    if (move.kind == StepperMove::Kind::set) return set(move.instance, move.value, move.belief);
    return step(move.alternative);
}

std::vector<std::string> Stepper::instances() const {
    std::vector<std::string> out;
    for (const auto& instance : impl_->ir.instances) out.push_back(instance.text);
    return out;
}

std::vector<std::string> Stepper::values(std::string_view instance) const {
    const auto id = impl_->find_instance(instance);
    if (!id) return {};
    return impl_->value_names(*id);
}

} // namespace hatp
