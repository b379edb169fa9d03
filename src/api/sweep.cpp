// Sweeps: instantiating a sweep's problems, planning them (one shard of them, in parallel when
// asked, rows handed over in order within a bounded window), and the Table-1 renderings, written
// row by row (planning.md §7, docs/cli.md `hatp sweep`, docs/limits.md).
#include "api/sweep.hpp"

#include "api/domain_impl.hpp"
#include "api/locate.hpp"
#include "common/errors.hpp"
#include "common/plural.hpp"
#include "planner/domain_index.hpp"
#include "planner/workspace.hpp"
#include "planner/planner.hpp"
#include "planner/render.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <new>
#include <system_error>
#include <thread>

namespace hatp {
namespace sweeps {

std::vector<std::size_t> digits(const ir::Sweep& sweep, std::uint64_t n) {
    // The last dimension is the least significant digit: peel digits off from the end.
    std::vector<std::size_t> result(sweep.dimensions.size(), 0);
    for (std::size_t d = sweep.dimensions.size(); d-- > 0;) {
        const std::uint64_t radix = sweep.dimensions[d].values.size();
        if (radix == 0) continue;  // the checker rejects empty dimensions; stay total anyway
        result[d] = static_cast<std::size_t>(n % radix);
        n /= radix;
    }
    return result;
}

ir::Problem instantiate(const ir::Domain& domain, const ir::Sweep& sweep, std::uint64_t n) {
    ir::Problem problem = domain.problems.at(static_cast<std::size_t>(sweep.base_problem));
    problem.name = fmt::format("{}[{}]", sweep.name, n);
    const std::vector<std::size_t> chosen = digits(sweep, n);
    // Truth first, so that the human's belief (the truth unless overridden) follows it; belief
    // dimensions then override the base problem's overrides, whatever their order in the sweep.
    for (std::size_t d = 0; d < sweep.dimensions.size(); ++d) {
        const ir::Dimension& dimension = sweep.dimensions[d];
        if (dimension.values.empty()) continue;
        const ir::Value value = dimension.values[chosen[d]];
        switch (dimension.kind) {
        case ir::Dimension::Kind::truth:
            problem.truth.at(static_cast<std::size_t>(dimension.instance)) = value;
            break;
        case ir::Dimension::Kind::first:
            problem.first = static_cast<int>(value);
            break;
        case ir::Dimension::Kind::belief:
            break;
        }
    }
    for (std::size_t d = 0; d < sweep.dimensions.size(); ++d) {
        const ir::Dimension& dimension = sweep.dimensions[d];
        if (dimension.kind != ir::Dimension::Kind::belief || dimension.values.empty()) continue;
        const ir::Value value = dimension.values[chosen[d]];
        auto existing = std::find_if(problem.human_belief.begin(), problem.human_belief.end(),
                                     [&](const auto& entry) { return entry.first == dimension.instance; });
        if (existing != problem.human_belief.end())
            existing->second = value;
        else
            problem.human_belief.emplace_back(dimension.instance, value);
    }
    return problem;
}

namespace {

// Walks the part of the policy that `Policy::plans` prints (at a solved robot choice only the
// selected child), noting whether a communication or a human WAIT occurs. The policy may share
// nodes (a DAG), so each node is looked at once.
struct PrintedPolicyScan {
    const Policy& policy;
    std::vector<char> seen;
    bool communicates = false;
    bool human_waits = false;
    std::uint64_t communications = 0;
    std::uint64_t human_wait_steps = 0;

    explicit PrintedPolicyScan(const Policy& p) : policy(p), seen(p.nodes.size(), 0) {}

    void run() {
        if (policy.nodes.empty()) return;
        std::vector<std::uint32_t> pending{policy.root};  // explicit stack: deep policies are fine
        while (!pending.empty()) {
            const std::uint32_t index = pending.back();
            pending.pop_back();
            if (index >= policy.nodes.size() || seen[index]) continue;
            seen[index] = 1;
            const PolicyNode& node = policy.nodes[index];
            for (const Step& step : node.steps) {
                if (step.kind == StepKind::communicate) {
                    communicates = true;
                    ++communications;
                }
                if (step.kind == StepKind::wait && step.agent == AgentRole::human) {
                    human_waits = true;
                    ++human_wait_steps;
                }
            }
            if (node.choice == ChoiceKind::robot && node.solved && node.selected_child) {
                pending.push_back(node.children[*node.selected_child]);
            } else {
                pending.insert(pending.end(), node.children.begin(), node.children.end());
            }
        }
    }
};

std::string result_text(const Policy& policy) {
    if (policy.status == PlanStatus::solved) return "S";
    if (policy.failure) return to_string(policy.failure->kind);
    return to_string(policy.status == PlanStatus::limit ? FailureKind::limit : FailureKind::error);
}

}  // namespace

SweepRow::Outcome summarise(const Policy& policy) {
    SweepRow::Outcome outcome;
    outcome.result = result_text(policy);
    PrintedPolicyScan scan(policy);
    scan.run();
    outcome.communicates = scan.communicates;
    outcome.human_waits = scan.human_waits;
    outcome.communications = scan.communications;
    outcome.human_wait_steps = scan.human_wait_steps;
    outcome.cost = policy.cost;
    if (policy.status != PlanStatus::solved) outcome.failure = policy.failure;
    if (policy.metrics) {  // the 2023 rules report their own figures (planning.md §9.5)
        outcome.communicates = policy.communicates;
        outcome.human_waits = policy.human_waits;
        outcome.delayed = policy.delayed;
        outcome.non_rel_div = policy.non_rel_div;
        outcome.metrics = policy.metrics;
    }
    outcome.plans = policy.plans(&outcome.plans_truncated);
    return outcome;
}

SweepRow::Outcome summarise(planner::PlanOutline&& plan) {
    SweepRow::Outcome outcome;
    if (plan.status == PlanStatus::solved)
        outcome.result = "S";
    else if (plan.failure)
        outcome.result = to_string(plan.failure->kind);
    else
        outcome.result = to_string(plan.status == PlanStatus::limit ? FailureKind::limit : FailureKind::error);
    outcome.communicates = plan.communications > 0;
    outcome.human_waits = plan.human_wait_steps > 0;
    outcome.communications = plan.communications;
    outcome.human_wait_steps = plan.human_wait_steps;
    outcome.cost = plan.cost;
    if (plan.status != PlanStatus::solved) outcome.failure = plan.failure;
    if (plan.metrics) {  // as summarise(const Policy&), from what PolicyBuilder::summarise_2023 reads
        outcome.communicates = plan.metrics->com > 0;
        outcome.human_waits = plan.metrics->human_wait > 0;
        outcome.delayed = plan.metrics->delay > 0;
        outcome.non_rel_div = plan.non_rel_div;
        outcome.metrics = plan.metrics;
    }
    outcome.plans = std::move(plan.plans);
    outcome.plans_truncated = plan.plans_truncated;
    return outcome;
}

}  // namespace sweeps

namespace {

// Plans problem n of the sweep in every requested model.
SweepRow run_problem(const Domain::Impl& impl, const ir::Sweep& sweep, std::uint64_t n,
                     const SweepOptions& options, const planner::DomainIndex& index, planner::WorkspacePool& workspaces) {
    SweepRow row;
    row.index = n;
    const std::vector<std::size_t> chosen = sweeps::digits(sweep, n);
    for (std::size_t d = 0; d < sweep.dimensions.size(); ++d) {
        const auto& texts = sweep.dimensions[d].value_texts;
        row.dimension_values.push_back(chosen[d] < texts.size() ? texts[chosen[d]] : std::string());
    }
    const ir::Problem problem = sweeps::instantiate(*impl.ir, sweep, n);
    std::unique_ptr<planner::SearchWorkspace> workspace = workspaces.acquire();
    for (BeliefModel model : options.models) {
        PlanOptions plan_options;
        plan_options.beliefs = model;
        // The 2023 rules are those of the observed model; an omniscient column keeps §1–§8.
        if (model == BeliefModel::observed) {
            plan_options.semantics = options.semantics;
            plan_options.delay = options.delay;
        }
        plan_options.max_nodes = options.max_nodes;
        plan_options.timeout_seconds = options.timeout_seconds;
        // A row, its plan texts included, comes from the search's own records
        // (planner::PlanOutline) without building the Policy.
        planner::PlanOutline outline = planner::plan_outline(*impl.ir, problem, plan_options, impl.functions, &index,
                                                             workspace.get(), options.plans);
        if (outline.failure) locate::failure(*outline.failure, impl.text);
        row.outcomes.push_back(sweeps::summarise(std::move(outline)));
    }
    workspaces.release(std::move(workspace));
    return row;
}

// Plans `count` problems (`produce(k)` makes the row of the k-th) and hands the rows to
// `deliver` in order, from the calling thread, each as soon as it and every row before it exist.
// With several jobs, workers plan ahead of the next row to deliver by at most `window` rows, so
// memory is bounded by the window, not by `count`. An exception thrown by `produce` (a worker)
// or by `deliver` / `progress` (the caller's callbacks) stops the workers and is rethrown here
// once they have all finished.
class OrderedRun {
public:
    using Produce = std::function<SweepRow(std::uint64_t)>;
    using Deliver = std::function<void(SweepRow&&)>;
    using Progress = std::function<void(std::uint64_t, std::uint64_t)>;

    OrderedRun(std::uint64_t count, unsigned jobs, Produce produce, Deliver deliver, const Progress& progress)
        : count_(count), jobs_(jobs), produce_(std::move(produce)), deliver_(std::move(deliver)), progress_(progress) {}

    void run() {
        if (jobs_ <= 1 || count_ <= 1) return run_serially();
        window_ = static_cast<std::uint64_t>(jobs_) * 4;
        slots_.resize(static_cast<std::size_t>(std::min<std::uint64_t>(window_, count_)));
        const unsigned thread_count = static_cast<unsigned>(std::min<std::uint64_t>(jobs_, count_));
        std::vector<std::thread> threads;
        threads.reserve(thread_count);
        try {
            for (unsigned t = 0; t < thread_count; ++t) threads.emplace_back([this] { work(); });
        } catch (const std::system_error&) {
            // No more threads to be had: the ones that started do the work; with none, this one does.
            if (threads.empty()) return run_serially();
        }
        try {
            hand_over();
        } catch (...) {
            stop(std::current_exception());
        }
        for (std::thread& thread : threads) thread.join();
        if (failure_) std::rethrow_exception(failure_);
    }

private:
    struct Slot {
        bool ready = false;
        SweepRow row;
    };

    void run_serially() {
        for (std::uint64_t k = 0; k < count_; ++k) {
            deliver_(produce_(k));
            if (progress_) progress_(k + 1, count_);
        }
    }

    // A worker: takes the next problem once it is within the window of the next row to deliver.
    void work() {
        for (;;) {
            std::uint64_t k = 0;
            {
                std::unique_lock lock(mutex_);
                changed_.wait(lock, [&] { return stopped_ || next_ >= count_ || next_ < delivered_ + window_; });
                if (stopped_ || next_ >= count_) return;
                k = next_++;
            }
            try {
                SweepRow row = produce_(k);
                std::lock_guard lock(mutex_);
                Slot& slot = slots_[static_cast<std::size_t>(k % slots_.size())];
                slot.row = std::move(row);
                slot.ready = true;
            } catch (...) {
                stop(std::current_exception());
                return;
            }
            changed_.notify_all();
        }
    }

    // The calling thread: delivers the rows in order as they become ready.
    void hand_over() {
        while (delivered_ < count_) {
            SweepRow row;
            {
                std::unique_lock lock(mutex_);
                Slot& slot = slots_[static_cast<std::size_t>(delivered_ % slots_.size())];
                changed_.wait(lock, [&] { return stopped_ || slot.ready; });
                if (stopped_) return;
                row = std::move(slot.row);
                slot = Slot{};
            }
            deliver_(std::move(row));
            {
                std::lock_guard lock(mutex_);
                ++delivered_;
            }
            changed_.notify_all();
            if (progress_) progress_(delivered_, count_);
        }
    }

    void stop(std::exception_ptr failure) {
        {
            std::lock_guard lock(mutex_);
            if (!failure_) failure_ = std::move(failure);
            stopped_ = true;
        }
        changed_.notify_all();
    }

    const std::uint64_t count_;
    const unsigned jobs_;
    Produce produce_;
    Deliver deliver_;
    const Progress& progress_;
    std::uint64_t window_ = 1;

    std::mutex mutex_;
    std::condition_variable changed_;
    std::vector<Slot> slots_;        // row k waits in slots_[k % size] until delivered
    std::uint64_t next_ = 0;         // the next problem a worker takes
    std::uint64_t delivered_ = 0;    // rows handed over so far
    bool stopped_ = false;
    std::exception_ptr failure_;
};

// The shard's problems are n = shard_index, shard_index + shard_count, …, below `total`.
std::uint64_t shard_size(std::uint64_t total, std::uint64_t shard_index, std::uint64_t shard_count) {
    if (shard_index >= total) return 0;
    return (total - shard_index - 1) / shard_count + 1;
}

}  // namespace

SweepResult Domain::sweep_heading(std::string_view name, const SweepOptions& options) const {
    SweepResult result;
    const int index = impl_->sweep_index(name);
    if (index < 0) return result;  // unknown: an empty result without a name (see has_sweep)
    const ir::Sweep& sweep = impl_->ir->sweeps[static_cast<std::size_t>(index)];
    result.name = sweep.name;
    result.models = options.models;
    result.semantics = options.semantics;
    result.delay = options.delay;
    for (const ir::Dimension& dimension : sweep.dimensions) result.dimension_headers.push_back(dimension.header);
    if (options.shard_count == 0) {
        result.error = "invalid shard: the shard count must be at least 1";
    } else if (options.shard_index >= options.shard_count) {
        result.error = fmt::format("invalid shard: the shard index ({}) must be below the shard count ({})",
                                   options.shard_index, options.shard_count);
    } else {
        result.problems = shard_size(sweep.problem_count(), options.shard_index, options.shard_count);
    }
    return result;
}

Domain::SweepProblem Domain::sweep_problem(std::string_view name, std::uint64_t n) const {
    SweepProblem out;
    const int index = impl_->sweep_index(name);
    if (index < 0) {
        out.error = fmt::format("no sweep `{}`{}", name, impl_->sweep_suggestion(name));
        return out;
    }
    const ir::Domain& domain = *impl_->ir;
    const ir::Sweep& sweep = domain.sweeps[static_cast<std::size_t>(index)];
    if (n >= sweep.problem_count()) {
        out.error = fmt::format("sweep `{}` has {}, numbered 0 to {}; there is no row {}", sweep.name,
                                counted(sweep.problem_count(), "problem"), sweep.problem_count() - 1, n);
        return out;
    }
    out.problem = domain.problems.at(static_cast<std::size_t>(sweep.base_problem)).name;
    const std::vector<std::size_t> chosen = sweeps::digits(sweep, n);
    for (std::size_t d = 0; d < sweep.dimensions.size(); ++d) {
        const ir::Dimension& dimension = sweep.dimensions[d];
        if (dimension.values.empty()) continue;
        const std::string& value = dimension.value_texts.at(chosen[d]);
        switch (dimension.kind) {
        case ir::Dimension::Kind::truth:
            out.overrides.init.push_back(InstanceValue{domain.instances[static_cast<std::size_t>(dimension.instance)].text, value});
            break;
        case ir::Dimension::Kind::belief:
            out.overrides.belief.push_back(
                InstanceValue{domain.instances[static_cast<std::size_t>(dimension.instance)].text, value});
            break;
        case ir::Dimension::Kind::first:
            out.overrides.first = dimension.values[chosen[d]] == ir::robot ? AgentRole::robot : AgentRole::human;
            break;
        }
    }
    return out;
}

SweepResult Domain::sweep(std::string_view name, const SweepOptions& options) const {
    const auto started = std::chrono::steady_clock::now();
    SweepResult result = sweep_heading(name, options);
    if (result.name.empty() || !result.error.empty()) return result;
    const ir::Sweep& sweep = impl_->ir->sweeps[static_cast<std::size_t>(impl_->sweep_index(name))];
    const std::uint64_t count = result.problems;
    unsigned jobs = options.jobs;
    if (jobs == 0) jobs = std::max(1u, std::thread::hardware_concurrency());
    // What the planner derives from the domain alone, built once for every problem (and job).
    const planner::DomainIndex index(*impl_->ir);
    // ... and the searches' memory, passed from one problem to the next of each job.
    planner::WorkspacePool workspaces;
    auto produce = [&](std::uint64_t k) {
        return run_problem(*impl_, sweep, options.shard_index + k * options.shard_count, options, index, workspaces);
    };
    std::uint64_t delivered = 0;
    auto deliver = [&](SweepRow&& row) {
        ++delivered;
        if (options.on_row)
            options.on_row(row);
        else
            result.rows.push_back(std::move(row));
    };
    try {
        OrderedRun(count, jobs, produce, deliver, options.progress).run();
    } catch (const std::bad_alloc&) {
        // The rows kept (without on_row) can outgrow memory; the planner reports its own.
        result.error = out_of_memory_message(fmt::format("sweeping ({} of {} done)", delivered, counted(count, "problem")));
    }
    result.millis = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
    return result;
}

// ---------------------------------------------------------------------------------------------
// Rendering

namespace {

// A count over a total, and its percentage truncated (not rounded) to two decimals, as the
// reference prints it: 96/417 is 23.02 %, not 23.03 %.
struct Ratio {
    std::uint64_t count = 0;
    std::uint64_t total = 0;

    std::string percent(unsigned decimals = 2) const {
        if (total == 0) return "-";
        std::uint64_t scale = 1;
        for (unsigned d = 0; d < decimals; ++d) scale *= 10;
        // count <= total < 2^64 / 10^8 in any sweep that can run; beyond, fall back to a double.
        if (count > std::numeric_limits<std::uint64_t>::max() / (100 * scale))
            return fmt::format("{:.{}f}", static_cast<double>(count) * 100.0 / static_cast<double>(total), decimals);
        const std::uint64_t units = count * 100 * scale / total;
        if (decimals == 0) return std::to_string(units);
        return fmt::format("{}.{:0{}}", units / scale, units % scale, decimals);
    }
    double percent_value() const {
        return total == 0 ? 0.0 : static_cast<double>(count * 10000 / total) / 100.0;
    }
};

// The Table-1 figures of one belief model: `S` over all problems, failures by kind over all
// failures, `Com` and `HWait` over all problems. A model planned under the 2023 rules (its
// outcomes carry metrics) has, instead, `Com`, `HWait`, `Delayed` and `NonRelDiv` over the solved
// problems, and the mean of each root metric over the solved problems (planning.md §9.5).
struct ModelSummary {
    BeliefModel model = BeliefModel::observed;
    Ratio solved;
    std::vector<std::pair<std::string, Ratio>> failures;  // the kinds shown, in a fixed order
    Ratio communicates;
    Ratio human_waits;
    bool rules_2023 = false;
    Ratio delayed;
    Ratio non_rel_div;
    Metrics mean;  // over the solved problems; all 0 when none is
};

// Whether the outcomes of model `m` come from the 2023 rules: the planner reports metrics then.
bool has_2023_results(const SweepResult& result, std::size_t model_index) {
    for (const SweepRow& row : result.rows)
        if (model_index < row.outcomes.size() && row.outcomes[model_index].metrics) return true;
    return false;
}

const std::vector<std::string>& failure_kinds() {
    static const std::vector<std::string> kinds = [] {
        std::vector<std::string> names;
        // X3: GOAL beside NA and IDL (the agendas are done, but the goal does not hold).
        for (FailureKind kind : {FailureKind::na, FailureKind::idl, FailureKind::goal, FailureKind::unresolved,
                                 FailureKind::loop, FailureKind::error, FailureKind::limit})
            names.emplace_back(to_string(kind));
        return names;
    }();
    return kinds;
}

// One model's counts, accumulated row by row (a streamed sweep keeps these, not the rows).
struct ModelCounts {
    std::uint64_t solved = 0;
    std::uint64_t failed = 0;
    std::uint64_t communicates = 0;
    std::uint64_t human_waits = 0;
    std::vector<std::uint64_t> by_kind = std::vector<std::uint64_t>(failure_kinds().size(), 0);
    // The 2023 rules' figures, over the solved problems (planning.md §9.5).
    std::uint64_t solved_communicates = 0, solved_human_waits = 0, delayed = 0, non_rel_div = 0;
    Metrics metric_sums;  // summed in row order, divided once at the end, as the reference does

    void add(const SweepRow::Outcome& outcome) {
        if (outcome.result == "S") {
            ++solved;
        } else {
            ++failed;
            const auto& kinds = failure_kinds();
            const auto kind = std::find(kinds.begin(), kinds.end(), outcome.result);
            if (kind != kinds.end()) ++by_kind[static_cast<std::size_t>(kind - kinds.begin())];
        }
        if (outcome.communicates) ++communicates;
        if (outcome.human_waits) ++human_waits;
        if (outcome.result != "S") return;
        if (outcome.communicates) ++solved_communicates;
        if (outcome.human_waits) ++solved_human_waits;
        if (outcome.delayed) ++delayed;
        if (outcome.non_rel_div) ++non_rel_div;
        if (outcome.metrics) {
            metric_sums.com += outcome.metrics->com;
            metric_sums.human_wait += outcome.metrics->human_wait;
            metric_sums.length += outcome.metrics->length;
            metric_sums.delay += outcome.metrics->delay;
        }
    }
};

// The figures of one model over `total` rows.
ModelSummary summarise_model(BeliefModel model, bool rules_2023, const ModelCounts& counts, std::uint64_t total) {
    ModelSummary summary;
    summary.model = model;
    summary.rules_2023 = rules_2023;
    summary.solved.count = counts.solved;
    summary.communicates.count = counts.communicates;
    summary.human_waits.count = counts.human_waits;
    summary.solved.total = summary.communicates.total = summary.human_waits.total = total;
    if (rules_2023) {
        // Shares of the solved problems, and the mean root metrics over them.
        const std::uint64_t solved = counts.solved;
        summary.communicates = Ratio{counts.solved_communicates, solved};
        summary.human_waits = Ratio{counts.solved_human_waits, solved};
        summary.delayed = Ratio{counts.delayed, solved};
        summary.non_rel_div = Ratio{counts.non_rel_div, solved};
        if (solved > 0) {
            const auto n = static_cast<double>(solved);
            const Metrics& s = counts.metric_sums;
            summary.mean = Metrics{s.com / n, s.human_wait / n, s.length / n, s.delay / n};
        }
    }
    // The paper's omniscient column always shows NA and IDL; any other kind shows when it occurs.
    for (std::size_t k = 0; k < failure_kinds().size(); ++k) {
        const bool always = summary.model == BeliefModel::omniscient && k < 2;
        if (always || counts.by_kind[k] > 0)
            summary.failures.emplace_back(failure_kinds()[k], Ratio{counts.by_kind[k], counts.failed});
    }
    return summary;
}

// What the renderings need besides the rows: the heading, then the counts of the rows seen.
struct SweepTotals {
    std::string name;
    std::vector<std::string> dimension_headers;
    std::vector<BeliefModel> models;
    std::uint64_t problems = 0;  // announced before the rows (JSON `problems`)
    std::uint64_t rows = 0;      // rows seen
    std::vector<bool> rules_2023;     // per model: planned under the 2023 rules (its extra columns)
    std::vector<ModelCounts> counts;  // per model
    SweepRenderOptions options;
    // `--by DIM`: the dimension's position (or -1), and per value text (in first-seen order) the
    // number of rows and each model's counts.
    int by = -1;
    struct ByValue {
        std::string value;
        std::uint64_t rows = 0;
        std::vector<ModelCounts> counts;
    };
    std::vector<ByValue> by_values;

    void add(const SweepRow& row) {
        ++rows;
        for (std::size_t m = 0; m < row.outcomes.size() && m < counts.size(); ++m) counts[m].add(row.outcomes[m]);
        if (by < 0 || static_cast<std::size_t>(by) >= row.dimension_values.size()) return;
        const std::string& value = row.dimension_values[static_cast<std::size_t>(by)];
        auto found = std::find_if(by_values.begin(), by_values.end(), [&](const ByValue& v) { return v.value == value; });
        if (found == by_values.end()) {
            by_values.push_back(ByValue{value, 0, std::vector<ModelCounts>(models.size())});
            found = by_values.end() - 1;
        }
        ++found->rows;
        for (std::size_t m = 0; m < row.outcomes.size() && m < found->counts.size(); ++m)
            found->counts[m].add(row.outcomes[m]);
    }
    ModelSummary summary(std::size_t m) const { return summarise_model(models[m], rules_2023[m], counts[m], rows); }
};

struct Line {
    std::string label;
    Ratio ratio;
    bool of_failures = false;  // a share of the failed problems, not of all
};

std::vector<Line> table_lines(const ModelSummary& summary) {
    std::vector<Line> lines;
    lines.push_back({"S", summary.solved});
    for (const auto& [kind, ratio] : summary.failures) lines.push_back({kind, ratio, true});
    if (summary.model == BeliefModel::observed || summary.rules_2023) {
        lines.push_back({"Com", summary.communicates});
        lines.push_back({"HWait", summary.human_waits});
    }
    if (summary.rules_2023) {
        lines.push_back({"Delayed", summary.delayed});
        lines.push_back({"NonRelDiv", summary.non_rel_div});
    }
    return lines;
}

// `--by DIM`: for each value of the dimension, each model's shares on one line.
std::string render_breakdown(const SweepTotals& result) {
    const unsigned decimals = result.options.decimals;
    std::string out = fmt::format("\nby {}\n", result.dimension_headers[static_cast<std::size_t>(result.by)]);
    for (const SweepTotals::ByValue& value : result.by_values) {
        out += fmt::format("  {} = {} ({})\n", result.dimension_headers[static_cast<std::size_t>(result.by)],
                           value.value, counted(value.rows, "problem"));
        for (std::size_t m = 0; m < result.models.size(); ++m) {
            const ModelSummary summary = summarise_model(result.models[m], result.rules_2023[m], value.counts[m], value.rows);
            std::string line;
            for (const Line& l : table_lines(summary))
                line += fmt::format("{}{} {} %", line.empty() ? "" : ", ", l.label, l.ratio.percent(decimals));
            out += fmt::format("    {:<11}{}\n", to_string(summary.model), line);
        }
    }
    return out;
}

std::string render_table(const SweepTotals& result) {
    const unsigned decimals = result.options.decimals;
    std::string out = fmt::format("sweep {}: {}\n", result.name, counted(result.rows, "problem"));
    for (std::size_t m = 0; m < result.models.size(); ++m) {
        const ModelSummary summary = result.summary(m);
        const std::vector<Line> lines = table_lines(summary);
        out += fmt::format("\n{}{}\n", to_string(summary.model), summary.rules_2023 ? " (2023 rules)" : "");
        // The 2022 layout is kept to the byte; the 2023 labels need a wider column.
        const std::size_t label_width = summary.rules_2023 ? 10 : 6;
        for (const Line& line : lines) {
            const std::string fraction = fmt::format("{}/{}", line.ratio.count, line.ratio.total);
            const bool of_solved = summary.rules_2023 && line.label != "S" && !line.of_failures;
            out += fmt::format("  {:<{}}{:>10}  {:>6} %{}\n", line.label, label_width, fraction, line.ratio.percent(decimals),
                               line.of_failures ? "  (of the failures)"
                               : of_solved      ? "  (of the solved)"
                                                : "");
        }
        if (summary.rules_2023)
            out += fmt::format("  mean metrics of the solved: com {}, human_wait {}, length {}, delay {}\n",
                               render::number(summary.mean.com), render::number(summary.mean.human_wait),
                               render::number(summary.mean.length), render::number(summary.mean.delay));
    }
    if (result.by >= 0) out += render_breakdown(result);
    return out;
}

std::string join_plans(const std::vector<std::string>& plans) {
    std::string joined;
    for (std::size_t i = 0; i < plans.size(); ++i) {
        if (i > 0) joined += " / ";
        joined += plans[i];
    }
    return joined;
}

// Under the 2023 rules a model's columns gain `M_delayed`, `M_non_rel_div` (0/1) and `M_metrics`
// (`(com, human_wait, length, delay)`, `-` when the planner gave none) after `M_human_wait`
// (planning.md §9.8); a 2022 model's columns are as they always were.
std::string tsv_header(const SweepTotals& result) {
    std::string out = "n";
    for (const std::string& header : result.dimension_headers) out += "\t" + header;
    for (std::size_t m = 0; m < result.models.size(); ++m) {
        const std::string name = to_string(result.models[m]);
        out += fmt::format("\t{0}\t{0}_com\t{0}_human_wait", name);
        if (result.rules_2023[m]) out += fmt::format("\t{0}_delayed\t{0}_non_rel_div\t{0}_metrics", name);
        out += fmt::format("\t{0}_cost\t{0}_communications\t{0}_human_waits\t{0}_failure\t{0}_plans", name);
    }
    out += '\n';
    return out;
}

std::string tsv_row(const SweepTotals& result, const SweepRow& row) {
    std::string out = std::to_string(row.index);
    for (const std::string& value : row.dimension_values) out += "\t" + value;
    for (std::size_t m = 0; m < row.outcomes.size(); ++m) {
        const SweepRow::Outcome& outcome = row.outcomes[m];
        out += fmt::format("\t{}\t{}\t{}", outcome.result, outcome.communicates ? 1 : 0, outcome.human_waits ? 1 : 0);
        if (m < result.rules_2023.size() && result.rules_2023[m])
            out += fmt::format("\t{}\t{}\t{}", outcome.delayed ? 1 : 0, outcome.non_rel_div ? 1 : 0,
                               outcome.metrics ? render::metrics_tuple(*outcome.metrics) : std::string("-"));
        out += fmt::format("\t{}\t{}\t{}\t{}", render::number(outcome.cost), outcome.communications,
                           outcome.human_wait_steps, outcome.failure && !outcome.failure->step.empty() ? outcome.failure->step : "-");
        out += "\t" + join_plans(outcome.plans);
    }
    out += '\n';
    return out;
}

// The JSON object is written in pieces (heading, rows, summary), each dumped on its own and
// indented to its depth, so that a streamed sweep writes exactly what `dump(2)` of the whole
// object would: `{"sweep", "problems", "dimensions", "models", "rows": […], "summary", "millis"}`.
using json = nlohmann::ordered_json;

json metrics_json(const Metrics& metrics) {
    return json{{"com", metrics.com}, {"human_wait", metrics.human_wait}, {"length", metrics.length},
                {"delay", metrics.delay}};
}

// `value` dumped with indent 2, as it reads `depth` levels deep.
std::string json_at_depth(const json& value, int depth) {
    const std::string text = value.dump(2);
    const std::string indent(static_cast<std::size_t>(depth) * 2, ' ');
    std::string out;
    out.reserve(text.size() + text.size() / 8);
    // dump escapes newlines inside strings: every newline is layout. Copied a line at a time.
    std::size_t from = 0;
    for (std::size_t newline; (newline = text.find('\n', from)) != std::string::npos; from = newline + 1) {
        out.append(text, from, newline + 1 - from);
        out += indent;
    }
    out.append(text, from, std::string::npos);
    return out;
}

// A dimension value as JSON: a whole number or a boolean as such, a constant as a string.
json typed_value(const std::string& text) {
    if (text == "true") return true;
    if (text == "false") return false;
    const bool negative = !text.empty() && text[0] == '-';
    const std::size_t digits_from = negative ? 1 : 0;
    if (text.size() > digits_from && text.size() <= 18 &&
        std::all_of(text.begin() + static_cast<std::ptrdiff_t>(digits_from), text.end(), [](char c) { return c >= '0' && c <= '9'; }))
        return std::stoll(text);
    return text;
}

std::string json_heading(const SweepTotals& result) {
    json models = json::array();
    for (BeliefModel model : result.models) models.push_back(to_string(model));
    return fmt::format("{{\n  \"sweep\": {},\n  \"problems\": {},\n  \"dimensions\": {},\n  \"models\": {},\n  \"rows\": [",
                       json(result.name).dump(), result.problems, json_at_depth(json(result.dimension_headers), 1),
                       json_at_depth(models, 1));
}

std::string json_row(const SweepTotals& result, const SweepRow& row, bool first) {
    json entry;
    entry["n"] = row.index;
    json values = json::object();
    for (std::size_t d = 0; d < row.dimension_values.size() && d < result.dimension_headers.size(); ++d)
        values[result.dimension_headers[d]] = typed_value(row.dimension_values[d]);
    entry["values"] = values;
    for (std::size_t m = 0; m < row.outcomes.size() && m < result.models.size(); ++m) {
        const SweepRow::Outcome& outcome = row.outcomes[m];
        json cell = json{{"result", outcome.result}, {"com", outcome.communicates}, {"human_wait", outcome.human_waits}};
        if (outcome.metrics) {
            cell["delayed"] = outcome.delayed;
            cell["non_rel_div"] = outcome.non_rel_div;
            cell["metrics"] = metrics_json(*outcome.metrics);
        }
        // A whole cost as a JSON integer (`9`, not `9.0`), a fractional one (a human choice's mean) as is.
        if (outcome.cost == std::floor(outcome.cost) && std::fabs(outcome.cost) < 1e15)
            cell["cost"] = static_cast<std::int64_t>(outcome.cost);
        else
            cell["cost"] = outcome.cost;
        cell["communications"] = outcome.communications;
        cell["human_waits"] = outcome.human_wait_steps;
        if (outcome.failure)
            cell["failure"] = json{{"kind", to_string(outcome.failure->kind)}, {"step", outcome.failure->step},
                                   {"message", outcome.failure->message}};
        else
            cell["failure"] = nullptr;
        cell["plans"] = outcome.plans;
        cell["plans_truncated"] = outcome.plans_truncated;
        entry[to_string(result.models[m])] = cell;
    }
    return std::string(first ? "" : ",") + "\n    " + json_at_depth(entry, 2);
}

std::string json_ending(const SweepTotals& result, double millis) {
    auto ratio_json = [](const Ratio& ratio) {
        return json{{"count", ratio.count}, {"of", ratio.total}, {"percent", ratio.percent_value()}};
    };
    json summary = json::object();
    for (std::size_t m = 0; m < result.models.size(); ++m) {
        const ModelSummary model = result.summary(m);
        json figures;
        figures["S"] = ratio_json(model.solved);
        for (const auto& [kind, ratio] : model.failures) figures[kind] = ratio_json(ratio);
        figures["Com"] = ratio_json(model.communicates);
        figures["HWait"] = ratio_json(model.human_waits);
        if (model.rules_2023) {
            figures["Delayed"] = ratio_json(model.delayed);
            figures["NonRelDiv"] = ratio_json(model.non_rel_div);
            figures["mean_metrics"] = metrics_json(model.mean);
        }
        summary[to_string(model.model)] = figures;
    }
    if (!result.options.stats)
        return fmt::format("{}],\n  \"summary\": {}\n}}\n", result.rows > 0 ? "\n  " : "", json_at_depth(summary, 1));
    return fmt::format("{}],\n  \"summary\": {},\n  \"stats\": {{\n    \"millis\": {}\n  }}\n}}\n",
                       result.rows > 0 ? "\n  " : "", json_at_depth(summary, 1), json(millis).dump());
}

}  // namespace

struct SweepWriter::State {
    SweepFormat format = SweepFormat::table;
    SweepTotals totals;
};

SweepWriter::SweepWriter(SweepFormat format, const SweepResult& heading)
    : SweepWriter(format, heading, SweepRenderOptions{}) {}

SweepWriter::SweepWriter(SweepFormat format, const SweepResult& heading, const SweepRenderOptions& options)
    : state_(std::make_unique<State>()) {
    state_->format = format;
    SweepTotals& totals = state_->totals;
    totals.options = options;
    totals.options.decimals = std::min(options.decimals, 6u);
    for (std::size_t d = 0; d < heading.dimension_headers.size(); ++d)
        if (!options.by.empty() && heading.dimension_headers[d] == options.by) totals.by = static_cast<int>(d);
    totals.name = heading.name;
    totals.dimension_headers = heading.dimension_headers;
    totals.models = heading.models;
    totals.problems = heading.rows.empty() ? heading.problems : heading.rows.size();
    totals.counts.resize(heading.models.size());
    // A model has the 2023 columns when it was planned under the 2023 rules (the heading says so,
    // so a streamed header knows before any row), or when given rows carry the 2023 results.
    for (std::size_t m = 0; m < heading.models.size(); ++m)
        totals.rules_2023.push_back((heading.semantics == Semantics::v2023 && heading.models[m] == BeliefModel::observed) ||
                                    has_2023_results(heading, m));
}

SweepWriter::~SweepWriter() = default;

std::string SweepWriter::begin() {
    switch (state_->format) {
    case SweepFormat::table: return {};
    case SweepFormat::tsv: return tsv_header(state_->totals);
    case SweepFormat::json: return json_heading(state_->totals);
    }
    return {};
}

std::string SweepWriter::row(const SweepRow& row) {
    SweepTotals& totals = state_->totals;
    const bool first = totals.rows == 0;
    totals.add(row);
    switch (state_->format) {
    case SweepFormat::table: return {};
    case SweepFormat::tsv: return tsv_row(totals, row);
    case SweepFormat::json: return json_row(totals, row, first);
    }
    return {};
}

std::string SweepWriter::end(double millis) {
    switch (state_->format) {
    case SweepFormat::table: return render_table(state_->totals);
    case SweepFormat::tsv: return {};
    case SweepFormat::json: return json_ending(state_->totals, millis);
    }
    return {};
}

std::vector<SweepModelFigures> SweepWriter::figures() const {
    const SweepTotals& totals = state_->totals;
    std::vector<SweepModelFigures> out;
    for (std::size_t m = 0; m < totals.models.size(); ++m) {
        const ModelSummary summary = totals.summary(m);
        SweepModelFigures model;
        model.model = summary.model;
        model.rules_2023 = summary.rules_2023;
        for (const Line& line : table_lines(summary)) {
            SweepFigure figure;
            figure.label = line.label;
            figure.count = line.ratio.count;
            figure.total = line.ratio.total;
            figure.of = line.of_failures                         ? SweepFigure::Of::failures
                        : summary.rules_2023 && line.label != "S" ? SweepFigure::Of::solved
                                                                  : SweepFigure::Of::problems;
            model.figures.push_back(std::move(figure));
        }
        if (summary.rules_2023) model.mean = summary.mean;
        out.push_back(std::move(model));
    }
    return out;
}

std::string render_sweep(const SweepResult& result, SweepFormat format) {
    return render_sweep(result, format, SweepRenderOptions{});
}

std::string render_sweep(const SweepResult& result, SweepFormat format, const SweepRenderOptions& options) {
    SweepWriter writer(format, result, options);
    std::string out = writer.begin();
    for (const SweepRow& row : result.rows) out += writer.row(row);
    out += writer.end(result.millis);
    return out;
}

}  // namespace hatp
