// The words of the language: the one table that the grammar's keyword rules, the parser's
// recovery, `hatp::keywords()`, the language server's completion and the editors' syntax files
// (checked by a test) derive from.
//
// Reserved words can never be names. Contextual words are keywords only where the grammar asks
// for them (`at` after `observable`, `wait` after `cost`, …) and names everywhere else, so older
// domains that use them as names keep working.
#pragma once

#include <array>
#include <cstddef>
#include <string_view>

namespace hatp::lexicon {

inline constexpr std::array<std::string_view, 46> reserved_words = {
    "domain",      "place",      "type",      "object",   "enum",   "agent", "controllable", "uncontrollable",
    "attribute",   "observable", "inferable", "hidden",   "action", "task",  "method",       "trigger",
    "by",          "when",       "pre",       "done",     "effect", "cost",  "if",           "else",
    "and",         "or",         "not",       "true",     "false",  "bool",  "int",          "self",
    "problem",     "init",       "belief",    "agenda",   "first",  "sweep", "of",           "vary",
    "communicate", "about",      "extern",    "function", "exists", "forall"};

// `at`/`position` after an observability word, `wait`/`idle`/`delay` after `cost`; the modelling
// clauses of extensions X3–X5: `goal` opens a problem clause, `refutable` follows an observable
// attribute's location, `weight` follows a method's name.
inline constexpr std::array<std::string_view, 8> contextual_words = {"at",    "position", "wait",      "idle",
                                                                     "delay", "goal",     "refutable", "weight"};

// Keywords that open a top-level declaration (`cost` only when followed by `wait`/`idle`/`delay`).
inline constexpr std::array<std::string_view, 15> declaration_words = {
    "domain", "place",   "type",        "object", "enum",   "agent",   "attribute", "action",
    "task",   "trigger", "communicate", "cost",   "extern", "problem", "sweep"};

// Keywords that open a statement inside a block.
inline constexpr std::array<std::string_view, 13> statement_words = {
    "pre", "done", "effect", "cost", "method", "init", "belief", "agenda", "first", "vary", "about", "if", "goal"};

// The built-in types, in the order of their ids in the IR (ir::type_bool, type_int, type_place,
// type_agent); all four are reserved words.
inline constexpr std::array<std::string_view, 4> builtin_types = {"bool", "int", "place", "agent"};

template <std::size_t N>
constexpr bool contains(const std::array<std::string_view, N>& words, std::string_view word) {
    for (std::string_view w : words)
        if (w == word) return true;
    return false;
}

constexpr bool is_reserved(std::string_view word) {
    return contains(reserved_words, word);
}
constexpr bool is_keyword(std::string_view word) {
    return is_reserved(word) || contains(contextual_words, word);
}

// Every declaration and statement word is a keyword of one kind or the other, and the built-in
// types are reserved.
static_assert([] {
    for (std::string_view w : declaration_words)
        if (!is_keyword(w)) return false;
    for (std::string_view w : statement_words)
        if (!is_keyword(w)) return false;
    for (std::string_view w : builtin_types)
        if (!is_reserved(w)) return false;
    return true;
}());

} // namespace hatp::lexicon
