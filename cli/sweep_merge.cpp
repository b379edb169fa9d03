// See sweep_merge.hpp.
#include "sweep_merge.hpp"

#include "cli.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

namespace hatp::cli {
namespace {

bool read_text(const std::string& path, std::string& text) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return false;
    std::ostringstream buffer;
    buffer << in.rdbuf();
    text = std::move(buffer).str();
    return !in.bad();
}

std::vector<std::string> split(const std::string& text, char separator) {
    std::vector<std::string> parts;
    std::size_t start = 0;
    for (;;) {
        const std::size_t at = text.find(separator, start);
        parts.push_back(text.substr(start, at == std::string::npos ? std::string::npos : at - start));
        if (at == std::string::npos) return parts;
        start = at + 1;
    }
}

bool whole_number_text(const std::string& text) {
    return !text.empty() && text.size() <= 19 && std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// TSV: every shard has the same header; rows are sorted by `n` (column 1).
int merge_tsv(const std::vector<std::string>& files, const std::vector<std::string>& texts) {
    std::string header;
    std::vector<std::pair<std::uint64_t, std::string>> rows;
    for (std::size_t f = 0; f < texts.size(); ++f) {
        std::vector<std::string> lines = split(texts[f], '\n');
        if (!lines.empty() && lines.back().empty()) lines.pop_back();
        if (lines.empty()) {
            print_error(fmt::format("`{}` is empty: not the output of `hatp sweep --format tsv`", files[f]));
            return exit_usage;
        }
        if (f == 0) header = lines[0];
        else if (lines[0] != header) {
            print_error(fmt::format("`{}` has another header than `{}`: the shards come from different sweeps or options",
                                    files[f], files[0]));
            return exit_usage;
        }
        for (std::size_t l = 1; l < lines.size(); ++l) {
            const std::string n = lines[l].substr(0, lines[l].find('\t'));
            if (!whole_number_text(n)) {
                print_error(fmt::format("`{}` line {}: `{}` is not a problem number", files[f], l + 1, n));
                return exit_usage;
            }
            rows.emplace_back(std::stoull(n), lines[l]);
        }
    }
    std::sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (std::size_t k = 1; k < rows.size(); ++k)
        if (rows[k].first == rows[k - 1].first) {
            print_error(fmt::format("problem {} appears in two shards: the shards overlap", rows[k].first));
            return exit_usage;
        }
    std::string out = header + "\n";
    for (const auto& row : rows) out += row.second + "\n";
    std::fputs(out.c_str(), stdout);
    return exit_success;
}

using json = nlohmann::ordered_json;

std::string value_text(const json& value) {
    if (value.is_string()) return value.get<std::string>();
    if (value.is_boolean()) return value.get<bool>() ? "true" : "false";
    return value.dump();
}

std::optional<BeliefModel> model_named(const std::string& name) {
    if (name == "observed") return BeliefModel::observed;
    if (name == "omniscient") return BeliefModel::omniscient;
    return std::nullopt;
}

std::optional<FailureKind> failure_kind_named(const std::string& name) {
    for (FailureKind kind : {FailureKind::na, FailureKind::idl, FailureKind::unresolved, FailureKind::loop,
                             FailureKind::error, FailureKind::limit, FailureKind::goal})
        if (name == to_string(kind)) return kind;
    return std::nullopt;
}

// A row of `hatp sweep --format json` back as the library's SweepRow.
SweepRow row_from_json(const json& entry, const SweepResult& heading) {
    SweepRow row;
    row.index = entry.at("n").get<std::uint64_t>();
    for (const std::string& header : heading.dimension_headers) row.dimension_values.push_back(value_text(entry.at("values").at(header)));
    for (BeliefModel model : heading.models) {
        const json& cell = entry.at(to_string(model));
        SweepRow::Outcome outcome;
        outcome.result = cell.at("result").get<std::string>();
        outcome.communicates = cell.at("com").get<bool>();
        outcome.human_waits = cell.at("human_wait").get<bool>();
        if (cell.contains("metrics")) {
            outcome.delayed = cell.at("delayed").get<bool>();
            outcome.non_rel_div = cell.at("non_rel_div").get<bool>();
            const json& m = cell.at("metrics");
            outcome.metrics = Metrics{m.at("com").get<double>(), m.at("human_wait").get<double>(),
                                      m.at("length").get<double>(), m.at("delay").get<double>()};
        }
        outcome.cost = cell.at("cost").get<double>();
        outcome.communications = cell.at("communications").get<std::uint64_t>();
        outcome.human_wait_steps = cell.at("human_waits").get<std::uint64_t>();
        if (!cell.at("failure").is_null()) {
            const json& f = cell.at("failure");
            const auto kind = failure_kind_named(f.at("kind").get<std::string>());
            if (!kind) throw std::runtime_error("unknown failure kind `" + f.at("kind").get<std::string>() + "`");
            outcome.failure = Failure{*kind, f.at("step").get<std::string>(), f.at("message").get<std::string>()};
        }
        outcome.plans = cell.at("plans").get<std::vector<std::string>>();
        outcome.plans_truncated = cell.at("plans_truncated").get<bool>();
        row.outcomes.push_back(std::move(outcome));
    }
    return row;
}

int merge_json(const std::vector<std::string>& files, const std::vector<std::string>& texts, const std::string& format,
               const SweepRenderOptions& options) {
    SweepResult merged;
    for (std::size_t f = 0; f < texts.size(); ++f) {
        try {
            const json shard = json::parse(texts[f]);
            SweepResult heading;
            heading.name = shard.at("sweep").get<std::string>();
            heading.dimension_headers = shard.at("dimensions").get<std::vector<std::string>>();
            for (const auto& name : shard.at("models")) {
                const auto model = model_named(name.get<std::string>());
                if (!model) throw std::runtime_error("unknown belief model " + name.dump());
                heading.models.push_back(*model);
            }
            if (f == 0) {
                merged.name = heading.name;
                merged.dimension_headers = heading.dimension_headers;
                merged.models = heading.models;
            } else if (heading.name != merged.name || heading.dimension_headers != merged.dimension_headers ||
                       heading.models != merged.models) {
                print_error(fmt::format("`{}` is from another sweep or other belief models than `{}`", files[f], files[0]));
                return exit_usage;
            }
            merged.problems += shard.at("problems").get<std::uint64_t>();
            if (shard.contains("stats")) merged.millis = std::max(merged.millis, shard.at("stats").at("millis").get<double>());
            for (const json& entry : shard.at("rows")) {
                SweepRow row = row_from_json(entry, merged);
                for (const auto& outcome : row.outcomes)
                    if (outcome.metrics) merged.semantics = Semantics::v2023;
                merged.rows.push_back(std::move(row));
            }
        } catch (const std::exception& e) {
            print_error(fmt::format("`{}` is not the output of `hatp sweep --format json`: {}", files[f], e.what()));
            return exit_usage;
        }
    }
    std::sort(merged.rows.begin(), merged.rows.end(), [](const SweepRow& a, const SweepRow& b) { return a.index < b.index; });
    for (std::size_t k = 1; k < merged.rows.size(); ++k)
        if (merged.rows[k].index == merged.rows[k - 1].index) {
            print_error(fmt::format("problem {} appears in two shards: the shards overlap", merged.rows[k].index));
            return exit_usage;
        }
    if (format == "markdown" || format == "latex") {
        SweepWriter writer(SweepFormat::table, merged, options);
        for (const SweepRow& row : merged.rows) writer.row(row);
        const std::vector<ComparedSweep> one{ComparedSweep{std::string(), merged.name, writer.figures()}};
        const std::string table = format == "latex" ? latex_table(one, options.decimals) : markdown_table(one, options.decimals);
        std::fputs(table.c_str(), stdout);
        return exit_success;
    }
    const SweepFormat out_format = format == "tsv" ? SweepFormat::tsv : format == "table" ? SweepFormat::table : SweepFormat::json;
    // The heading's row count is the rows' (render_sweep): `problems` stays the shards' sum.
    const std::string text = render_sweep(merged, out_format, options);
    std::fputs(text.c_str(), stdout);
    return exit_success;
}

struct Column {
    std::string heading;  // the sweep
    std::string model;
    const SweepModelFigures* figures;
};

std::vector<std::string> figure_labels(const std::vector<ComparedSweep>& sweeps) {
    static const std::vector<std::string> order = {"S",     "NA",    "IDL", "GOAL",  "UNRESOLVED", "LOOP",
                                                   "ERROR", "LIMIT", "Com", "HWait", "Delayed",    "NonRelDiv"};
    std::vector<std::string> labels;
    for (const std::string& label : order)
        for (const ComparedSweep& sweep : sweeps)
            for (const SweepModelFigures& model : sweep.figures)
                for (const SweepFigure& figure : model.figures)
                    if (figure.label == label && std::find(labels.begin(), labels.end(), label) == labels.end())
                        labels.push_back(label);
    return labels;
}

std::string percent(const SweepFigure& figure, unsigned decimals) {
    if (figure.total == 0) return "-";
    std::uint64_t scale = 1;
    for (unsigned d = 0; d < decimals; ++d) scale *= 10;
    if (figure.count > std::numeric_limits<std::uint64_t>::max() / (100 * scale))
        return fmt::format("{:.{}f}", static_cast<double>(figure.count) * 100.0 / static_cast<double>(figure.total), decimals);
    const std::uint64_t units = figure.count * 100 * scale / figure.total;  // truncated, as the reference does
    return decimals == 0 ? std::to_string(units) : fmt::format("{}.{:0{}}", units / scale, units % scale, decimals);
}

const SweepFigure* find_figure(const SweepModelFigures& model, const std::string& label) {
    for (const SweepFigure& figure : model.figures)
        if (figure.label == label) return &figure;
    return nullptr;
}

std::string latex_escaped(const std::string& text) {
    std::string out;
    for (char c : text) {
        if (c == '_' || c == '%' || c == '&' || c == '#' || c == '$') out += '\\';
        out += c;
    }
    return out;
}

std::vector<Column> columns(const std::vector<ComparedSweep>& sweeps) {
    std::vector<Column> out;
    for (const ComparedSweep& sweep : sweeps)
        for (const SweepModelFigures& model : sweep.figures)
            out.push_back(Column{sweep.domain.empty() ? sweep.sweep : sweep.domain + " " + sweep.sweep, std::string(to_string(model.model)) + (model.rules_2023 ? " (2023)" : ""), &model});
    return out;
}

constexpr const char* table_note =
    "S: share of all problems; failure kinds: share of the failed problems; Com, HWait: share of all problems "
    "(under the 2023 rules, of the solved ones, as Delayed and NonRelDiv).";

} // namespace

std::string markdown_table(const std::vector<ComparedSweep>& sweeps, unsigned decimals) {
    const std::vector<Column> cols = columns(sweeps);
    std::string out = "| |";
    for (const Column& c : cols) out += fmt::format(" {} {} |", c.heading, c.model);
    out += "\n|---|";
    for (std::size_t k = 0; k < cols.size(); ++k) out += "---:|";
    out += "\n";
    for (const std::string& label : figure_labels(sweeps)) {
        out += fmt::format("| {} |", label);
        for (const Column& c : cols) {
            const SweepFigure* figure = find_figure(*c.figures, label);
            out += figure ? fmt::format(" {} |", percent(*figure, decimals)) : std::string(" |");
        }
        out += "\n";
    }
    return out + "\n" + table_note + "\n";
}

std::string latex_table(const std::vector<ComparedSweep>& sweeps, unsigned decimals) {
    const std::vector<Column> cols = columns(sweeps);
    std::string out = "% " + std::string(table_note) + "\n\\begin{tabular}{l";
    for (std::size_t k = 0; k < cols.size(); ++k) out += 'r';
    out += "}\n\\hline\n";
    // First heading line: one multicolumn per sweep.
    for (const ComparedSweep& sweep : sweeps)
        out += fmt::format(" & \\multicolumn{{{}}}{{c}}{{{}}}", sweep.figures.size(),
                           latex_escaped(sweep.domain.empty() ? sweep.sweep : sweep.domain + " " + sweep.sweep));
    out += " \\\\\n";
    for (const Column& c : cols) out += " & " + latex_escaped(c.model);
    out += " \\\\\n\\hline\n";
    for (const std::string& label : figure_labels(sweeps)) {
        out += latex_escaped(label);
        for (const Column& c : cols) {
            const SweepFigure* figure = find_figure(*c.figures, label);
            out += " & " + (figure ? percent(*figure, decimals) : std::string());
        }
        out += " \\\\\n";
    }
    return out + "\\hline\n\\end{tabular}\n";
}

int merge_sweep_outputs(const std::vector<std::string>& files, const std::string& format, const SweepRenderOptions& options) {
    std::vector<std::string> texts(files.size());
    for (std::size_t f = 0; f < files.size(); ++f)
        if (!read_text(files[f], texts[f])) {
            print_error(fmt::format("cannot read `{}`", files[f]));
            return exit_usage;
        }
    const bool json_shards = !texts.front().empty() && texts.front().front() == '{';
    for (std::size_t f = 1; f < texts.size(); ++f)
        if ((!texts[f].empty() && texts[f].front() == '{') != json_shards) {
            print_error("the shards mix TSV and JSON outputs: merge one kind at a time");
            return exit_usage;
        }
    if (!json_shards) {
        if (!format.empty() && format != "tsv") {
            print_error("TSV shards merge into TSV; for --format json, table, markdown or latex merge the shards' JSON outputs");
            return exit_usage;
        }
        return merge_tsv(files, texts);
    }
    return merge_json(files, texts, format.empty() ? std::string("json") : format, options);
}

} // namespace hatp::cli
