// How the planner scales with the size of a domain, on generated families (docs/performance.md).
//
// Each family is a `.hatp` text generated for a size N and planned in a child process of its own
// (so that its peak memory is its own), in the observed belief model with the 2022 rules (but
// boxes-2023):
//
//   boxes-chain   Preparing Box with N boxes; the shared task `work` has one method per box whose
//                 guard reads two instances (`sent(b{i-1}) and not sent(bi)`), and the robot's
//                 `prepare` one grounded method per box (`b == bi and …`).
//   boxes-nested  the same with the guards written as in examples/box.hatp: box i's method
//                 requires every earlier box sent, `sent(b1) and … and sent(b{i-1}) and not sent(bi)`
//                 (up to N conjuncts).
//   capacity      one box that holds N balls, filled by both agents.
//   branching     the human chooses one of N items (a human choice with N alternatives), then the
//                 robot serves it.
//   irrelevant    the human believes a wrong value of N attributes nobody reads, and of one the
//                 task reads: the robot must tell it that one.
//   joint         the human must be told N values at once (a guard reads all of them), among N+4
//                 divergences.
//   boxes-2023    boxes-chain under the 2023 rules.
//
// Prints per size: nodes, states, ms, nodes per second, µs per node, bytes per state (the growth
// of the child's peak resident memory over its state before planning, per interned state), the
// child's peak resident memory, and the result; then per family the fitted growth exponents of
// time and of time per node (least squares over log N, from the sizes that planned).
//
//   bench_scale [--family NAME]... [--sizes N,N,...] [--timeout SECONDS] [--large]
//   bench_scale --emit FAMILY N      (prints the generated text, to plan or profile with `hatp plan`)
//
// --large adds the large sizes (8,192 boxes, 16,384 balls, 100,000 branches). Figures are
// wall time on a shared machine: compare ratios within one run.
#include <hatp/hatp.hpp>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace {

std::string number(long i) { return std::to_string(i); }

// `object p1, p2, …, pn : type;`
std::string objects(const char* prefix, long n, const char* type) {
    std::string text = "object ";
    for (long i = 1; i <= n; ++i) text += (i > 1 ? ", " : "") + std::string(prefix) + number(i);
    return text + " : " + type + ";\n";
}

// `term(first) and … and term(last)` (empty when first > last).
template <class Term>
std::string conjunction(long first, long last, Term term) {
    std::string text;
    for (long i = first; i <= last; ++i) text += (i > first ? " and " : "") + term(i);
    return text;
}

// What every family shares: the two agents at place1 (and place2), their positions observable.
std::string head(const char* name) {
    return std::string("domain ") + name +
           ";\nplace place1, place2;\nagent robot controllable;\nagent human uncontrollable;\n"
           "attribute at(a: agent) : place observable position;\n";
}

// The robot's channel and the one problem `base`, both agents at place1; `init`, `belief`
// (the human's) and `agendas` are the rest of the problem's body.
std::string tail(const std::string& init, const std::string& belief, const std::string& agendas, const char* first) {
    std::string text = "communicate robot -> human;\nproblem base {\n  init { at(robot) = place1; at(human) = place1;" +
                       init + " }\n";
    if (!belief.empty()) text += "  belief human {" + belief + " }\n";
    return text + agendas + "  first " + first + ";\n}\n";
}

// Preparing Box with `n` boxes; `nested`: box i's method of `work` requires all earlier boxes sent.
std::string boxes(long n, bool nested, long capacity) {
    const auto sent = [](long j) { return "sent(b" + number(j) + ")"; };
    std::string t = head("boxes");
    t += "type box;\n" + objects("b", n, "box");
    t += "attribute bucket : int observable at place1;\n"
         "attribute balls(b: box) : int inferable at place1 = 0;\n"
         "attribute sticker(b: box) : bool observable at place1 = false;\n"
         "attribute sent(b: box) : bool observable at place1 = false;\n"
         "attribute capacity : int observable at place1 = " + number(capacity) + ";\n"
         "action add_ball(b: box) by robot, human {\n"
         "  pre bucket > 0 and balls(b) < capacity;\n"
         "  effect { bucket -= 1; balls(b) = balls(b) + 1; }\n}\n"
         "action add_sticker(b: box) by robot { pre not sticker(b); effect sticker(b) = true; }\n"
         "action send(b: box) by human { pre balls(b) >= capacity and sticker(b); effect sent(b) = true; }\n";
    t += "task work() by robot, human {\n";
    for (long i = 1; i <= n; ++i) {
        const std::string earlier = nested ? conjunction(1, i - 1, sent) : i > 1 ? sent(i - 1) : "";
        const std::string guard = (earlier.empty() ? "" : earlier + " and ") + "not " + sent(i);
        t += "  method w" + number(i) + " when " + guard + " { prepare(b" + number(i) + "); }\n";
    }
    t += "  method all_sent when " + (nested ? conjunction(1, n, sent) : sent(n)) + " { }\n}\n";
    t += "task prepare(b: box) by human {\n"
         "  method fill when balls(b) < capacity and bucket > 0 { add_ball(b); work(); }\n"
         "  method ship when balls(b) >= capacity and sticker(b) { send(b); work(); }\n}\n"
         "task prepare(b: box) by robot {\n"
         "  method fill when balls(b) < capacity and bucket > 0 { add_ball(b); work(); }\n"
         "  method stick when not sticker(b) and balls(b) >= capacity { add_sticker(b); work(); }\n";
    for (long i = 1; i <= n; ++i) {
        t += "  method next" + number(i) + " when b == b" + number(i) + " and sticker(b) and balls(b) >= capacity { ";
        if (i < n) t += "prepare(b" + number(i + 1) + "); ";
        t += "}\n";
    }
    t += "}\n";
    return t + tail(" bucket = " + number(capacity * n + 1) + ";", "",
                    "  agenda robot { work(); }\n  agenda human { work(); }\n", "robot");
}

std::string branching(long n) {
    std::string t = head("branching");
    t += "type item;\n" + objects("i", n, "item");
    t += "attribute picked : item observable at place1;\n"
         "attribute chosen : bool observable at place1 = false;\n"
         "attribute served : bool observable at place1 = false;\n"
         "action pick(x: item) by human { pre not chosen; effect { picked = x; chosen = true; } }\n"
         "action serve(x: item) by robot { pre chosen and not served; effect served = true; }\n"
         "task choose() by human {\n";
    for (long i = 1; i <= n; ++i) t += "  method m" + number(i) + " { pick(i" + number(i) + "); }\n";
    t += "}\ntask react() by robot { method go when chosen { serve(picked); } }\n";
    return t + tail(" picked = i1;", "", "  agenda robot { react(); }\n  agenda human { choose(); }\n", "human");
}

// `noise` divergences nobody reads and `relevant` ones that the human's only method reads together.
std::string divergences(long noise, long relevant) {
    std::string t = head("divergences");
    t += "type note;\n" + objects("n", noise, "note");
    t += "type key;\n" + objects("k", relevant, "key");
    t += "attribute noise(x: note) : int inferable at place1 = 0;\n"
         "attribute ok(x: key) : bool inferable at place1 = true;\n"
         "attribute finished : bool observable at place1 = false;\n"
         "action finish() by human { pre not finished; effect finished = true; }\n"
         "task go() by human {\n  method now when " +
         conjunction(1, relevant, [](long k) { return "ok(k" + number(k) + ")"; }) + " { finish(); }\n}\n";
    std::string belief;
    for (long i = 1; i <= noise; ++i) belief += " noise(n" + number(i) + ") = 1;";
    for (long k = 1; k <= relevant; ++k) belief += " ok(k" + number(k) + ") = false;";
    return t + tail("", belief, "  agenda human { go(); }\n", "human");
}

struct Family {
    const char* name;
    std::vector<long> sizes, large;
    std::string (*generate)(long);
    hatp::Semantics semantics = hatp::Semantics::v2022;
};

const Family families[] = {
    {"boxes-chain", {128, 256, 512, 1024, 2048}, {3072, 8192}, [](long n) { return boxes(n, false, 2); }},
    {"boxes-nested", {64, 128, 256, 384, 512}, {}, [](long n) { return boxes(n, true, 2); }},
    {"capacity", {1024, 2048, 4096, 8192}, {16384}, [](long n) { return boxes(1, false, n); }},
    {"branching", {1000, 4000, 16000}, {100000}, [](long n) { return branching(n); }},
    {"irrelevant", {1000, 4000, 16000}, {64000}, [](long n) { return divergences(n, 1); }},
    {"joint", {2, 4, 6, 8, 10}, {12}, [](long n) { return divergences(4, n); }},
    // The chain-guard boxes under the 2023 rules (a tree search: no result is shared).
    {"boxes-2023", {128, 256, 512, 1024}, {2048}, [](long n) { return boxes(n, false, 2); }, hatp::Semantics::v2023},
};

struct Figures {
    double ms = 0;
    unsigned long long nodes = 0, states = 0;
    long peak_kb = 0, base_kb = 0;
    char result[96] = {};
};

long peak_kb() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return usage.ru_maxrss;
}

// Plans one size in a child process; false when the child died.
bool measure(const Family& family, long n, double timeout, Figures& out) {
    int channel[2];
    if (pipe(channel) != 0) return false;
    const pid_t child = fork();
    if (child == 0) {
        close(channel[0]);
        Figures f;
        const hatp::LoadResult loaded = hatp::load_string(family.generate(n));
        if (!loaded.domain) {
            std::snprintf(f.result, sizeof f.result, "rejected: %s %s",
                          loaded.diagnostics.empty() ? "" : loaded.diagnostics.front().code.c_str(),
                          loaded.diagnostics.empty() ? "" : loaded.diagnostics.front().message.substr(0, 50).c_str());
        } else {
            hatp::PlanOptions options;
            options.timeout_seconds = timeout;
            options.semantics = family.semantics;
            f.base_kb = peak_kb();
            const auto start = std::chrono::steady_clock::now();
            const hatp::Policy policy = loaded.domain->plan("base", options);
            f.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
            f.peak_kb = peak_kb();
            f.nodes = policy.stats.nodes;
            f.states = policy.stats.states;
            if (policy.status == hatp::PlanStatus::solved) std::snprintf(f.result, sizeof f.result, "S");
            else std::snprintf(f.result, sizeof f.result, "%s %s", policy.failure ? hatp::to_string(policy.failure->kind) : "?",
                               policy.failure ? policy.failure->message.substr(0, 60).c_str() : "");
        }
        const ssize_t written = write(channel[1], &f, sizeof f);
        _exit(written == static_cast<ssize_t>(sizeof f) ? 0 : 1);
    }
    close(channel[1]);
    const ssize_t got = read(channel[0], &out, sizeof out);
    close(channel[0]);
    int status = 0;
    waitpid(child, &status, 0);
    return got == static_cast<ssize_t>(sizeof out);
}

// The least-squares slope of log(y) over log(x).
double exponent(const std::vector<double>& x, const std::vector<double>& y) {
    const double n = static_cast<double>(x.size());
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (std::size_t k = 0; k < x.size(); ++k) {
        const double lx = std::log(x[k]), ly = std::log(y[k]);
        sx += lx, sy += ly, sxx += lx * lx, sxy += lx * ly;
    }
    const double d = n * sxx - sx * sx;
    return d == 0 ? 0 : (n * sxy - sx * sy) / d;
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<std::string> chosen;
    std::vector<long> sizes;
    double timeout = 120;
    bool large = false;
    for (int a = 1; a < argc; ++a) {
        if (!std::strcmp(argv[a], "--family") && a + 1 < argc) chosen.emplace_back(argv[++a]);
        else if (!std::strcmp(argv[a], "--sizes") && a + 1 < argc) {
            for (char* p = argv[++a]; *p;) {
                sizes.push_back(std::strtol(p, &p, 10));
                if (*p == ',') ++p;
                else if (*p) break;
            }
        } else if (!std::strcmp(argv[a], "--timeout") && a + 1 < argc) timeout = std::atof(argv[++a]);
        else if (!std::strcmp(argv[a], "--large")) large = true;
        else if (!std::strcmp(argv[a], "--emit") && a + 2 < argc) {
            // The generated text of one size, to plan or profile it with `hatp plan`.
            for (const Family& family : families)
                if (family.name == std::string(argv[a + 1])) {
                    std::fputs(family.generate(std::strtol(argv[a + 2], nullptr, 10)).c_str(), stdout);
                    return 0;
                }
            std::fprintf(stderr, "unknown family `%s`\n", argv[a + 1]);
            return 2;
        } else {
            std::fprintf(stderr, "usage: bench_scale [--family NAME]... [--sizes N,N,...] [--timeout S] [--large]\n"
                                 "       bench_scale --emit FAMILY N\n");
            return 2;
        }
    }
    std::printf("%-13s %7s %9s %9s %10s %11s %8s %11s %9s  %s\n", "family", "N", "nodes", "states", "ms", "nodes/s",
                "us/node", "bytes/state", "peak MB", "result");
    int status = 0;
    for (const Family& family : families) {
        if (!chosen.empty() && std::find(chosen.begin(), chosen.end(), family.name) == chosen.end()) continue;
        std::vector<long> these = sizes.empty() ? family.sizes : sizes;
        if (large && sizes.empty()) these.insert(these.end(), family.large.begin(), family.large.end());
        std::vector<double> xs, times, per_node;
        for (const long n : these) {
            Figures f;
            if (!measure(family, n, timeout, f)) {
                std::printf("%-13s %7ld  (the child process died)\n", family.name, n);
                status = 1;
                continue;
            }
            const double us_per_node = f.nodes ? 1000.0 * f.ms / static_cast<double>(f.nodes) : 0;
            const double bytes_per_state =
                f.states ? 1024.0 * static_cast<double>(f.peak_kb - f.base_kb) / static_cast<double>(f.states) : 0;
            std::printf("%-13s %7ld %9llu %9llu %10.2f %11.0f %8.2f %11.0f %9.1f  %s\n", family.name, n, f.nodes, f.states,
                        f.ms, f.ms > 0 ? static_cast<double>(f.nodes) / (f.ms / 1000.0) : 0.0, us_per_node,
                        bytes_per_state, static_cast<double>(f.peak_kb) / 1024.0, f.result);
            std::fflush(stdout);
            if (f.result[0] == 'S' && f.result[1] == 0 && f.ms > 0) {
                xs.push_back(static_cast<double>(n));
                times.push_back(f.ms);
                per_node.push_back(us_per_node);
            }
        }
        if (xs.size() >= 2)
            std::printf("%-13s growth exponent: time ~ N^%.2f, time per node ~ N^%.2f\n", family.name,
                        exponent(xs, times), exponent(xs, per_node));
    }
    return status;
}
