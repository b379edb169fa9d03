// Rendering diagnostics for people, editors and tools.
//
// The library never prints: it hands `Diagnostic` values back, and this file turns them into text
// in one of three styles (hatp.hpp: `render_diagnostics`). `human` follows rustc and Elm — a
// header with the code, the location, the source line in a gutter and a caret under the span —
// because that is what a domain author reads first. `gnu` is the one-line
// `file:line:col: severity: message [CODE]` form that vim, Emacs and VS Code's `$gcc` problem
// matcher parse. `json` is for other programs. Lines are 1-based and columns count bytes
// everywhere (LineColumn in hatp.hpp); only the human style, which draws a caret, needs to know
// how wide characters are on screen, so it alone decodes UTF-8 and expands tabs.
#include "common/utf8.hpp"

#include <hatp/hatp.hpp>

#include <algorithm>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace hatp {
namespace {

const char* severity_name(Severity severity) {
    switch (severity) {
    case Severity::error: return "error";
    case Severity::warning: return "warning";
    case Severity::note: return "note";
    }
    return "error";
}

// "note" or "help", as the human and JSON styles write a note's kind.
const char* note_kind_name(NoteKind kind) { return kind == NoteKind::help ? "help" : "note"; }

// ANSI SGR sequences, empty when colour is off so that call sites stay unconditional.
struct Palette {
    std::string_view reset, bold, error, warning, note, gutter;
    static Palette make(bool colour) {
        if (!colour) return {};
        return {"\x1b[0m", "\x1b[1m", "\x1b[1;31m", "\x1b[1;33m", "\x1b[1;32m", "\x1b[1;34m"};
    }
    std::string_view of(Severity severity) const {
        switch (severity) {
        case Severity::error: return error;
        case Severity::warning: return warning;
        case Severity::note: return note;
        }
        return error;
    }
};

// A span clamped to the text, with end never before begin: diagnostics come from many stages and
// a renderer must not be the one to crash on an off-by-one.
Span clamp(Span span, std::string_view text) {
    const auto size = static_cast<std::uint32_t>(text.size());
    span.begin = std::min(span.begin, size);
    span.end = std::clamp(span.end, span.begin, size);
    return span;
}

struct SourceLine {
    std::uint32_t number = 1;
    std::uint32_t begin = 0;  // byte offset of the first character of the line
    std::string_view text;    // without the line break (and without a trailing '\r')
};

SourceLine line_at(std::string_view text, std::uint32_t offset) {
    SourceLine line;
    line.number = line_column(text, offset).line;
    std::uint32_t begin = offset;
    while (begin > 0 && text[begin - 1] != '\n') --begin;
    std::uint32_t end = offset;
    while (end < text.size() && text[end] != '\n') ++end;
    if (end > begin && text[end - 1] == '\r') --end;
    line.begin = begin;
    line.text = text.substr(begin, end - begin);
    return line;
}

// A sequence whose lead byte's announced length is all there (continuation bytes included).
bool well_formed(std::string_view sequence) {
    const auto lead = static_cast<unsigned char>(sequence[0]);
    if (lead < 0x80) return true;
    if (sequence.size() != utf8::sequence_length(lead) || sequence.size() == 1) return false;
    return std::all_of(sequence.begin() + 1, sequence.end(), utf8::is_continuation);
}

// Terminal cells taken by a code point: East Asian wide and fullwidth characters (and emoji)
// take two, so that the caret lands under them.
unsigned cell_width(char32_t cp) {
    const bool wide = (cp >= 0x1100 && cp <= 0x115F) || (cp >= 0x2E80 && cp <= 0xA4CF) ||
                      (cp >= 0xAC00 && cp <= 0xD7A3) || (cp >= 0xF900 && cp <= 0xFAFF) ||
                      (cp >= 0xFE30 && cp <= 0xFE4F) || (cp >= 0xFF00 && cp <= 0xFF60) ||
                      (cp >= 0xFFE0 && cp <= 0xFFE6) || (cp >= 0x1F300 && cp <= 0x1F64F) ||
                      (cp >= 0x1F900 && cp <= 0x1F9FF) || (cp >= 0x20000 && cp <= 0x3FFFD);
    return wide ? 2 : 1;
}

constexpr unsigned tab_width = 4;

// The source line as it is drawn (tabs expanded, control characters made visible), and for each
// byte offset of the line the screen column where that byte starts, so that a span's byte range
// becomes a caret's column range.
struct DrawnLine {
    std::string text;
    std::vector<unsigned> column_of_byte;  // size = line length + 1 (the end of the line)
};

DrawnLine draw(std::string_view line) {
    DrawnLine drawn;
    drawn.column_of_byte.reserve(line.size() + 1);
    unsigned column = 0;
    for (std::size_t i = 0; i < line.size();) {
        const auto lead = static_cast<unsigned char>(line[i]);
        std::size_t length = std::min<std::size_t>(utf8::sequence_length(lead), line.size() - i);
        for (std::size_t k = 0; k < length; ++k) drawn.column_of_byte.push_back(column);
        if (lead == '\t') {
            const unsigned spaces = tab_width - column % tab_width;
            drawn.text.append(spaces, ' ');
            column += spaces;
        } else if (lead < 0x20 || lead == 0x7F || !well_formed(line.substr(i, length))) {
            // U+FFFD: never send control bytes or broken UTF-8 from the source to a terminal.
            drawn.text += "\xEF\xBF\xBD";
            column += 1;
        } else {
            drawn.text.append(line.substr(i, length));
            column += length == 1 ? 1 : cell_width(utf8::decode(line.substr(i, length)));
        }
        i += length;
    }
    drawn.column_of_byte.push_back(column);
    return drawn;
}

// One snippet: the location arrow, the source line and a marker under the span. A span over
// several lines is underlined to the end of its first line.
void render_snippet(std::string& out, const Palette& p, std::string_view file_name, std::string_view text,
                    Span span, char marker, std::string_view marker_colour, std::size_t gutter_width) {
    span = clamp(span, text);
    const LineColumn at = line_column(text, span.begin);
    const SourceLine line = line_at(text, span.begin);
    const DrawnLine drawn = draw(line.text);
    const std::string blank(gutter_width, ' ');

    out += fmt::format("{}{}-->{} {}:{}:{}\n", blank, p.gutter, p.reset, file_name, at.line, at.column);
    out += fmt::format("{} {}|{}\n", blank, p.gutter, p.reset);
    out += fmt::format("{}{:>{}} |{} {}\n", p.gutter, line.number, gutter_width, p.reset, drawn.text);

    const std::uint32_t line_end = line.begin + static_cast<std::uint32_t>(line.text.size());
    const std::uint32_t first = std::min(span.begin, line_end) - line.begin;
    const std::uint32_t last = std::min(span.end, line_end) - line.begin;
    const unsigned start_column = drawn.column_of_byte[first];
    const unsigned end_column = drawn.column_of_byte[last];
    const unsigned width = std::max(1u, end_column - start_column);  // an empty span still gets a caret
    out += fmt::format("{} {}|{} {}{}{}{}\n", blank, p.gutter, p.reset, std::string(start_column, ' '),
                       marker_colour, std::string(width, marker), p.reset);
}

std::size_t gutter_width_for(const Diagnostic& d, std::string_view text) {
    std::uint32_t widest = line_column(text, clamp(d.span, text).begin).line;
    for (const Note& note : d.notes)
        if (note.span) widest = std::max(widest, line_column(text, clamp(*note.span, text).begin).line);
    return std::to_string(widest).size();
}

void render_human(std::string& out, const Diagnostic& d, std::string_view file_name, std::string_view text,
                  const Palette& p) {
    const std::string_view colour = p.of(d.severity);
    const std::string code = d.code.empty() ? "" : fmt::format("[{}]", d.code);
    out += fmt::format("{}{}{}{}: {}{}\n", colour, severity_name(d.severity), code, p.reset,
                       fmt::format("{}{}", p.bold, d.message), p.reset);

    const std::size_t gutter = gutter_width_for(d, text);
    render_snippet(out, p, file_name, text, d.span, '^', colour, gutter);

    // Notes without a place come right under the snippet, rustc's `= note:`; a note that points
    // somewhere gets its own snippet, underlined with '-' so it does not read as the error.
    const std::string blank(gutter, ' ');
    for (const Note& note : d.notes) {
        if (note.span) continue;
        out += fmt::format("{} {}={} {}{}{}: {}\n", blank, p.gutter, p.reset, p.bold, note_kind_name(note.kind), p.reset,
                           note.message);
    }
    for (const Note& note : d.notes) {
        if (!note.span) continue;
        out += fmt::format("{}{}{}: {}\n", p.note, note_kind_name(note.kind), p.reset, note.message);
        render_snippet(out, p, file_name, text, *note.span, '-', p.note, gutter);
    }
}

// gnu lines must stay one line each (help notes are written as notes there, as GCC writes its
// fix-it hints: Emacs and vim know the severities error, warning and note), whatever a message contains.
std::string one_line(std::string_view message) {
    std::string line(message);
    std::replace(line.begin(), line.end(), '\n', ' ');
    std::replace(line.begin(), line.end(), '\r', ' ');
    return line;
}

void render_gnu(std::string& out, const Diagnostic& d, std::string_view file_name, std::string_view text) {
    const LineColumn at = line_column(text, clamp(d.span, text).begin);
    out += fmt::format("{}:{}:{}: {}: {}", file_name, at.line, at.column, severity_name(d.severity), one_line(d.message));
    if (!d.code.empty()) out += fmt::format(" [{}]", d.code);
    out += '\n';
    for (const Note& note : d.notes) {
        const LineColumn note_at = note.span ? line_column(text, clamp(*note.span, text).begin) : at;
        out += fmt::format("{}:{}:{}: note: {}\n", file_name, note_at.line, note_at.column, one_line(note.message));
    }
}

// Position fields shared by a diagnostic and its notes: 1-based, the end just after the span.
void add_range(nlohmann::ordered_json& object, std::string_view text, Span span) {
    span = clamp(span, text);
    const LineColumn begin = line_column(text, span.begin);
    const LineColumn end = line_column(text, span.end);
    object["line"] = begin.line;
    object["column"] = begin.column;
    object["end_line"] = end.line;
    object["end_column"] = end.column;
}

void render_json(std::string& out, const Diagnostic& d, std::string_view file_name, std::string_view text) {
    nlohmann::ordered_json object;
    object["file"] = file_name;
    add_range(object, text, d.span);
    object["severity"] = severity_name(d.severity);
    object["code"] = d.code;
    object["message"] = d.message;
    auto notes = nlohmann::ordered_json::array();
    for (const Note& note : d.notes) {
        nlohmann::ordered_json entry;
        entry["message"] = note.message;
        entry["kind"] = note_kind_name(note.kind);
        if (note.span) add_range(entry, text, *note.span);
        if (note.replacement) {
            nlohmann::ordered_json replacement;
            add_range(replacement, text, note.replacement->span);
            replacement["text"] = note.replacement->text;
            entry["replacement"] = std::move(replacement);
        }
        notes.push_back(std::move(entry));
    }
    object["notes"] = std::move(notes);
    // Source text need not be valid UTF-8; invalid bytes become U+FFFD rather than an exception.
    out += object.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

} // namespace

std::string render_diagnostics(const std::vector<Diagnostic>& diagnostics, std::string_view file_name,
                               std::string_view text, DiagnosticStyle style, bool colour) {
    std::string out;
    const Palette palette = Palette::make(colour && style == DiagnosticStyle::human);
    for (std::size_t i = 0; i < diagnostics.size(); ++i) {
        switch (style) {
        case DiagnosticStyle::human:
            if (i > 0) out += '\n';
            render_human(out, diagnostics[i], file_name, text, palette);
            break;
        case DiagnosticStyle::gnu: render_gnu(out, diagnostics[i], file_name, text); break;
        case DiagnosticStyle::json:
            if (i > 0) out += ',';
            render_json(out, diagnostics[i], file_name, text);
            break;
        }
    }
    return out;
}

void sort_diagnostics(std::vector<Diagnostic>& diagnostics) {
    std::stable_sort(diagnostics.begin(), diagnostics.end(), [](const Diagnostic& a, const Diagnostic& b) {
        if (a.span.begin != b.span.begin) return a.span.begin < b.span.begin;
        return static_cast<int>(a.severity) < static_cast<int>(b.severity);
    });
}

} // namespace hatp
