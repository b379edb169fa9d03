// The 2023 rules of the search (planning.md §9): communication on the robot's turn before its
// alternatives split, the choice kinds of §9.2, metric-based robot choices (§9.3) and delay
// (§9.4), behind PlanOptions::semantics == Semantics::v2023.
//
// The 2022 search (search.cpp) shares the result of a state between every branch that reaches it
// (a DAG). This one explores the joint tree as a tree, without sharing results, for two reasons:
// the metrics of §9.3 are counted from the root, so a state's value depends on how it was
// reached (and the human-kind means in binary64 must be taken over the whole branches, in child
// order, to give the reference's numbers exactly), and under delay a turn's DELAY alternatives
// and whether a branch is delaying depend on the branch's history (D1–D3 walk back along it).
// States are still interned (ids), and a state met again on its own path is a LOOP as in §4.
// The cost is a tree as large as the number of branches, which the node, time and memory limits
// bound as in 2022.
//
// The tree reuses the 2022 machinery: the human's turn (`Successors::human_turn`, §5,
// unchanged), taking an alternative, the chains of links and `PolicyBuilder::build_policy`. What
// is new: the robot's turn (`Successors::robot_turn_2023`), the path of `Frame2023`s with each turn's communications
// and DELAY alternatives, and the metrics kept per head and per terminal link (TerminalExtra).
#include "common/errors.hpp"
#include "planner/planner.hpp"
#include "planner/search.hpp"

#include <algorithm>
#include <limits>
#include <new>

namespace hatp::planner {

using ir::Value;

namespace {

std::uint64_t path_key(StateId state, bool delaying) {
    return (static_cast<std::uint64_t>(state.value) << 1) | (delaying ? 1U : 0U);
}

// §9.3.3: `a` dominates `b` on (com, human_wait): no worse in both, better in one.
bool dominates(const Metrics& a, const Metrics& b) {
    return a.com <= b.com && a.human_wait <= b.human_wait && (a.com < b.com || a.human_wait < b.human_wait);
}

} // namespace

void Search::Counts::add(const StepRec& step) {
    if (step.kind == StepKind::communicate) {
        ++com;
        return;
    }
    ++length;  // actions, WAIT, IDLE and DELAY
    if (step.kind == StepKind::wait && step.agent == ir::human) ++human_wait;
    if (step.kind == StepKind::delay) ++delay;
}

Metrics Search::Counts::metrics() const {
    return Metrics{static_cast<double>(com), static_cast<double>(human_wait), static_cast<double>(length),
                   static_cast<double>(delay)};
}

std::string invalid_options(const PlanOptions& options) {
    if (options.delay && options.semantics != Semantics::v2023) return "delay requires the 2023 rules (Semantics::v2023)";
    if (options.semantics == Semantics::v2023 && options.beliefs != BeliefModel::observed)
        return "the 2023 rules apply to the observed belief model only";
    return {};
}

std::size_t Search::bytes_2023() const {
    return frames_2023_.capacity() * sizeof(Frame2023) + pre_stack_.capacity() * sizeof(StepRec) +
           heads_2023_.capacity() * sizeof(Head2023) + on_path_2023_.size() * 4 * sizeof(std::uint64_t) +
           request_log_.capacity() * sizeof(std::uint32_t) + results_.extra_bytes();
}

std::uint32_t Search::terminal_2023(Link::Kind kind, std::uint32_t ref, bool solved, const Metrics& metrics,
                                    bool diverges) {
    const std::uint32_t link = results_.terminal_link(kind, ref, solved);
    results_.set_extra(link, PolicyBuilder::TerminalExtra{true, diverges, metrics});
    return link;
}

// Expands a turn and puts it on the path; false when it is a delaying robot turn with nothing
// left for the human to do (D4: the DELAY alternative is abandoned), in which case nothing was
// pushed.
bool Search::push_2023(StateId state, bool delaying, const Counts& counts) {
    const Key key = decode(state);
    if (delaying) {
        ctx_.space.load_vector(key.truth, delaying_truth_);
        if (beliefs_.copresent(delaying_truth_)) delaying = false;  // D4
    }
    if (delaying && key.turn == ir::robot && key.agenda[ir::human] == ctx_.space.empty_list()) return false;
    ctx_.limits.count_node();
    std::vector<Edge>& edge_stack = successors_.edges();

    Frame2023 frame;
    frame.state = state;
    frame.delaying = delaying;
    frame.key = key;
    frame.turn_key = key;
    frame.pre_begin = static_cast<std::uint32_t>(pre_stack_.size());
    frame.edges_begin = static_cast<std::uint32_t>(edge_stack.size());
    frame.heads_begin = static_cast<std::uint32_t>(heads_2023_.size());
    if (delaying && key.turn == ir::robot) {
        // D4: another DELAY, then the human's turn, still delaying.
        Edge edge;
        StepRec& step = edge.steps[0];
        step.agent = ir::robot;
        step.kind = StepKind::delay;
        step.cost = ctx_.domain.delay_cost;
        step.truth = key.truth;
        step.belief = key.belief;
        edge.step_count = 1;
        Key next = key;
        next.turn = ir::human;
        next.inactive[ir::robot] = 0;  // a DELAY is neither WAIT nor IDLE (§9.4 D3)
        edge.outcome = Outcome::child;
        edge.child = intern_state(next);
        edge_stack.push_back(edge);
    } else if (key.turn == ir::human) {
        Expansion expansion;
        expansion.edges_begin = expansion.edges_end = frame.edges_begin;
        successors_.human_turn(key, expansion);
        if (expansion.pre_failure >= 0) {
            frame.pre_failure = expansion.pre_failure;
        } else if (expansion.has_pre_step) {
            pre_stack_.push_back(expansion.pre_step);
            frame.turn_key.belief = expansion.pre_step.belief;
            frame.turn_key.inactive[ir::robot] = 0;
        }
    } else {
        successors_.robot_turn_2023(key, pre_stack_, frame.turn_key, frame.pre_failure, frame.edges_begin);
    }
    frame.pre_end = static_cast<std::uint32_t>(pre_stack_.size());
    frame.edges_end = static_cast<std::uint32_t>(edge_stack.size());
    frame.children_delaying = delaying && frame.edges_end - frame.edges_begin == 1;  // D5
    frame.after_pre = counts;
    for (auto p = frame.pre_begin; p < frame.pre_end; ++p) frame.after_pre.add(pre_stack_[p]);
    frames_2023_.push_back(std::move(frame));
    on_path_2023_.insert(path_key(state, delaying));
    if (ctx_.options.delay) request_delay_2023();
    return true;
}

// D1–D3, after the communications of the turn on top of the path.
void Search::request_delay_2023() {
    const std::size_t top = frames_2023_.size() - 1;
    const Frame2023& turn = frames_2023_[top];
    if (turn.pre_end == turn.pre_begin) return;
    const StepRec& last = pre_stack_[turn.pre_end - 1];
    if (last.payload_end - last.payload_begin != 1) return;
    const auto instance = static_cast<std::size_t>(ctx_.payloads[last.payload_begin].first);
    const auto& attribute = ctx_.domain.attributes[static_cast<std::size_t>(ctx_.domain.instances[instance].attribute)];
    if (attribute.observability != ir::Observability::inferable) return;
    // The pair (B[i], W[i]) just before that communication.
    const bool first = turn.pre_end - 1 == turn.pre_begin;
    const std::uint32_t before_truth = first ? turn.key.truth : pre_stack_[turn.pre_end - 2].truth;
    const std::uint32_t before_belief = first ? turn.key.belief : pre_stack_[turn.pre_end - 2].belief;
    const VectorStore& vectors = ctx_.space.vectors();
    const Value believed = vectors.get(before_belief)[instance];
    const Value true_value = vectors.get(before_truth)[instance];
    if (believed == true_value) return;
    if (vectors.get(root_key_2023_.belief)[instance] == believed &&
        vectors.get(root_key_2023_.truth)[instance] == true_value)
        return;
    auto pair_holds = [&](std::uint32_t truth, std::uint32_t belief) {
        return vectors.get(belief)[instance] == believed && vectors.get(truth)[instance] == true_value;
    };
    // D2: walk back along the branch, turn by turn: each turn's communications, then the step of
    // the alternative it is following (none for the top turn, whose last communication we start
    // before). The state before a step is the one after the step before it, or the turn's start.
    std::vector<const StepRec*> steps;
    for (std::size_t f = top + 1; f-- > 0;) {
        const Frame2023& frame = frames_2023_[f];
        steps.clear();
        const std::uint32_t pre_limit = f == top ? turn.pre_end - 1 : frame.pre_end;
        for (auto p = frame.pre_begin; p < pre_limit; ++p) steps.push_back(&pre_stack_[p]);
        const std::size_t own = frame.edges_end - frame.edges_begin;
        const Edge* edge = nullptr;
        if (f != top) {
            edge = frame.next < own ? &successors_.edges()[frame.edges_begin + frame.next] : &frame.delay_edges[frame.next - own];
            for (std::size_t k = 0; k < edge->step_count; ++k) steps.push_back(&edge->steps[k]);
        }
        for (std::size_t k = steps.size(); k-- > 0;) {
            const std::uint32_t truth = k == 0 ? frame.key.truth : steps[k - 1]->truth;
            const std::uint32_t belief = k == 0 ? frame.key.belief : steps[k - 1]->belief;
            if (pair_holds(truth, belief)) continue;
            // The creating step: only a robot action, done as one of this turn's own alternatives,
            // gets a DELAY alternative.
            const StepRec& created = *steps[k];
            if (created.kind != StepKind::action || created.agent != ir::robot || edge == nullptr ||
                frame.next >= own || frame.key.turn != ir::robot)
                return;
            Frame2023& target = frames_2023_[f];
            const std::uint32_t alternative = target.next;
            if (std::find(target.delay_for.begin(), target.delay_for.end(), alternative) != target.delay_for.end())
                return;  // D3: one DELAY alternative per alternative
            // D3: from the state before the action (after the turn's communications), the human's
            // agenda after it, the robot's agenda after it with the action put back in front.
            const Key after = decode(edge->child);
            Key next = target.turn_key;
            next.agenda[ir::robot] = ctx_.space.cons(created.call, after.agenda[ir::robot]);
            next.agenda[ir::human] = after.agenda[ir::human];
            next.turn = ir::human;
            next.inactive[ir::robot] = 0;
            Edge delay;
            StepRec& step = delay.steps[0];
            step.agent = ir::robot;
            step.kind = StepKind::delay;
            step.cost = ctx_.domain.delay_cost;
            step.truth = target.turn_key.truth;
            step.belief = target.turn_key.belief;
            delay.step_count = 1;
            delay.outcome = Outcome::child;
            delay.child = intern_state(next);
            target.delay_edges.push_back(delay);
            target.delay_for.push_back(alternative);
            target.delay_abandoned.push_back(0);
            request_log_.push_back(static_cast<std::uint32_t>(f));
            return;
        }
    }
    // The pair has held since the start: no creating step.
}

// D6: the delaying branch met a robot turn with nothing left for the human to do. Its DELAY
// alternative is removed as if it had never been added: the delaying turns above it are popped
// (a delaying branch has no choice, so they hold no finished alternative), and the DELAY
// requests made from inside it are withdrawn.
void Search::abandon_delay_2023() {
    std::size_t owner = frames_2023_.size();
    bool found = false;
    while (!found && owner > 0) {
        const Frame2023& frame = frames_2023_[--owner];
        found = frame.next >= frame.edges_end - frame.edges_begin;
    }
    if (!found) {
        // The search started inside a delaying branch (the stepper's) and the DELAY alternative
        // that branch belongs to is above it: end this alternative in a failure that says so.
        Frame2023& top = frames_2023_.back();
        const std::uint32_t failure = ctx_.add_failure(FailureKind::error, "R:DELAY", "the DELAY alternative is abandoned here");
        const std::uint32_t leaf = terminal_2023(Link::Kind::failure, failure, false, top.after_pre.metrics(), false);
        const std::size_t own = top.edges_end - top.edges_begin;
        const Edge& edge = top.next < own ? successors_.edges()[top.edges_begin + top.next] : top.delay_edges[top.next - own];
        heads_2023_.push_back(Head2023{results_.edge_chain(edge, leaf), true, top.after_pre.metrics(), edge.weight, edge.methods});
        ++top.next;
        return;
    }
    while (frames_2023_.size() > owner + 1) {
        const Frame2023& frame = frames_2023_.back();
        on_path_2023_.erase(path_key(frame.state, frame.delaying));
        successors_.edges().resize(frame.edges_begin);
        pre_stack_.resize(frame.pre_begin);
        heads_2023_.resize(frame.heads_begin);
        frames_2023_.pop_back();
    }
    Frame2023& turn = frames_2023_[owner];
    while (request_log_.size() > turn.log_mark) {
        const std::uint32_t f = request_log_.back();
        request_log_.pop_back();
        if (f > owner) continue;
        Frame2023& requested = frames_2023_[f];
        requested.delay_edges.pop_back();
        requested.delay_for.pop_back();
        requested.delay_abandoned.pop_back();
    }
    turn.delay_abandoned[turn.next - (turn.edges_end - turn.edges_begin)] = 1;
    ++turn.next;
}

std::pair<std::uint32_t, Metrics> Search::finish_frame_2023(Frame2023& frame) {
    const Head2023* heads = heads_2023_.data() + frame.heads_begin;
    const std::size_t count = heads_2023_.size() - frame.heads_begin;
    const std::size_t own = frame.edges_end - frame.edges_begin;
    std::uint32_t head_link = 0;
    Metrics metrics = frame.after_pre.metrics();
    if (frame.pre_failure >= 0) {
        head_link = terminal_2023(Link::Kind::failure, static_cast<std::uint32_t>(frame.pre_failure), false, metrics,
                                  false);
    } else if (count == 0) {
        head_link = terminal_2023(Link::Kind::failure, ctx_.add_failure(FailureKind::error, "", "no alternative to refine"),
                                  false, metrics, false);
    } else if (count == 1) {
        head_link = heads[0].link;
        metrics = heads[0].metrics;
    } else {
        // §9.2: a robot choice when the robot acts and the turn did not start with a
        // communication, or when a single own alternative received DELAY alternatives (D7).
        const bool robot_choice =
            frame.key.turn == ir::robot && (frame.pre_end == frame.pre_begin || own == 1);
        ChoiceRec choice;
        choice.kind = robot_choice ? ChoiceKind::robot : ChoiceKind::human;
        for (std::size_t k = 0; k < count; ++k) {
            choice.heads.push_back(heads[k].link);
            choice.methods.push_back(heads[k].methods);
        }
        Link link;
        link.kind = Link::Kind::choice;
        if (robot_choice) {
            // §9.3.3: the first solved child, replaced by each later solved child that dominates
            // it; with none solved, the same over every child (and nothing is selected).
            std::int32_t best = -1, fallback = 0;
            for (std::size_t k = 0; k < count; ++k) {
                if (k > 0 && dominates(heads[k].metrics, heads[fallback].metrics)) fallback = static_cast<std::int32_t>(k);
                if (!results_.link(heads[k].link).solved) continue;
                if (best < 0 || dominates(heads[k].metrics, heads[best].metrics)) best = static_cast<std::int32_t>(k);
            }
            choice.selected = best;
            const std::size_t pick = static_cast<std::size_t>(best >= 0 ? best : fallback);
            link.solved = best >= 0;
            link.value = results_.link(heads[pick].link).value;
            metrics = heads[pick].metrics;
        } else {
            // §9.3.2: means in child order, in binary64. X5: at the human's turn, weighted by the
            // alternatives' weights (every weight 1 gives the plain means, bit for bit); the
            // robot's alternatives of a turn valued as a human choice count alike.
            Rational value;  // costs stay exact (X8.2); the metrics are binary64 means (§9.3.2)
            Metrics sum;
            std::int64_t total = 0;
            const bool weighted = frame.key.turn == ir::human;
            link.solved = true;
            for (std::size_t k = 0; k < count; ++k) {
                const std::int64_t w = weighted ? heads[k].weight : 1;
                const auto wd = static_cast<double>(w);
                value += results_.link(heads[k].link).value * w;
                if (__builtin_add_overflow(total, w, &total)) throw RationalOverflow{};
                if (weighted) choice.weights.push_back(w);
                sum.com += wd * heads[k].metrics.com;
                sum.human_wait += wd * heads[k].metrics.human_wait;
                sum.length += wd * heads[k].metrics.length;
                sum.delay += wd * heads[k].metrics.delay;
                link.solved = link.solved && results_.link(heads[k].link).solved;
            }
            const auto n = static_cast<double>(total);
            link.value = value.divided_by(total);
            metrics = Metrics{sum.com / n, sum.human_wait / n, sum.length / n, sum.delay / n};
        }
        if (!link.solved) link.first_failure = results_.choice_first_failure(heads, count);  // as in 2022
        head_link = results_.choice_link(std::move(choice), link);
        results_.set_extra(head_link, PolicyBuilder::TerminalExtra{true, false, metrics});
    }
    for (auto p = frame.pre_end; p-- > frame.pre_begin;) head_link = results_.step_link(pre_stack_[p], head_link);
    return {head_link, metrics};
}

std::uint32_t Search::search_2023(StateId root, bool delaying) {
    std::vector<Edge>& edge_stack = successors_.edges();
    const std::size_t edges_base = edge_stack.size();
    try {
        if (!push_2023(root, delaying, Counts{})) {
            // Only the stepper starts a search inside a delaying branch, and only inside a DELAY
            // alternative that was not abandoned; should it be, say so rather than plan nothing.
            const std::uint32_t failure = ctx_.add_failure(FailureKind::error, "R:DELAY", "the DELAY alternative is abandoned here");
            root_turn_2023_ = RootTurn2023{};
            root_turn_2023_.pre_failure = static_cast<std::int32_t>(failure);
            root_turn_2023_.link = terminal_2023(Link::Kind::failure, failure, false, Metrics{}, false);
            return root_turn_2023_.link;
        }
        std::uint32_t finished = 0;
        while (!frames_2023_.empty()) {
            Frame2023& frame = frames_2023_.back();
            const std::size_t own = frame.edges_end - frame.edges_begin;
            const std::size_t total = own + frame.delay_edges.size();
            if (frame.pre_failure < 0 && frame.next < total) {
                const bool is_delay = frame.next >= own;
                if (is_delay) frame.log_mark = request_log_.size();
                // A copy: pushing the child may move the frames and the edge stack.
                const Edge edge = is_delay ? frame.delay_edges[frame.next - own] : edge_stack[frame.edges_begin + frame.next];
                Counts counts = frame.after_pre;
                for (std::size_t k = 0; k < edge.step_count; ++k) counts.add(edge.steps[k]);
                if (edge.outcome == Outcome::child) {
                    const bool child_delaying = is_delay || frame.children_delaying;
                    if (on_path_2023_.count(path_key(edge.child, child_delaying)) != 0) {
                        const std::uint32_t failure = ctx_.add_failure(
                            FailureKind::loop, edge.step_count ? make_step(ctx_, edge.steps[edge.step_count - 1]).text() : "",
                            "the branch comes back to a state already on its path");
                        const std::uint32_t leaf = terminal_2023(Link::Kind::failure, failure, false, counts.metrics(), false);
                        heads_2023_.push_back(Head2023{results_.edge_chain(edge, leaf), true, counts.metrics(), edge.weight, edge.methods});
                        ++frame.next;
                    } else if (!push_2023(edge.child, child_delaying, counts)) {
                        abandon_delay_2023();
                    }
                    continue;
                }
                const bool success = edge.outcome == Outcome::success;
                const bool diverges = success && frame.turn_key.truth != frame.turn_key.belief;
                const std::uint32_t leaf = success ? terminal_2023(Link::Kind::success, 0, true, counts.metrics(), diverges)
                                                   : terminal_2023(Link::Kind::failure, edge.failure, false, counts.metrics(), false);
                heads_2023_.push_back(Head2023{results_.edge_chain(edge, leaf), !success, counts.metrics(), edge.weight, edge.methods});
                ++frame.next;
                continue;
            }
            // Every alternative, its DELAY alternatives included, is evaluated.
            const auto [result, metrics] = finish_frame_2023(frame);
            if (frames_2023_.size() == 1) {  // the root: what the stepper shows of this turn
                root_turn_2023_ = RootTurn2023{};
                root_turn_2023_.communications.assign(pre_stack_.begin() + frame.pre_begin, pre_stack_.begin() + frame.pre_end);
                root_turn_2023_.pre_failure = frame.pre_failure;
                root_turn_2023_.own = frame.edges_end - frame.edges_begin;
                root_turn_2023_.children_delaying = frame.children_delaying;
                root_turn_2023_.edges.assign(edge_stack.begin() + frame.edges_begin, edge_stack.begin() + frame.edges_end);
                for (std::size_t k = 0; k < frame.delay_edges.size(); ++k)
                    if (!frame.delay_abandoned[k]) root_turn_2023_.edges.push_back(frame.delay_edges[k]);
                root_turn_2023_.heads.assign(heads_2023_.begin() + frame.heads_begin, heads_2023_.end());
                root_turn_2023_.link = result;
            }
            on_path_2023_.erase(path_key(frame.state, frame.delaying));
            edge_stack.resize(frame.edges_begin);
            pre_stack_.resize(frame.pre_begin);
            heads_2023_.resize(frame.heads_begin);
            frames_2023_.pop_back();
            finished = result;
            if (!frames_2023_.empty()) {
                Frame2023& parent = frames_2023_.back();
                const std::size_t parent_own = parent.edges_end - parent.edges_begin;
                const Edge& edge = parent.next < parent_own ? edge_stack[parent.edges_begin + parent.next]
                                                            : parent.delay_edges[parent.next - parent_own];
                heads_2023_.push_back(Head2023{results_.edge_chain(edge, result), false, metrics, edge.weight, edge.methods});
                ++parent.next;
            }
        }
        request_log_.clear();
        return finished;
    } catch (...) {
        // Leave nothing half-built for a later search of the same Search (the stepper's).
        frames_2023_.clear();
        pre_stack_.clear();
        heads_2023_.clear();
        on_path_2023_.clear();
        request_log_.clear();
        edge_stack.resize(edges_base);
        throw;
    }
}

// The stepper's view of one turn under the 2023 rules: the tree is searched from `state` (a tree
// has no shared results to reuse), and the root turn's alternatives, its DELAY alternatives
// included, are read from what that search kept. The metrics are counted from `state`, which
// selects as from the root (the same prefix is added to every child). The caller says whether
// `state` is inside a delaying branch (ExploreAlternative::delaying). DELAY requests from below
// that would walk back above `state` are not made: they would add DELAY alternatives to earlier
// turns only, never to this one or below it.
bool Search::explore_turn_2023(StateId state, ExploreTurn& out, std::string& error, bool delaying) {
    out = ExploreTurn{};
    const Key key = decode(state);
    out.actor = key.turn;
    out.truth = VectorId{key.truth};
    out.belief = VectorId{key.belief};
    ctx_.limits.restart(true);
    if (const std::string invalid = invalid_options(ctx_.options); !invalid.empty()) {
        out.failure = Failure{FailureKind::error, "", invalid};
        return true;
    }
    try {
        search_2023(state, delaying && ctx_.options.delay);
    } catch (const LimitReached& limit) {
        // search_2023 left nothing half-built.
        error = limit.message;
        return false;
    } catch (const std::bad_alloc&) {
        error = out_of_memory_message("searching from this state");
        return false;
    }
    const RootTurn2023& root = root_turn_2023_;
    const Link& link = results_.link(root.link);
    out.solved = link.solved;
    out.value = link.value.to_double();
    if (link.first_failure >= 0) out.first_failure = ctx_.failures[static_cast<std::size_t>(link.first_failure)];
    std::vector<Step> shared;  // the robot's communications, shown in front of each alternative
    for (const StepRec& step : root.communications) {
        if (key.turn == ir::human) {
            out.communication = make_step(ctx_, step);
        } else {
            shared.push_back(make_step(ctx_, step));
        }
        out.truth = VectorId{step.truth};
        out.belief = VectorId{step.belief};
    }
    if (root.pre_failure >= 0) {
        out.failure = ctx_.failures[static_cast<std::size_t>(root.pre_failure)];
        return true;
    }
    if (root.edges.empty()) {
        out.failure = Failure{FailureKind::error, "", "no alternative to refine"};
        return true;
    }
    // The chain after the communications ends in the root's choice, or is its only alternative's.
    std::uint32_t after = root.link;
    for (std::size_t k = 0; k < root.communications.size(); ++k) after = results_.link(after).next;
    if (root.heads.size() == 1) {
        out.selected = results_.link(root.heads[0].link).solved ? 0 : -1;
    } else {
        out.selected = results_.choice(results_.link(after).ref).selected;
        out.choice = results_.choice(results_.link(after).ref).kind;
    }
    for (std::size_t k = 0; k < root.edges.size(); ++k) {
        const Edge& edge = root.edges[k];
        ExploreAlternative alternative = explore_alternative(edge, shared, out.truth, out.belief);
        if (k < root.heads.size()) {
            alternative.solved = results_.link(root.heads[k].link).solved;
            alternative.value = results_.link(root.heads[k].link).value.to_double();
            alternative.metrics = root.heads[k].metrics;
        }
        alternative.delaying = ctx_.options.delay && (k >= root.own || root.children_delaying);
        out.alternatives.push_back(std::move(alternative));
    }
    return true;
}

} // namespace hatp::planner
