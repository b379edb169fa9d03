// hatp — the embedding API.
//
// This is the only header an embedder (and the `hatp` program) includes. It uses standard-library
// types only: the parser, the checker's tables, the IR and the planner stay behind it. Nothing in
// the library prints; diagnostics and results are values handed back to the caller, who decides
// how to show them. There is no global state: several `Domain`s can be loaded and planned from
// different threads at once (one `Domain` may be planned from several threads concurrently; the
// host functions registered on it must then be thread-safe).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hatp {

// ---------------------------------------------------------------------------------------------
// Diagnostics

enum class Severity : std::uint8_t { error, warning, note };

// A half-open range of byte offsets into one file's text.
struct Span {
    std::uint32_t begin = 0;
    std::uint32_t end = 0;
};

// An edit that would fix the mistake: the text of `span` replaced by `text` (an empty span
// inserts). Editors offer it as a quick fix (the language server's code actions).
struct Replacement {
    Span span;
    std::string text;
};

enum class NoteKind : std::uint8_t {
    note,  // more about the mistake ("first declared here")
    help,  // what to write instead ("did you mean `move`?"), often with a replacement
};

struct Note {
    std::string message;
    std::optional<Span> span;  // where the note points, if anywhere (e.g. a first declaration)
    NoteKind kind = NoteKind::note;
    std::optional<Replacement> replacement = std::nullopt;  // help notes: the suggested edit, when there is one
};

struct Diagnostic {
    Severity severity = Severity::error;
    std::string code;     // stable: E01xx syntax, E02xx names, E03xx types, E04xx agents/tasks,
                          // E05xx problems/sweeps, Wxxxx warnings (docs/diagnostics.md)
    std::string message;  // lowercase, no trailing period, code in backticks
    Span span;
    std::vector<Note> notes;
    bool at_end_of_input = false;  // a syntax error at the very end (input may be incomplete)
};

// 1-based line and column (column counted in bytes) of a byte offset.
struct LineColumn {
    std::uint32_t line = 1;
    std::uint32_t column = 1;
};
LineColumn line_column(std::string_view text, std::uint32_t byte_offset);
// The same column counted in UTF-16 code units, 0-based (what LSP wants).
std::uint32_t utf16_column(std::string_view text, std::uint32_t byte_offset);

enum class DiagnosticStyle : std::uint8_t { human, gnu, json };

// Renders diagnostics of one file. `human` draws the source line and a caret (with ANSI colour
// when `colour` is set); `gnu` is one `FILE:LINE:COL: severity: message [CODE]` line each; `json`
// is one JSON object per diagnostic, comma-separated, for the caller to wrap in an array.
std::string render_diagnostics(const std::vector<Diagnostic>& diagnostics, std::string_view file_name,
                               std::string_view text, DiagnosticStyle style, bool colour = false);

// Sorts by position, errors before warnings at the same position.
void sort_diagnostics(std::vector<Diagnostic>& diagnostics);

// ---------------------------------------------------------------------------------------------
// Policies (the planner's result), as data

enum class BeliefModel : std::uint8_t { observed, omniscient };
enum class AgentRole : std::uint8_t { robot, human };
enum class StepKind : std::uint8_t { action, wait, idle, communicate, delay };  // delay: 2023 rules, R:DELAY
// The failure kinds of planning.md §6 (printed in capitals: `NA`, `IDL`, …; see to_string) and X3's GOAL.
// Lower-case enumerators: `ERROR` is a macro under <windows.h>.
enum class FailureKind : std::uint8_t { na, idl, unresolved, loop, error, limit, goal };
enum class ChoiceKind : std::uint8_t { none, robot, human };

const char* to_string(FailureKind kind);
const char* to_string(BeliefModel model);

// An attribute instance and a value, both as written in the domain (`balls(box1)`, `2`).
struct InstanceValue {
    std::string instance;
    std::string value;
};

// A human-belief divergence: what the human believes versus the truth.
struct Divergence {
    std::string instance;
    std::string believed;
    std::string truth;
};

struct Step {
    AgentRole agent = AgentRole::robot;
    StepKind kind = StepKind::action;
    std::string name;               // action name; empty for WAIT/IDLE/communicate
    std::vector<std::string> args;  // action arguments as written
    std::int64_t cost = 0;
    std::vector<InstanceValue> payload;     // communicate: what is told, in divergence order
    std::vector<Divergence> divergences;    // the human's divergences after this step
    // `R:move(kitchen)`, `H:WAIT`, `R:IDLE`, `R:COM(stove=off,salt_in_pot=true)`
    std::string text() const;
};

struct Failure {
    FailureKind kind = FailureKind::na;
    std::string step;     // the failing step or task, e.g. `H:pour_pasta()`
    std::string message;  // for ERROR and LIMIT: what happened
};

// The 2023 rules' branch metrics (planning.md §9.3): along a branch from the root, the number of
// communications, of human WAITs, of steps that are not communications, and of DELAYs; at a
// human-kind choice the mean of its children's (so fractional), at a robot choice the selected
// child's.
struct Metrics {
    double com = 0;
    double human_wait = 0;
    double length = 0;
    double delay = 0;
};

// A node is a run of consecutive steps; it ends in a leaf (success or failure) or in a choice
// between children. A long plan without choices is one node, not a deep chain.
struct PolicyNode {
    std::vector<Step> steps;
    ChoiceKind choice = ChoiceKind::none;
    std::vector<std::uint32_t> children;  // indices into Policy::nodes
    // A robot choice: the position in `children` (not an index into Policy::nodes) of the
    // alternative the robot takes, `nodes[children[*selected_child]]`; empty when no alternative works.
    std::optional<std::uint32_t> selected_child;
    std::optional<Failure> failure;         // a leaf that fails
    bool solved = false;
    double value = 0;  // cost of the steps of this node plus the value of what follows
    double choice_value = 0;  // a choice: its own value, what follows the steps (each converted from the exact value)
    std::optional<Metrics> metrics;  // 2023 rules only: the metrics of the branch(es) through this node
    // An alternative of a choice (a child): the methods the refinement took to produce its first
    // step, outermost first, as `task.method` (`cook.default`, `come_add_salt.walk`); empty when
    // the step came from the agenda without a method (an action, WAIT, IDLE) or for the root.
    std::vector<std::string> methods;
    // X5: as a child of a human choice, the product of the weights of the methods that produced
    // this alternative (the choice's value is the weighted mean of its children's); 1 elsewhere.
    std::uint64_t weight = 1;
};

struct PlanStats {
    std::uint64_t nodes = 0;   // search nodes expanded
    std::uint64_t states = 0;  // distinct search states interned
    double millis = 0;
};

enum class PlanStatus : std::uint8_t { solved, unsolved, limit };

struct Policy {
    PlanStatus status = PlanStatus::unsolved;
    std::optional<Failure> failure;  // the first failure met (planning.md §6) when not solved
    double cost = 0;                 // the root's value
    PlanStats stats;
    std::vector<PolicyNode> nodes;
    std::uint32_t root = 0;
    std::vector<Divergence> initial_divergences;  // before the first step, like a step's divergences

    // The reported results of the 2023 rules (planning.md §9.5); empty/false under 2022.
    std::optional<Metrics> metrics;  // the root's (com, human_wait, length, delay)
    bool communicates = false;       // some branch of the policy has a communication
    bool human_waits = false;        // ... a human WAIT
    bool delayed = false;            // ... a DELAY
    bool non_rel_div = false;        // some solved leaf of the whole tree ends with a divergence

    // One string per branch, `plans` format (docs/planning.md): at a solved robot choice only the
    // selected child's branches; every branch elsewhere. At most `max_plans` branches are listed;
    // `truncated`, when given, says whether some were left out (the list itself holds plans only).
    static constexpr std::size_t max_plans = 100'000;
    std::vector<std::string> plans(bool* truncated = nullptr) const;
};

enum class PolicyFormat : std::uint8_t { tree, plans, json, dot };
// How a policy is rendered besides its format.
struct RenderOptions {
    // json, tree: include `stats` (nodes, states, milliseconds); false makes two runs' outputs
    // identical, so that they can be diffed.
    bool stats = true;
    // dot: draw only the robot's policy (at a solved robot choice, only the selected alternative).
    bool selected_only = false;
    // dot: the title's names (empty: left out) and the belief model / rules it was planned with.
    std::string domain;
    std::string problem;
    std::string rules;  // e.g. `observed, 2022 rules`
};
std::string render_policy(const Policy& policy, PolicyFormat format);
// The `plans` rendering written piece by piece, one call of `write` per branch (its line with the
// newline), so that a policy with very many branches is never held as one text: the calls
// together are `render_policy(policy, PolicyFormat::plans)`.
void render_policy_plans(const Policy& policy, const std::function<void(std::string_view)>& write);
std::string render_policy(const Policy& policy, PolicyFormat format, const RenderOptions& options);
// The number of steps (vertices) the `dot` rendering of `policy` would draw with `selected_only`,
// counting shared nodes once: what decides whether Graphviz can lay it out.
std::size_t dot_vertex_count(const Policy& policy, bool selected_only);

// Which planner rules apply: the 2022 model (planning.md §1–§8, the AAAI23 reference) or the
// 2023 rules of the follow-up papers (planning.md §9: communication before the robot's
// alternatives split, metric-based robot choices, and optionally delay).
enum class Semantics : std::uint8_t { v2022, v2023 };

// Changes to a problem made by the host instead of writing `.hatp` text (a robot fills them in
// from perception). Instances and values are written as in the domain (`at(robot)`,
// `balls(box1)`, `kitchen`, `true`, `3`; spaces in an instance ignored); agenda entries are calls
// with constant arguments (`cook()`, `move(kitchen)`), tasks or actions of that agent.
struct ProblemOverrides {
    std::vector<InstanceValue> init;    // truth values replacing the problem's `init`
    // The human's belief: replaces the problem's `belief` override of the same instance, adds one
    // otherwise (everything not overridden starts equal to the truth, as in the language).
    std::vector<InstanceValue> belief;
    std::optional<std::vector<std::string>> robot_agenda;  // replaces the robot's agenda
    std::optional<std::vector<std::string>> human_agenda;  // replaces the human's agenda
    std::optional<AgentRole> first;                         // who acts first
    bool empty() const {
        return init.empty() && belief.empty() && !robot_agenda && !human_agenda && !first;
    }
};

struct PlanOptions {
    BeliefModel beliefs = BeliefModel::observed;
    Semantics semantics = Semantics::v2022;
    bool delay = false;  // §9.4: postpone unseen robot actions; only with Semantics::v2023
    std::uint64_t max_nodes = 0;  // 0: no limit
    double timeout_seconds = 0;   // 0: no limit
    // false: the robot never communicates (the human acts on its belief as it is); the stepper's
    // `why` replans so to show what a communication prevented.
    bool communicate = true;
    // Applied to the problem before planning (Domain::plan, Stepper::create); an override that
    // does not fit the domain makes the result an ERROR (see Domain::check_overrides).
    ProblemOverrides overrides;
};

// ---------------------------------------------------------------------------------------------
// Sweeps

struct SweepRow {
    std::uint64_t index = 0;
    std::vector<std::string> dimension_values;
    // Per model shown (in SweepResult::models order):
    struct Outcome {
        std::string result;  // `S` or the failure kind
        bool communicates = false;
        bool human_waits = false;
        double cost = 0;                    // the policy's cost (the root's value)
        // In the printed policy (the branches `plans` lists), each shared node counted once: the
        // robot's communications and the human's WAIT steps.
        std::uint64_t communications = 0;
        std::uint64_t human_wait_steps = 0;
        std::optional<Failure> failure;     // not solved: the failure met first
        bool plans_truncated = false;       // `plans` was capped at Policy::max_plans
        bool delayed = false;         // 2023 rules (planning.md §9.5)
        bool non_rel_div = false;     // 2023 rules
        std::optional<Metrics> metrics;  // 2023 rules: the root's metrics
        std::vector<std::string> plans;
    };
    std::vector<Outcome> outcomes;
};

struct SweepResult {
    std::string name;
    std::vector<std::string> dimension_headers;
    std::vector<BeliefModel> models;
    Semantics semantics = Semantics::v2022;  // the rules asked for (SweepOptions::semantics)
    bool delay = false;
    std::vector<SweepRow> rows;    // empty when the rows were streamed (SweepOptions::on_row)
    std::uint64_t problems = 0;    // the problems planned (this shard's), streamed or not
    double millis = 0;
    // Non-empty: the sweep was not run, or stopped, and why (invalid shard options, out of
    // memory); the rows before the stop are kept.
    std::string error;
};

enum class SweepFormat : std::uint8_t { table, tsv, json };
std::string render_sweep(const SweepResult& result, SweepFormat format);
struct SweepRenderOptions;
std::string render_sweep(const SweepResult& result, SweepFormat format, const SweepRenderOptions& options);

// The same rendering written as the rows come (with SweepOptions::on_row): `begin` before the
// first row, `row` for each row in index order, `end` after the last. Their concatenation is
// exactly `render_sweep` of the whole result; the writer keeps per-model counts, never rows.
// `heading` gives the name, dimension headers, models and `problems` (its rows are not read
// when empty, counted otherwise).
// How a sweep is rendered besides its format.
struct SweepRenderOptions {
    unsigned decimals = 2;  // table: digits after the point of each percentage (truncated), 0–6
    // table: also the figures of each value of this dimension (a header of the sweep's `vary`s);
    // empty: none.
    std::string by;
    bool stats = true;      // json: the `stats` object (the sweep's milliseconds); false for diffs
};

// One figure of Table 1: `label` (`S`, a failure kind, `Com`, …), a count over a total, and
// what the total is (all problems, the failed ones, or the solved ones under the 2023 rules).
struct SweepFigure {
    std::string label;
    std::uint64_t count = 0;
    std::uint64_t total = 0;
    enum class Of : std::uint8_t { problems, failures, solved } of = Of::problems;
};
struct SweepModelFigures {
    BeliefModel model = BeliefModel::observed;
    bool rules_2023 = false;
    std::vector<SweepFigure> figures;
    std::optional<Metrics> mean;  // 2023 rules: the mean root metrics of the solved problems
};

class SweepWriter {
public:
    SweepWriter(SweepFormat format, const SweepResult& heading);
    SweepWriter(SweepFormat format, const SweepResult& heading, const SweepRenderOptions& options);
    ~SweepWriter();
    SweepWriter(const SweepWriter&) = delete;
    SweepWriter& operator=(const SweepWriter&) = delete;

    std::string begin();                    // table: nothing; tsv: the header; json: up to `"rows": [`
    std::string row(const SweepRow& row);   // table: nothing; tsv, json: the row
    std::string end(double millis);         // table: everything; tsv: nothing; json: the summary
    // The Table-1 figures of the rows seen so far, per model (what `table` prints).
    std::vector<SweepModelFigures> figures() const;

private:
    struct State;
    std::unique_ptr<State> state_;
};

struct SweepOptions {
    std::vector<BeliefModel> models = {BeliefModel::omniscient, BeliefModel::observed};
    Semantics semantics = Semantics::v2022;
    bool delay = false;  // only with Semantics::v2023
    // Sharding: run only the problems whose index n has n % shard_count == shard_index, so that a
    // sweep can be split across processes or machines; the shards' rows together are exactly the
    // unsharded result. shard_count 0, or shard_index >= shard_count, is an error
    // (SweepResult::error); a shard with no problem (shard_index >= the number of problems) is
    // an empty result.
    std::uint64_t shard_index = 0;
    std::uint64_t shard_count = 1;
    // Streaming: when set, each row is handed to this callback in index order (from the calling
    // thread) as soon as it and every row before it are planned, and SweepResult::rows stays
    // empty, so that memory is bounded by what is being planned, not by the number of problems.
    // With jobs > 1 at most a few rows per job are planned ahead of the next row to hand over.
    // An exception thrown by on_row or progress stops the sweep and reaches the caller.
    std::function<void(const SweepRow&)> on_row;
    unsigned jobs = 1;  // 0: one per hardware thread
    std::uint64_t max_nodes = 0;
    double timeout_seconds = 0;  // per problem
    // Fill SweepRow::Outcome::plans (and plans_truncated). False leaves them empty, which is
    // cheaper (no plan texts are written); every other field is the same. Either way a sweep
    // summarises each problem from the search itself, without building its Policy.
    bool plans = true;
    // Called after each problem (from the calling thread), with done and total counts.
    std::function<void(std::uint64_t, std::uint64_t)> progress;
};

// ---------------------------------------------------------------------------------------------
// Domains

// A host function for an `extern function` declaration: pure, takes and returns values as
// 64-bit integers (bool as 0/1, constants as their ids from Domain::constant_id). An exception
// it throws (derived from std::exception) ends the branch being planned with ERROR and its
// `what()`, like any other run-time error.
using HostFunction = std::function<std::int64_t(const std::vector<std::int64_t>&)>;

// An `extern function` declaration, with types written as in the language (`place`, `int`,
// `bool`, `place | agent`).
struct FunctionSignature {
    std::string name;
    std::vector<std::string> parameter_names;
    std::vector<std::string> parameter_types;
    std::string result_type;
};

class Domain;

struct LoadResult {
    std::shared_ptr<Domain> domain;         // null when the text has errors
    std::vector<Diagnostic> diagnostics;    // sorted; errors and warnings
    std::string text;                       // the text that was read
    bool unreadable = false;                // the file could not be read (message in io_error)
    std::string io_error;
    bool has_errors() const;
};

LoadResult load_file(const std::string& path);
LoadResult load_string(std::string text);

// A checked, compiled domain with its problems and sweeps. Immutable after loading, except for
// registering host functions (do that before planning).
class Domain {
public:
    ~Domain();
    Domain(const Domain&) = delete;
    Domain& operator=(const Domain&) = delete;

    const std::string& name() const;
    std::vector<std::string> problems() const;
    std::vector<std::string> sweeps() const;
    bool has_problem(std::string_view name) const;
    bool has_sweep(std::string_view name) const;

    // Registers the implementation of `extern function NAME`. Returns an error message when the
    // name is not declared as an extern function, empty on success.
    std::string register_function(std::string_view name, HostFunction function);
    // The same, with the host's signature checked against the declaration: parameter and result
    // types written as in the language (`place`, `int`, `place | agent`, in any order).
    std::string register_function(std::string_view name, const std::vector<std::string>& parameter_types,
                                  std::string_view result_type, HostFunction function);
    std::optional<std::int64_t> constant_id(std::string_view name) const;
    // The name of the constant with that id (the inverse of constant_id), if there is one.
    std::optional<std::string> constant_name(std::int64_t id) const;
    // The domain's `extern function` declarations, in declaration order.
    std::vector<FunctionSignature> extern_functions() const;
    // Whether `overrides` fit problem `problem`: empty when they do, else what is wrong
    // (unknown problem, instance, value, task or action, wrong arguments).
    std::string check_overrides(std::string_view problem, const ProblemOverrides& overrides) const;

    Policy plan(std::string_view problem, const PlanOptions& options = {}) const;
    SweepResult sweep(std::string_view sweep, const SweepOptions& options = {}) const;
    // What `sweep` returns before it plans anything (name, dimension headers, models, the
    // shard's number of problems, or the error of invalid options), for a SweepWriter.
    SweepResult sweep_heading(std::string_view sweep, const SweepOptions& options = {}) const;

    // Problem n of a sweep (numbered as the sweep's rows are) as its base problem and the
    // overrides its dimensions make, so that `plan(problem, options with these overrides)` plans
    // exactly that row. `error` is set (and the rest empty) for an unknown sweep or n out of range.
    struct SweepProblem {
        std::string problem;
        ProblemOverrides overrides;
        std::string error;
    };
    SweepProblem sweep_problem(std::string_view sweep, std::uint64_t n) const;

    std::string dump_ir() const;

    // The library's internals (src/api/domain_impl.hpp); not part of the API.
    struct Impl;
    explicit Domain(std::unique_ptr<Impl> impl);

private:
    friend struct DomainAccess;
    std::unique_ptr<Impl> impl_;
};

// ---------------------------------------------------------------------------------------------
// The stepper: walking through a problem's policy one turn at a time (the engine of `hatp repl`).
//
// A stepper stands at one position of the joint tree: a state (truth, the human's belief, both
// agendas, who acts next) or the end of a branch. It offers the alternatives of the next turn as
// the planner generates them, with the one the policy picks, and moves along any of them; it can
// go back, follow the policy to the end, change the truth or the belief (a what-if, replanned from
// there) and explain a communication by replanning without it. Every failure to do what was asked
// is a returned message; nothing throws or prints.

// Empty `message`: done. Otherwise what went wrong, for the user.
struct StepperStatus {
    std::string message;
    bool ok() const { return message.empty(); }
};

// One alternative of the next turn.
struct StepperAlternative {
    std::vector<Step> steps;           // its steps: one, or a communication and the robot's action
    std::vector<std::string> methods;  // the methods that produced it (PolicyNode::methods)
    bool ends_in_success = false;      // the branch ends right after it, solved
    std::optional<Failure> failure;    // the branch ends right after it, failing
    bool solved = false;               // the policy from here through this alternative is solved
    double value = 0;                  // its cost (expected cost across later human choices)
    std::optional<Metrics> metrics;    // 2023 rules: its metrics (planning.md §9.3), counted from here
    std::uint64_t weight = 1;          // X5: at a human turn, its weight (product of its methods' weights)
};

struct StepperOptions {
    std::optional<AgentRole> actor;    // who acts; none at the end of a branch
    std::optional<Step> communication; // human turn: what the robot tells first, before any alternative
    std::vector<StepperAlternative> alternatives;  // numbered from 1 for the user
    std::optional<std::size_t> chosen; // robot turn: the policy's pick (index into alternatives)
    std::optional<Failure> failure;    // the turn, or the branch, ends in this failure
    bool at_end = false;               // the branch has ended (success or `failure`)
    std::string error;                 // a limit stopped the search: no alternatives known
    bool solved = false;               // the policy from here (as `policy()` would give it)
    double value = 0;
    std::optional<Failure> first_failure;
};

struct StepperAgendas {
    std::vector<std::string> robot;    // tasks and actions still to do, first first: `cook()`
    std::vector<std::string> human;
};

// What `why` found about the last communication on the path — or, with the 2023 rules' delay,
// the last DELAY if it came later: then `communication` is that `R:DELAY` step, `fixed` is
// empty, and `without` is the policy, with delay off, from the robot turn where the run of
// DELAYs began (what acting at once would have needed: its communications).
struct StepperExplanation {
    StepperStatus status;              // not ok: there is nothing to explain, and why
    Step communication;                // the communication (or the DELAY)
    std::size_t step_number = 0;       // its 1-based position on the path
    std::vector<Divergence> fixed;     // the divergences it aligned (belief before it, truth)
    std::size_t replanned_from = 0;    // the step number of the state replanned without it
    Policy without;                    // the policy from there with communication (or delay) disabled
};

// How the position was reached from the problem's start, for replaying it (`reload`).
struct StepperMove {
    enum class Kind : std::uint8_t { step, set } kind = Kind::step;
    std::size_t alternative = 0;       // step: the 0-based alternative
    std::string instance, value;       // set
    bool belief = false;               // set: the human's belief rather than the truth
};

class Stepper {
public:
    // A stepper at the start of `problem`; null with `error` set when the problem is unknown or
    // the options cannot be planned with (delay without the 2023 rules, or the 2023 rules with
    // the omniscient model).
    static std::unique_ptr<Stepper> create(std::shared_ptr<const Domain> domain, std::string_view problem,
                                           const PlanOptions& options, std::string& error);
    ~Stepper();
    Stepper(const Stepper&) = delete;
    Stepper& operator=(const Stepper&) = delete;

    const std::string& problem() const;
    std::size_t step_number() const;                // steps taken from the start
    std::optional<AgentRole> next_actor() const;    // none at the end of a branch
    bool at_end() const;
    std::optional<Failure> end_failure() const;     // at the end of a failing branch

    std::vector<InstanceValue> state() const;       // every attribute instance in the truth
    std::vector<InstanceValue> belief() const;      // ... and in the human's belief
    std::vector<Divergence> divergences() const;
    StepperAgendas agendas() const;                 // at the end: those of the last state

    StepperOptions options();
    // The alternative `run` takes here: the policy's pick at a robot turn (the cheapest when
    // nothing is solved), the first at a human turn; none at the end.
    std::optional<std::size_t> default_alternative();
    StepperStatus step(std::size_t alternative);   // 0-based
    const std::vector<Step>& last_steps() const;   // the steps that led to this position (none after a set)
    StepperStatus back();
    // Follows default alternatives to the end of the branch; the steps taken are appended.
    StepperStatus run(std::vector<Step>& taken);
    // The policy from the current position (replanned from here).
    Policy policy();
    StepperExplanation why();
    // What-if: sets an attribute instance (`balls(box1)`, spaces ignored) to a value as written in
    // the domain, in the truth or in the human's belief, as a new position (back undoes it). A
    // change of the truth is then observed by the human as situation assessment allows (observed
    // model); a change of the belief is taken as it is.
    StepperStatus set(std::string_view instance, std::string_view value, bool in_belief);

    std::vector<StepperMove> moves() const;         // from the start to here
    StepperStatus apply(const StepperMove& move);

    // For completion: every instance's text, and the values an instance can take (empty for int).
    std::vector<std::string> instances() const;
    std::vector<std::string> values(std::string_view instance) const;

    struct Impl;
private:
    explicit Stepper(std::unique_ptr<Impl> impl);
    StepperOptions options_here();  // options() before failures are located in the source
    std::unique_ptr<Impl> impl_;
};

// ---------------------------------------------------------------------------------------------
// Editor support: everything `check` finds, plus where each name is declared and used.

struct SymbolInfo {
    std::string name;
    std::string kind;    // `place`, `attribute`, `action`, `task`, `method`, `parameter`, …
    Span name_span;      // the declaring identifier
    Span decl_span;      // the whole declaration
    std::string detail;  // one-line signature; for attributes their type, observability and location
    std::string doc;     // the `///` doc comment
};

struct SymbolReference {
    Span span;
    std::uint32_t symbol;  // index into Analysis::symbols
};

struct Analysis {
    std::vector<Diagnostic> diagnostics;  // the same as load_string's
    std::vector<SymbolInfo> symbols;
    std::vector<SymbolReference> references;  // every use of a declared name, in source order
};

// Parses and checks without compiling a Domain; cheap enough to run on every keystroke.
Analysis analyze(std::string_view text);

// The language's words, for completion and syntax colouring: the reserved words (which cannot be
// names), then the contextual ones (`refutable`, `weight`, `goal`, ...: keywords only where the
// grammar expects them, ordinary names elsewhere).
const std::vector<std::string>& keywords();

// "Did you mean": the closest of `candidates` to a mistyped `name`, if one is close enough (never
// `name` itself), for front ends that check names the library does not see (a command line's
// problem and sweep names). The checker's rule: within a third of the name's length in edits, a
// swap of two adjacent letters counting as one, the alphabetically first among the closest.
std::optional<std::string> closest_name(std::string_view name, const std::vector<std::string>& candidates);

// The AST of a text, rendered (for `hatp dump --stage ast`); diagnostics are appended.
std::string dump_ast(std::string_view text, std::vector<Diagnostic>& diagnostics);

const char* version();

} // namespace hatp
