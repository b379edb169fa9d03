// Context-sensitive completion (lsp_completion.hpp explains the approach).
#include "lsp_completion.hpp"

#include "lsp_document.hpp"

#include "common/keywords.hpp"
#include "common/lexical.hpp"

#include <algorithm>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace hatp::lsp {
namespace {

using lexical::is_word_char;
using lexical::is_word_start;
using lexical::Token;

// The tokens of `text` (words, numbers, punctuation, two-character operators such as `->` kept
// whole), comments skipped; `in_comment` tells whether the text ends inside a comment.
std::vector<Token> lex(std::string_view text, bool* in_comment = nullptr) {
    lexical::Tokens scanned = lexical::tokenize(text);
    if (in_comment) *in_comment = scanned.ends_in_comment;
    return std::move(scanned.tokens);
}

// A keyword that completion offers: a word of the language's table (src/common/keywords.hpp),
// checked when this file compiles.
struct Keyword {
    std::string_view word;
    // implicit, so that a list of string literals `{"pre", "done"}` is a list of keywords
    consteval Keyword(const char* text) : word(text) {
        if (!lexicon::is_keyword(word)) throw "completion offers a word that is not a keyword";
    }
};

// A `{` block still open at the cursor, with the statement that opened it (`action move(p:
// place) by robot, human`, `agenda human`, `effect`, …).
struct OpenBlock {
    std::vector<Token> header;
    std::string_view first() const { return header.empty() ? std::string_view{} : header.front().text; }
};

// Where the cursor is: the open blocks, outermost first, and the tokens of the statement being
// written (before the word under the cursor).
struct CursorContext {
    std::vector<OpenBlock> blocks;
    std::vector<Token> statement;
    int paren_depth = 0;  // unclosed `(` in the statement
    std::uint32_t declaration_start = 0;  // where the enclosing top-level declaration begins
    std::string_view first() const { return statement.empty() ? std::string_view{} : statement.front().text; }
    std::string_view last() const { return statement.empty() ? std::string_view{} : statement.back().text; }
    std::string_view innermost() const { return blocks.empty() ? std::string_view{} : blocks.back().first(); }
    bool statement_has(std::string_view word) const {
        return std::any_of(statement.begin(), statement.end(), [&](const Token& t) { return t.text == word; });
    }
};

CursorContext cursor_context(const std::vector<Token>& tokens) {
    CursorContext context;
    for (const Token& token : tokens) {
        if (context.blocks.empty() && context.statement.empty()) context.declaration_start = token.offset;
        if (token.text == "{") {
            context.blocks.push_back({std::move(context.statement)});
            context.statement.clear();
            context.paren_depth = 0;
        } else if (token.text == "}") {
            if (!context.blocks.empty()) context.blocks.pop_back();
            context.statement.clear();
            context.paren_depth = 0;
        } else if (token.text == ";") {
            context.statement.clear();
            context.paren_depth = 0;
        } else {
            if (token.text == "(") ++context.paren_depth;
            if (token.text == ")" && context.paren_depth > 0) --context.paren_depth;
            context.statement.push_back(token);
        }
    }
    return context;
}

// The names after `by` in a declaration header, up to `{` or `when`.
std::vector<std::string_view> agents_after_by(const std::vector<Token>& header) {
    std::vector<std::string_view> agents;
    bool after_by = false;
    for (const Token& token : header) {
        if (token.text == "{" || token.text == "when") break;
        if (token.text == "by") {
            after_by = true;
        } else if (after_by && is_word_start(token.text.front())) {
            agents.push_back(token.text);
        }
    }
    return agents;
}

class ItemList {
public:
    explicit ItemList(const Analysis& analysis) : analysis_(analysis) {}

    void keyword(Keyword keyword) { table_word(keyword.word); }
    // A word known to be in the table.
    void table_word(std::string_view word) {
        if (!seen_.insert(std::string(word) + "\x01keyword").second) return;
        items_.push_back({{"label", word}, {"kind", 14}});  // Keyword
    }
    // A parameter found in the text only (the analysis, when it has it, gives its type first).
    void parameter(std::string_view name) {
        if (!seen_.insert(std::string(name) + "\x01parameter").second) return;
        items_.push_back({{"label", name}, {"kind", lsp_completion_kind("parameter")}});
    }
    void keywords(std::initializer_list<Keyword> words) {
        for (Keyword word : words) keyword(word);
    }
    // Every symbol of one of `kinds` that `accept` (when given) admits.
    template <typename Filter>
    void symbols(std::initializer_list<std::string_view> kinds, Filter accept) {
        for (std::uint32_t i = 0; i < analysis_.symbols.size(); ++i) {
            const SymbolInfo& s = analysis_.symbols[i];
            if (s.name.empty() || std::find(kinds.begin(), kinds.end(), s.kind) == kinds.end()) continue;
            if (!accept(i, s)) continue;
            // Two `cook` tasks (one per agent) are one completion.
            if (!seen_.insert(s.name + "\x01" + s.kind).second) continue;
            Json item = {{"label", s.name}, {"kind", lsp_completion_kind(s.kind)}, {"detail", s.detail}};
            if (!s.doc.empty()) item["documentation"] = {{"kind", "markdown"}, {"value", s.doc}};
            items_.push_back(std::move(item));
        }
    }
    void symbols(std::initializer_list<std::string_view> kinds) {
        symbols(kinds, [](std::uint32_t, const SymbolInfo&) { return true; });
    }
    Json take() { return std::move(items_); }

private:
    const Analysis& analysis_;
    Json items_ = Json::array();
    std::set<std::string> seen_;
};

class Completer {
public:
    Completer(std::string_view text, const Analysis& analysis, std::uint32_t offset)
        : text_(text), offset_(offset), items_(analysis) {}

    Json run() {
        bool in_comment = false;
        // The word under the cursor is what the client filters on; the context is before it.
        std::uint32_t word_start = offset_;
        while (word_start > 0 && is_word_char(text_[word_start - 1])) --word_start;
        tokens_ = lex(text_.substr(0, word_start), &in_comment);
        if (in_comment) return Json::array();
        context_ = cursor_context(tokens_);
        if (context_.statement.empty()) {
            statement_start();
        } else {
            inside_statement();
        }
        return items_.take();
    }

private:
    void statement_start() {
        const std::string_view block = context_.innermost();
        if (context_.blocks.empty()) {
            for (std::string_view word : lexicon::declaration_words) items_.table_word(word);
        } else if (block == "action") {
            items_.keywords({"pre", "done", "effect", "cost"});
        } else if (block == "task") {
            items_.keywords({"done", "method"});
        } else if (block == "method" || block == "trigger" || block == "agenda") {
            subtasks();
        } else if (block == "problem") {
            items_.keywords({"init", "belief", "agenda", "first", "goal"});
        } else if (block == "init" || block == "belief") {
            items_.symbols({"attribute"});
        } else if (block == "effect" || block == "if" || block == "else" || block == "forall") {
            effect_start();
        } else if (block == "sweep") {
            items_.keyword("vary");
        } else if (block == "communicate") {
            items_.keywords({"cost", "about"});
        }
    }

    void inside_statement() {
        const std::string_view first = context_.first(), last = context_.last();
        const std::size_t size = context_.statement.size();
        const bool declares = first == "action" || first == "task" || first == "trigger";

        if (size == 1 && (first == "domain" || first == "place" || first == "type" || first == "enum" ||
                          first == "attribute" || declares || first == "problem" || first == "sweep" ||
                          first == "method" || first == "extern" || first == "object")) {
            if (first == "extern") items_.keyword("function");
            return;  // a new name is being written
        }
        if (last == "observable" || last == "inferable") return items_.keywords({"at", "position"});
        // X4: `refutable` after `observable position` or `observable at LOCATION`.
        if (first == "attribute" && context_.statement_has("observable") && !context_.statement_has("refutable")) {
            if (last == "position") return items_.keyword("refutable");
            if (context_.statement_has("at") && last != "at") items_.keyword("refutable");
        }
        if (last == "by" || (declares && context_.paren_depth == 0 && context_.statement_has("by") &&
                             !context_.statement_has("when") && last == ","))
            return agents();
        if (first == "agent") {
            if (size > 1) items_.keywords({"controllable", "uncontrollable"});  // after the name
            return;
        }
        if ((first == "agenda" || first == "belief" || first == "first") && size == 1) return agents();
        if (first == "communicate" && (size == 1 || last == "->")) return agents();
        if (first == "cost" && context_.blocks.empty()) {
            if (size == 1) return items_.keywords({"wait", "idle", "delay"});
            if (last == "(") return agents();
            return;
        }
        if (first == "sweep" && last == "of") return items_.symbols({"problem"});
        if (first == "about") return attributes_list();
        if (first == "vary") return vary();
        if (first == "effect" && size == 1) return effect_start();
        if (last == ":" || last == "|") {
            if (first == "object") return items_.symbols({"type"});
            return types();
        }
        if (first == "method" && last != "when" && last != "weight" && !context_.statement_has("when")) {
            // X5: `method NAME [weight N] [when EXPR]`.
            if (size == 2) return items_.keywords({"weight", "when"});
            return items_.keyword("when");
        }
        if ((context_.innermost() == "method" || context_.innermost() == "trigger" ||
             context_.innermost() == "agenda") && context_.paren_depth == 0)
            return;  // after a subtask's name: only `(` fits
        expression();
    }

    void vary() {
        const auto& s = context_.statement;
        const bool over_first = s.size() >= 2 && s[1].text == "first";
        if (s.size() == 1) {
            items_.keywords({"belief", "first"});
            return attributes_list();
        }
        if (s[1].text == "belief" && s.size() == 2) return agents();
        if (s[1].text == "belief" && s.size() == 3) return attributes_list();
        if (context_.statement_has(":")) {
            if (over_first) return agents();
            return constants();
        }
        if (context_.paren_depth > 0) return constants();
    }

    void effect_start() {
        items_.keywords({"if", "forall"});
        attributes_list();
    }

    void attributes_list() { items_.symbols({"attribute"}); }
    void agents() { items_.symbols({"agent"}); }
    void constants() { items_.symbols({"place", "object", "agent", "enum literal"}); }

    void types() {
        items_.keywords({"place", "agent", "bool", "int"});
        items_.symbols({"type", "enum"});
    }

    void expression() {
        constants();
        items_.symbols({"attribute", "extern function"});
        items_.symbols({"parameter"}, [&](std::uint32_t, const SymbolInfo& s) {
            return s.name_span.begin >= context_.declaration_start && s.name_span.begin < offset_;
        });
        // A declaration with a syntax error may be missing from the analysis; its parameters are
        // still in the text (`(NAME :`, `, NAME :`, `exists NAME :`).
        for (std::size_t i = 1; i + 1 < tokens_.size(); ++i) {
            const Token& name = tokens_[i];
            const std::string_view before = tokens_[i - 1].text;
            if (name.offset < context_.declaration_start || !is_word_start(name.text.front())) continue;
            if (tokens_[i + 1].text == ":" &&
                (before == "(" || before == "," || before == "exists" || before == "forall"))
                items_.parameter(name.text);
        }
        const std::string_view declaration = context_.blocks.empty() ? context_.first() : context_.blocks.front().first();
        if (declaration == "action" || declaration == "task" || declaration == "trigger") items_.keyword("self");
        items_.keywords({"true", "false", "not", "and", "or", "exists", "forall"});
    }

    // The tasks and actions the agent(s) of the enclosing method, trigger or agenda can do.
    void subtasks() {
        std::vector<std::string_view> owners;
        const auto& blocks = context_.blocks;
        const OpenBlock& block = blocks.back();
        if (block.first() == "agenda" && block.header.size() >= 2) {
            owners.push_back(block.header[1].text);
        } else if (block.first() == "trigger") {
            owners = agents_after_by(block.header);
        } else if (block.first() == "method" && blocks.size() >= 2 && blocks[blocks.size() - 2].first() == "task") {
            owners = agents_after_by(blocks[blocks.size() - 2].header);
        }
        items_.symbols({"task", "action"}, [&](std::uint32_t, const SymbolInfo& s) {
            if (owners.empty()) return true;  // unknown agent: offer everything
            const std::vector<std::string_view> performers = agents_of(s);
            return std::any_of(performers.begin(), performers.end(), [&](std::string_view agent) {
                return std::find(owners.begin(), owners.end(), agent) != owners.end();
            });
        });
    }

    // The agents an action or task declaration lists after `by`.
    std::vector<std::string_view> agents_of(const SymbolInfo& symbol) const {
        if (symbol.decl_span.end > text_.size() || symbol.decl_span.begin >= symbol.decl_span.end) return {};
        std::string_view declaration = text_.substr(symbol.decl_span.begin, symbol.decl_span.end - symbol.decl_span.begin);
        declaration = declaration.substr(0, declaration.find('{'));
        return agents_after_by(lex(declaration));
    }

    std::string_view text_;
    std::uint32_t offset_;
    std::vector<Token> tokens_;  // the text before the word under the cursor
    ItemList items_;
    CursorContext context_;
};

} // namespace

Json completion_items(std::string_view text, const Analysis& analysis, std::uint32_t offset) {
    offset = std::min<std::uint32_t>(offset, static_cast<std::uint32_t>(text.size()));
    return Completer(text, analysis, offset).run();
}

} // namespace hatp::lsp
