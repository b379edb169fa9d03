// How long `hatp lsp` takes to re-check a large document after an edit (budget: 50 ms for a
// 5,000-line domain, issue "Editor support").
//
// It generates a 5,000-line domain — places, agents, attributes, actions, tasks with methods,
// problems — then, like the server on `didChange`, applies a one-line edit, re-analyses the whole
// text and converts the diagnostics (published after every change) and the document symbols to
// LSP JSON, serialised as they would be sent. Figures per step: median and worst of the runs.
//
// The server's document code is the internal `hatp_lsp` library (cli/lsp_*.cpp), linked here.
#include "lsp_document.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

namespace {

constexpr int target_lines = 5000;

// A domain of about `target_lines` lines: each block of actions and tasks uses the places and
// attributes declared before it, and a problem puts every task on an agenda so nothing is unused.
std::string generate_domain() {
    std::string text = "/// A generated domain for the re-check benchmark.\ndomain big;\n\n";
    constexpr int places = 40;
    text += "place";
    for (int p = 0; p < places; ++p) text += fmt::format("{} room{}", p ? "," : "", p);
    text += ";\n\nagent robot controllable;\nagent human uncontrollable;\nenum light { dark, lit };\n\n";
    text += "/// Where each agent is.\nattribute at(a: agent) : place observable position;\n";

    int lines = static_cast<int>(std::count(text.begin(), text.end(), '\n'));
    std::vector<std::string> tasks;
    for (int block = 0; lines < target_lines - 20; ++block) {
        const std::string room = fmt::format("room{}", block % places);
        std::string chunk = fmt::format(
            "\n/// The lamp of block {0}.\n"
            "attribute lamp{0} : light observable at {1} = dark;\n"
            "/// A counter of block {0}.\n"
            "attribute count{0}(p: place) : int inferable at p = 0;\n"
            "\n/// Switches lamp {0} on.\n"
            "action switch{0}() by robot, human {{\n"
            "  pre at(self) == {1} and lamp{0} == dark;\n"
            "  done lamp{0} == lit;\n"
            "  effect {{ lamp{0} = lit; count{0}(at(self)) += 1; }}\n"
            "  cost 2;\n"
            "}}\n"
            "\naction walk{0}(p: place) by robot, human {{\n"
            "  done at(self) == p;\n"
            "  effect at(self) = p;\n"
            "}}\n"
            "\n/// Lights lamp {0}, walking there first when needed.\n"
            "task light{0}() by robot {{\n"
            "  done lamp{0} == lit;\n"
            "  method here when at(self) == {1} {{ switch{0}(); }}\n"
            "  method away when at(self) != {1} {{ walk{0}({1}); switch{0}(); }}\n"
            "}}\n",
            block, room);
        text += chunk;
        tasks.push_back(fmt::format("light{}", block));
        lines += static_cast<int>(std::count(chunk.begin(), chunk.end(), '\n'));
    }
    text += "\nproblem everything {\n  init { at(robot) = room0; at(human) = room0; }\n  agenda robot {\n";
    for (const std::string& task : tasks) text += "    " + task + "();\n";
    text += "  }\n}\n";
    return text;
}

double thread_cpu_millis() {
    timespec now{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
    return static_cast<double>(now.tv_sec) * 1e3 + static_cast<double>(now.tv_nsec) / 1e6;
}

// Wall-clock and CPU time of one step over the runs. The machine is shared, so the wall clock
// also counts time spent waiting for a core; CPU time is what the step itself costs.
class Figures {
public:
    class Timer {
    public:
        explicit Timer(Figures& figures)
            : figures_(figures), wall_(std::chrono::steady_clock::now()), cpu_(thread_cpu_millis()) {}
        ~Timer() {
            figures_.wall_.push_back(
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - wall_).count());
            figures_.cpu_.push_back(thread_cpu_millis() - cpu_);
        }

    private:
        Figures& figures_;
        std::chrono::steady_clock::time_point wall_;
        double cpu_;
    };

    double median_cpu() { return median(cpu_); }
    std::string summary() {
        return fmt::format("CPU median {:6.2f} ms, worst {:6.2f} ms | wall median {:6.2f} ms, worst {:6.2f} ms",
                           median(cpu_), worst(cpu_), median(wall_), worst(wall_));
    }

private:
    static double median(std::vector<double> values) {
        std::sort(values.begin(), values.end());
        return values[values.size() / 2];
    }
    static double worst(const std::vector<double>& values) { return *std::max_element(values.begin(), values.end()); }

    std::vector<double> wall_, cpu_;
};

} // namespace

int main() {
    using hatp::lsp::Document;
    using hatp::lsp::Json;
    const std::string text = generate_domain();
    const auto line_count = std::count(text.begin(), text.end(), '\n');
    Document document("file:///big.hatp", text);
    const std::size_t clean_diagnostics = document.analysis().diagnostics.size();
    fmt::print("document: {} lines, {} bytes, {} symbols, {} references, {} diagnostics\n", line_count, text.size(),
               document.analysis().symbols.size(), document.analysis().references.size(), clean_diagnostics);

    // The edit: an unknown name typed into the first action's precondition, then undone, so
    // the runs alternate between a text with one error and the clean text.
    const std::size_t target = text.find("lamp0 == dark");
    const Json at = document.position_of(static_cast<std::uint32_t>(target));
    const Json after = {{"line", at["line"]}, {"character", at["character"].get<int>() + 5}};
    const Json breaking = {{"range", {{"start", at}, {"end", after}}}, {"text", "lampX"}};

    constexpr int runs = 30;
    Figures analysis_only, recheck, symbols;
    for (int run = 0; run < runs; ++run) {
        {
            const Figures::Timer timer(analysis_only);
            const hatp::Analysis fresh = hatp::analyze(document.text());
        }

        // What didChange costs: apply, re-analyse, build and serialise publishDiagnostics.
        const Json change = run % 2 == 0 ? breaking : Json{{"text", text}};
        std::string published;
        {
            const Figures::Timer timer(recheck);
            document.apply_change(change);
            published = Json{{"uri", document.uri()}, {"diagnostics", document.diagnostics()}}.dump();
        }
        if (run % 2 == 0 && published.find("E0201") == std::string::npos) {
            std::fputs("lsp_recheck: the edit did not produce the expected error\n", stderr);
            return 1;
        }

        const Figures::Timer timer(symbols);
        const std::string outline = document.document_symbols().dump();
    }
    fmt::print("analyze()                               : {}\n", analysis_only.summary());
    fmt::print("didChange: edit + analyze + diagnostics : {}\n", recheck.summary());
    fmt::print("documentSymbol JSON                     : {}\n", symbols.summary());
    fmt::print("budget 50 ms for a re-check (median CPU time): {}\n", recheck.median_cpu() < 50 ? "met" : "EXCEEDED");
    return clean_diagnostics == 0 ? 0 : 1;
}
