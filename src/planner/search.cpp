#include "planner/search.hpp"

#include "planner/planner.hpp"

#include <algorithm>
#include <limits>
#include <new>
#include <utility>

namespace hatp::planner {

using ir::Value;

namespace {

// Policy::plans of the one-node policy `run` and `plan` return when no chain was built (invalid
// options, a limit, no memory): that node's failure.
std::vector<std::string> failure_plans(const Failure& failure) { return {std::string("FAIL:") + to_string(failure.kind)}; }

} // namespace

Search::Search(const ir::Domain& domain, const ir::Problem& problem, const PlanOptions& options,
               const std::vector<HostFunction>& functions, const DomainIndex* index, SearchWorkspace* workspace)
    : functions_(functions),
      given_index_(index),
      ctx_(domain, problem, options, functions, index, workspace),
      refiner_(ctx_),
      beliefs_(ctx_),
      successors_(ctx_, refiner_, beliefs_),
      results_(ctx_, refiner_) {
    ctx_.limits.set_memory_use([this] { return bytes_in_use(); });
}

Search::~Search() {
    if (!ctx_.workspace) return;
    ctx_.space.release_to(*ctx_.workspace);
    refiner_.release_to(*ctx_.workspace);
    successors_.release_to(*ctx_.workspace);
    results_.release_to(*ctx_.workspace);
}

bool Search::reusable_for(const ir::Domain& domain, const std::vector<HostFunction>& functions,
                          const DomainIndex* index) const {
    // A search that grew large gives its memory back rather than keep it for small ones.
    constexpr std::size_t max_kept = 16 * SearchWorkspace::max_kept_bytes;
    return &domain == &ctx_.domain && &functions == &functions_ && index == given_index_ && index != nullptr &&
           bytes_in_use() <= max_kept;
}

void Search::reset(const ir::Problem& problem, const PlanOptions& options) {
    ctx_.reset(problem, options);
    refiner_.clear();
    beliefs_.clear();
    successors_.clear();
    results_.clear();
    info_.clear();
    frames_.clear();
    head_stack_.clear();
    visited_pool_.clear();
    visited_stack_.clear();
    record_.clear();
    frames_2023_.clear();
    pre_stack_.clear();
    heads_2023_.clear();
    on_path_2023_.clear();
    request_log_.clear();
    delaying_truth_.clear();
    root_key_2023_ = Key{};
    root_turn_2023_ = RootTurn2023{};
}

void SearchDeleter::operator()(Search* search) const { delete search; }

namespace {

// The workspace's search, reset for `problem` (or a new one when it cannot be reused).
Search& search_in(SearchWorkspace& workspace, const ir::Domain& domain, const ir::Problem& problem,
                  const PlanOptions& options, const std::vector<HostFunction>& functions, const DomainIndex* index) {
    if (workspace.search && workspace.search->reusable_for(domain, functions, index)) {
        workspace.search->reset(problem, options);
    } else {
        workspace.search.reset();  // gives its memory back to the workspace first
        workspace.search.reset(new Search(domain, problem, options, functions, index, &workspace));
    }
    return *workspace.search;
}

} // namespace

std::size_t Search::bytes_in_use() const {
    return ctx_.space.bytes() + results_.bytes() + frames_.capacity() * sizeof(Frame) +
           successors_.edges().capacity() * sizeof(Edge) + head_stack_.capacity() * sizeof(Head) +
           info_.capacity() * sizeof(StateInfo) +
           (visited_pool_.capacity() + visited_stack_.capacity()) * sizeof(std::uint32_t) + refiner_.bytes() +
           bytes_2023();
}

StateId Search::intern_state(const Key& key) {
    const StateId id = ctx_.space.intern_state(key);
    grow_info();
    return id;
}

// ---------------------------------------------------------------------------------------------
// Chains and the depth-first search (planning.md §6)

std::uint32_t Search::finish_frame(Frame& frame) {
    const Expansion& e = frame.expansion;
    const Head* heads = head_stack_.data() + frame.heads_begin;
    const std::size_t count = head_stack_.size() - frame.heads_begin;
    std::uint32_t head_link = 0;
    if (e.pre_failure >= 0) {
        head_link = results_.terminal_link(Link::Kind::failure, static_cast<std::uint32_t>(e.pre_failure), false);
    } else if (count == 0) {
        head_link = results_.terminal_link(Link::Kind::failure, ctx_.add_failure(FailureKind::error, "", "no alternative to refine"), false);
    } else if (count == 1) {
        head_link = heads[0].link;
    } else {
        const int turn = decode(frame.state).turn;
        ChoiceRec choice;
        choice.kind = turn == ir::robot ? ChoiceKind::robot : ChoiceKind::human;
        for (std::size_t k = 0; k < count; ++k) {
            choice.heads.push_back(heads[k].link);
            choice.methods.push_back(heads[k].methods);
        }
        Link link;
        link.kind = Link::Kind::choice;
        if (choice.kind == ChoiceKind::robot) {
            // The cheapest solved child (ties: the first); with none solved, the cheapest.
            std::int32_t best = -1, cheapest = -1;
            for (std::size_t k = 0; k < count; ++k) {
                const Link& child = results_.link(heads[k].link);
                if (cheapest < 0 || child.value < results_.link(heads[cheapest].link).value)
                    cheapest = static_cast<std::int32_t>(k);
                if (child.solved && (best < 0 || child.value < results_.link(heads[best].link).value))
                    best = static_cast<std::int32_t>(k);
            }
            choice.selected = best;
            link.solved = best >= 0;
            link.value = results_.link(heads[best >= 0 ? best : cheapest].link).value;
        } else {
            // X5: the weighted mean (with every weight 1, the plain mean).
            Rational sum;
            std::int64_t total = 0;
            link.solved = true;
            for (std::size_t k = 0; k < count; ++k) {
                sum += results_.link(heads[k].link).value * heads[k].weight;
                if (__builtin_add_overflow(total, heads[k].weight, &total)) throw RationalOverflow{};
                link.solved = link.solved && results_.link(heads[k].link).solved;
                choice.weights.push_back(heads[k].weight);
            }
            link.value = sum.divided_by(total);
        }
        if (!link.solved) link.first_failure = results_.choice_first_failure(heads, count);
        head_link = results_.choice_link(std::move(choice), link);
    }
    if (e.has_pre_step) head_link = results_.step_link(e.pre_step, head_link);
    return head_link;
}

std::uint32_t Search::search_from(StateId root) {
    auto push = [&](StateId state) {
        ctx_.limits.count_node();
        Frame frame;
        frame.state = state;
        frame.min_loop = std::numeric_limits<std::uint32_t>::max();
        frame.heads_begin = static_cast<std::uint32_t>(head_stack_.size());
        frame.visited_begin = static_cast<std::uint32_t>(visited_stack_.size());
        successors_.expand(decode(state), frame.expansion);
        grow_info();
        info(state).status = Status::on_stack;
        info(state).depth = static_cast<std::uint32_t>(frames_.size());
        frames_.push_back(frame);
    };
    // A search may be resumed from other states of the same Search (the stepper does): when a
    // limit interrupts this one, leave no state marked as on the path and no half-built frame.
    std::vector<Edge>& edge_stack = successors_.edges();
    const std::size_t edges_base = edge_stack.size();
    const std::size_t heads_base = head_stack_.size();
    try {
        const std::uint32_t result = search_loop(push, root);
        visited_stack_.clear();
        return result;
    } catch (...) {
        for (const Frame& frame : frames_) info(frame.state).status = Status::fresh;
        frames_.clear();
        edge_stack.resize(edges_base);
        head_stack_.resize(heads_base);
        visited_stack_.clear();
        throw;
    }
}

template <class Push>
std::uint32_t Search::search_loop(Push& push, StateId root) {
    std::vector<Edge>& edge_stack = successors_.edges();
    push(root);
    std::uint32_t finished = 0;
    while (!frames_.empty()) {
        const std::size_t top = frames_.size() - 1;
        Frame& frame = frames_[top];
        const Expansion& expansion = frame.expansion;
        const std::uint32_t edge_index = expansion.edges_begin + frame.next;
        if (expansion.pre_failure < 0 && edge_index < expansion.edges_end) {
            const Edge& edge = edge_stack[edge_index];
            if (edge.outcome == Outcome::child) {
                const StateId child = edge.child;
                const Status status = info(child).status;
                if (status == Status::on_stack) {
                    const std::uint32_t failure = ctx_.add_failure(
                        FailureKind::loop, edge.step_count ? make_step(ctx_, edge.steps[edge.step_count - 1]).text() : "",
                        "the branch comes back to a state already on its path");
                    const std::uint32_t leaf = results_.terminal_link(Link::Kind::failure, failure, false);
                    head_stack_.push_back(Head{results_.edge_chain(edge, leaf), true, edge.weight, edge.methods});
                    frame.min_loop = std::min(frame.min_loop, info(child).depth);
                    visited_stack_.push_back(child.value);
                    ++frame.next;
                } else if ((status == Status::shared || status == Status::path_dependent) && reusable_here(child)) {
                    frame.min_loop = std::min(frame.min_loop, reuse_record(child));
                    head_stack_.push_back(Head{results_.edge_chain(edge, info(child).result), false, edge.weight, edge.methods});
                    ++frame.next;
                } else {
                    push(child);  // invalidates `frame` and `edge`
                }
                continue;
            }
            const std::uint32_t leaf = edge.outcome == Outcome::success
                                           ? results_.terminal_link(Link::Kind::success, 0, true)
                                           : results_.terminal_link(Link::Kind::failure, edge.failure, false);
            head_stack_.push_back(Head{results_.edge_chain(edge, leaf), edge.outcome == Outcome::failure, edge.weight, edge.methods});
            ++frame.next;
            continue;
        }
        // Every alternative is evaluated: this state's chain is complete.
        const std::uint32_t result = finish_frame(frame);
        const StateId state = frame.state;
        const auto depth = static_cast<std::uint32_t>(top);
        const std::uint32_t min_loop = frame.min_loop;
        info(state).result = result;
        // A result that depended on a LOOP to a state above this one is reused only where the
        // same states are above it again (sharing.cpp).
        info(state).status = min_loop < depth ? Status::path_dependent : Status::shared;
        store_record(state, frame.visited_begin, depth);
        head_stack_.resize(frame.heads_begin);
        edge_stack.resize(expansion.edges_begin);
        frames_.pop_back();
        finished = result;
        if (!frames_.empty()) {
            Frame& parent = frames_.back();
            const Edge& edge = edge_stack[parent.expansion.edges_begin + parent.next];
            head_stack_.push_back(Head{results_.edge_chain(edge, result), false, edge.weight, edge.methods});
            parent.min_loop = std::min(parent.min_loop, min_loop);
            ++parent.next;
        }
    }
    return finished;
}

std::uint32_t Search::search_root(StateId& root) {
    std::optional<Failure> initial_error;
    root = explore_root(initial_error);
    if (initial_error && initial_error->kind == FailureKind::limit) throw LimitReached{initial_error->message};
    if (initial_error) {
        ctx_.failures.push_back(*initial_error);
        return results_.terminal_link(Link::Kind::failure, static_cast<std::uint32_t>(ctx_.failures.size() - 1), false);
    }
    return ctx_.options.semantics == Semantics::v2023 ? search_2023(root) : search_from(root);
}

Policy Search::run() {
    Policy policy;
    if (const std::string invalid = invalid_options(ctx_.options); !invalid.empty()) {
        policy.failure = Failure{FailureKind::error, "", invalid};
        PolicyNode node;
        node.failure = policy.failure;
        policy.nodes.push_back(std::move(node));
        return policy;
    }
    try {
        StateId root;
        const std::uint32_t root_link = search_root(root);
        policy = results_.build_policy(root_link, decode(root));
        if (ctx_.options.semantics == Semantics::v2023) PolicyBuilder::summarise_2023(policy);
    } catch (const LimitReached& stopped) {  // RationalOverflow included
        policy = Policy{};
        policy.status = PlanStatus::limit;
        policy.failure = Failure{FailureKind::limit, "", stopped.what()};
        PolicyNode node;
        node.failure = policy.failure;
        policy.nodes.push_back(std::move(node));
        policy.root = 0;
    }
    policy.stats.nodes = ctx_.limits.nodes();
    policy.stats.states = ctx_.space.state_count();
    policy.stats.millis =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - ctx_.limits.started()).count();
    return policy;
}

PlanOutline Search::run_outline(bool plans) {
    PlanOutline outline;
    if (const std::string invalid = invalid_options(ctx_.options); !invalid.empty()) {
        outline.failure = Failure{FailureKind::error, "", invalid};
        if (plans) outline.plans = failure_plans(*outline.failure);
        return outline;
    }
    try {
        StateId root;
        outline = results_.outline(search_root(root), plans);
    } catch (const LimitReached& stopped) {  // RationalOverflow included
        outline = PlanOutline{};
        outline.status = PlanStatus::limit;
        outline.failure = Failure{FailureKind::limit, "", stopped.what()};
        if (plans) outline.plans = failure_plans(*outline.failure);
    }
    return outline;
}

Policy plan(const ir::Domain& domain, const ir::Problem& problem, const PlanOptions& options,
            const std::vector<HostFunction>& functions, const DomainIndex* index, SearchWorkspace* workspace) {
    try {
        if (workspace && workspace->keep_search) return search_in(*workspace, domain, problem, options, functions, index).run();
        Search search(domain, problem, options, functions, index, workspace);
        return search.run();
    } catch (const std::bad_alloc&) {
        if (workspace) workspace->search.reset();
        // The search is gone with its memory, so there is room to say what happened.
        Policy policy;
        policy.status = PlanStatus::limit;
        policy.failure = Failure{FailureKind::limit, "", out_of_memory_message("planning `" + problem.name + "`")};
        PolicyNode node;
        node.failure = policy.failure;
        policy.nodes.push_back(std::move(node));
        return policy;
    }
}

} // namespace hatp::planner

namespace hatp::planner {

PlanOutline plan_outline(const ir::Domain& domain, const ir::Problem& problem, const PlanOptions& options,
                         const std::vector<HostFunction>& functions, const DomainIndex* index, SearchWorkspace* workspace,
                         bool plans) {
    try {
        if (workspace && workspace->keep_search)
            return search_in(*workspace, domain, problem, options, functions, index).run_outline(plans);
        Search search(domain, problem, options, functions, index, workspace);
        return search.run_outline(plans);
    } catch (const std::bad_alloc&) {
        if (workspace) workspace->search.reset();
        PlanOutline outline;
        outline.status = PlanStatus::limit;
        outline.failure = Failure{FailureKind::limit, "", out_of_memory_message("planning `" + problem.name + "`")};
        if (plans) outline.plans = failure_plans(*outline.failure);
        return outline;
    }
}

} // namespace hatp::planner
