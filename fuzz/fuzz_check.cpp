// Fuzzes the front end: any bytes through load_string (parse, check, compile) and analyze (the
// editor path, with its symbol tables). Neither may crash, hang or leak; both must agree on
// whether the text has errors.
#include "token_mutator.hpp"

#include <hatp/hatp.hpp>

#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    const hatp::LoadResult loaded = hatp::load_string(text);
    const hatp::Analysis analysis = hatp::analyze(text);
    bool analysis_has_errors = false;
    for (const hatp::Diagnostic& d : analysis.diagnostics)
        if (d.severity == hatp::Severity::error) analysis_has_errors = true;
    if (analysis_has_errors != loaded.has_errors()) std::abort();  // the two paths disagree
    // Rendering is part of what every user sees.
    (void)hatp::render_diagnostics(loaded.diagnostics, "fuzz.hatp", text, hatp::DiagnosticStyle::human);
    (void)hatp::render_diagnostics(loaded.diagnostics, "fuzz.hatp", text, hatp::DiagnosticStyle::json);
    return 0;
}

extern "C" std::size_t LLVMFuzzerCustomMutator(std::uint8_t* data, std::size_t size, std::size_t max_size,
                                               unsigned seed) {
    return hatp::fuzz::mutate_tokens(data, size, max_size, seed);
}
