// One open `.hatp` document as the language server sees it, and the LSP answers computed from it.
//
// A `Document` holds the client's text, an index of its line starts and the latest
// `hatp::analyze` result of the whole text (analysis is fast enough that incremental re-checking
// is not worth its complexity; bench/lsp_recheck.cpp measures it). A change can leave the
// analysis stale for the server to redo once typing pauses (`Analyse::later`); the queries below
// read the analysis as it is, so the server analyses a stale document before asking them.
// Positions cross the protocol as 0-based lines and UTF-16 columns; inside, everything is a
// byte offset, as in `hatp::Span`. Out-of-range positions from the client are clamped, never
// trusted. Each query returns ready-to-send LSP JSON.
#pragma once

#include "lsp_jsonrpc.hpp"

#include <hatp/hatp.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace hatp::lsp {

class Document {
public:
    Document(std::string uri, std::string text);

    enum class Analyse : bool { now, later };
    // Replaces the text (a full-text change); re-analyses now, or marks the analysis stale.
    void set_text(std::string text, Analyse when = Analyse::now);
    // Applies one `TextDocumentContentChangeEvent`: with a `range` it edits that part, without
    // one it replaces everything. Returns false when the change is malformed (nothing changed).
    bool apply_change(const Json& change, Analyse when = Analyse::now);
    // The analysis is of an older text (a change with Analyse::later came since).
    bool stale() const { return stale_; }
    // Brings a stale analysis up to date (nothing when it is current).
    void analyse();

    const std::string& uri() const { return uri_; }
    const std::string& text() const { return text_; }
    const Analysis& analysis() const { return analysis_; }

    // Byte offset of an LSP position (clamped to the text).
    std::uint32_t offset_of(std::uint64_t line, std::uint64_t character) const;
    // The same for a JSON `Position`; nothing when it is not one.
    std::optional<std::uint32_t> offset_of(const Json& position) const;
    Json position_of(std::uint32_t offset) const;
    Json range_of(Span span) const;
    Json location_of(Span span) const;

    // `Diagnostic[]` for publishDiagnostics.
    Json diagnostics() const;
    Json diagnostic_item(const Diagnostic& d) const;  // one LSP Diagnostic
    // `DocumentSymbol[]`, declarations nested in the declaration that contains them.
    Json document_symbols() const;
    // `Hover` or null.
    Json hover(std::uint32_t offset) const;
    // `Location` or null.
    Json definition(std::uint32_t offset) const;
    // `Location[]`.
    Json references(std::uint32_t offset, bool include_declaration) const;
    // `CompletionList` (lsp_completion.hpp decides what fits the position).
    Json completion(std::uint32_t offset) const;
    // Quick fixes (LSP CodeAction[]): one per help note with a replacement, of every diagnostic
    // that `range` touches.
    Json code_actions(Span range) const;

    // The symbol named at `offset`: a use of it, or its declaring identifier.
    std::optional<std::uint32_t> symbol_at(std::uint32_t offset) const;
    std::optional<Span> name_span_at(std::uint32_t offset) const;

private:
    void reindex();

    std::string uri_;
    std::string text_;
    std::vector<std::uint32_t> line_starts_;
    Analysis analysis_;
    bool stale_ = false;
};

// The LSP `SymbolKind` and `CompletionItemKind` numbers for a hatp symbol kind
// (`SymbolInfo::kind`).
int lsp_symbol_kind(const std::string& hatp_kind);
int lsp_completion_kind(const std::string& hatp_kind);

// Markdown shown for a symbol on hover and in completion details.
std::string symbol_markdown(const SymbolInfo& symbol);

} // namespace hatp::lsp
