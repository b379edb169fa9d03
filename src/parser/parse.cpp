// Text to AST: the only translation unit that instantiates the PEGTL grammar.
//
// One pass of `tao::pegtl::parse< grammar::file >` with
//  - an *action* that records a flat CST node (cst.hpp) for each selected rule that matched,
//    and reports the two error productions (`=` in a condition, `==` in an assignment);
//  - a *control* that truncates the CST when a rule fails or is unwound (so backtracking and
//    recovery leave no debris), keeps the "in action `move`" context stack, bounds the nesting
//    depth of recursive rules, and turns every raised error into a Diagnostic with its code
//    before `try_catch` swallows the exception at the next recovery point.
// Then the CST is lowered to the AST (lower.cpp). Syntax diagnostics never throw out of here.
#include "cst.hpp"

#include "hatp_errors.hpp"
#include "hatp_grammar.hpp"

#include "common/keywords.hpp"
#include "common/lexical.hpp"
#include "common/plural.hpp"
#include "common/utf8.hpp"

#include <parser/ast.hpp>

#include <fmt/format.h>

#include <algorithm>

#include <limits>
#include <set>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

namespace hatp::syntax {
namespace {

namespace pegtl = tao::pegtl;
namespace g = hatp::grammar;
using cst::NodeKind;

// Past this depth of nested expressions/effects the parse stops with E0110, well before the
// C++ stack is at risk: each level costs about fifty PEGTL frames, measured at ~3 KB of stack in
// an optimised build and ~32 KB under AddressSanitizer, so 100 levels stay under 4 MB even there.
constexpr std::uint32_t max_nesting = 100;
// Past this many syntax errors, the rest of the file is not worth reading.
constexpr std::size_t max_errors = 100;

// ---------------------------------------------------------------------------------------------
// Which rules make CST nodes

template <typename Rule>
constexpr NodeKind node_kind() {
    // names: every role derives from `name` (types from `type_name`)
    if constexpr (std::is_base_of_v<g::name, Rule> || std::is_base_of_v<g::type_name, Rule>) return NodeKind::name;
    else if constexpr (std::is_base_of_v<g::integer_literal, Rule>) return NodeKind::integer;
    else if constexpr (std::is_same_v<Rule, g::agent_kind> || std::is_same_v<Rule, g::cost_kind> || std::is_same_v<Rule, g::position_word> || std::is_same_v<Rule, g::refutable_word>) return NodeKind::word;
    else if constexpr (std::is_same_v<Rule, g::boolean_literal>) return NodeKind::boolean;
    else if constexpr (std::is_same_v<Rule, g::self_ref>) return NodeKind::self;
    else if constexpr (std::is_same_v<Rule, g::unary_operator> || std::is_same_v<Rule, g::multiplicative_operator> ||
                       std::is_same_v<Rule, g::additive_operator> || std::is_same_v<Rule, g::comparison_operator> ||
                       std::is_same_v<Rule, g::misused_assign_in_condition> || std::is_same_v<Rule, g::and_operator> ||
                       std::is_same_v<Rule, g::or_operator> || std::is_same_v<Rule, g::effect_operator> ||
                       std::is_same_v<Rule, g::init_operator>) return NodeKind::op;
    else if constexpr (std::is_same_v<Rule, g::call_or_name>) return NodeKind::call;
    else if constexpr (std::is_same_v<Rule, g::argument_list>) return NodeKind::argument_list;
    else if constexpr (std::is_same_v<Rule, g::parenthesised>) return NodeKind::parenthesised;
    else if constexpr (std::is_same_v<Rule, g::quantifier>) return NodeKind::quantifier;
    else if constexpr (std::is_same_v<Rule, g::negated>) return NodeKind::negated;
    else if constexpr (std::is_same_v<Rule, g::product>) return NodeKind::product;
    else if constexpr (std::is_same_v<Rule, g::sum>) return NodeKind::sum;
    else if constexpr (std::is_same_v<Rule, g::comparison>) return NodeKind::comparison;
    else if constexpr (std::is_same_v<Rule, g::conjunction>) return NodeKind::conjunction;
    else if constexpr (std::is_base_of_v<g::disjunction, Rule>) return NodeKind::disjunction;
    else if constexpr (std::is_same_v<Rule, g::lvalue>) return NodeKind::lvalue;
    else if constexpr (std::is_same_v<Rule, g::assignment_effect>) return NodeKind::assignment_effect;
    else if constexpr (std::is_same_v<Rule, g::conditional_effect>) return NodeKind::conditional_effect;
    else if constexpr (std::is_same_v<Rule, g::forall_effect>) return NodeKind::forall_effect;
    else if constexpr (std::is_base_of_v<g::effect_block, Rule>) return NodeKind::effect_block;
    else if constexpr (std::is_same_v<Rule, g::assignment>) return NodeKind::assignment;
    else if constexpr (std::is_same_v<Rule, g::assignment_block>) return NodeKind::assignment_block;
    else if constexpr (std::is_same_v<Rule, g::subtask_call>) return NodeKind::subtask_call;
    else if constexpr (std::is_same_v<Rule, g::subtask_block>) return NodeKind::subtask_block;
    else if constexpr (std::is_same_v<Rule, g::type_ref>) return NodeKind::type_ref;
    else if constexpr (std::is_same_v<Rule, g::param>) return NodeKind::param;
    else if constexpr (std::is_same_v<Rule, g::param_list>) return NodeKind::param_list;
    else if constexpr (std::is_same_v<Rule, g::agent_list>) return NodeKind::agent_list;
    else if constexpr (std::is_same_v<Rule, g::observable_clause>) return NodeKind::observable_clause;
    else if constexpr (std::is_same_v<Rule, g::inferable_clause>) return NodeKind::inferable_clause;
    else if constexpr (std::is_same_v<Rule, g::hidden_clause>) return NodeKind::hidden_clause;
    else if constexpr (std::is_same_v<Rule, g::pre_clause>) return NodeKind::pre_clause;
    else if constexpr (std::is_same_v<Rule, g::done_clause>) return NodeKind::done_clause;
    else if constexpr (std::is_same_v<Rule, g::effect_clause>) return NodeKind::effect_clause;
    else if constexpr (std::is_same_v<Rule, g::cost_clause>) return NodeKind::cost_clause;
    else if constexpr (std::is_same_v<Rule, g::action_body>) return NodeKind::action_body;
    else if constexpr (std::is_same_v<Rule, g::task_body>) return NodeKind::task_body;
    else if constexpr (std::is_same_v<Rule, g::communicate_cost>) return NodeKind::communicate_cost;
    else if constexpr (std::is_same_v<Rule, g::communicate_about>) return NodeKind::communicate_about;
    else if constexpr (std::is_same_v<Rule, g::init_block>) return NodeKind::init_block;
    else if constexpr (std::is_same_v<Rule, g::belief_block>) return NodeKind::belief_block;
    else if constexpr (std::is_same_v<Rule, g::agenda_block>) return NodeKind::agenda_block;
    else if constexpr (std::is_same_v<Rule, g::first_clause>) return NodeKind::first_clause;
    else if constexpr (std::is_same_v<Rule, g::goal_clause>) return NodeKind::goal_clause;
    else if constexpr (std::is_same_v<Rule, g::method_weight>) return NodeKind::method_weight;
    else if constexpr (std::is_same_v<Rule, g::vary>) return NodeKind::vary;
    else if constexpr (std::is_same_v<Rule, g::vary_first>) return NodeKind::vary_first;
    else if constexpr (std::is_same_v<Rule, g::vary_belief>) return NodeKind::vary_belief;
    else if constexpr (std::is_same_v<Rule, g::vary_truth>) return NodeKind::vary_truth;
    else if constexpr (std::is_same_v<Rule, g::domain_decl>) return NodeKind::domain_decl;
    else if constexpr (std::is_same_v<Rule, g::place_decl>) return NodeKind::place_decl;
    else if constexpr (std::is_same_v<Rule, g::type_decl>) return NodeKind::type_decl;
    else if constexpr (std::is_same_v<Rule, g::object_decl>) return NodeKind::object_decl;
    else if constexpr (std::is_same_v<Rule, g::enum_decl>) return NodeKind::enum_decl;
    else if constexpr (std::is_same_v<Rule, g::agent_decl>) return NodeKind::agent_decl;
    else if constexpr (std::is_same_v<Rule, g::attribute_decl>) return NodeKind::attribute_decl;
    else if constexpr (std::is_same_v<Rule, g::action_decl>) return NodeKind::action_decl;
    else if constexpr (std::is_same_v<Rule, g::task_decl>) return NodeKind::task_decl;
    else if constexpr (std::is_same_v<Rule, g::method_decl>) return NodeKind::method_decl;
    else if constexpr (std::is_same_v<Rule, g::trigger_decl>) return NodeKind::trigger_decl;
    else if constexpr (std::is_same_v<Rule, g::communicate_decl>) return NodeKind::communicate_decl;
    else if constexpr (std::is_same_v<Rule, g::cost_decl>) return NodeKind::cost_decl;
    else if constexpr (std::is_same_v<Rule, g::extern_decl>) return NodeKind::extern_decl;
    else if constexpr (std::is_same_v<Rule, g::problem_decl>) return NodeKind::problem_decl;
    else if constexpr (std::is_same_v<Rule, g::sweep_decl>) return NodeKind::sweep_decl;
    else return NodeKind::none;
}

// Operator chains with a single operand add nothing: the operand stands for the chain.
constexpr bool is_chain(NodeKind kind) {
    return kind == NodeKind::product || kind == NodeKind::sum || kind == NodeKind::comparison ||
           kind == NodeKind::conjunction || kind == NodeKind::disjunction;
}

// Rules that recurse: their nesting depth is bounded.
template <typename Rule>
constexpr bool nesting_guarded = std::is_base_of_v<g::disjunction, Rule> || std::is_same_v<Rule, g::negated> ||
                                 std::is_same_v<Rule, g::effect>;

// Rules that never fail, so `must< R >` on them never raises (they need no message).
template <typename Rule> struct never_fails : std::false_type {};
template <> struct never_fails<g::sep> : std::true_type {};
template <typename... R> struct never_fails<pegtl::opt<R...>> : std::true_type {};
template <typename... R> struct never_fails<pegtl::star<R...>> : std::true_type {};
template <typename Item> struct never_fails<g::block_items<Item>> : std::true_type {};

// The rule behind the wrappers that only add padding or repetition.
template <typename Rule> struct unwrapped { using type = Rule; };
template <typename Rule> struct unwrapped<g::p<Rule>> : unwrapped<Rule> {};
template <typename Rule> struct unwrapped<g::comma_list<Rule>> : unwrapped<Rule> {};

// ---------------------------------------------------------------------------------------------
// Parse state

struct Context {
    const g::context_entry* entry;
    std::string_view name;
    std::uint32_t begin = 0;  // where the construct starts
};

// Rules that end a construct (`;`, `}`, `)`): when one is missing, the mistake is right after the
// construct's last token, not at the next token (which is often on the next line).
template <typename Rule>
constexpr bool ends_construct = std::is_base_of_v<g::semicolon, Rule> || std::is_base_of_v<g::close_brace, Rule> ||
                                std::is_base_of_v<g::close_paren, Rule>;

// Thrown (not a parse_error, so no `try_catch` stops it) once there are too many errors.
struct TooManyErrors {};

struct State {
    std::string_view text;
    cst::Cst cst;
    std::vector<std::uint32_t> marks;  // CST size at the start of each active rule
    std::vector<Context> contexts;
    std::uint32_t nesting = 0;
    bool aborting = false;
    std::vector<Diagnostic>& diagnostics;
    std::size_t errors = 0;
    // Offsets that already have an error: a second error at the same place is a consequence
    // of the first (or the same error met again while backtracking), never news.
    std::set<std::uint32_t> reported;
    bool unterminated_comment = false;
    std::vector<SkippedText> skipped;
    std::vector<ExpectedKeyword> expected_keywords;

    State(std::string_view t, std::vector<Diagnostic>& d) : text(t), diagnostics(d) {}

    std::uint32_t offset(const char* p) const { return static_cast<std::uint32_t>(p - text.data()); }

    // Records a syntax error unless the same error at the same place is already known (the
    // parser may pass over the same text twice while backtracking).
    // Returns the diagnostic recorded, or nullptr when it was not news. `at` is where the
    // offending token starts (the span may lie before it, after the last good token).
    Diagnostic* report(diag::Code code, std::string message, std::uint32_t begin, std::uint32_t end) {
        return report_at(code, std::move(message), begin, end, begin);
    }
    Diagnostic* report_at(diag::Code code, std::string message, std::uint32_t begin, std::uint32_t end, std::uint32_t at) {
        // After an unterminated comment ran to the end, whatever is missing there is implied.
        if (unterminated_comment && at >= text.size()) return nullptr;
        if (!reported.insert(at).second) return nullptr;
        if (code == diag::code::unterminated_comment) unterminated_comment = true;
        if (errors == max_errors) {
            Diagnostic d;
            d.code = std::string(diag::code::too_many_syntax_errors.text());
            d.message = "too many syntax errors, the rest of the file was not read";
            d.span = {begin, begin};
            d.at_end_of_input = false;
            diagnostics.push_back(std::move(d));
            ++errors;
            aborting = true;
            throw TooManyErrors{};
        }
        Diagnostic d;
        d.severity = Severity::error;
        d.code = std::string(code.text());
        d.message = std::move(message);
        d.span = {begin, end};
        d.at_end_of_input = at >= text.size();
        diagnostics.push_back(std::move(d));
        ++errors;
        return &diagnostics.back();
    }

    // Scans the tokens from `from` to `to`: where the last one ends, and the `{`/`(` still open.
    struct Scanned {
        std::uint32_t last_token_end;
        std::vector<std::uint32_t> open_braces, open_parens;
    };
    Scanned scan(std::uint32_t from, std::uint32_t to) const {
        Scanned s{from, {}, {}};
        const char* p = text.data() + from;
        const char* stop = text.data() + to;
        while ((p = lexical::skip_separators(p, stop)) < stop) {
            const char* e = lexical::token_end(p, stop);
            const std::uint32_t here = offset(p);
            if (*p == '{') s.open_braces.push_back(here);
            if (*p == '(') s.open_parens.push_back(here);
            if (*p == '}' && !s.open_braces.empty()) s.open_braces.pop_back();
            if (*p == ')' && !s.open_parens.empty()) s.open_parens.pop_back();
            s.last_token_end = offset(e);
            p = e;
        }
        return s;
    }

    // Records text skipped by a sync rule, with its words. Comments hold no words, and neither
    // does the rest of a line after `#`: that is a comment written as in another language
    // (reported with a hint), and a name it mentions declares nothing.
    void skip(std::uint32_t begin, std::uint32_t end, bool declaration) {
        SkippedText s;
        s.span = {begin, end};
        s.declaration = declaration;
        const char* p = text.data() + begin;
        const char* stop = text.data() + end;
        while ((p = lexical::skip_separators(p, stop)) < stop) {
            if (*p == '#') {
                while (p < stop && *p != '\n') ++p;
                continue;
            }
            const char* e = lexical::token_end(p, stop);
            if (lexical::is_word_start(*p)) s.words.emplace_back(p, static_cast<std::size_t>(e - p));
            p = e;
        }
        skipped.push_back(std::move(s));
    }

    // ", in method `walk` of task `get_pasta`"
    std::string context_suffix() const {
        if (contexts.empty()) return {};
        const Context& inner = contexts.back();
        if (inner.entry->named != nullptr && inner.name.empty()) return {};  // the name is what is missing
        auto describe = [](const Context& c) {
            if (c.entry->named != nullptr && !c.name.empty()) return fmt::format("{} `{}`", c.entry->named, c.name);
            return std::string(c.entry->unnamed);
        };
        if (contexts.size() >= 2) return fmt::format(", in {} of {}", describe(inner), describe(contexts[contexts.size() - 2]));
        return fmt::format(", in {}", describe(inner));
    }
};

// ---------------------------------------------------------------------------------------------
// Action: record CST nodes, name contexts, report error productions

template <typename Rule>
struct record_node {
    template <typename ActionInput>
    static void apply(const ActionInput& in, State& st) {
        constexpr NodeKind kind = node_kind<Rule>();
        const auto begin = st.offset(in.begin());
        const auto end = st.offset(in.end());
        if constexpr (std::is_base_of_v<g::declared_name, Rule>) {
            if (!st.contexts.empty() && st.contexts.back().name.empty())
                st.contexts.back().name = st.text.substr(begin, end - begin);
        }
        if constexpr (std::is_same_v<Rule, g::misused_assign_in_condition>) {
            if (Diagnostic* d = st.report(diag::code::assign_in_condition,
                                          fmt::format("expected `==` to compare, found `=`{}", st.context_suffix()), begin, end))
                d->notes.push_back({"write `==` to compare", std::nullopt, NoteKind::help, Replacement{{begin, end}, "=="}});
        }
        if constexpr (std::is_same_v<Rule, g::effect_operator> || std::is_same_v<Rule, g::init_operator>) {
            if (in.string_view() == "==")
                if (Diagnostic* d = st.report(diag::code::compare_in_assignment,
                                              fmt::format("use `=` to assign, `==` compares{}", st.context_suffix()), begin, end))
                    d->notes.push_back({"write `=` to assign", std::nullopt, NoteKind::help, Replacement{{begin, end}, "="}});
        }
        if constexpr (std::is_same_v<Rule, g::refutable_after_inferable> || std::is_same_v<Rule, g::refutable_after_hidden>) {
            constexpr const char* kind = std::is_same_v<Rule, g::refutable_after_inferable> ? "an `inferable`" : "a `hidden`";
            if (Diagnostic* d = st.report(diag::code::expected_observability,
                                          fmt::format("`refutable` applies only to an observable attribute, not to "
                                                      "{} one{}", kind, st.context_suffix()),
                                          begin, end)) {
                // the word and the blank before it
                const std::uint32_t from = st.offset(std::find_if_not(std::make_reverse_iterator(in.begin()),
                                                                      std::make_reverse_iterator(st.text.data()),
                                                                      [](char c) { return c == ' ' || c == '\t'; })
                                                         .base());
                d->notes.push_back({"a belief is refuted by not seeing the value where it should be, so only "
                                    "`observable at EXPR refutable` and `observable position refutable` exist: "
                                    "remove `refutable`, or make the attribute observable",
                                    std::nullopt, NoteKind::help, Replacement{{from, end}, ""}});
            }
        }
        if constexpr (std::is_same_v<Rule, g::unterminated_block_comment>) {
            // the comment's `/*` is just before the rest of the text that this rule swallowed
            st.report(diag::code::unterminated_comment, "unterminated block comment: `/*` without `*/`", begin - 2, begin);
        }
        if constexpr (std::is_same_v<Rule, g::declaration_sync> || std::is_same_v<Rule, g::statement_sync>) {
            st.skip(begin, end, std::is_same_v<Rule, g::declaration_sync>);
        }
        if constexpr (kind != NodeKind::none) {
            const std::uint32_t first = st.marks.back();
            const auto here = static_cast<std::uint32_t>(st.cst.nodes.size());
            if constexpr (is_chain(kind)) {
                if (here - first <= 1) return;  // a lone operand
            }
            st.cst.nodes.push_back({begin, end, first, kind});
        }
    }
};

template <typename Rule>
struct action : std::conditional_t<node_kind<Rule>() != NodeKind::none || std::is_base_of_v<g::declared_name, Rule> ||
                                       std::is_same_v<Rule, g::misused_assign_in_condition> ||
                                       std::is_same_v<Rule, g::refutable_after_inferable> ||
                                       std::is_same_v<Rule, g::refutable_after_hidden> ||
                                       std::is_same_v<Rule, g::declaration_sync> || std::is_same_v<Rule, g::statement_sync> ||
                                       std::is_same_v<Rule, g::unterminated_block_comment>,
                                   record_node<Rule>, pegtl::nothing<Rule>> {};

// ---------------------------------------------------------------------------------------------
// Hints for what users coming from other languages write

// Help notes for the token a syntax error met: C's `&&`, `||` and `!`, a `#` comment, a letter
// outside ASCII.
void add_hints(std::string_view token, const char* at, const char* end, std::uint32_t offset, std::vector<Note>& notes) {
    const std::string_view rest(at, static_cast<std::size_t>(end - at));
    auto replace = [&](std::size_t length, const char* by, std::string message) {
        notes.push_back({std::move(message), std::nullopt, NoteKind::help,
                         Replacement{{offset, offset + static_cast<std::uint32_t>(length)}, by}});
    };
    if (rest.substr(0, 2) == "&&") replace(2, "and", "write `and` for a conjunction");
    else if (rest.substr(0, 2) == "||") replace(2, "or", "write `or` for a disjunction");
    else if (rest.substr(0, 1) == "!" && rest.substr(0, 2) != "!=") replace(1, "not ", "write `not` for a negation");
    else if (rest.substr(0, 1) == "#") replace(1, "//", "comments start with `//` (or are written `/* ... */`)");
    else if (!token.empty() && static_cast<unsigned char>(token[0]) >= 0x80)
        notes.push_back({"names are ASCII: letters, digits and `_`, starting with a letter or `_`", std::nullopt,
                         NoteKind::help});
}

// How a message names the token met: in backticks when it can be shown as it is; a control
// character or a byte that is not UTF-8 by its code, so messages stay printable, valid UTF-8.
std::string describe_token(std::string_view token) {
    const auto lead = static_cast<unsigned char>(token.empty() ? 0 : token[0]);
    if (lead < 0x20 || lead == 0x7F) return fmt::format("the control character U+{:04X}", static_cast<unsigned>(lead));
    if (lead >= 0x80) {
        const std::size_t length = (lead >> 5) == 0x6 ? 2 : (lead >> 4) == 0xE ? 3 : (lead >> 3) == 0x1E ? 4 : 0;
        if (length == 0 || token.size() != length) return fmt::format("the byte 0x{:02X}, which is not UTF-8", static_cast<unsigned>(lead));
    }
    return fmt::format("`{}`", token);
}

// ---------------------------------------------------------------------------------------------
// Control

template <typename Rule>
struct control : pegtl::normal<Rule> {
    template <typename ParseInput>
    static void start(const ParseInput& in, State& st) {
        if constexpr (nesting_guarded<Rule>) {
            if (st.nesting >= max_nesting) {
                const auto at = st.offset(in.current());
                st.report(diag::code::nesting_too_deep,
                          fmt::format("nesting too deep: more than {} levels of parentheses, operators or effects",
                                      max_nesting),
                          at, at + 1);
                throw pegtl::parse_error("nesting too deep", pegtl::position(at, 1, 1, std::string()));
            }
            ++st.nesting;
        }
        if constexpr (context_info_of().unnamed != nullptr)
            st.contexts.push_back({&g::context_info<Rule>, {}, st.offset(in.current())});
        st.marks.push_back(static_cast<std::uint32_t>(st.cst.nodes.size()));
    }

    template <typename ParseInput>
    static void success(const ParseInput&, State& st) {
        leave(st, false);
    }
    template <typename ParseInput>
    static void failure(const ParseInput&, State& st) {
        leave(st, true);
    }
    template <typename ParseInput>
    static void unwind(const ParseInput&, State& st) {
        leave(st, !st.aborting);
    }

    template <typename ParseInput>
    [[noreturn]] static void raise(const ParseInput& in, State& st) {
        using Target = typename unwrapped<Rule>::type;
        if constexpr (never_fails<Rule>::value) {
            throw std::logic_error("a rule that cannot fail was raised");
        } else {
            constexpr g::error_entry entry = g::error_info<Rule>;
            static_assert(entry.message != nullptr, "every rule that can raise needs an error_info entry");
            // the offending token: a word, a two-character operator (ours or another
            // language's), a whole UTF-8 character
            const char* at = lexical::skip_separators(in.current(), in.end());
            const char* token_end = lexical::token_end(at, in.end());
            std::string message = entry.message;
            const std::string_view found(at, static_cast<std::size_t>(token_end - at));
            const bool reserved = lexicon::is_reserved(lexical::word_at(at, in.end()));
            std::uint32_t begin = st.offset(at), end = st.offset(token_end);
            std::vector<Note> notes;
            if constexpr (ends_construct<Target>) {
                // Reported right after the construct's last token, saying what came instead, with
                // the `{` or `(` that is still open.
                const std::uint32_t from = st.contexts.empty() ? 0 : st.contexts.back().begin;
                const auto scanned = st.scan(std::min(from, begin), begin);
                begin = end = scanned.last_token_end;
                const auto& open = std::is_base_of_v<g::close_paren, Target> ? scanned.open_parens : scanned.open_braces;
                if (!std::is_base_of_v<g::semicolon, Target> && !open.empty())
                    notes.push_back({fmt::format("the `{}` opened here is not closed",
                                                 std::is_base_of_v<g::close_paren, Target> ? '(' : '{'),
                                     Span{open.back(), open.back() + 1}});
            }
            // Every message says what was met instead. Where a name or an operand was expected, a
            // reserved word is named as such (`stove == of`): it looks like a name but is not one.
            if (at >= in.end()) message += ", found the end of the file";
            else if (reserved && !ends_construct<Target>) message += fmt::format(", found the reserved word `{}`", found);
            else message += fmt::format(", found {}", describe_token(found));
            add_hints(found, at, in.end(), st.offset(at), notes);
            message += st.context_suffix();
            if (Diagnostic* d = st.report_at(entry.code, std::move(message), begin, end, st.offset(at))) {
                d->notes.insert(d->notes.end(), notes.begin(), notes.end());
                // a word where keywords were expected may be one misspelt (the checker suggests)
                constexpr auto& keywords = g::keyword_info<Rule>;
                if (!keywords.empty() && !lexical::word_at(at, in.end()).empty() && !reserved)
                    st.expected_keywords.push_back({d->span, {keywords.begin(), keywords.end()}});
            }
            throw pegtl::parse_error(entry.message, pegtl::position(st.offset(at), 1, 1, std::string()));
        }
    }

private:
    static constexpr g::context_entry context_info_of() { return g::context_info<Rule>; }

    static void leave(State& st, bool discard) {
        if (discard) st.cst.nodes.resize(st.marks.back());
        st.marks.pop_back();
        if constexpr (context_info_of().unnamed != nullptr) st.contexts.pop_back();
        if constexpr (nesting_guarded<Rule>) --st.nesting;
    }
};

// A first pass over the raw bytes: the grammar only admits ASCII outside comments, but comments
// may hold any UTF-8, and an editor must be told about bytes that are not UTF-8 at all.
void check_utf8(std::string_view text, std::vector<Diagnostic>& diagnostics) {
    std::size_t bad = 0;
    std::uint32_t first_bad = 0;
    for (std::size_t i = 0; i < text.size();) {
        const std::size_t len = utf8::valid_sequence_length(text, i);
        const bool ok = len != 0;
        if (ok) {
            i += len;
        } else {
            if (bad++ == 0) first_bad = static_cast<std::uint32_t>(i);
            ++i;
        }
    }
    if (bad == 0) return;
    Diagnostic d;
    d.code = std::string(diag::code::invalid_utf8.text());
    d.message = fmt::format("the file is not valid UTF-8: {} cannot be decoded, the first one here", counted(bad, "byte"));
    d.span = {first_bad, first_bad + 1};
    diagnostics.push_back(std::move(d));
}

} // namespace

Module parse(std::string_view text, std::vector<Diagnostic>& diagnostics) {
    // Spans are 32-bit; a longer text is refused outright rather than mis-addressed.
    if (text.size() >= std::numeric_limits<std::uint32_t>::max()) {
        Diagnostic d;
        d.code = std::string(diag::code::expected_declaration.text());
        d.message = "the file is too large (4 GiB or more)";
        diagnostics.push_back(std::move(d));
        return {};
    }
    check_utf8(text, diagnostics);
    State st(text, diagnostics);
    pegtl::memory_input<pegtl::tracking_mode::lazy, pegtl::eol::lf_crlf> in(text.data(), text.size(), "");
    try {
        (void)pegtl::parse<g::file, action, control>(in, st);
    } catch (const TooManyErrors&) {
        // reported; keep what parsed so far
    } catch (const pegtl::parse_error&) {
        // already reported by control::raise (only reachable outside any recovery point)
    }
    Module module = cst::lower(st.cst, text, diagnostics);
    module.skipped = std::move(st.skipped);
    module.expected_keywords = std::move(st.expected_keywords);
    return module;
}

} // namespace hatp::syntax
