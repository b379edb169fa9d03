#include "repl_session.hpp"

#include "cli.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>

namespace hatp::cli::repl {

namespace {

struct CommandInfo {
    const char* name;
    const char* usage;
    const char* summary;
};

// In the order `help` lists them.
const CommandInfo commands[] = {
    {"help", "help", "this list"},
    {"problems", "problems", "the file's problems (* the current one)"},
    {"problem", "problem NAME", "start over with another problem"},
    {"state", "state", "the truth: every attribute instance"},
    {"belief", "belief", "the human's belief (divergent values show the truth)"},
    {"diff", "diff", "the human's belief divergences"},
    {"agenda", "agenda", "what each agent still has to do"},
    {"options", "options", "the next turn's alternatives, numbered (* the robot's choice)"},
    {"step", "step [N]", "take alternative N (default: the robot's choice, or the human's first)"},
    {"back", "back", "undo the last step or set"},
    {"run", "run", "follow the robot's choices and the human's first alternatives to the end"},
    {"tree", "tree", "the policy from here"},
    {"why", "why", "why the last communication was needed (replans without it)"},
    {"set", "set [belief] ATTR = VALUE", "what-if: change the truth or the human's belief, and replan"},
    {"reload", "reload", "re-read the file, keeping the position when possible"},
    {"quit", "quit", "end the session (so does end of input)"},
};

std::string trim(std::string_view text) {
    const auto begin = text.find_first_not_of(" \t\r\n");
    if (begin == std::string_view::npos) return {};
    const auto end = text.find_last_not_of(" \t\r\n");
    return std::string(text.substr(begin, end - begin + 1));
}

std::vector<std::string> words(std::string_view text) {
    std::vector<std::string> out;
    std::size_t k = 0;
    while (k < text.size()) {
        while (k < text.size() && (text[k] == ' ' || text[k] == '\t')) ++k;
        const std::size_t begin = k;
        while (k < text.size() && text[k] != ' ' && text[k] != '\t') ++k;
        if (k > begin) out.emplace_back(text.substr(begin, k - begin));
    }
    return out;
}

bool starts_with(std::string_view text, std::string_view prefix) { return text.substr(0, prefix.size()) == prefix; }

std::string without_spaces(std::string_view text) {
    std::string out;
    for (const char c : text)
        if (c != ' ' && c != '\t') out += c;
    return out;
}

// The commands a word may name: itself when it is one, else those it is a prefix of.
std::vector<std::string> resolve(std::string_view word) {
    std::vector<std::string> found;
    for (const auto& c : commands)
        if (word == c.name) return {c.name};
    for (const auto& c : commands)
        if (starts_with(c.name, word)) found.emplace_back(c.name);
    return found;
}

std::string error(std::string_view message) { return fmt::format("error: {}\n", message); }

std::string failure_text(const Failure& failure) {
    std::string text = fmt::format("FAIL:{}", to_string(failure.kind));
    if (!failure.step.empty()) text += fmt::format(" at {}", failure.step);
    if (!failure.message.empty()) text += fmt::format(": {}", failure.message);
    return text;
}

std::string step_line(std::size_t number, const Step& step) {
    return fmt::format("{}  {}  [cost {}]\n", number, step.text(), step.cost);
}

std::string steps_text(const std::vector<Step>& steps) {
    if (steps.empty()) return "(no step: both agendas are done)";
    std::string text;
    for (const Step& step : steps) {
        if (!text.empty()) text += ' ';
        text += step.text();
    }
    return text;
}

std::string outlook(bool solved, double value, const std::optional<Failure>& first_failure) {
    if (solved) return fmt::format("solved, cost {}", value);
    return first_failure ? fmt::format("not solved, {}", failure_text(*first_failure)) : std::string("not solved");
}

const char* agent_name(AgentRole role) { return role == AgentRole::robot ? "robot" : "human"; }

// `(1, 0, 5, 0)`: the 2023 rules' (com, human_wait, length, delay), each number the shortest
// text that reads back as the same double.
std::string metrics_text(const Metrics& m) {
    auto number = [](double value) { return value == 0 ? std::string("0") : fmt::format("{}", value); };
    return fmt::format("({}, {}, {}, {})", number(m.com), number(m.human_wait), number(m.length), number(m.delay));
}

// The communications on the branches `Policy::plans` lists (the robot's picks, every human
// alternative), each text once, in the order met.
std::vector<std::string> policy_communications(const Policy& policy) {
    std::vector<std::string> found;
    if (policy.nodes.empty()) return found;
    std::vector<char> seen(policy.nodes.size(), 0);
    std::vector<std::uint32_t> pending{policy.root};
    while (!pending.empty()) {
        const std::uint32_t index = pending.back();
        pending.pop_back();
        if (index >= policy.nodes.size() || seen[index]) continue;
        seen[index] = 1;
        const PolicyNode& node = policy.nodes[index];
        for (const Step& step : node.steps)
            if (step.kind == StepKind::communicate && std::find(found.begin(), found.end(), step.text()) == found.end())
                found.push_back(step.text());
        if (node.choice == ChoiceKind::robot && node.solved && node.selected_child) {
            pending.push_back(node.children[*node.selected_child]);
        } else {
            for (std::size_t k = node.children.size(); k-- > 0;) pending.push_back(node.children[k]);
        }
    }
    return found;
}

} // namespace

const std::vector<std::string>& Session::command_names() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> out;
        for (const auto& c : commands) out.emplace_back(c.name);
        return out;
    }();
    return names;
}

Session::Session(std::string path, std::shared_ptr<Domain> domain, const std::string& problem,
                 const PlanOptions& options)
    : path_(std::move(path)), domain_(std::move(domain)), options_(options) {
    const auto problems = domain_->problems();
    const std::string start = !problem.empty() ? problem : problems.empty() ? std::string() : problems.front();
    std::string ignored;
    if (!start.empty()) stepper_ = Stepper::create(domain_, start, options_, ignored);
}

std::string Session::prompt() const {
    if (!stepper_) return "[no problem]> ";
    const auto actor = stepper_->next_actor();
    return fmt::format("[{} {}]> ", stepper_->step_number(), actor ? agent_name(*actor) : "end");
}

std::string Session::position() const {
    if (!stepper_) return "no problem (the file declares none)\n";
    std::string text = fmt::format("problem {}, step {}, ", stepper_->problem(), stepper_->step_number());
    if (const auto actor = stepper_->next_actor()) return text + fmt::format("{} acts next\n", agent_name(*actor));
    const auto failure = stepper_->end_failure();
    return text + fmt::format("the branch ends: {}\n", failure ? failure_text(*failure) : "success");
}

Response Session::execute(std::string_view line) {
    const std::string text = trim(line);
    if (text.empty() || text[0] == '#') return {};
    const auto space = text.find_first_of(" \t");
    const std::string word = text.substr(0, space);
    const std::string arguments = space == std::string::npos ? std::string() : trim(text.substr(space));

    const auto candidates = resolve(word);
    if (candidates.empty()) return {error(fmt::format("unknown command `{}` (`help` lists the commands)", word))};
    if (candidates.size() > 1) {
        std::string list;
        for (const auto& c : candidates) list += (list.empty() ? "`" : ", `") + c + "`";
        return {error(fmt::format("`{}` is ambiguous: {}", word, list))};
    }
    const std::string& command = candidates.front();
    const bool takes_arguments = command == "problem" || command == "step" || command == "set";
    if (!takes_arguments && !arguments.empty()) return {error(fmt::format("`{}` takes no argument", command))};
    if (command == "quit") return {{}, true};
    if (command == "help") return {cmd_help()};
    if (command == "problems") return {cmd_problems()};
    if (command == "problem") return {cmd_problem(arguments)};
    if (command == "reload") return {cmd_reload()};
    if (!stepper_) return {error("the file has no problem to step through")};
    if (command == "state") return {cmd_state()};
    if (command == "belief") return {cmd_belief()};
    if (command == "diff") return {cmd_diff()};
    if (command == "agenda") return {cmd_agenda()};
    if (command == "options") return {cmd_options()};
    if (command == "step") return {cmd_step(arguments)};
    if (command == "back") return {cmd_back()};
    if (command == "run") return {cmd_run()};
    if (command == "tree") return {cmd_tree()};
    if (command == "why") return {cmd_why()};
    return {cmd_set(arguments)};  // the only command left
}

std::string Session::cmd_help() const {
    std::string text;
    for (const auto& c : commands) text += fmt::format("  {:<27} {}\n", c.usage, c.summary);
    return text + "Commands may be shortened to any unambiguous prefix.\n";
}

std::string Session::cmd_problems() const {
    std::string text;
    for (const auto& name : domain_->problems())
        text += fmt::format("{} {}\n", stepper_ && stepper_->problem() == name ? '*' : ' ', name);
    return text.empty() ? "no problems\n" : text;
}

std::string Session::cmd_problem(std::string_view name) {
    if (name.empty()) return error("`problem` needs a problem name (`problems` lists them)");
    std::string message;
    auto stepper = Stepper::create(domain_, name, options_, message);
    if (!stepper) return error(fmt::format("{} (`problems` lists them)", message));
    stepper_ = std::move(stepper);
    return position();
}

std::string Session::cmd_state() const {
    std::string text;
    for (const auto& [instance, value] : stepper_->state()) text += fmt::format("{} = {}\n", instance, value);
    return text;
}

std::string Session::cmd_belief() const {
    const auto truth = stepper_->state();
    const auto belief = stepper_->belief();
    std::string text;
    for (std::size_t i = 0; i < belief.size(); ++i) {
        text += fmt::format("{} = {}", belief[i].instance, belief[i].value);
        if (i < truth.size() && truth[i].value != belief[i].value) text += fmt::format("  (truth {})", truth[i].value);
        text += '\n';
    }
    return text;
}

std::string Session::cmd_diff() const {
    std::string text;
    for (const auto& d : stepper_->divergences())
        text += fmt::format("{}: the human believes {} (truth {})\n", d.instance, d.believed, d.truth);
    return text.empty() ? "no divergences\n" : text;
}

std::string Session::cmd_agenda() const {
    const StepperAgendas agendas = stepper_->agendas();
    auto list = [](const std::vector<std::string>& calls) {
        std::string text;
        for (const auto& call : calls) text += (text.empty() ? "" : ", ") + call;
        return text.empty() ? std::string("(empty)") : text;
    };
    return fmt::format("robot: {}\nhuman: {}\n", list(agendas.robot), list(agendas.human));
}

std::string Session::cmd_options() {
    const StepperOptions options = stepper_->options();
    if (options.at_end) return position();
    if (!options.error.empty()) return error(options.error);
    std::string text = fmt::format("step {}, {} acts; from here: {}\n", stepper_->step_number(),
                                   agent_name(*options.actor), outlook(options.solved, options.value, options.first_failure));
    if (options.communication)
        text += fmt::format("  the robot first communicates: {}  [cost {}]\n", options.communication->text(),
                            options.communication->cost);
    if (options.failure) return text + fmt::format("  no alternative: {}\n", failure_text(*options.failure));
    // X5: the human's alternatives' weights, when some weighs more than 1.
    const bool weighted = std::any_of(options.alternatives.begin(), options.alternatives.end(),
                                      [](const StepperAlternative& a) { return a.weight != 1; });
    for (std::size_t k = 0; k < options.alternatives.size(); ++k) {
        const StepperAlternative& a = options.alternatives[k];
        std::string end = a.ends_in_success ? ", then success"
                          : a.failure       ? fmt::format(", then {}", failure_text(*a.failure))
                                            : std::string();
        // Under the 2023 rules the metrics are what the robot compares (planning.md §11).
        const std::string metrics = a.metrics ? ", metrics " + metrics_text(*a.metrics) : std::string();
        const std::string weight = weighted ? fmt::format(", weight {}", a.weight) : std::string();
        // Which methods produced the alternative (PolicyNode::methods).
        std::string methods;
        for (const std::string& m : a.methods) methods += (methods.empty() ? ", by " : " > ") + m;
        text += fmt::format("{} {}  {}  (value {}{}{}, {}{}{})\n", options.chosen == k ? '*' : ' ', k + 1,
                            steps_text(a.steps), a.value, weight, metrics, a.solved ? "solved" : "not solved", methods,
                            end);
    }
    return text;
}

std::string Session::cmd_step(std::string_view argument) {
    std::size_t index = 0;
    if (argument.empty()) {
        const auto chosen = stepper_->default_alternative();
        if (!chosen) {
            // Let the stepper say why there is no step to take (an end, a failing turn, a limit).
            const StepperStatus status = stepper_->step(0);
            return error(status.ok() ? "there is no step to take here" : status.message);
        }
        index = *chosen;
    } else {
        std::size_t number = 0;
        const auto [end, code] = std::from_chars(argument.data(), argument.data() + argument.size(), number);
        if (code != std::errc{} || end != argument.data() + argument.size())
            return error(fmt::format("`{}` is not an alternative number (`options` numbers them)", argument));
        if (number == 0) return error("alternatives are numbered from 1");
        index = number - 1;
    }
    std::size_t number = stepper_->step_number();
    const StepperStatus status = stepper_->step(index);
    if (!status.ok()) return error(status.message);
    std::string text;
    for (const Step& step : stepper_->last_steps()) text += step_line(++number, step);
    return text + position();
}

std::string Session::cmd_back() {
    const StepperStatus status = stepper_->back();
    if (!status.ok()) return error(status.message);
    return "back at " + position();
}

std::string Session::cmd_run() {
    if (stepper_->at_end()) return error("the branch has already ended (`back` goes back)");
    std::size_t number = stepper_->step_number();
    std::vector<Step> taken;
    const StepperStatus status = stepper_->run(taken);
    std::string text;
    for (const Step& step : taken) text += step_line(++number, step);
    if (!status.ok()) text += status.message + '\n';
    return text + position();
}

std::string Session::cmd_tree() { return render_policy(stepper_->policy(), PolicyFormat::tree); }

std::string Session::cmd_why() {
    const StepperExplanation why = stepper_->why();
    if (!why.status.ok()) return error(why.status.message);
    if (why.communication.kind == StepKind::delay) return why_delay(why);
    std::string fixed;
    for (const auto& d : why.fixed)
        fixed += fmt::format("{}{} (the human believed {}, truth {})", fixed.empty() ? "" : "; ", d.instance, d.believed,
                             d.truth);
    std::string text = fmt::format("step {}: {} aligned {}\n", why.step_number, why.communication.text(), fixed);
    const Policy& p = why.without;
    text += fmt::format("without it (replanned from step {} with no communication): {}\n", why.replanned_from,
                        p.status == PlanStatus::solved ? fmt::format("still solved, cost {}", p.cost)
                        : p.failure                    ? fmt::format("not solved, {}", failure_text(*p.failure))
                                                       : std::string("not solved"));
    for (const auto& plan : p.plans()) text += fmt::format("  {}\n", plan);
    return text;
}

// A DELAY (2023 rules with delay): what acting at once, from where the robot began delaying,
// would have needed — the communications of that policy.
std::string Session::why_delay(const StepperExplanation& why) const {
    const Policy& p = why.without;
    std::string text = fmt::format("step {}: {} postponed the robot's action until the human could see it\n",
                                   why.step_number, why.communication.text());
    std::string outcome = p.status == PlanStatus::solved ? fmt::format("solved, cost {}", p.cost)
                          : p.failure                    ? fmt::format("not solved, {}", failure_text(*p.failure))
                                                         : std::string("not solved");
    if (p.metrics) outcome += fmt::format(", metrics {}", metrics_text(*p.metrics));
    text += fmt::format("acting at once (replanned from step {} with delay off): {}\n", why.replanned_from, outcome);
    const auto told = policy_communications(p);
    if (told.empty()) {
        text += "  it needs no communication (the delay saved a human wait, not a communication)\n";
    } else {
        std::string list;
        for (const auto& c : told) list += (list.empty() ? "" : ", ") + c;
        text += fmt::format("  the robot would have to communicate: {}\n", list);
    }
    for (const auto& plan : p.plans()) text += fmt::format("  {}\n", plan);
    return text;
}

std::string Session::cmd_set(std::string_view arguments) {
    std::string rest(arguments);
    auto equals = rest.find('=');
    if (equals == std::string::npos) return error("usage: set [belief] ATTR = VALUE");
    // `belief` first, with an instance after it, selects the human's belief.
    const auto target = words(std::string_view(rest).substr(0, equals));
    const bool in_belief = target.size() >= 2 && target.front() == "belief";
    if (in_belief) {
        rest = trim(std::string_view(rest).substr(rest.find("belief") + 6));
        equals = rest.find('=');
    }
    const std::string instance = without_spaces(rest.substr(0, equals));
    const std::string value = trim(std::string_view(rest).substr(equals + 1));
    if (instance.empty() || value.empty()) return error("usage: set [belief] ATTR = VALUE");
    std::string previous;
    for (const auto& iv : in_belief ? stepper_->belief() : stepper_->state())
        if (iv.instance == instance) previous = iv.value;
    const StepperStatus status = stepper_->set(instance, value, in_belief);
    if (!status.ok()) return error(status.message);
    const StepperOptions options = stepper_->options();
    const std::string replanned =
        options.error.empty() ? outlook(options.solved, options.value, options.first_failure) : options.error;
    return fmt::format("{} = {} in the {} (was {}); replanned from step {}: {}\n", instance, value,
                       in_belief ? "human's belief" : "truth", previous, stepper_->step_number(), replanned);
}

std::string Session::cmd_reload() {
    LoadResult loaded = load_source_file(path_);
    if (loaded.unreadable)
        return error(fmt::format("{}; the session keeps the version loaded before",
                                 loaded.io_error.empty() ? fmt::format("cannot read `{}`", path_) : loaded.io_error));
    if (loaded.has_errors() || !loaded.domain) {
        std::vector<Diagnostic> errors;
        for (const auto& d : loaded.diagnostics)
            if (d.severity == Severity::error) errors.push_back(d);
        return error(fmt::format("`{}` has errors now; the session keeps the version loaded before", path_)) +
               render_diagnostics(errors, path_, loaded.text, DiagnosticStyle::gnu);
    }
    std::shared_ptr<Domain> domain = loaded.domain;
    if (!stepper_) {
        domain_ = std::move(domain);
        const auto problems = domain_->problems();
        std::string ignored;
        if (!problems.empty()) stepper_ = Stepper::create(domain_, problems.front(), options_, ignored);
        return fmt::format("reloaded {}: ", path_) + position();
    }
    std::string message;
    auto stepper = Stepper::create(domain, stepper_->problem(), options_, message);
    if (!stepper)
        return error(fmt::format("`{}` no longer has problem `{}`; the session keeps the version loaded before", path_,
                                 stepper_->problem()));
    const auto moves = stepper_->moves();
    std::size_t replayed = 0;
    std::string stopped;
    for (const auto& move : moves) {
        const StepperStatus status = stepper->apply(move);
        if (!status.ok()) {
            stopped = status.message;
            break;
        }
        ++replayed;
    }
    domain_ = std::move(domain);
    stepper_ = std::move(stepper);
    const std::string kept = replayed == moves.size()
                                 ? std::string("position kept")
                                 : fmt::format("{} of {} replayed (then: {})", replayed, plural(moves.size(), "move"), stopped);
    return fmt::format("reloaded {}: {}; ", path_, kept) + position();
}

std::vector<std::string> Session::completions(std::string_view before, std::string_view word) const {
    std::vector<std::string> pool;
    const auto previous = words(before);
    if (previous.empty()) {
        pool = command_names();
    } else if (const auto command = resolve(previous.front()); command.size() == 1) {
        if (command.front() == "problem" && previous.size() == 1) {
            pool = domain_->problems();
        } else if (command.front() == "set" && stepper_) {
            const auto equals = before.find('=');
            if (equals == std::string_view::npos) {
                // `set ▮` offers `belief` and the instances; `set belief ▮` the instances.
                const bool first_argument = previous.size() == 1;
                if (first_argument) pool.emplace_back("belief");
                if (first_argument || (previous.size() == 2 && previous[1] == "belief"))
                    for (auto& instance : stepper_->instances()) pool.push_back(std::move(instance));
            } else {
                std::string instance(before.substr(0, equals));
                const auto command_end = instance.find_first_of(" \t");  // drop the command
                instance = command_end == std::string::npos ? std::string() : instance.substr(command_end);
                if (const auto w = words(instance); !w.empty() && w.front() == "belief" && w.size() > 1)
                    instance = instance.substr(instance.find("belief") + 6);
                pool = stepper_->values(without_spaces(instance));
            }
        }
    }
    std::vector<std::string> out;
    for (auto& candidate : pool)
        if (starts_with(candidate, word)) out.push_back(std::move(candidate));
    return out;
}

} // namespace hatp::cli::repl
