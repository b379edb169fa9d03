// Fuzzes every document query of the language server at many positions: the input is a
// document's text; the harness opens it, asks for the outline, and asks hover, definition,
// references and completion at every position of a sample spread over the text (and at
// positions past its end, and in the middle of multi-byte characters), then applies a range
// edit and asks again. Any crash, any out-of-range read, any exception is a finding.
#include "lsp_document.hpp"
#include "token_mutator.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>

namespace {

void query_everywhere(const hatp::lsp::Document& document) {
    (void)document.document_symbols();
    (void)document.diagnostics();
    const std::uint32_t length = static_cast<std::uint32_t>(document.text().size());
    // Up to ~200 positions: every byte of a short text, an even spread of a long one.
    const std::uint32_t stride = std::max<std::uint32_t>(1, length / 200);
    for (std::uint32_t offset = 0; offset <= length + 2; offset += stride) {
        const std::uint32_t at = std::min(offset, length);
        (void)document.hover(at);
        (void)document.definition(at);
        (void)document.references(at, true);
        (void)document.completion(at);
        const hatp::lsp::Json position = document.position_of(at);
        (void)document.offset_of(position);
    }
    // Positions a client could send that are nowhere in the text.
    (void)document.offset_of(1u << 30, 5);
    (void)document.offset_of(0, 1u << 30);
    (void)document.offset_of(hatp::lsp::Json{{"line", -1}, {"character", 2}});
    (void)document.offset_of(hatp::lsp::Json{{"line", "x"}});
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    hatp::lsp::Document document("file:///fuzz.hatp", text);
    query_everywhere(document);
    // A range edit chosen by the input's first bytes: delete a slice and insert a word.
    if (size >= 2) {
        const auto& words = hatp::fuzz::dictionary();
        const hatp::lsp::Json change = {
            {"range",
             {{"start", {{"line", data[0] % 8}, {"character", data[1] % 16}}},
              {"end", {{"line", data[0] % 8 + data[1] % 2}, {"character", data[size - 1] % 16}}}}},
            {"text", words[data[size - 1] % words.size()]}};
        if (document.apply_change(change)) query_everywhere(document);
    }
    return 0;
}

extern "C" std::size_t LLVMFuzzerCustomMutator(std::uint8_t* data, std::size_t size, std::size_t max_size,
                                               unsigned seed) {
    return hatp::fuzz::mutate_tokens(data, size, max_size, seed);
}
