// Which checker diagnostics follow from a syntax error (see consequences.hpp).
#include "semantics/consequences.hpp"

#include "common/diagnostic_codes.hpp"

#include <algorithm>

namespace hatp::sema {
namespace {

namespace code = diag::code;

bool has_word(const syntax::SkippedText& skipped, std::string_view word) {
    return std::find(skipped.words.begin(), skipped.words.end(), word) != skipped.words.end();
}

bool inside(Span inner, Span outer) {
    return inner.begin >= outer.begin && inner.end <= outer.end;
}

bool is_consequence(const Diagnostic& d, const syntax::Module& module, std::string_view text, bool incomplete) {
    const diag::CodeInfo* info = diag::find_code(d.code);
    if (info == nullptr || !info->can_follow_missing_declaration) return false;
    if (incomplete) return true;
    const auto& skipped = module.skipped;
    const auto any = [&](auto&& predicate) { return std::any_of(skipped.begin(), skipped.end(), predicate); };
    const diag::Code c = diag::Code::at(static_cast<std::size_t>(info - diag::registry));
    const std::string_view named = d.span.end <= text.size() && d.span.begin < d.span.end
                                       ? text.substr(d.span.begin, d.span.end - d.span.begin)
                                       : std::string_view();
    if (c == code::unused_declaration) return any([&](const syntax::SkippedText& s) { return has_word(s, named); });
    if (info->stage == diag::Stage::warnings) return !skipped.empty();
    if (c == code::not_one_controllable_agent || c == code::not_one_uncontrollable_agent)
        return any(
            [](const syntax::SkippedText& s) { return s.declaration && !s.words.empty() && s.words[0] == "agent"; });
    if (c == code::no_position_attribute)
        return any([](const syntax::SkippedText& s) {
            return s.declaration && !s.words.empty() && s.words[0] == "attribute";
        });
    if (c == code::domain_not_first)
        return any(
            [](const syntax::SkippedText& s) { return s.declaration && !s.words.empty() && s.words[0] == "domain"; });
    if (c == code::instances_without_value) {
        for (const auto& decl : module.decls) {
            if (!std::holds_alternative<syntax::ProblemDecl>(decl.body)) continue;
            if (any([&](const syntax::SkippedText& s) { return inside(s.span, decl.span); })) return true;
        }
        return false;
    }
    if (c == code::task_without_method || c == code::sweep_size) {
        // a broken method (or `vary`) was skipped inside the task (or the sweep) that has none;
        // a sweep with dimensions is too large whatever was skipped
        for (const auto& decl : module.decls) {
            if (!inside(d.span, decl.span)) continue;
            const auto* sweep = std::get_if<syntax::SweepDecl>(&decl.body);
            const bool empty = c == code::task_without_method ? std::holds_alternative<syntax::TaskDecl>(decl.body)
                                                              : sweep != nullptr && sweep->dimensions.empty();
            if (empty && any([&](const syntax::SkippedText& s) { return !s.declaration && inside(s.span, decl.span); }))
                return true;
        }
        return false;
    }
    // an unknown name of some kind: could a skipped declaration have declared it?
    return any([&](const syntax::SkippedText& s) { return s.declaration && has_word(s, named); });
}

} // namespace

void drop_consequences_of_skipped_text(const syntax::Module& module, std::string_view text,
                                       std::vector<Diagnostic>& diagnostics, std::size_t first) {
    // A syntax error at the very end, or a comment that ran to it: the rest is yet to be written.
    const bool incomplete = std::any_of(
        diagnostics.begin(), diagnostics.begin() + static_cast<std::ptrdiff_t>(first),
        [](const Diagnostic& d) { return d.at_end_of_input || d.code == diag::code::unterminated_comment.text(); });
    diagnostics.erase(std::remove_if(diagnostics.begin() + static_cast<std::ptrdiff_t>(first), diagnostics.end(),
                                     [&](const Diagnostic& d) { return is_consequence(d, module, text, incomplete); }),
                      diagnostics.end());
}

} // namespace hatp::sema
