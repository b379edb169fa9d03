// Parse throughput: generates a 100,000-line domain in memory (attributes, actions with
// preconditions and effect blocks, tasks with guarded methods, problems), parses it with
// syntax::parse, and prints the size, the time, MB/s and the peak resident memory.
// Goal: the whole file in under a second on an ordinary machine.
//
//     bench_parse_throughput [LINES]
#include <parser/ast.hpp>

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>
#include <string>

namespace {

// Appends one group of declarations; returns the number of lines it added.
int append_group(std::string& text, int i) {
    const std::string n = std::to_string(i);
    text += "/// Counter " + n + ".\n";
    text += "attribute count" + n + "(p: place) : int inferable at p = 0;\n";
    text += "action step" + n + "(p: place) by robot, human {\n";
    text += "  pre at(self) == p and count" + n + "(p) < 10 * (2 + 1) or not ready;\n";
    text += "  done count" + n + "(p) >= 30;\n";
    text += "  effect {\n";
    text += "    count" + n + "(p) += 1;\n";
    text += "    if count" + n + "(p) == 29 { ready = true; } else { ready = false; }\n";
    text += "  }\n";
    text += "  cost 1;\n";
    text += "}\n";
    text += "task work" + n + "(p: place) by robot {\n";
    text += "  method here when at(self) == p { step" + n + "(p); }\n";
    text += "  method there when at(self) != p { move(p); step" + n + "(p); }\n";
    text += "}\n";
    return 15;
}

} // namespace

int main(int argc, char** argv) {
    const long target_lines = argc > 1 ? std::strtol(argv[1], nullptr, 10) : 100000;
    std::string text =
        "domain bench;\nplace kitchen, room;\nagent robot controllable;\nagent human uncontrollable;\n"
        "attribute at(a: agent) : place observable position;\nattribute ready : bool hidden = false;\n"
        "action move(p: place) by robot, human { done at(self) == p; effect at(self) = p; }\n";
    long lines = 7;
    for (int i = 0; lines < target_lines - 6; ++i) lines += append_group(text, i);
    text += "problem base {\n  init { at(robot) = kitchen; at(human) = room; }\n  agenda robot { work0(kitchen); }\n  first human;\n}\n";
    lines += 5;

    std::vector<hatp::Diagnostic> diagnostics;
    rusage before{};
    getrusage(RUSAGE_SELF, &before);
    const auto start = std::chrono::steady_clock::now();
    const hatp::syntax::Module module = hatp::syntax::parse(text, diagnostics);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    // CPU time as well as wall time: on a loaded machine the wall clock says little.
    const auto cpu = [](const rusage& r) {
        return static_cast<double>(r.ru_utime.tv_sec + r.ru_stime.tv_sec) +
               static_cast<double>(r.ru_utime.tv_usec + r.ru_stime.tv_usec) / 1e6;
    };
    const double cpu_seconds = cpu(usage) - cpu(before);
    const double megabytes = static_cast<double>(text.size()) / (1024.0 * 1024.0);
    std::printf("lines            %ld\n", lines);
    std::printf("bytes            %zu (%.2f MB)\n", text.size(), megabytes);
    std::printf("declarations     %zu\n", module.decls.size());
    std::printf("diagnostics      %zu\n", diagnostics.size());
    std::printf("parse time       %.3f s wall, %.3f s CPU\n", seconds, cpu_seconds);
    std::printf("throughput       %.1f MB/s (wall)\n", megabytes / seconds);
    std::printf("peak memory      %.1f MB (ru_maxrss, whole process)\n", static_cast<double>(usage.ru_maxrss) / 1024.0);
    std::printf("goal (< 1 s)     %s\n", seconds < 1.0 ? "met" : "missed");
    return diagnostics.empty() ? 0 : 1;
}
