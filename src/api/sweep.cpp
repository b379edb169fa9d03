// Sweeps: instantiating a sweep's problems, planning them (in parallel when asked), and the
// Table-1 renderings (planning.md §7, tools.md `hatp sweep`).
#include "api/sweep.hpp"

#include "api/domain_impl.hpp"
#include "planner/planner.hpp"
#include "planner/render.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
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
                if (step.kind == StepKind::communicate) communicates = true;
                if (step.kind == StepKind::wait && step.agent == AgentRole::human) human_waits = true;
            }
            if (node.choice == ChoiceKind::robot && node.solved && node.selected) {
                pending.push_back(*node.selected);
            } else {
                pending.insert(pending.end(), node.children.begin(), node.children.end());
            }
        }
    }
};

std::string result_text(const Policy& policy) {
    if (policy.status == PlanStatus::solved) return "S";
    if (policy.failure) return to_string(policy.failure->kind);
    return to_string(policy.status == PlanStatus::limit ? FailureKind::LIMIT : FailureKind::ERROR);
}

}  // namespace

SweepRow::Outcome summarise(const Policy& policy) {
    SweepRow::Outcome outcome;
    outcome.result = result_text(policy);
    PrintedPolicyScan scan(policy);
    scan.run();
    outcome.communicates = scan.communicates;
    outcome.human_waits = scan.human_waits;
    if (policy.metrics) {  // the 2023 rules report their own figures (planning.md §9.5)
        outcome.communicates = policy.communicates;
        outcome.human_waits = policy.human_waits;
        outcome.delayed = policy.delayed;
        outcome.non_rel_div = policy.non_rel_div;
        outcome.metrics = policy.metrics;
    }
    outcome.plans = policy.plans();
    return outcome;
}

}  // namespace sweeps

namespace {

// Plans problem n of the sweep in every requested model.
SweepRow run_problem(const Domain::Impl& impl, const ir::Sweep& sweep, std::uint64_t n,
                     const SweepOptions& options) {
    SweepRow row;
    row.index = n;
    const std::vector<std::size_t> chosen = sweeps::digits(sweep, n);
    for (std::size_t d = 0; d < sweep.dimensions.size(); ++d) {
        const auto& texts = sweep.dimensions[d].value_texts;
        row.dimension_values.push_back(chosen[d] < texts.size() ? texts[chosen[d]] : std::string());
    }
    const ir::Problem problem = sweeps::instantiate(*impl.ir, sweep, n);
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
        const Policy policy = planner::plan(*impl.ir, problem, plan_options, impl.functions);
        row.outcomes.push_back(sweeps::summarise(policy));
    }
    return row;
}

// Runs `work(n)` for every n in [0, count) on `jobs` threads. Each n writes only its own result,
// so the outcome does not depend on the number of threads. Progress is reported from the
// calling thread; the first exception thrown by a worker is rethrown there after all joined.
template <typename Work>
void run_parallel(std::uint64_t count, unsigned jobs, const std::function<void(std::uint64_t, std::uint64_t)>& progress,
                  Work&& work) {
    auto run_serially = [&] {
        for (std::uint64_t n = 0; n < count; ++n) {
            work(n);
            if (progress) progress(n + 1, count);
        }
    };
    if (jobs <= 1 || count <= 1) return run_serially();
    std::atomic<std::uint64_t> next{0};
    std::atomic<bool> stop{false};
    std::mutex mutex;
    std::condition_variable changed;
    std::uint64_t completed = 0;
    std::exception_ptr failure;

    auto worker = [&] {
        for (;;) {
            if (stop.load()) return;
            const std::uint64_t n = next.fetch_add(1);
            if (n >= count) return;
            try {
                work(n);
            } catch (...) {
                std::lock_guard lock(mutex);
                if (!failure) failure = std::current_exception();
                stop.store(true);
            }
            {
                std::lock_guard lock(mutex);
                ++completed;
            }
            changed.notify_one();
        }
    };
    const unsigned thread_count = static_cast<unsigned>(std::min<std::uint64_t>(jobs, count));
    std::vector<std::thread> threads;
    threads.reserve(thread_count);
    try {
        for (unsigned t = 0; t < thread_count; ++t) threads.emplace_back(worker);
    } catch (const std::system_error&) {
        // No more threads to be had: the ones that started do the work; with none, this one does.
        if (threads.empty()) return run_serially();
    }

    std::uint64_t reported = 0;
    {
        std::unique_lock lock(mutex);
        while (reported < count) {
            changed.wait(lock, [&] { return completed > reported || stop.load(); });
            if (stop.load()) break;
            const std::uint64_t now = completed;
            lock.unlock();
            try {
                if (progress)
                    for (std::uint64_t done = reported + 1; done <= now; ++done) progress(done, count);
            } catch (...) {
                // The caller's callback threw: stop the workers before letting it through.
                lock.lock();
                if (!failure) failure = std::current_exception();
                stop.store(true);
                break;
            }
            reported = now;
            lock.lock();
        }
    }
    for (std::thread& thread : threads) thread.join();
    if (failure) std::rethrow_exception(failure);
}

}  // namespace

SweepResult Domain::sweep(std::string_view name, const SweepOptions& options) const {
    const auto started = std::chrono::steady_clock::now();
    SweepResult result;
    const int index = impl_->sweep_index(name);
    if (index < 0) return result;  // unknown: an empty result without a name (see has_sweep)
    const ir::Sweep& sweep = impl_->ir->sweeps[static_cast<std::size_t>(index)];
    result.name = sweep.name;
    result.models = options.models;
    for (const ir::Dimension& dimension : sweep.dimensions) result.dimension_headers.push_back(dimension.header);

    const std::uint64_t count = sweep.problem_count();
    result.rows.resize(static_cast<std::size_t>(count));
    unsigned jobs = options.jobs;
    if (jobs == 0) jobs = std::max(1u, std::thread::hardware_concurrency());
    run_parallel(count, jobs, options.progress, [&](std::uint64_t n) {
        result.rows[static_cast<std::size_t>(n)] = run_problem(*impl_, sweep, n, options);
    });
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

    std::string percent() const {
        if (total == 0) return "-";
        const std::uint64_t hundredths = count * 10000 / total;
        return fmt::format("{}.{:02}", hundredths / 100, hundredths % 100);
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
        for (FailureKind kind : {FailureKind::NA, FailureKind::IDL, FailureKind::UNRESOLVED, FailureKind::LOOP,
                                 FailureKind::ERROR, FailureKind::LIMIT})
            names.emplace_back(to_string(kind));
        return names;
    }();
    return kinds;
}

ModelSummary summarise_model(const SweepResult& result, std::size_t model_index) {
    ModelSummary summary;
    summary.model = result.models[model_index];
    summary.rules_2023 = has_2023_results(result, model_index);
    const std::uint64_t total = result.rows.size();
    std::vector<std::uint64_t> by_kind(failure_kinds().size(), 0);
    std::uint64_t failed = 0;
    for (const SweepRow& row : result.rows) {
        if (model_index >= row.outcomes.size()) continue;
        const SweepRow::Outcome& outcome = row.outcomes[model_index];
        if (outcome.result == "S") {
            ++summary.solved.count;
        } else {
            ++failed;
            const auto& kinds = failure_kinds();
            const auto kind = std::find(kinds.begin(), kinds.end(), outcome.result);
            if (kind != kinds.end()) ++by_kind[static_cast<std::size_t>(kind - kinds.begin())];
        }
        if (summary.rules_2023) {
            if (outcome.result != "S") continue;
            if (outcome.delayed) ++summary.delayed.count;
            if (outcome.non_rel_div) ++summary.non_rel_div.count;
            if (outcome.metrics) {
                summary.mean.com += outcome.metrics->com;
                summary.mean.human_wait += outcome.metrics->human_wait;
                summary.mean.length += outcome.metrics->length;
                summary.mean.delay += outcome.metrics->delay;
            }
        }
        if (outcome.communicates) ++summary.communicates.count;
        if (outcome.human_waits) ++summary.human_waits.count;
    }
    summary.solved.total = summary.communicates.total = summary.human_waits.total = total;
    if (summary.rules_2023) {
        // Shares of the solved problems; the means are sums in row order divided once, as the
        // reference computes them.
        const std::uint64_t solved = summary.solved.count;
        summary.communicates.total = summary.human_waits.total = solved;
        summary.delayed.total = summary.non_rel_div.total = solved;
        if (solved > 0) {
            const auto n = static_cast<double>(solved);
            summary.mean = Metrics{summary.mean.com / n, summary.mean.human_wait / n, summary.mean.length / n,
                                   summary.mean.delay / n};
        }
    }
    // The paper's omniscient column always shows NA and IDL; any other kind shows when it occurs.
    for (std::size_t k = 0; k < failure_kinds().size(); ++k) {
        const bool always = summary.model == BeliefModel::omniscient && k < 2;
        if (always || by_kind[k] > 0) summary.failures.emplace_back(failure_kinds()[k], Ratio{by_kind[k], failed});
    }
    return summary;
}

std::string render_table(const SweepResult& result) {
    struct Line {
        std::string label;
        Ratio ratio;
        bool of_failures = false;  // a share of the failed problems, not of all
    };
    std::string out = fmt::format("sweep {}: {} problems\n", result.name, result.rows.size());
    for (std::size_t m = 0; m < result.models.size(); ++m) {
        const ModelSummary summary = summarise_model(result, m);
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
        out += fmt::format("\n{}{}\n", to_string(summary.model), summary.rules_2023 ? " (2023 rules)" : "");
        // The 2022 layout is kept to the byte; the 2023 labels need a wider column.
        const std::size_t label_width = summary.rules_2023 ? 10 : 6;
        for (const Line& line : lines) {
            const std::string fraction = fmt::format("{}/{}", line.ratio.count, line.ratio.total);
            const bool of_solved = summary.rules_2023 && line.label != "S" && !line.of_failures;
            out += fmt::format("  {:<{}}{:>10}  {:>6} %{}\n", line.label, label_width, fraction, line.ratio.percent(),
                               line.of_failures ? "  (of the failures)"
                               : of_solved      ? "  (of the solved)"
                                                : "");
        }
        if (summary.rules_2023)
            out += fmt::format("  mean metrics of the solved: com {}, human_wait {}, length {}, delay {}\n",
                               render::exact(summary.mean.com), render::exact(summary.mean.human_wait),
                               render::exact(summary.mean.length), render::exact(summary.mean.delay));
    }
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
std::string render_tsv(const SweepResult& result) {
    std::vector<bool> rules_2023;
    for (std::size_t m = 0; m < result.models.size(); ++m) rules_2023.push_back(has_2023_results(result, m));
    std::string out = "n";
    for (const std::string& header : result.dimension_headers) out += "\t" + header;
    for (std::size_t m = 0; m < result.models.size(); ++m) {
        const std::string name = to_string(result.models[m]);
        out += fmt::format("\t{0}\t{0}_com\t{0}_human_wait", name);
        if (rules_2023[m]) out += fmt::format("\t{0}_delayed\t{0}_non_rel_div\t{0}_metrics", name);
        out += fmt::format("\t{}_plans", name);
    }
    out += '\n';
    for (const SweepRow& row : result.rows) {
        out += std::to_string(row.index);
        for (const std::string& value : row.dimension_values) out += "\t" + value;
        for (std::size_t m = 0; m < row.outcomes.size(); ++m) {
            const SweepRow::Outcome& outcome = row.outcomes[m];
            out += fmt::format("\t{}\t{}\t{}", outcome.result, outcome.communicates ? 1 : 0, outcome.human_waits ? 1 : 0);
            if (m < rules_2023.size() && rules_2023[m])
                out += fmt::format("\t{}\t{}\t{}", outcome.delayed ? 1 : 0, outcome.non_rel_div ? 1 : 0,
                                   outcome.metrics ? render::metrics_tuple(*outcome.metrics) : std::string("-"));
            out += "\t" + join_plans(outcome.plans);
        }
        out += '\n';
    }
    return out;
}

std::string render_json(const SweepResult& result) {
    using json = nlohmann::ordered_json;
    json out;
    out["sweep"] = result.name;
    out["problems"] = result.rows.size();
    out["dimensions"] = result.dimension_headers;
    json models = json::array();
    for (BeliefModel model : result.models) models.push_back(to_string(model));
    out["models"] = models;

    auto metrics_json = [](const Metrics& metrics) {
        return json{{"com", metrics.com}, {"human_wait", metrics.human_wait}, {"length", metrics.length},
                    {"delay", metrics.delay}};
    };
    auto ratio_json = [](const Ratio& ratio) {
        return json{{"count", ratio.count}, {"of", ratio.total}, {"percent", ratio.percent_value()}};
    };
    json summary = json::object();
    for (std::size_t m = 0; m < result.models.size(); ++m) {
        const ModelSummary model = summarise_model(result, m);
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
    out["summary"] = summary;

    json rows = json::array();
    for (const SweepRow& row : result.rows) {
        json entry;
        entry["n"] = row.index;
        json values = json::object();
        for (std::size_t d = 0; d < row.dimension_values.size() && d < result.dimension_headers.size(); ++d)
            values[result.dimension_headers[d]] = row.dimension_values[d];
        entry["values"] = values;
        for (std::size_t m = 0; m < row.outcomes.size() && m < result.models.size(); ++m) {
            const SweepRow::Outcome& outcome = row.outcomes[m];
            json cell = json{{"result", outcome.result}, {"com", outcome.communicates}, {"human_wait", outcome.human_waits}};
            if (outcome.metrics) {
                cell["delayed"] = outcome.delayed;
                cell["non_rel_div"] = outcome.non_rel_div;
                cell["metrics"] = metrics_json(*outcome.metrics);
            }
            cell["plans"] = outcome.plans;
            entry[to_string(result.models[m])] = cell;
        }
        rows.push_back(entry);
    }
    out["rows"] = rows;
    out["millis"] = result.millis;
    return out.dump(2) + "\n";
}

}  // namespace

std::string render_sweep(const SweepResult& result, SweepFormat format) {
    switch (format) {
    case SweepFormat::table: return render_table(result);
    case SweepFormat::tsv: return render_tsv(result);
    case SweepFormat::json: return render_json(result);
    }
    return {};
}

}  // namespace hatp
