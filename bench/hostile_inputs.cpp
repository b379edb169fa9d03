// Hostile inputs: how long parsing and checking take on generated files that used to be slow,
// at growing sizes, so that the growth (near-linear, or not) shows. Prints one line per case and
// size: bytes, wall and CPU seconds, and the diagnostics found. No goal is asserted here: the
// tests prove what each input must produce, this program measures how long it takes.
//
//     bench_hostile_inputs [SCALE]      (SCALE multiplies every size; default 1)
//
// The cases:
//   parse-10mb     a 10 MB file of ordinary actions (was a timed test in tests/parser)
//   garbage        200 KB of random bytes
//   recursion      tasks whose subtasks take every argument combination (the W0003 lint)
//   triggers       many triggers over a deep task graph (the W0004 lint)
//   did-you-mean   many unknown names among many constants (the E0201 suggestions)
#include <hatp/hatp.hpp>
#include <parser/ast.hpp>

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <random>
#include <string>
#include <vector>

namespace {

const std::string header =
    "domain bench;\nplace kitchen, room;\nagent robot controllable;\nagent human uncontrollable;\n"
    "attribute at(a: agent) : place observable position;\n";
const std::string footer = "problem p { init { at(robot) = kitchen; at(human) = room; } }\n";

std::string ten_megabytes(int scale) {
    std::string text = header;
    const std::size_t target = static_cast<std::size_t>(scale) * 10 * 1024 * 1024;
    for (int i = 0; text.size() < target; ++i) {
        const std::string n = std::to_string(i);
        text += "action a" + n + "(p: place) by robot {\n  pre at(self) != p and x" + n +
                " >= 2 * (y + 1);\n  effect { at(self) = p; x" + n + " += 1; }\n  cost 1;\n}\n";
    }
    return text;
}

std::string garbage(int scale) {
    std::mt19937 random(12345);
    std::string text(static_cast<std::size_t>(scale) * 200000, '\0');
    for (char& c : text) c = static_cast<char>(random() & 0xFF);
    return text;
}

// `tasks` tasks over three parameters of a 16-constant type, calling one another in a ring
// before any action, with arguments read from an attribute: each call stands for up to 256
// argument combinations, and together they reach all 4,096 of every task.
std::string recursion(int tasks) {
    std::string text = header + "type k;\nobject ";
    for (int c = 0; c < 16; ++c) text += (c ? ", c" : "c") + std::to_string(c);
    text += " : k;\nattribute pick : k hidden = c0;\naction wave() by robot { }\n";
    for (int t = 0; t < tasks; ++t) {
        const std::string next = std::to_string((t + 1) % tasks), after = std::to_string((t + 2) % tasks);
        text += "task t" + std::to_string(t) + "(x: k, y: k, z: k) by robot {\n";
        text += "  method a { t" + next + "(x, pick, pick); t" + after + "(pick, x, pick); wave(); }\n";
        text += "  method b when x != y { t" + after + "(pick, pick, z); wave(); }\n";
        text += "  method c { t" + next + "(y, z, pick); }\n}\n";
    }
    return text + footer;
}

// `triggers` triggers, each calling the first of a chain of `triggers` tasks, each of which calls
// the next and a few actions; the condition reads an attribute nothing writes.
std::string triggers(int count) {
    std::string text = header + "attribute stuck : bool hidden = false;\nattribute n : int hidden = 0;\n";
    for (int a = 0; a < count; ++a)
        text += "action act" + std::to_string(a) + "() by robot { effect n += 1; }\n";
    for (int t = 0; t < count; ++t) {
        const std::string me = std::to_string(t);
        text += "task chain" + me + "() by robot { method m { act" + me + "(); act" + std::to_string((t * 7) % count) +
                "();" + (t + 1 < count ? " chain" + std::to_string(t + 1) + "();" : "") + " } }\n";
    }
    for (int t = 0; t < count; ++t)
        text += "trigger watch" + std::to_string(t) + " by robot when stuck { chain0(); }\n";
    return text + footer;
}

// `count` constants `placeNNNNN` and `count` preconditions reading unknown names of the same
// length, so that no length filter alone spares a comparison.
std::string did_you_mean(int count) {
    std::string text = header + "type spot;\nobject ";
    for (int c = 0; c < count; ++c) text += (c ? ", s" : "s") + std::to_string(100000 + c);
    text += " : spot;\nattribute here : spot hidden = s100000;\n";
    for (int a = 0; a < count; ++a)
        text += "action go" + std::to_string(a) + "() by robot { pre here == q" + std::to_string(200000 + a) + "; }\n";
    return text + footer;
}

double cpu_seconds() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
           static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) / 1e6;
}

// Parses only (`analyze` would also check, and the generated actions read undeclared names).
void measure_parse(const char* name, const std::string& text) {
    const double cpu_before = cpu_seconds();
    const auto start = std::chrono::steady_clock::now();
    std::vector<hatp::Diagnostic> diagnostics;
    const hatp::syntax::Module module = hatp::syntax::parse(text, diagnostics);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("%-14s %10zu bytes  %8.3f s wall  %8.3f s CPU  %6zu diagnostics, %zu declarations\n", name, text.size(),
                seconds, cpu_seconds() - cpu_before, diagnostics.size(), module.decls.size());
    std::fflush(stdout);
}

// Parses and checks.
void measure(const char* name, const std::string& text) {
    const double cpu_before = cpu_seconds();
    const auto start = std::chrono::steady_clock::now();
    const hatp::Analysis analysis = hatp::analyze(text);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double cpu = cpu_seconds() - cpu_before;
    std::size_t errors = 0, warnings = 0;
    for (const auto& d : analysis.diagnostics) (d.severity == hatp::Severity::error ? errors : warnings) += 1;
    std::printf("%-14s %10zu bytes  %8.3f s wall  %8.3f s CPU  %6zu errors  %6zu warnings\n", name, text.size(), seconds,
                cpu, errors, warnings);
    std::fflush(stdout);
}

} // namespace

int main(int argc, char** argv) {
    const int scale = argc > 1 ? std::max(1, std::atoi(argv[1])) : 1;
    measure_parse("parse-10mb", ten_megabytes(scale));
    measure_parse("garbage", garbage(scale));
    for (int size : {5, 10, 20, 40}) measure("recursion", recursion(size * scale));
    for (int size : {250, 500, 1000, 2000}) measure("triggers", triggers(size * scale));
    for (int size : {1000, 2000, 4000, 8000}) measure("did-you-mean", did_you_mean(size * scale));
    return 0;
}
