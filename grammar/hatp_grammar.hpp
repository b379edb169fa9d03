// The grammar of `.hatp` files (spec/language.md §1–2) as PEGTL 3.2.7 rules.
//
// Rules only: no actions, no AST, no messages (those live in hatp_errors.hpp and src/parser/).
// The rules are ordered from the lexical level (whitespace, comments, words, keywords) up to
// `file`. Conventions that the rest of the parser relies on:
//
//  - Whitespace and comments (`sep`) are written *before* an element, through `p< R >`, never
//    after, so that every rule's match ends on its last token and its span has no trailing blanks.
//  - `if_must< keyword, ... >` commits: once a declaration or clause keyword matched, every later
//    failure is a syntax error reported at that spot (with the message of the failing rule).
//  - Recovery happens only at declaration and statement boundaries: `recover< R, Sync >` tries
//    `must< R >` inside `try_catch` and, on a syntax error, skips ahead with a sync rule that
//    always consumes at least one character (see `declaration_sync` and `statement_sync`).
//  - Error productions accept the most common slips and let the parse continue:
//    `misused_assign_in_condition` (a single `=` where `==` was meant),
//    `misused_compare_in_assignment` (`==` where `=` was meant) and `refutable_after_inferable`
//    / `refutable_after_hidden`. The parser reports them.
//  - Recursion (parentheses, `not`/`-`, nested `if`/`forall` effects) goes through the
//    `nesting_guarded` rules, whose depth the parser's control class bounds, so hostile input
//    cannot make PEGTL recurse deeply.
#pragma once

#include "common/keywords.hpp"
#include "common/lexical.hpp"

#include <tao/pegtl.hpp>
#include <tao/pegtl/contrib/analyze_traits.hpp>

#include <array>
#include <cstddef>
#include <string_view>
#include <utility>

namespace hatp::grammar {

namespace pegtl = tao::pegtl;

// The words of the language live in one table (src/common/keywords.hpp); the keyword rules
// below are generated from it, and the sync rules read them through the shared lexical scanner
// (src/common/lexical.hpp).
using lexicon::declaration_words;
using lexicon::reserved_words;
using lexicon::statement_words;

// ---------------------------------------------------------------------------------------------
// The recovery scanner over raw text, used only by the sync rules (which must skip whole tokens,
// comments and balanced braces without recursion), built on the shared lexical scanner.
namespace scan {

using lexical::first_on_line;
using lexical::is_word_start;
using lexical::skip_separators;
using lexical::token_end;

// Whether the word at `p` opens a top-level declaration.
inline bool declaration_at(const char* p, const char* end) {
    const std::string_view word = lexical::word_at(p, end);
    if (!lexicon::contains(lexicon::declaration_words, word)) return false;
    if (word != "cost") return true;
    const char* next = skip_separators(p + word.size(), end);
    const std::string_view after = lexical::word_at(next, end);
    return after == "wait" || after == "idle" || after == "delay";
}

// Declaration keywords that cannot also be a type name inside a declaration (`place`, `agent`
// and `type` can), so meeting one at brace depth 0 means a new declaration started.
inline bool unambiguous_declaration_at(const char* p, const char* end) {
    const std::string_view word = lexical::word_at(p, end);
    return declaration_at(p, end) && word != "place" && word != "agent" && word != "type";
}

inline bool statement_at(const char* p, const char* end) {
    return lexicon::contains(lexicon::statement_words, lexical::word_at(p, end));
}

enum class sync_level { declaration, statement };

// Skips from `p` (at least one token) to the next recovery point; returns where to resume.
//  - declaration level: stop after a `;` or a closing `}` at depth 0, or before a declaration
//    keyword that starts a line (or that cannot be a type name, at depth 0).
//  - statement level: stop after a `;` or a balanced `}` at depth 0, before a `}` that closes
//    the enclosing block, or before a statement keyword starting a line at depth 0 or a
//    declaration keyword starting a line.
inline const char* sync(const char* begin, const char* p, const char* end, sync_level level) {
    long braces = 0;
    long parens = 0;
    bool consumed = false;
    while (true) {
        p = skip_separators(p, end);
        if (p >= end) return end;
        if (*p == '#') {
            // a comment as other languages write it (reported with a hint): skip its whole line,
            // so a keyword in it does not look like the next declaration
            while (p < end && *p != '\n') ++p;
            consumed = true;
            continue;
        }
        if (consumed && is_word_start(*p)) {
            const bool line_start = first_on_line(begin, p);
            if (line_start && declaration_at(p, end)) return p;
            if (level == sync_level::declaration && braces <= 0 && parens <= 0 &&
                unambiguous_declaration_at(p, end))
                return p;
            if (level == sync_level::statement && line_start && braces <= 0 && parens <= 0 &&
                statement_at(p, end))
                return p;
        }
        const char c = *p;
        if (c == '}' && braces <= 0) {
            if (level == sync_level::statement && consumed) return p;  // closes the enclosing block
            ++p;
            if (level == sync_level::declaration) {
                // a stray `}` (with its `;`) ends the skipped declaration
                const char* q = skip_separators(p, end);
                return q < end && *q == ';' ? q + 1 : p;
            }
            return p;
        }
        p = token_end(p, end);
        consumed = true;
        if (c == '{') ++braces;
        if (c == '(') ++parens;
        if (c == ')' && parens > 0) --parens;
        if (c == ';' && braces <= 0) return p;
        if (c == '}') {
            --braces;
            if (braces == 0) {
                if (level == sync_level::declaration) {
                    const char* q = skip_separators(p, end);
                    return q < end && *q == ';' ? q + 1 : p;
                }
                // `if C { … } else …` is one statement: skip its `else` branch too
                const char* q = skip_separators(p, end);
                if (lexical::word_at(q, end) == "else") continue;
                return p;
            }
        }
    }
}

} // namespace scan

// ---------------------------------------------------------------------------------------------
// Custom rules (each with its analyze traits below the namespace).

// Skips a broken declaration; always consumes at least one character.
struct declaration_sync {
    using rule_t = declaration_sync;
    using subs_t = pegtl::type_list<>;
    template <typename ParseInput>
    [[nodiscard]] static bool match(ParseInput& in) {
        if (in.empty()) return false;
        const char* to = scan::sync(in.begin(), in.current(), in.end(), scan::sync_level::declaration);
        in.bump(static_cast<std::size_t>(to - in.current()));
        return true;
    }
};

// Skips a broken statement inside a block; always consumes at least one character.
struct statement_sync {
    using rule_t = statement_sync;
    using subs_t = pegtl::type_list<>;
    template <typename ParseInput>
    [[nodiscard]] static bool match(ParseInput& in) {
        if (in.empty()) return false;
        const char* to = scan::sync(in.begin(), in.current(), in.end(), scan::sync_level::statement);
        if (to == in.current()) to = scan::token_end(to, in.end());
        in.bump(static_cast<std::size_t>(to - in.current()));
        return true;
    }
};

// Succeeds, consuming nothing, at a declaration keyword that starts a line: a block whose `}` is
// missing ends there, so the next declaration is not swallowed.
struct declaration_on_new_line {
    using rule_t = declaration_on_new_line;
    using subs_t = pegtl::type_list<>;
    template <typename ParseInput>
    [[nodiscard]] static bool match(ParseInput& in) {
        return !in.empty() && scan::first_on_line(in.begin(), in.current()) &&
               scan::declaration_at(in.current(), in.end());
    }
};

// clang-format off

// ---------------------------------------------------------------------------------------------
// Lexical structure

struct byte_order_mark : pegtl::string< '\xEF', '\xBB', '\xBF' > {};
struct line_comment : pegtl::seq< pegtl::two< '/' >, pegtl::until< pegtl::eolf > > {};
struct block_comment_open : pegtl::string< '/', '*' > {};
struct block_comment_close : pegtl::string< '*', '/' > {};
struct unterminated_block_comment : pegtl::until< pegtl::eof > {};
struct block_comment : pegtl::seq< block_comment_open, pegtl::sor< pegtl::until< block_comment_close >, unterminated_block_comment > > {};
struct sep : pegtl::star< pegtl::sor< pegtl::space, line_comment, block_comment > > {};

// `p< R >`: R preceded by optional whitespace and comments.
template< typename Rule > struct p : pegtl::seq< sep, Rule > {};

// `keyword< "word" >`: the PEGTL keyword rule (the word, not followed by a letter, digit or `_`)
// spelt by the entry of the table (src/common/keywords.hpp) that holds that word; a word that is
// in neither table does not compile, so the rules and the table cannot drift apart.
template< std::size_t N >
struct word_literal {
    char text[ N ];
    consteval word_literal( const char( &s )[ N ] ) {
        for( std::size_t i = 0; i < N; ++i ) text[ i ] = s[ i ];
    }
    constexpr std::string_view view() const { return { text, N - 1 }; }
};
template< word_literal Word >
consteval std::string_view table_word() {
    for( std::string_view w : lexicon::reserved_words )
        if( w == Word.view() ) return w;
    for( std::string_view w : lexicon::contextual_words )
        if( w == Word.view() ) return w;
    throw "a keyword rule for a word that is not in src/common/keywords.hpp";
}
template< word_literal Word, std::size_t... I >
auto keyword_rule( std::index_sequence< I... > ) -> pegtl::ascii::keyword< table_word< Word >()[ I ]... >;
template< word_literal Word >
using keyword = decltype( keyword_rule< Word >( std::make_index_sequence< table_word< Word >().size() >() ) );

struct kw_domain : keyword< "domain" > {};
struct kw_place : keyword< "place" > {};
struct kw_type : keyword< "type" > {};
struct kw_object : keyword< "object" > {};
struct kw_enum : keyword< "enum" > {};
struct kw_agent : keyword< "agent" > {};
struct kw_controllable : keyword< "controllable" > {};
struct kw_uncontrollable : keyword< "uncontrollable" > {};
struct kw_attribute : keyword< "attribute" > {};
struct kw_observable : keyword< "observable" > {};
struct kw_inferable : keyword< "inferable" > {};
struct kw_hidden : keyword< "hidden" > {};
struct kw_action : keyword< "action" > {};
struct kw_task : keyword< "task" > {};
struct kw_method : keyword< "method" > {};
struct kw_trigger : keyword< "trigger" > {};
struct kw_by : keyword< "by" > {};
struct kw_when : keyword< "when" > {};
struct kw_pre : keyword< "pre" > {};
struct kw_done : keyword< "done" > {};
struct kw_effect : keyword< "effect" > {};
struct kw_cost : keyword< "cost" > {};
struct kw_if : keyword< "if" > {};
struct kw_else : keyword< "else" > {};
struct kw_and : keyword< "and" > {};
struct kw_or : keyword< "or" > {};
struct kw_not : keyword< "not" > {};
struct kw_true : keyword< "true" > {};
struct kw_false : keyword< "false" > {};
struct kw_bool : keyword< "bool" > {};
struct kw_int : keyword< "int" > {};
struct kw_self : keyword< "self" > {};
struct kw_problem : keyword< "problem" > {};
struct kw_init : keyword< "init" > {};
struct kw_belief : keyword< "belief" > {};
struct kw_agenda : keyword< "agenda" > {};
struct kw_first : keyword< "first" > {};
struct kw_sweep : keyword< "sweep" > {};
struct kw_of : keyword< "of" > {};
struct kw_vary : keyword< "vary" > {};
struct kw_communicate : keyword< "communicate" > {};
struct kw_about : keyword< "about" > {};
struct kw_extern : keyword< "extern" > {};
struct kw_function : keyword< "function" > {};
struct kw_exists : keyword< "exists" > {};
struct kw_forall : keyword< "forall" > {};

// Contextual words: keywords only where the grammar asks for them, identifiers elsewhere.
struct kw_at : keyword< "at" > {};
struct kw_position : keyword< "position" > {};
struct kw_wait : keyword< "wait" > {};
struct kw_idle : keyword< "idle" > {};
struct kw_delay : keyword< "delay" > {};
// The modelling clauses (extensions X3–X5) are contextual too, so older domains that use these
// words as names keep working: `goal` opens a problem clause, `refutable` follows an observable
// attribute's location, `weight` follows a method's name.
struct kw_goal : keyword< "goal" > {};
struct kw_refutable : keyword< "refutable" > {};
struct kw_weight : keyword< "weight" > {};

// A reserved word as a whole word (the keyword rules above are generated from the same table; a
// parser test checks that every reserved word has its rule). One table lookup instead of trying 46 keyword rules
// before every identifier.
struct reserved_word {
    using rule_t = reserved_word;
    using subs_t = pegtl::type_list<>;
    template< typename ParseInput >
    [[nodiscard]] static bool match( ParseInput& in ) {
        const std::string_view word = lexical::word_at( in.current(), in.end() );
        if( !lexicon::is_reserved( word ) ) return false;
        in.bump( word.size() );
        return true;
    }
};

// Any identifier that is not a reserved word. Every role a name plays is its own rule (derived
// from `name`) so that each gets its own error message.
struct name : pegtl::seq< pegtl::not_at< reserved_word >, pegtl::identifier > {};
// The name a declaration introduces (the parser uses it to say "in action `move`").
struct declared_name : name {};

struct integer_literal : pegtl::seq< pegtl::opt< pegtl::one< '-' > >, pegtl::plus< pegtl::digit >, pegtl::not_at< pegtl::identifier_other > > {};

struct semicolon : pegtl::one< ';' > {};
struct comma : pegtl::one< ',' > {};
struct colon : pegtl::one< ':' > {};
struct open_paren : pegtl::one< '(' > {};
struct close_paren : pegtl::one< ')' > {};
struct open_brace : pegtl::one< '{' > {};
struct close_brace : pegtl::one< '}' > {};
struct union_bar : pegtl::one< '|' > {};
struct arrow : pegtl::string< '-', '>' > {};

// `R {, R}` where a comma commits to another R.
template< typename Rule > struct comma_list : pegtl::seq< Rule, pegtl::star< pegtl::if_must< p< comma >, p< Rule > > > > {};

// A recovery point: R, or on a syntax error inside it, skip to the next boundary.
template< typename Rule, typename Sync > struct recover : pegtl::sor< pegtl::try_catch< pegtl::must< Rule > >, Sync > {};

// The end of a block's items: its `}`, the end of input, or (when the `}` is missing) the next
// declaration starting a line.
struct block_end : pegtl::sor< close_brace, pegtl::eof, declaration_on_new_line > {};
template< typename Item > struct block_items : pegtl::star< pegtl::not_at< block_end >, recover< Item, statement_sync >, sep > {};

// ---------------------------------------------------------------------------------------------
// Names by role

struct reference_name : name {};   // an attribute, constant, parameter or function in an expression
struct bound_variable : name {};   // the variable of a quantifier or a `forall` effect
struct agent_ref : name {};
struct attribute_ref : name {};
struct problem_ref : name {};
struct subtask_name : name {};
struct param_name : name {};
struct type_name : pegtl::sor< kw_bool, kw_int, kw_place, kw_agent, name > {};

struct domain_name : declared_name {};
struct place_name : declared_name {};
struct type_decl_name : declared_name {};
struct object_name : declared_name {};
struct enum_name : declared_name {};
struct enum_literal : declared_name {};
struct agent_name : declared_name {};
struct attribute_name : declared_name {};
struct action_name : declared_name {};
struct task_name : declared_name {};
struct method_name : declared_name {};
struct trigger_name : declared_name {};
struct extern_name : declared_name {};
struct problem_name : declared_name {};
struct sweep_name : declared_name {};

// ---------------------------------------------------------------------------------------------
// Types and parameters

struct type_ref : pegtl::seq< type_name, pegtl::star< pegtl::if_must< p< union_bar >, p< type_name > > > > {};
struct param : pegtl::if_must< param_name, p< colon >, p< type_ref > > {};
struct param_list_end : close_paren {};
struct param_list : pegtl::if_must< open_paren, sep, pegtl::opt< comma_list< param > >, p< param_list_end > > {};
struct agent_list : comma_list< agent_ref > {};

// ---------------------------------------------------------------------------------------------
// Expressions: or < and < comparisons < + - < * < unary `not` `-` < primary

struct expr;
struct argument_list_end : close_paren {};
struct argument_list : pegtl::if_must< open_paren, sep, pegtl::opt< comma_list< expr > >, p< argument_list_end > > {};
struct call_or_name : pegtl::seq< reference_name, pegtl::opt< p< argument_list > > > {};
struct parenthesis_end : close_paren {};
struct parenthesised : pegtl::if_must< open_paren, p< expr >, p< parenthesis_end > > {};
struct boolean_literal : pegtl::sor< kw_true, kw_false > {};
struct self_ref : kw_self {};
struct quantifier_keyword : pegtl::sor< kw_exists, kw_forall > {};
struct quantifier_open : open_paren {};
struct quantifier : pegtl::if_must< quantifier_keyword, p< bound_variable >, p< colon >, p< type_name >, p< quantifier_open >, p< expr >, p< parenthesis_end > > {};
struct primary : pegtl::sor< parenthesised, boolean_literal, integer_literal, self_ref, quantifier, call_or_name > {};

struct minus_sign : pegtl::seq< pegtl::one< '-' >, pegtl::not_at< pegtl::sor< pegtl::digit, pegtl::one< '=', '>' > > > > {};
struct unary_operator : pegtl::sor< kw_not, minus_sign > {};
struct unary;
struct negated : pegtl::if_must< unary_operator, p< unary > > {};
struct unary : pegtl::sor< negated, primary > {};

struct multiplicative_operator : pegtl::one< '*' > {};
struct product : pegtl::seq< unary, pegtl::star< pegtl::if_must< p< multiplicative_operator >, p< unary > > > > {};
struct additive_operator : pegtl::sor< pegtl::seq< pegtl::one< '+' >, pegtl::not_at< pegtl::one< '=' > > >, pegtl::seq< pegtl::one< '-' >, pegtl::not_at< pegtl::one< '=', '>' > > > > {};
struct sum : pegtl::seq< product, pegtl::star< pegtl::if_must< p< additive_operator >, p< product > > > > {};
struct comparison_operator : pegtl::sor< pegtl::string< '=', '=' >, pegtl::string< '!', '=' >, pegtl::string< '<', '=' >, pegtl::string< '>', '=' >, pegtl::one< '<' >, pegtl::one< '>' > > {};
// Error production: `a = b` in a condition; reported, then read as `a == b`.
struct misused_assign_in_condition : pegtl::seq< pegtl::one< '=' >, pegtl::not_at< pegtl::one< '=' > > > {};
struct comparison : pegtl::seq< sum, pegtl::opt< pegtl::sor< pegtl::if_must< p< comparison_operator >, p< sum > >, pegtl::if_must< p< misused_assign_in_condition >, p< sum > > > > > {};
struct and_operator : kw_and {};
struct conjunction : pegtl::seq< comparison, pegtl::star< pegtl::if_must< p< and_operator >, p< comparison > > > > {};
struct or_operator : kw_or {};
struct disjunction : pegtl::seq< conjunction, pegtl::star< pegtl::if_must< p< or_operator >, p< conjunction > > > > {};
struct expr : disjunction {};

// ---------------------------------------------------------------------------------------------
// Effects and assignments

struct lvalue : pegtl::seq< attribute_ref, pegtl::opt< p< argument_list > > > {};
// Error production: `x == v` where an assignment was meant; reported, then read as `x = v`.
struct misused_compare_in_assignment : pegtl::string< '=', '=' > {};
struct assign_sign : pegtl::seq< pegtl::one< '=' >, pegtl::not_at< pegtl::one< '=' > > > {};
struct add_assign : pegtl::string< '+', '=' > {};
struct subtract_assign : pegtl::string< '-', '=' > {};
struct effect_operator : pegtl::sor< misused_compare_in_assignment, add_assign, subtract_assign, assign_sign > {};
struct effect_value : expr {};
struct effect_end : semicolon {};
struct assignment_effect : pegtl::if_must< lvalue, p< effect_operator >, p< effect_value >, p< effect_end > > {};

struct effect;
struct effect_block_end : close_brace {};
struct effect_block : pegtl::if_must< open_brace, sep, block_items< effect >, p< effect_block_end > > {};
struct if_condition : expr {};
struct if_block : effect_block {};
struct else_block : effect_block {};
struct else_branch : pegtl::if_must< kw_else, p< else_block > > {};
struct conditional_effect : pegtl::if_must< kw_if, p< if_condition >, p< if_block >, pegtl::opt< p< else_branch > > > {};
struct forall_type : type_name {};
struct forall_effect : pegtl::if_must< kw_forall, p< bound_variable >, p< colon >, p< forall_type >, p< effect_block > > {};
struct effect : pegtl::sor< conditional_effect, forall_effect, assignment_effect > {};

struct init_operator : pegtl::sor< misused_compare_in_assignment, assign_sign > {};
struct assignment_value : expr {};
struct assignment_end : semicolon {};
struct assignment : pegtl::if_must< lvalue, p< init_operator >, p< assignment_value >, p< assignment_end > > {};
struct assignment_block_end : close_brace {};
struct assignment_block : pegtl::if_must< open_brace, sep, block_items< assignment >, p< assignment_block_end > > {};

struct subtask_open : open_paren {};
struct subtask_end : semicolon {};
struct subtask_call : pegtl::if_must< subtask_name, p< subtask_open >, sep, pegtl::opt< comma_list< expr > >, p< argument_list_end >, p< subtask_end > > {};
struct subtask_block_end : close_brace {};
struct subtask_block : pegtl::if_must< open_brace, sep, block_items< subtask_call >, p< subtask_block_end > > {};

// ---------------------------------------------------------------------------------------------
// Declarations

struct domain_end : semicolon {};
struct domain_decl : pegtl::if_must< kw_domain, p< domain_name >, p< domain_end > > {};

struct place_end : semicolon {};
struct place_decl : pegtl::if_must< kw_place, p< comma_list< place_name > >, p< place_end > > {};

struct type_end : semicolon {};
struct type_decl : pegtl::if_must< kw_type, p< type_decl_name >, p< type_end > > {};

struct object_colon : colon {};
struct object_type : type_name {};
struct object_end : semicolon {};
struct object_decl : pegtl::if_must< kw_object, p< comma_list< object_name > >, p< object_colon >, p< object_type >, p< object_end > > {};

struct enum_open : open_brace {};
struct enum_close : close_brace {};
struct enum_end : semicolon {};
struct enum_decl : pegtl::if_must< kw_enum, p< enum_name >, p< enum_open >, p< comma_list< enum_literal > >, p< enum_close >, p< enum_end > > {};

struct agent_kind : pegtl::sor< kw_controllable, kw_uncontrollable > {};
struct agent_end : semicolon {};
struct agent_decl : pegtl::if_must< kw_agent, p< agent_name >, p< agent_kind >, p< agent_end > > {};

struct location : unary {};
struct location_clause : pegtl::if_must< kw_at, p< location > > {};
struct position_word : kw_position {};
struct observable_target : pegtl::sor< position_word, location_clause > {};
struct refutable_word : kw_refutable {};
struct observable_clause : pegtl::if_must< kw_observable, p< observable_target >, pegtl::opt< p< refutable_word > > > {};
// Error productions: `refutable` after `inferable` or `hidden` (it belongs to observable
// attributes only); reported, then ignored.
struct refutable_after_inferable : kw_refutable {};
struct refutable_after_hidden : kw_refutable {};
struct inferable_clause : pegtl::seq< kw_inferable, pegtl::opt< p< location_clause > >, pegtl::opt< p< refutable_after_inferable > > > {};
struct hidden_clause : pegtl::seq< kw_hidden, pegtl::opt< p< refutable_after_hidden > > > {};
struct observability : pegtl::sor< observable_clause, inferable_clause, hidden_clause > {};
struct default_value : expr {};
struct default_clause : pegtl::if_must< assign_sign, p< default_value > > {};
struct attribute_colon : colon {};
struct attribute_end : semicolon {};
struct attribute_decl : pegtl::if_must< kw_attribute, p< attribute_name >, pegtl::opt< p< param_list > >, p< attribute_colon >, p< type_ref >, p< observability >, pegtl::opt< p< default_clause > >, p< attribute_end > > {};

struct pre_condition : expr {};
struct pre_end : semicolon {};
struct pre_clause : pegtl::if_must< kw_pre, p< pre_condition >, p< pre_end > > {};
struct done_condition : expr {};
struct done_end : semicolon {};
struct done_clause : pegtl::if_must< kw_done, p< done_condition >, p< done_end > > {};
struct effect_body : pegtl::sor< effect_block, effect > {};
struct effect_clause : pegtl::if_must< kw_effect, p< effect_body > > {};
// X6: an action's cost is any int expression (an integer literal is the constant case).
struct cost_value : expr {};
struct cost_end : semicolon {};
struct cost_clause : pegtl::if_must< kw_cost, p< cost_value >, p< cost_end > > {};
struct action_clause : pegtl::sor< pre_clause, done_clause, effect_clause, cost_clause > {};
struct action_open : open_brace {};
struct action_close : close_brace {};
struct action_body : pegtl::if_must< action_open, sep, block_items< action_clause >, p< action_close > > {};
struct action_by : kw_by {};
struct action_decl : pegtl::if_must< kw_action, p< action_name >, p< param_list >, p< action_by >, p< agent_list >, p< action_body > > {};

struct method_guard_condition : expr {};
struct method_guard : pegtl::if_must< kw_when, p< method_guard_condition > > {};
struct method_weight_value : integer_literal {};
struct method_weight : pegtl::if_must< kw_weight, p< method_weight_value > > {};
struct method_decl : pegtl::if_must< kw_method, p< method_name >, pegtl::opt< p< method_weight > >, pegtl::opt< p< method_guard > >, p< subtask_block > > {};
struct task_item : pegtl::sor< done_clause, method_decl > {};
struct task_open : open_brace {};
struct task_close : close_brace {};
struct task_body : pegtl::if_must< task_open, sep, block_items< task_item >, p< task_close > > {};
struct task_by : kw_by {};
struct task_decl : pegtl::if_must< kw_task, p< task_name >, p< param_list >, p< task_by >, p< agent_list >, p< task_body > > {};

struct trigger_by : kw_by {};
struct trigger_when : kw_when {};
struct trigger_condition : expr {};
struct trigger_decl : pegtl::if_must< kw_trigger, p< trigger_name >, p< trigger_by >, p< agent_ref >, p< trigger_when >, p< trigger_condition >, p< subtask_block > > {};

struct communicate_cost_value : integer_literal {};
struct communicate_cost_end : semicolon {};
struct communicate_cost : pegtl::if_must< kw_cost, p< communicate_cost_value >, p< communicate_cost_end > > {};
struct about_end : semicolon {};
struct communicate_about : pegtl::if_must< kw_about, p< comma_list< attribute_ref > >, p< about_end > > {};
struct communicate_clause : pegtl::sor< communicate_cost, communicate_about > {};
struct communicate_close : close_brace {};
struct communicate_block : pegtl::if_must< open_brace, sep, block_items< communicate_clause >, p< communicate_close > > {};
struct communicate_arrow : arrow {};
struct communicate_decl : pegtl::if_must< kw_communicate, p< agent_ref >, p< communicate_arrow >, p< agent_ref >, pegtl::opt< p< communicate_block > >, pegtl::opt< p< semicolon > > > {};

struct cost_kind : pegtl::sor< kw_wait, kw_idle, kw_delay > {};
struct cost_open : open_paren {};
struct cost_close : close_paren {};
struct cost_decl_value : integer_literal {};
struct cost_decl_end : semicolon {};
struct cost_decl : pegtl::if_must< kw_cost, p< cost_kind >, p< cost_open >, p< agent_ref >, p< cost_close >, p< cost_decl_value >, p< cost_decl_end > > {};

struct extern_function : kw_function {};
struct extern_colon : colon {};
struct extern_end : semicolon {};
struct extern_decl : pegtl::if_must< kw_extern, p< extern_function >, p< extern_name >, p< param_list >, p< extern_colon >, p< type_ref >, p< extern_end > > {};

struct init_block : pegtl::if_must< kw_init, p< assignment_block > > {};
struct belief_block : pegtl::if_must< kw_belief, p< agent_ref >, p< assignment_block > > {};
struct agenda_block : pegtl::if_must< kw_agenda, p< agent_ref >, p< subtask_block > > {};
struct first_end : semicolon {};
struct first_clause : pegtl::if_must< kw_first, p< agent_ref >, p< first_end > > {};
struct goal_condition : expr {};
struct goal_end : semicolon {};
struct goal_clause : pegtl::if_must< kw_goal, p< goal_condition >, p< goal_end > > {};
struct problem_clause : pegtl::sor< init_block, belief_block, agenda_block, first_clause, goal_clause > {};
struct problem_open : open_brace {};
struct problem_close : close_brace {};
struct problem_body : pegtl::if_must< problem_open, sep, block_items< problem_clause >, p< problem_close > > {};
struct problem_decl : pegtl::if_must< kw_problem, p< problem_name >, p< problem_body > > {};

struct vary_colon : colon {};
struct vary_value : expr {};
struct vary_end : semicolon {};
struct vary_first : pegtl::if_must< kw_first, p< vary_colon >, p< comma_list< agent_ref > >, p< vary_end > > {};
struct vary_belief : pegtl::if_must< kw_belief, p< agent_ref >, p< lvalue >, p< vary_colon >, p< comma_list< vary_value > >, p< vary_end > > {};
struct vary_truth : pegtl::if_must< lvalue, p< vary_colon >, p< comma_list< vary_value > >, p< vary_end > > {};
struct vary_dimension : pegtl::sor< vary_first, vary_belief, vary_truth > {};
struct vary : pegtl::if_must< kw_vary, p< vary_dimension > > {};
struct sweep_of : kw_of {};
struct sweep_open : open_brace {};
struct sweep_close : close_brace {};
struct sweep_body : pegtl::if_must< sweep_open, sep, block_items< vary >, p< sweep_close > > {};
struct sweep_decl : pegtl::if_must< kw_sweep, p< sweep_name >, p< sweep_of >, p< problem_ref >, p< sweep_body > > {};

// `cost` opens a declaration only before `wait`/`idle`/`delay`; that choice is made by `cost_decl`
// itself, which is tried last so no other declaration starts with `cost`.
struct declaration : pegtl::sor< domain_decl, place_decl, type_decl, object_decl, enum_decl, agent_decl, attribute_decl, action_decl, task_decl, trigger_decl, communicate_decl, extern_decl, problem_decl, sweep_decl, cost_decl > {};

struct file : pegtl::seq< pegtl::opt< byte_order_mark >, sep, pegtl::star< pegtl::not_at< pegtl::eof >, recover< declaration, declaration_sync >, sep >, pegtl::eof > {};

// clang-format on

} // namespace hatp::grammar

// The custom rules are opaque to `analyze()`; tell it what they consume.
namespace tao::pegtl {
template <typename Name>
struct analyze_traits<Name, hatp::grammar::declaration_sync> : analyze_any_traits<> {};
template <typename Name>
struct analyze_traits<Name, hatp::grammar::statement_sync> : analyze_any_traits<> {};
template <typename Name>
struct analyze_traits<Name, hatp::grammar::declaration_on_new_line> : analyze_opt_traits<> {};
template <typename Name>
struct analyze_traits<Name, hatp::grammar::reserved_word> : analyze_any_traits<> {};
} // namespace tao::pegtl
