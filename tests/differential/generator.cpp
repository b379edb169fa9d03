#include "differential/generator.hpp"

#include <string>
#include <vector>

namespace differential {

namespace {

// SplitMix64: small, fast and the same everywhere.
class Random {
public:
    explicit Random(std::uint64_t seed) : state_(seed * 0x9E3779B97F4A7C15ull + 0x632BE59BD9B4E019ull) {}
    std::uint64_t next() {
        std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    int below(int n) { return static_cast<int>(next() % static_cast<std::uint64_t>(n)); }
    bool chance(int percent) { return below(100) < percent; }
    template <class T>
    const T& pick(const std::vector<T>& v) { return v[static_cast<std::size_t>(below(static_cast<int>(v.size())))]; }

private:
    std::uint64_t state_;
};

struct Attribute {
    std::string name;
    bool is_int = false;
};

class Generator {
public:
    explicit Generator(std::uint64_t seed) : r_(seed), seed_(seed) {}

    GeneratedDomain run() {
        GeneratedDomain out;
        std::string& t = out.text;
        t += "domain generated_" + std::to_string(seed_) + ";\n";
        const int place_count = 2 + r_.below(2);
        for (int p = 0; p < place_count; ++p) places_.push_back("p" + std::to_string(p));
        t += "place " + join(places_) + ";\n";
        t += "agent robot controllable;\nagent human uncontrollable;\n";
        t += std::string("attribute at(a: agent) : place observable position") + (r_.chance(25) ? " refutable" : "") + ";\n";

        const int attribute_count = 2 + r_.below(3);
        for (int k = 0; k < attribute_count; ++k) {
            Attribute a{(r_.chance(65) ? "b" : "n") + std::to_string(k), false};
            a.is_int = a.name[0] == 'n';
            t += "attribute " + a.name + " : " + (a.is_int ? "int" : "bool") + " " + observability() + " = " +
                 (a.is_int ? std::to_string(r_.below(2)) : (r_.chance(50) ? "true" : "false")) + ";\n";
            attributes_.push_back(a);
        }
        has_flags_ = r_.chance(50);
        if (has_flags_) {
            const int kind = r_.below(3);
            t += std::string("attribute f(q: place) : bool ") +
                 (kind == 0 ? "observable at q" : kind == 1 ? "inferable" : "hidden") + " = false;\n";
        }

        const int channel = r_.below(3);
        if (channel == 1) t += "communicate robot -> human;\n";
        if (channel == 2) {
            std::vector<std::string> about;
            for (const auto& a : attributes_)
                if (r_.chance(60)) about.push_back(a.name);
            if (about.empty()) about.push_back(attributes_.front().name);
            t += "communicate robot -> human { cost " + std::to_string(r_.below(4)) + "; about " + join(about) + "; }\n";
        }
        if (r_.chance(30)) t += "cost wait(human) " + std::to_string(r_.below(3)) + ";\n";
        if (r_.chance(20)) t += "cost idle(robot) 1;\n";

        has_move_ = r_.chance(60);
        if (has_move_)
            t += "action move(p: place) by robot, human { done at(self) == p; effect at(self) = p; cost " +
                 std::to_string(r_.below(3)) + "; }\n";
        for (int agent = 0; agent < 2; ++agent) {
            const int count = 2 + r_.below(3);
            for (int k = 0; k < count; ++k) {
                const std::string name = std::string(agent == 0 ? "ra" : "ha") + std::to_string(k);
                actions_[agent].push_back(name);
                t += action(name, agent);
            }
            const int task_count = 1 + r_.below(3);
            for (int k = 0; k < task_count; ++k) tasks_[agent].push_back(std::string(agent == 0 ? "rt" : "ht") + std::to_string(k));
        }
        for (int agent = 0; agent < 2; ++agent) {
            for (const auto& name : tasks_[agent]) t += task(name, agent);
            if (has_move_ && r_.chance(40)) {
                t += std::string("task go(p: place) by ") + agent_name(agent) +
                     " { done at(self) == p; method walk { move(p); } }\n";
                has_go_[agent] = true;
            }
        }
        if (r_.chance(30)) {
            const int agent = r_.below(2);
            t += std::string("trigger notice by ") + agent_name(agent) + " when " + condition(false, 1) + " { " +
                 r_.pick(actions_[agent]) + "(); }\n";
            if (r_.chance(40))  // a second trigger of the same agent: both may rise at one check
                t += std::string("trigger notice_too by ") + agent_name(agent) + " when " + condition(false, 1) + " { " +
                     r_.pick(actions_[agent]) + "(); }\n";
        }

        const int problem_count = 2 + r_.below(2);
        for (int k = 0; k < problem_count; ++k) {
            const std::string name = "pr" + std::to_string(k);
            out.problems.push_back(name);
            t += problem(name);
        }
        return out;
    }

private:
    static std::string join(const std::vector<std::string>& items) {
        std::string out;
        for (const auto& item : items) out += (out.empty() ? "" : ", ") + item;
        return out;
    }
    static const char* agent_name(int agent) { return agent == 0 ? "robot" : "human"; }

    std::string observability() {
        switch (r_.below(5)) {
        case 0:
        case 1: return "observable at " + r_.pick(places_) + (r_.chance(30) ? " refutable" : "");
        case 2: return "inferable";
        case 3: return "hidden";
        default: return r_.chance(50) ? "observable at robot" : "inferable at " + r_.pick(places_);
        }
    }

    std::string atom(bool with_self) {
        for (;;) {
            switch (r_.below(7)) {
            case 0:
            case 1: {
                const auto& a = r_.pick(attributes_);
                if (a.is_int) {
                    const int op = r_.below(3);
                    return a.name + (op == 0 ? " == " : op == 1 ? " < " : " > ") + std::to_string(r_.below(3));
                }
                return r_.chance(50) ? a.name : "not " + a.name;
            }
            case 2:
                if (with_self) return "at(self) == " + r_.pick(places_);
                return "at(human) == " + r_.pick(places_);
            case 3: return r_.chance(50) ? "at(robot) == at(human)" : "at(robot) != at(human)";
            case 4:
                if (!has_flags_) continue;
                return "f(" + r_.pick(places_) + ")";
            case 5:
                if (!has_flags_) continue;
                return r_.chance(50) ? "exists q : place (f(q))" : "forall q : place (not f(q))";
            default: return r_.chance(50) ? "true" : "at(robot) == " + r_.pick(places_);
            }
        }
    }

    std::string condition(bool with_self, int depth = 0) {
        if (depth < 1 && r_.chance(30))
            return atom(with_self) + (r_.chance(50) ? " and " : " or ") + condition(with_self, depth + 1);
        return atom(with_self);
    }

    std::string bool_value() {
        switch (r_.below(3)) {
        case 0: return "true";
        case 1: return "false";
        default: {
            std::vector<std::string> bools;
            for (const auto& a : attributes_)
                if (!a.is_int) bools.push_back(a.name);
            return bools.empty() ? "true" : "not " + r_.pick(bools);
        }
        }
    }

    // One assignment to an attribute not yet written by this action; adds to `pre` what keeps
    // int values small (so most state spaces stay finite).
    std::string assignment(std::vector<std::string>& written, std::vector<std::string>& pre, bool top_level) {
        for (int tries = 0; tries < 6; ++tries) {
            const auto& a = r_.pick(attributes_);
            bool seen = false;
            for (const auto& w : written) seen = seen || w == a.name;
            if (seen) continue;
            written.push_back(a.name);
            if (!a.is_int) return a.name + " = " + bool_value() + ";";
            const int op = top_level ? r_.below(3) : 0;
            if (op == 1) {
                pre.push_back(a.name + " < 2");
                return a.name + " += 1;";
            }
            if (op == 2) {
                pre.push_back(a.name + " > 0");
                return a.name + " -= 1;";
            }
            return a.name + " = " + std::to_string(r_.below(3)) + ";";
        }
        return {};
    }

    std::string action(const std::string& name, int agent) {
        std::vector<std::string> written, pre;
        std::vector<std::string> effects;
        const int count = 1 + r_.below(2);
        for (int k = 0; k < count; ++k) {
            const int kind = r_.below(10);
            if (kind < 6) {
                auto e = assignment(written, pre, true);
                if (!e.empty()) effects.push_back(e);
            } else if (kind < 8) {
                std::vector<std::string> ignored;
                auto then_part = assignment(written, ignored, false);
                auto else_part = assignment(written, ignored, false);
                if (then_part.empty()) continue;
                effects.push_back("if " + condition(true) + " { " + then_part + " }" +
                                  (else_part.empty() ? "" : " else { " + else_part + " }"));
            } else if (has_flags_ && !flags_written_) {
                effects.push_back(std::string("forall q : place { f(q) = ") + (r_.chance(50) ? "true" : "false") + "; }");
            } else if (has_flags_) {
                effects.push_back("f(" + r_.pick(places_) + ") = " + (r_.chance(50) ? "true" : "false") + ";");
            }
        }
        if (r_.chance(35)) pre.push_back(condition(true));
        std::string text = "action " + name + "() by " + agent_name(agent) + " {";
        if (!pre.empty()) {
            std::string p;
            for (const auto& part : pre) p += (p.empty() ? "" : " and ") + ("(" + part + ")");
            text += " pre " + p + ";";
        }
        if (r_.chance(10)) text += " done " + condition(true) + ";";
        if (!effects.empty()) {
            text += " effect {";
            for (const auto& e : effects) text += " " + e;
            text += " }";
        }
        // Now and then a cost that depends on the state (it may go below 0: ERROR).
        std::vector<std::string> ints;
        for (const auto& a : attributes_)
            if (a.is_int) ints.push_back(a.name);
        if (!ints.empty() && r_.chance(25))
            text += " cost " + r_.pick(ints) + (r_.chance(70) ? " + " : " - ") + std::to_string(r_.below(3)) + "; }\n";
        else
            text += " cost " + std::to_string(r_.below(4)) + "; }\n";
        return text;
    }

    std::string call(int agent, bool tasks_too) {
        if (has_move_ && r_.chance(12)) return "move(" + r_.pick(places_) + ")";
        if (has_go_[agent] && r_.chance(10)) return "go(" + r_.pick(places_) + ")";
        if (tasks_too && r_.chance(30)) return r_.pick(tasks_[agent]) + "()";
        return r_.pick(actions_[agent]) + "()";
    }

    std::string task(const std::string& name, int agent) {
        std::string text = "task " + name + "() by " + agent_name(agent) + " {";
        if (r_.chance(30)) text += " done " + condition(true) + ";";
        const int methods = 1 + r_.below(3);
        for (int m = 0; m < methods; ++m) {
            text += " method m" + std::to_string(m);
            if (r_.chance(25)) text += " weight " + std::to_string(1 + r_.below(3));
            if (r_.chance(60)) text += " when " + condition(true);
            text += " {";
            const int kind = r_.below(10);
            if (kind == 0) {
                // empty: nothing left to do
            } else if (kind <= 2) {
                text += " " + call(agent, false) + "; " + name + "();";  // recursive after an action
            } else {
                const int length = 1 + r_.below(3);
                for (int k = 0; k < length; ++k) text += " " + call(agent, true) + ";";
            }
            text += " }";
        }
        return text + " }\n";
    }

    std::string problem(const std::string& name) {
        std::string text = "problem " + name + " {\n  init { at(robot) = " + r_.pick(places_) +
                           "; at(human) = " + r_.pick(places_) + ";";
        for (const auto& a : attributes_)
            if (r_.chance(50)) text += " " + a.name + " = " + (a.is_int ? std::to_string(r_.below(3)) : (r_.chance(50) ? "true" : "false")) + ";";
        text += " }\n";
        std::string belief;
        for (const auto& a : attributes_)
            if (r_.chance(35)) belief += " " + a.name + " = " + (a.is_int ? std::to_string(r_.below(3)) : (r_.chance(50) ? "true" : "false")) + ";";
        if (r_.chance(20)) belief += " at(robot) = " + r_.pick(places_) + ";";
        if (has_flags_ && r_.chance(25)) belief += " f(" + r_.pick(places_) + ") = true;";
        if (!belief.empty()) text += "  belief human {" + belief + " }\n";
        for (int agent : {1, 0}) {
            const int count = agent == 1 ? 1 + r_.below(2) : r_.below(3);
            if (count == 0) continue;
            text += std::string("  agenda ") + agent_name(agent) + " {";
            for (int k = 0; k < count; ++k) text += " " + (r_.chance(70) ? r_.pick(tasks_[agent]) + "()" : call(agent, true)) + ";";
            text += " }\n";
        }
        if (r_.chance(50)) text += "  first human;\n";
        if (r_.chance(25)) text += "  goal " + condition(false) + ";\n";
        return text + "}\n";
    }

    Random r_;
    std::uint64_t seed_;
    std::vector<std::string> places_;
    std::vector<Attribute> attributes_;
    bool has_flags_ = false, flags_written_ = false, has_move_ = false;
    bool has_go_[2] = {false, false};
    std::vector<std::string> actions_[2], tasks_[2];
};

} // namespace

GeneratedDomain generate_domain(std::uint64_t seed) { return Generator(seed).run(); }

} // namespace differential
