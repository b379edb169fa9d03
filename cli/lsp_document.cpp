// Document state and the position-based LSP queries (lsp_document.hpp).
#include "lsp_document.hpp"

#include "lsp_completion.hpp"

#include "common/lexical.hpp"
#include "common/utf8.hpp"

#include <algorithm>
#include <string_view>
#include <utility>

namespace hatp::lsp {
namespace {

enum LspSeverity : int { lsp_error = 1, lsp_warning = 2, lsp_information = 3 };

int lsp_severity(Severity severity) {
    switch (severity) {
    case Severity::error: return lsp_error;
    case Severity::warning: return lsp_warning;
    case Severity::note: return lsp_information;
    }
    return lsp_error;
}

bool contains(Span outer, Span inner) { return outer.begin <= inner.begin && inner.end <= outer.end; }

// A cursor touches a name when it is inside it or just after its last character (where it sits
// after typing the name).
bool touches(Span span, std::uint32_t offset) { return span.begin <= offset && offset <= span.end; }

std::optional<std::uint64_t> unsigned_member(const Json& object, const char* key) {
    if (!object.is_object()) return std::nullopt;
    const auto it = object.find(key);
    if (it == object.end() || !it->is_number_integer() || it->get<std::int64_t>() < 0) return std::nullopt;
    return it->get<std::uint64_t>();
}

} // namespace

int lsp_symbol_kind(const std::string& kind) {
    // LSP SymbolKind numbers.
    if (kind == "domain") return 2;                               // Module
    if (kind == "place" || kind == "object") return 14;           // Constant
    if (kind == "type") return 5;                                 // Class
    if (kind == "enum") return 10;                                // Enum
    if (kind == "enum literal") return 22;                        // EnumMember
    if (kind == "agent") return 19;                               // Object
    if (kind == "attribute") return 7;                            // Property
    if (kind == "action" || kind == "extern function") return 12; // Function
    if (kind == "task") return 11;                                // Interface
    if (kind == "method") return 6;                               // Method
    if (kind == "trigger") return 24;                             // Event
    if (kind == "problem") return 23;                             // Struct
    if (kind == "sweep") return 18;                               // Array
    if (kind == "parameter") return 13;                           // Variable
    return 13;
}

int lsp_completion_kind(const std::string& kind) {
    // LSP CompletionItemKind numbers.
    if (kind == "domain") return 9;                               // Module
    if (kind == "place" || kind == "object") return 21;           // Constant
    if (kind == "type") return 7;                                 // Class
    if (kind == "enum") return 13;                                // Enum
    if (kind == "enum literal") return 20;                        // EnumMember
    if (kind == "agent") return 21;                               // Constant
    if (kind == "attribute") return 10;                           // Property
    if (kind == "action" || kind == "extern function") return 3;  // Function
    if (kind == "task") return 8;                                 // Interface
    if (kind == "method") return 2;                               // Method
    if (kind == "trigger") return 23;                             // Event
    if (kind == "problem") return 22;                             // Struct
    if (kind == "sweep") return 22;                               // Struct
    if (kind == "parameter") return 6;                            // Variable
    return 1;                                                     // Text
}

std::string symbol_markdown(const SymbolInfo& symbol) {
    // Most details already start with their kind (`attribute at(a: agent) : place …`); the
    // others (parameters) get it in front so the hover says what the name is.
    std::string signature = symbol.detail.empty() ? symbol.name : symbol.detail;
    if (signature.rfind(symbol.kind, 0) != 0) signature = "(" + symbol.kind + ") " + signature;
    std::string markdown = "```hatp\n" + signature + "\n```";
    if (!symbol.doc.empty()) markdown += "\n\n" + symbol.doc;
    return markdown;
}

Document::Document(std::string uri, std::string text) : uri_(std::move(uri)) { set_text(std::move(text)); }

void Document::set_text(std::string text, Analyse when) {
    text_ = std::move(text);
    reindex();
    stale_ = true;
    if (when == Analyse::now) analyse();
}

void Document::analyse() {
    if (!stale_) return;
    analysis_ = analyze(text_);
    stale_ = false;
}

void Document::reindex() {
    line_starts_.assign(1, 0);
    for (std::size_t i = 0; i < text_.size(); ++i)
        if (text_[i] == '\n') line_starts_.push_back(static_cast<std::uint32_t>(i + 1));
}

bool Document::apply_change(const Json& change, Analyse when) {
    if (!change.is_object()) return false;
    const auto new_text = change.find("text");
    if (new_text == change.end() || !new_text->is_string()) return false;
    const auto range = change.find("range");
    if (range == change.end() || range->is_null()) {
        set_text(new_text->get<std::string>(), when);
        return true;
    }
    if (!range->is_object() || !range->contains("start") || !range->contains("end")) return false;
    const std::optional<std::uint32_t> begin = offset_of((*range)["start"]);
    const std::optional<std::uint32_t> end = offset_of((*range)["end"]);
    if (!begin || !end || *end < *begin) return false;
    std::string edited = text_;
    edited.replace(*begin, *end - *begin, new_text->get<std::string>());
    set_text(std::move(edited), when);
    return true;
}

std::uint32_t Document::offset_of(std::uint64_t line, std::uint64_t character) const {
    if (line >= line_starts_.size()) return static_cast<std::uint32_t>(text_.size());
    std::size_t i = line_starts_[line];
    // Walk the line in UTF-16 code units, stopping at its end whatever the client asked.
    for (std::uint64_t units = 0; i < text_.size() && text_[i] != '\n' && units < character;) {
        const std::uint32_t length = utf8::sequence_length(static_cast<unsigned char>(text_[i]));
        units += utf8::utf16_units(length);
        i = std::min<std::size_t>(i + length, text_.size());
    }
    return static_cast<std::uint32_t>(i);
}

std::optional<std::uint32_t> Document::offset_of(const Json& position) const {
    const auto line = unsigned_member(position, "line");
    const auto character = unsigned_member(position, "character");
    if (!line || !character) return std::nullopt;
    return offset_of(*line, *character);
}

Json Document::position_of(std::uint32_t offset) const {
    offset = std::min<std::uint32_t>(offset, static_cast<std::uint32_t>(text_.size()));
    const auto after = std::upper_bound(line_starts_.begin(), line_starts_.end(), offset);
    const auto line = static_cast<std::uint32_t>(after - line_starts_.begin() - 1);
    return Json{{"line", line}, {"character", utf16_column(text_, offset)}};
}

Json Document::range_of(Span span) const {
    return Json{{"start", position_of(span.begin)}, {"end", position_of(std::max(span.begin, span.end))}};
}

Json Document::location_of(Span span) const { return Json{{"uri", uri_}, {"range", range_of(span)}}; }

Json Document::diagnostic_item(const Diagnostic& d) const {
    std::string message = d.message;
    Json related = Json::array();
    for (const Note& note : d.notes) {
        if (note.span) {
            related.push_back({{"location", location_of(*note.span)}, {"message", note.message}});
        } else {
            // a note with no place to point at
            message += (note.kind == NoteKind::help ? "\nhelp: " : "\nnote: ") + note.message;
        }
    }
    Json item = {{"range", range_of(d.span)},
                 {"severity", lsp_severity(d.severity)},
                 {"code", d.code},
                 {"source", "hatp"},
                 {"message", message}};
    if (!related.empty()) item["relatedInformation"] = std::move(related);
    return item;
}

Json Document::diagnostics() const {
    Json list = Json::array();
    for (const Diagnostic& d : analysis_.diagnostics) list.push_back(diagnostic_item(d));
    return list;
}

Json Document::code_actions(Span range) const {
    // A span the range touches (an empty range is the cursor: inside the span or at an edge).
    const auto touches = [&](Span span) { return span.begin <= range.end && std::max(span.begin, span.end) >= range.begin; };
    Json actions = Json::array();
    for (const Diagnostic& d : analysis_.diagnostics) {
        for (const Note& note : d.notes) {
            if (note.kind != NoteKind::help || !note.replacement) continue;
            if (!touches(d.span) && !touches(note.replacement->span)) continue;
            Json edit = {{"range", range_of(note.replacement->span)}, {"newText", note.replacement->text}};
            actions.push_back({{"title", note.message},
                               {"kind", "quickfix"},
                               {"diagnostics", Json::array({diagnostic_item(d)})},
                               {"isPreferred", true},
                               {"edit", {{"changes", {{uri_, Json::array({std::move(edit)})}}}}}});
        }
    }
    return actions;
}

Json Document::document_symbols() const {
    // Parameters and quantified variables are not worth an outline entry.
    const auto& symbols = analysis_.symbols;
    std::vector<std::uint32_t> order;
    for (std::uint32_t i = 0; i < symbols.size(); ++i)
        if (symbols[i].kind != "parameter") order.push_back(i);
    // Outer declarations first, so a stack of open declarations yields the nesting.
    std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
        const Span x = symbols[a].decl_span, y = symbols[b].decl_span;
        return x.begin != y.begin ? x.begin < y.begin : x.end > y.end;
    });

    struct Node {
        std::uint32_t symbol;
        std::vector<std::size_t> children;
    };
    std::vector<Node> nodes;
    std::vector<std::size_t> roots, open;
    for (std::uint32_t index : order) {
        const Span span = symbols[index].decl_span;
        // Strict containment: `place kitchen, room;` gives both names the same declaration span,
        // and they are siblings, not parent and child.
        while (!open.empty()) {
            const Span outer = symbols[nodes[open.back()].symbol].decl_span;
            if (contains(outer, span) && (outer.begin != span.begin || outer.end != span.end)) break;
            open.pop_back();
        }
        nodes.push_back({index, {}});
        (open.empty() ? roots : nodes[open.back()].children).push_back(nodes.size() - 1);
        open.push_back(nodes.size() - 1);
    }

    // Built bottom-up (children come after their parent in `nodes`), so no recursion is needed.
    std::vector<Json> built(nodes.size());
    for (std::size_t n = nodes.size(); n-- > 0;) {
        const SymbolInfo& s = symbols[nodes[n].symbol];
        Span full = s.decl_span;
        full.begin = std::min(full.begin, s.name_span.begin);
        full.end = std::max(full.end, s.name_span.end);
        Json item = {{"name", s.name.empty() ? std::string("(unnamed)") : s.name},
                     {"detail", s.detail},
                     {"kind", lsp_symbol_kind(s.kind)},
                     {"range", range_of(full)},
                     {"selectionRange", range_of(s.name_span)}};
        if (!nodes[n].children.empty()) {
            Json children = Json::array();
            for (std::size_t child : nodes[n].children) children.push_back(std::move(built[child]));
            item["children"] = std::move(children);
        }
        built[n] = std::move(item);
    }
    Json list = Json::array();
    for (std::size_t root : roots) list.push_back(std::move(built[root]));
    return list;
}

std::optional<std::uint32_t> Document::symbol_at(std::uint32_t offset) const {
    for (const SymbolReference& reference : analysis_.references)
        if (touches(reference.span, offset) && reference.symbol < analysis_.symbols.size()) return reference.symbol;
    for (std::uint32_t i = 0; i < analysis_.symbols.size(); ++i)
        if (touches(analysis_.symbols[i].name_span, offset)) return i;
    return std::nullopt;
}

std::optional<Span> Document::name_span_at(std::uint32_t offset) const {
    for (const SymbolReference& reference : analysis_.references)
        if (touches(reference.span, offset) && reference.symbol < analysis_.symbols.size()) return reference.span;
    for (const SymbolInfo& symbol : analysis_.symbols)
        if (touches(symbol.name_span, offset)) return symbol.name_span;
    return std::nullopt;
}

namespace {

// What the modelling clauses mean, for a hover over their word (extensions X3–X6).
const char* clause_markdown(std::string_view word) {
    if (word == "goal")
        return "```hatp\ngoal EXPR;\n```\n\nIn a problem: a `bool` over the ground truth. A branch succeeds when "
               "both agendas are done *and* the goal holds; otherwise it fails with `GOAL`.";
    if (word == "refutable")
        return "```hatp\nobservable at EXPR refutable\n```\n\nA human who stands where its belief puts this "
               "instance, and does not find it there, learns its true value.";
    if (word == "weight")
        return "```hatp\nmethod NAME weight N\n```\n\nHow much likelier the human is to choose this method than one "
               "of weight 1 (the default): a human choice is worth the weighted mean of its alternatives.";
    if (word == "cost")
        return "```hatp\ncost EXPR;\n```\n\nIn an action: an `int` expression evaluated in the actor's own state "
               "before the action (default 1); a negative value ends the branch with `ERROR`.";
    return nullptr;
}

} // namespace

Json Document::hover(std::uint32_t offset) const {
    const auto symbol = symbol_at(offset);
    if (!symbol) {
        // A modelling clause's word (not a declared name: it can be one elsewhere).
        std::uint32_t begin = std::min<std::uint32_t>(offset, static_cast<std::uint32_t>(text_.size()));
        std::uint32_t end = begin;
        while (begin > 0 && lexical::is_word_char(text_[begin - 1])) --begin;
        while (end < text_.size() && lexical::is_word_char(text_[end])) ++end;
        const char* markdown = clause_markdown(std::string_view(text_).substr(begin, end - begin));
        if (!markdown) return nullptr;
        return Json{{"contents", {{"kind", "markdown"}, {"value", markdown}}}, {"range", range_of(Span{begin, end})}};
    }
    return Json{{"contents", {{"kind", "markdown"}, {"value", symbol_markdown(analysis_.symbols[*symbol])}}},
                {"range", range_of(*name_span_at(offset))}};
}

Json Document::definition(std::uint32_t offset) const {
    const auto symbol = symbol_at(offset);
    if (!symbol) return nullptr;
    return location_of(analysis_.symbols[*symbol].name_span);
}

Json Document::references(std::uint32_t offset, bool include_declaration) const {
    Json list = Json::array();
    const auto symbol = symbol_at(offset);
    if (!symbol) return list;
    if (include_declaration) list.push_back(location_of(analysis_.symbols[*symbol].name_span));
    for (const SymbolReference& reference : analysis_.references)
        if (reference.symbol == *symbol) list.push_back(location_of(reference.span));
    return list;
}

Json Document::completion(std::uint32_t offset) const {
    return Json{{"isIncomplete", false}, {"items", completion_items(text_, analysis_, offset)}};
}

} // namespace hatp::lsp
