#include "differential/naive_planner.hpp"

#include "common/errors.hpp"
#include "planner/evaluator.hpp"

#include <algorithm>
#include <optional>
#include <utility>

namespace differential {

using hatp::FailureKind;
using hatp::ir::Value;
namespace ir = hatp::ir;

namespace {

// An exact fraction, as small as the test needs (sums of integer costs and means).
struct Fraction {
    __extension__ typedef __int128 Int;
    Int num = 0, den = 1;

    static Int gcd(Int a, Int b) {
        if (a < 0) a = -a;
        while (b != 0) {
            Int t = a % b;
            a = b;
            b = t;
        }
        return a;
    }
    static Fraction make(Int n, Int d) {
        const Int g = gcd(n, d);
        return g > 1 ? Fraction{n / g, d / g} : Fraction{n, d};
    }
    Fraction plus(const Fraction& o) const { return make(num * o.den + o.num * den, den * o.den); }
    bool less(const Fraction& o) const { return num * o.den < o.num * den; }
    double to_double() const {  // the nearest double (both parts are exact doubles in these tests)
        return static_cast<double>(num) / static_cast<double>(den);
    }
};

struct Call {
    bool is_action = false;
    std::int32_t target = 0;
    std::vector<Value> args;
    bool operator==(const Call&) const = default;
};

struct State {
    std::vector<Value> truth, belief;
    std::vector<Call> agenda[2];
    int turn = 0;
    int inactive[2] = {0, 0};  // trailing WAIT/IDLE steps, at most 2 counted
    std::vector<bool> armed;   // X2: per trigger
    bool operator==(const State& o) const {
        return truth == o.truth && belief == o.belief && agenda[0] == o.agenda[0] && agenda[1] == o.agenda[1] &&
               turn == o.turn && inactive[0] == o.inactive[0] && inactive[1] == o.inactive[1] && armed == o.armed;
    }
};

enum class Kind { empty, both_empty, action, no_method, error };

struct Alternative {
    Kind kind = Kind::empty;
    std::vector<Call> list;      // the agenda as refined
    std::vector<Call> expansion;  // the first call and the rest of the expansion it came from
    std::int64_t weight = 1;      // X5: the product of the applied methods' weights
};

struct OutOfBudget {};

// What a subtree is worth.
struct Node {
    bool solved = false;
    Fraction value;
    std::optional<FailureKind> failure;
    std::vector<std::string> plans;
};

class Naive {
public:
    Naive(const ir::Domain& domain, const ir::Problem& problem, hatp::BeliefModel beliefs, std::uint64_t budget)
        : d_(domain), p_(problem), program_(domain), eval_(program_, no_functions_), observed_(beliefs == hatp::BeliefModel::observed),
          budget_(budget), slots_(256, 0) {}

    NaiveResult run() {
        NaiveResult out;
        State start;
        start.truth = p_.truth;
        start.belief = p_.truth;
        for (const auto& [instance, value] : p_.human_belief) start.belief[static_cast<std::size_t>(instance)] = value;
        for (int agent : {0, 1})
            for (const auto& call : p_.agenda[agent]) start.agenda[agent].push_back(Call{call.is_action, call.target, call.args});
        start.turn = p_.first;
        start.armed.assign(d_.triggers.size(), true);
        Node root;
        try {
            bool error = false;
            try {
                if (observed_) assess(start.truth, start.belief);
                check_triggers(start);  // X2: once before the first step
            } catch (const hatp::RuntimeError&) {
                error = true;
            }
            root = error ? leaf_failure(FailureKind::error) : search(start);
        } catch (const OutOfBudget&) {
            out.finished = false;
            return out;
        }
        out.solved = root.solved;
        out.value = root.value.to_double();
        if (!root.solved) out.failure = root.failure;
        out.plans = std::move(root.plans);
        return out;
    }

private:
    ir::ConstId self_of(int agent) const { return d_.agent_constant[agent]; }
    void bind(const Call& call) { std::copy(call.args.begin(), call.args.end(), slots_.begin()); }
    bool holds(ir::ExprId e, const std::vector<Value>& s, int agent) {
        return eval_.holds(e, s.data(), slots_.data(), self_of(agent));
    }

    std::string name_of(const Call& call) const {
        const auto& params = call.is_action ? d_.actions[static_cast<std::size_t>(call.target)].params
                                            : d_.tasks[static_cast<std::size_t>(call.target)].params;
        std::string text = call.is_action ? d_.actions[static_cast<std::size_t>(call.target)].name
                                          : d_.tasks[static_cast<std::size_t>(call.target)].name;
        text += '(';
        for (std::size_t k = 0; k < call.args.size(); ++k) {
            if (k) text += ',';
            text += d_.value_text(params[k].type, call.args[k]);
        }
        return text + ")";
    }

    // ---- §3 refinement
    std::vector<Call> body_calls(const std::vector<ir::Subtask>& body, const std::vector<Value>& s, int agent) {
        std::vector<Call> calls;
        for (const auto& sub : body) {
            const auto& params = sub.is_action ? d_.actions[static_cast<std::size_t>(sub.target)].params
                                               : d_.tasks[static_cast<std::size_t>(sub.target)].params;
            Call call{sub.is_action, sub.target, {}};
            for (std::size_t k = 0; k < sub.args.size(); ++k) {
                const Value v = eval_.eval(sub.args[k], s.data(), slots_.data(), self_of(agent));
                if (!eval_.value_in_type(params[k].type, v)) throw hatp::RuntimeError{"argument outside its type"};
                call.args.push_back(v);
            }
            calls.push_back(std::move(call));
        }
        return calls;
    }

    struct InProgress {
        Call task;
        std::size_t rest_length;  // the expansion is in progress while the list is longer
    };

    void refine_from(int agent, const std::vector<Value>& s, std::vector<Call> list, std::size_t produced,
                     std::vector<InProgress> ancestors, int expansions, bool other_empty, std::vector<Alternative>& out,
                     std::int64_t weight = 1) {
        const std::size_t first_out = out.size();
        refine_unweighted(agent, s, std::move(list), produced, std::move(ancestors), expansions, other_empty, out, weight);
        for (std::size_t k = first_out; k < out.size(); ++k)
            if (out[k].weight == 0) out[k].weight = weight;
    }

    // Alternatives are pushed with weight 0 meaning "this call's weight"; a method's recursion
    // passes its own product down.
    void refine_unweighted(int agent, const std::vector<Value>& s, std::vector<Call> list, std::size_t produced,
                           std::vector<InProgress> ancestors, int expansions, bool other_empty,
                           std::vector<Alternative>& out, std::int64_t weight) {
        const auto part = [&](const std::vector<Call>& l, std::size_t n) {
            return std::vector<Call>(l.begin(), l.begin() + static_cast<std::ptrdiff_t>(std::max<std::size_t>(n, 1)));
        };
        for (;;) {
            if (list.empty()) {
                out.push_back(Alternative{other_empty ? Kind::both_empty : Kind::empty, {}, {}, 0});
                return;
            }
            while (!ancestors.empty() && list.size() <= ancestors.back().rest_length) ancestors.pop_back();
            const Call front = list.front();
            try {
                bind(front);
                if (front.is_action) {
                    const auto& action = d_.actions[static_cast<std::size_t>(front.target)];
                    if (action.done != ir::no_expr && holds(action.done, s, agent)) {
                        list.erase(list.begin());
                        if (produced > 0) --produced;
                        continue;
                    }
                    out.push_back(Alternative{Kind::action, list, part(list, produced), 0});
                    return;
                }
                const auto& task = d_.tasks[static_cast<std::size_t>(front.target)];
                if (task.done != ir::no_expr && holds(task.done, s, agent)) {
                    list.erase(list.begin());
                    if (produced > 0) --produced;
                    continue;
                }
                for (const auto& a : ancestors)
                    if (a.task == front) {
                        out.push_back(Alternative{Kind::error, list, part(list, produced), 0});
                        return;
                    }
                if (expansions >= 10000) {
                    out.push_back(Alternative{Kind::error, list, part(list, produced), 0});
                    return;
                }
                const std::vector<Call> rest(list.begin() + 1, list.end());
                bool any = false;
                for (const auto& method : task.methods) {
                    bind(front);
                    std::vector<Call> body;
                    try {
                        if (!holds(method.guard, s, agent)) continue;
                        body = body_calls(method.body, s, agent);
                    } catch (const hatp::RuntimeError&) {
                        any = true;
                        out.push_back(Alternative{Kind::error, list, part(list, produced), 0});
                        continue;
                    }
                    any = true;
                    std::vector<Call> next = body;
                    next.insert(next.end(), rest.begin(), rest.end());
                    auto next_ancestors = ancestors;
                    if (!body.empty()) next_ancestors.push_back(InProgress{front, rest.size()});
                    const std::size_t next_produced = body.size() + (produced > 0 ? produced - 1 : 0);
                    refine_from(agent, s, std::move(next), next_produced, std::move(next_ancestors), expansions + 1,
                                other_empty, out, weight * method.weight);
                }
                if (!any) out.push_back(Alternative{Kind::no_method, list, part(list, produced), 0});
                return;
            } catch (const hatp::RuntimeError&) {
                out.push_back(Alternative{Kind::error, list, part(list, produced), 0});
                return;
            }
        }
    }

    std::vector<Alternative> refine(int agent, const std::vector<Value>& s, const std::vector<Call>& agenda,
                                    bool other_empty) {
        std::vector<Alternative> out;
        refine_from(agent, s, agenda, 0, {}, 0, other_empty, out);
        return out;
    }

    // ---- §5
    std::vector<Value> apply(const Call& call, const std::vector<Value>& from, const std::vector<Value>& to) {
        const auto& action = d_.actions[static_cast<std::size_t>(call.target)];
        bind(call);
        std::vector<hatp::planner::Write> writes;
        eval_.collect_writes(action, from.data(), slots_.data(), self_of(action.agent), writes);
        std::vector<Value> result = to;
        eval_.perform(writes, result);
        return result;
    }

    bool effects_differ(const Call& call, const std::vector<Value>& w, const std::vector<Value>& b) {
        const auto& action = d_.actions[static_cast<std::size_t>(call.target)];
        bind(call);
        const bool in_b = holds(action.pre, b, action.agent);
        bind(call);
        const bool in_w = holds(action.pre, w, action.agent);
        if (in_b != in_w) return true;
        if (!in_b) return false;
        if (action.cost_expr != ir::no_expr && cost_of(call, b) != cost_of(call, w)) return true;
        return apply(call, b, w) != apply(call, w, w) || apply(call, b, b) != apply(call, w, b);
    }

    bool refinements_differ(const std::vector<Alternative>& rb, const std::vector<Alternative>& rw,
                            const std::vector<Value>& w, const std::vector<Value>& b) {
        if (rb.size() != rw.size()) return true;
        for (std::size_t k = 0; k < rb.size(); ++k)
            if (rb[k].kind != rw[k].kind || rb[k].expansion != rw[k].expansion) return true;
        for (const auto& alt : rb)
            if (alt.kind == Kind::action && effects_differ(alt.list.front(), w, b)) return true;
        return false;
    }

    // The smallest set of communicable divergences, by size then lexicographically, for which
    // `fixed(aligned)` holds.
    template <class Fixed>
    std::optional<std::vector<std::size_t>> smallest_alignment(const std::vector<Value>& w, const std::vector<Value>& b,
                                                               Fixed fixed) {
        if (!d_.channel.exists) return std::nullopt;
        std::vector<std::size_t> divergent;
        for (std::size_t i = 0; i < w.size(); ++i)
            if (w[i] != b[i] && d_.channel.about_instance[i]) divergent.push_back(i);
        const std::size_t n = divergent.size();
        for (std::size_t size = 1; size <= n; ++size) {
            // Every subset of `size` elements, in lexicographic order, by recursion.
            std::optional<std::vector<std::size_t>> found;
            std::vector<std::size_t> chosen;
            const auto walk = [&](auto& self, std::size_t from) -> void {
                if (found) return;
                if (chosen.size() == size) {
                    std::vector<Value> aligned = b;
                    for (const auto k : chosen) aligned[divergent[k]] = w[divergent[k]];
                    if (fixed(aligned)) {
                        found.emplace();
                        for (const auto k : chosen) found->push_back(divergent[k]);
                    }
                    return;
                }
                for (std::size_t k = from; k < n; ++k) {
                    chosen.push_back(k);
                    self(self, k + 1);
                    chosen.pop_back();
                    if (found) return;
                }
            };
            walk(walk, 0);
            if (found) return found;
        }
        return std::nullopt;
    }

    std::string com_text(const std::vector<std::size_t>& set, const std::vector<Value>& w) const {
        std::string text = "R:COM(";
        for (std::size_t k = 0; k < set.size(); ++k) {
            if (k) text += ',';
            text += d_.instances[set[k]].text + "=" + d_.value_text(static_cast<ir::InstanceId>(set[k]), w[set[k]]);
        }
        return text + ")";
    }

    // X6: an action's cost in the actor's state.
    std::int64_t cost_of(const Call& call, const std::vector<Value>& s) {
        const auto& action = d_.actions[static_cast<std::size_t>(call.target)];
        if (action.cost_expr == ir::no_expr) return action.cost;
        bind(call);
        const Value cost = eval_.eval(action.cost_expr, s.data(), slots_.data(), self_of(action.agent));
        if (cost < 0) throw hatp::RuntimeError{"negative cost"};
        return cost;
    }

    // ---- §4
    // Where instance i is according to state s (nullopt: not observable).
    std::optional<Value> where_in(std::size_t i, const std::vector<Value>& s) {
        const auto& instance = d_.instances[i];
        const auto& attribute = d_.attributes[static_cast<std::size_t>(instance.attribute)];
        Value where = 0;
        if (attribute.observability == ir::Observability::position) {
            where = s[i];
        } else if (attribute.observability == ir::Observability::observable && instance.location != ir::no_expr) {
            std::copy(instance.args.begin(), instance.args.end(), slots_.begin());
            where = eval_.eval(instance.location, s.data(), slots_.data(), self_of(0));
        } else {
            return std::nullopt;
        }
        for (int agent : {0, 1})
            if (where == d_.agent_constant[agent]) where = s[static_cast<std::size_t>(d_.position_instance[agent])];
        return where;
    }

    void assess(const std::vector<Value>& w, std::vector<Value>& b) {
        const Value here = w[static_cast<std::size_t>(d_.position_instance[1])];
        const std::vector<Value> before = b;  // X4: both rules read the belief before the assessment
        for (std::size_t i = 0; i < d_.instances.size(); ++i) {
            const auto where = where_in(i, w);
            if (!where) continue;
            const bool refutable = d_.attributes[static_cast<std::size_t>(d_.instances[i].attribute)].refutable;
            if (*where == here || (refutable && *where_in(i, before) == here)) b[i] = w[i];
        }
    }

    // X2: rising edges; all firing triggers' subtasks, in declaration order, in front.
    void check_triggers(State& next) {
        for (int agent : {0, 1}) {
            const auto& view = agent == 0 ? next.truth : next.belief;
            std::vector<Call> queued;
            for (std::size_t t = 0; t < d_.triggers.size(); ++t) {
                const auto& trigger = d_.triggers[t];
                if (trigger.agent != agent) continue;
                const bool now = holds(trigger.condition, view, agent);
                if (next.armed[t] && now) {
                    next.armed[t] = false;
                    auto calls = body_calls(trigger.body, view, agent);
                    queued.insert(queued.end(), calls.begin(), calls.end());
                } else if (!next.armed[t] && !now) {
                    next.armed[t] = true;
                }
            }
            next.agenda[agent].insert(next.agenda[agent].begin(), queued.begin(), queued.end());
        }
    }

    bool copresent(const std::vector<Value>& w) const {
        return w[static_cast<std::size_t>(d_.position_instance[0])] == w[static_cast<std::size_t>(d_.position_instance[1])];
    }

    // An alternative's own steps and where they lead.
    struct Branch {
        std::vector<std::string> steps;
        Fraction cost;
        enum class End { state, success, failure } end = End::state;
        FailureKind failure = FailureKind::error;
        State next;
        std::int64_t weight = 1;
    };

    Node leaf_failure(FailureKind kind) {
        Node node;
        node.failure = kind;
        node.plans.push_back(std::string("FAIL:") + hatp::to_string(kind));
        return node;
    }

    // After an action, WAIT or IDLE of `actor`: triggers, deadlock, the next state.
    void after_step(Branch& branch, State next, int actor, bool inactive) {
        next.inactive[actor] = inactive ? std::min(next.inactive[actor] + 1, 2) : 0;
        try {
            check_triggers(next);
        } catch (const hatp::RuntimeError&) {
            branch.end = Branch::End::failure;
            branch.failure = FailureKind::error;
            return;
        }
        if (next.inactive[0] >= 2 && next.inactive[1] >= 2) {
            branch.end = Branch::End::failure;
            branch.failure = FailureKind::idl;
            return;
        }
        next.turn = 1 - actor;
        branch.next = std::move(next);
    }

    void fail(Branch& branch, FailureKind kind) {
        branch.end = Branch::End::failure;
        branch.failure = kind;
    }

    void add_step(Branch& branch, std::string text, std::int64_t cost) {
        branch.steps.push_back(std::move(text));
        branch.cost = branch.cost.plus(Fraction{cost, 1});
    }

    // X3: success only when the goal holds in the truth.
    void both_empty(Branch& branch, const State& s) {
        branch.end = Branch::End::success;
        if (p_.goal == ir::no_expr) return;
        try {
            if (!holds(p_.goal, s.truth, 0)) fail(branch, FailureKind::goal);
        } catch (const hatp::RuntimeError&) {
            fail(branch, FailureKind::error);
        }
    }

    Branch human_branch(const State& s, const Alternative& alt) {
        Branch branch;
        State next = s;
        switch (alt.kind) {
        case Kind::both_empty: both_empty(branch, s); return branch;
        case Kind::error: fail(branch, FailureKind::error); return branch;
        case Kind::empty:  // the agenda is what the refinement left: nothing
            add_step(branch, "H:IDLE", d_.idle_cost[1]);
            next.agenda[1].clear();
            after_step(branch, next, 1, true);
            return branch;
        case Kind::no_method:
            add_step(branch, "H:WAIT", d_.wait_cost[1]);
            next.agenda[1] = alt.list;
            after_step(branch, next, 1, true);
            return branch;
        case Kind::action: break;
        }
        const Call& a = alt.list.front();
        const auto& action = d_.actions[static_cast<std::size_t>(a.target)];
        std::int64_t cost = 0;
        try {
            bind(a);
            if (!holds(action.pre, s.belief, 1)) {
                add_step(branch, "H:WAIT", d_.wait_cost[1]);
                next.agenda[1] = alt.list;
                after_step(branch, next, 1, true);
                return branch;
            }
            bind(a);
            if (!holds(action.pre, s.truth, 1)) {
                fail(branch, FailureKind::na);
                return branch;
            }
            cost = cost_of(a, s.belief);
            next.belief = apply(a, s.belief, s.belief);
            next.truth = apply(a, s.truth, s.truth);
            if (observed_) assess(next.truth, next.belief);
        } catch (const hatp::RuntimeError&) {
            fail(branch, FailureKind::error);
            return branch;
        }
        add_step(branch, "H:" + name_of(a), cost);
        next.agenda[1].assign(alt.list.begin() + 1, alt.list.end());
        after_step(branch, next, 1, false);
        return branch;
    }

    Branch robot_branch(const State& s, const Alternative& alt) {
        Branch branch;
        State next = s;
        switch (alt.kind) {
        case Kind::both_empty: both_empty(branch, s); return branch;
        case Kind::error: fail(branch, FailureKind::error); return branch;
        case Kind::empty:  // the agenda is what the refinement left: nothing
            add_step(branch, "R:IDLE", d_.idle_cost[0]);
            next.agenda[0].clear();
            after_step(branch, next, 0, true);
            return branch;
        case Kind::no_method:
            add_step(branch, "R:WAIT", d_.wait_cost[0]);
            next.agenda[0] = alt.list;
            after_step(branch, next, 0, true);
            return branch;
        case Kind::action: break;
        }
        const Call& a = alt.list.front();
        const auto& action = d_.actions[static_cast<std::size_t>(a.target)];
        std::int64_t cost = 0;
        try {
            if (observed_ && effects_differ(a, next.truth, next.belief)) {
                const auto set = smallest_alignment(next.truth, next.belief, [&](const std::vector<Value>& aligned) {
                    return !effects_differ(a, next.truth, aligned);
                });
                if (!set) {
                    fail(branch, FailureKind::unresolved);
                    return branch;
                }
                add_step(branch, com_text(*set, next.truth), d_.channel.cost);
                for (const auto i : *set) next.belief[i] = next.truth[i];
                next.inactive[0] = 0;
            }
            bind(a);
            if (!holds(action.pre, next.truth, 0)) {
                add_step(branch, "R:WAIT", d_.wait_cost[0]);
                next.agenda[0] = alt.list;
                after_step(branch, next, 0, true);
                return branch;
            }
            bind(a);
            if (!holds(action.pre, next.belief, 0)) {
                fail(branch, FailureKind::na);
                return branch;
            }
            cost = cost_of(a, next.truth);
            const auto truth = apply(a, next.truth, next.truth);
            auto belief = apply(a, next.belief, next.belief);
            next.truth = truth;
            if (observed_)  // X1: watching never reveals a hidden instance
                for (std::size_t i = 0; i < belief.size(); ++i)
                    if (d_.attributes[static_cast<std::size_t>(d_.instances[i].attribute)].observability ==
                        ir::Observability::hidden)
                        belief[i] = next.belief[i];
            if (!observed_ || copresent(next.truth)) next.belief = belief;
            if (observed_) assess(next.truth, next.belief);
        } catch (const hatp::RuntimeError&) {
            branch.steps.clear();
            branch.cost = Fraction{};
            fail(branch, FailureKind::error);
            return branch;
        }
        add_step(branch, "R:" + name_of(a), cost);
        next.agenda[0].assign(alt.list.begin() + 1, alt.list.end());
        after_step(branch, next, 0, false);
        return branch;
    }

    Node prefixed(const std::vector<std::string>& steps, const Fraction& cost, Node node) {
        node.value = cost.plus(node.value);
        std::string prefix;
        for (const auto& step : steps) prefix += (prefix.empty() ? "" : " ") + step;
        if (!prefix.empty())
            for (auto& plan : node.plans) plan = plan.empty() ? prefix : prefix + " " + plan;
        return node;
    }

    Node search(const State& s) {
        if (++nodes_ > budget_ || path_.size() > max_depth) throw OutOfBudget{};
        path_.push_back(s);
        Node node = turn(s);
        path_.pop_back();
        return node;
    }

    Node turn(const State& s) {
        State here = s;
        std::vector<std::string> pre_steps;
        Fraction pre_cost;
        std::vector<Branch> branches;
        const int actor = s.turn;
        try {
            if (actor == 1) {
                auto rb = refine(1, here.belief, here.agenda[1], here.agenda[0].empty());
                if (observed_) {
                    const auto rw = refine(1, here.truth, here.agenda[1], here.agenda[0].empty());
                    if (refinements_differ(rb, rw, here.truth, here.belief)) {
                        const auto set = smallest_alignment(here.truth, here.belief, [&](const std::vector<Value>& aligned) {
                            return !refinements_differ(refine(1, aligned, here.agenda[1], here.agenda[0].empty()), rw,
                                                       here.truth, aligned);
                        });
                        if (!set) return leaf_failure(FailureKind::unresolved);
                        pre_steps.push_back(com_text(*set, here.truth));
                        pre_cost = Fraction{d_.channel.cost, 1};
                        for (const auto i : *set) here.belief[i] = here.truth[i];
                        here.inactive[0] = 0;
                        rb = refine(1, here.belief, here.agenda[1], here.agenda[0].empty());
                    }
                }
                for (const auto& alt : rb) {
                    branches.push_back(human_branch(here, alt));
                    branches.back().weight = alt.weight;
                }
            } else {
                for (const auto& alt : refine(0, here.truth, here.agenda[0], here.agenda[1].empty()))
                    branches.push_back(robot_branch(here, alt));
            }
        } catch (const hatp::RuntimeError&) {
            return leaf_failure(FailureKind::error);
        }

        std::vector<Node> children;
        std::vector<std::int64_t> weights;
        std::vector<bool> failed_at_once;
        for (auto& branch : branches) {
            Node child;
            bool at_once = false;
            if (branch.end == Branch::End::success) {
                child.solved = true;
                child.plans.emplace_back();
            } else if (branch.end == Branch::End::failure) {
                child = leaf_failure(branch.failure);
                at_once = true;
            } else if (std::find(path_.begin(), path_.end(), branch.next) != path_.end()) {
                child = leaf_failure(FailureKind::loop);
                at_once = true;
            } else {
                child = search(branch.next);
            }
            children.push_back(prefixed(branch.steps, branch.cost, std::move(child)));
            failed_at_once.push_back(at_once);
            weights.push_back(branch.weight);
        }

        Node node;
        if (children.size() == 1) {
            node = std::move(children.front());
        } else if (actor == 0) {
            std::optional<std::size_t> best;
            for (std::size_t k = 0; k < children.size(); ++k)
                if (children[k].solved && (!best || children[k].value.less(children[*best].value))) best = k;
            node.solved = best.has_value();
            if (best) {
                node.value = children[*best].value;
                node.plans = children[*best].plans;
            }
        } else {
            node.solved = true;
            Fraction sum;
            Fraction::Int total = 0;
            for (std::size_t k = 0; k < children.size(); ++k) {
                sum = sum.plus(Fraction::make(children[k].value.num * weights[k], children[k].value.den));
                total += weights[k];
                node.solved = node.solved && children[k].solved;
            }
            node.value = Fraction::make(sum.num, sum.den * total);
        }
        if (children.size() > 1) {
            // Every child's branches, except at a solved robot choice (the selected child's).
            if (actor == 1 || !node.solved) {
                node.plans.clear();
                for (const auto& child : children) node.plans.insert(node.plans.end(), child.plans.begin(), child.plans.end());
            }
            if (!node.solved) {
                for (std::size_t k = 0; k < children.size() && !node.failure; ++k)
                    if (failed_at_once[k]) node.failure = children[k].failure;
                for (std::size_t k = 0; k < children.size() && !node.failure; ++k)
                    if (!children[k].solved) node.failure = children[k].failure;
            }
        }
        return prefixed(pre_steps, pre_cost, std::move(node));
    }

    const ir::Domain& d_;
    const ir::Problem& p_;
    std::vector<hatp::HostFunction> no_functions_;
    hatp::planner::Program program_;
    hatp::planner::Evaluator eval_;
    bool observed_;
    std::uint64_t budget_;
    std::uint64_t nodes_ = 0;
    static constexpr std::size_t max_depth = 300;  // recursion on the C++ stack
    std::vector<Value> slots_;
    std::vector<State> path_;
};

} // namespace

NaiveResult naive_plan(const ir::Domain& domain, const ir::Problem& problem, hatp::BeliefModel beliefs,
                       std::uint64_t node_budget) {
    Naive naive(domain, problem, beliefs, node_budget);
    return naive.run();
}

} // namespace differential
