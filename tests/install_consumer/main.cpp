// An embedder's program: load a domain from a string, plan its problem, print the branches.
// Exits 0 only if the installed header and library work together end to end.
#include <hatp/hatp.hpp>

#include <cstdio>

int main() {
    const char* text = R"(domain consumer;
place here, there;
agent robot controllable;
agent human uncontrollable;
attribute at(a: agent) : place observable position;
action move(p: place) by robot, human {
  done at(self) == p;
  effect at(self) = p;
}
problem go {
  init { at(robot) = here; at(human) = here; }
  agenda robot { move(there); }
}
)";
    hatp::LoadResult loaded = hatp::load_string(text);
    if (loaded.has_errors()) {
        std::fputs(hatp::render_diagnostics(loaded.diagnostics, "consumer", loaded.text, hatp::DiagnosticStyle::gnu).c_str(),
                   stderr);
        return 1;
    }
    const hatp::Policy policy = loaded.domain->plan("go");
    std::printf("hatp %s: %s\n", hatp::version(), policy.status == hatp::PlanStatus::solved ? "solved" : "not solved");
    for (const std::string& branch : policy.plans()) std::printf("%s\n", branch.c_str());
    return policy.status == hatp::PlanStatus::solved ? 0 : 1;
}
