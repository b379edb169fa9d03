// The `plans` texts of a result chain (PolicyBuilder::plan_texts), written from the search's own
// records: what `Policy::plans` (render_text.cpp) gives for the policy `build_policy` would make
// of the same chain, without making it. A sweep's TSV and JSON rows need only these texts of a
// policy, and building the policy (every step's names, argument texts and divergences as
// strings) cost more than the search that found it.
#include "planner/policy_builder.hpp"

#include <hatp/hatp.hpp>

#include <string>
#include <vector>

namespace hatp::planner {

void append_step_text(const SearchContext& context, const StepRec& rec, std::string& out) {
    // As Step::text() of make_step(context, rec).
    const ir::Domain& domain = context.domain;
    out += rec.agent == ir::robot ? "R:" : "H:";
    switch (rec.kind) {
    case StepKind::wait: out += "WAIT"; return;
    case StepKind::idle: out += "IDLE"; return;
    case StepKind::delay: out += "DELAY"; return;
    case StepKind::communicate:
        out += "COM(";
        for (auto p = rec.payload_begin; p < rec.payload_end; ++p) {
            if (p != rec.payload_begin) out += ',';
            const auto& [instance, value] = context.payloads[p];
            out += domain.instances[static_cast<std::size_t>(instance)].text;
            out += '=';
            out += domain.value_text(instance, value);
        }
        out += ')';
        return;
    case StepKind::action: break;
    }
    const auto seq = context.space.call(rec.call);
    const auto& action = domain.actions[static_cast<std::size_t>(seq[0] >> 1)];
    out += action.name;
    out += '(';
    for (std::size_t k = 1; k < seq.size(); ++k) {
        if (k > 1) out += ',';
        out += k - 1 < action.params.size() ? domain.value_text(action.params[k - 1].type, seq[k]) : std::to_string(seq[k]);
    }
    out += ')';
}

bool PolicyBuilder::plan_texts(std::uint32_t root_link, std::vector<std::string>& out) const {
    // The walk of render_text.cpp's `each_plan` over the nodes build_policy makes: a node per
    // chain head, its steps up to the chain's first other link, its children the heads of the
    // choice there (a failure ends the branch with FAIL:kind). Shared heads are walked again
    // wherever they occur, as `plans` lists every branch.
    struct Item {
        std::uint32_t head;
        std::size_t prefix;  // the branch's text before this node
    };
    std::vector<Item> stack{{root_link, 0}};
    std::string current;
    std::size_t emitted = 0;
    while (!stack.empty()) {
        const Item item = stack.back();
        stack.pop_back();
        if (emitted >= Policy::max_plans) return true;
        current.resize(item.prefix);
        std::uint32_t l = item.head;
        for (; links_[l].kind == Link::Kind::step; l = links_[l].next) {
            if (!current.empty()) current += ' ';
            append_step_text(ctx_, steps_[links_[l].ref], current);
        }
        const Link& terminal = links_[l];
        const ChoiceRec* choice = terminal.kind == Link::Kind::choice ? &choices_[terminal.ref] : nullptr;
        if (!choice || choice->kind == ChoiceKind::none || choice->heads.empty()) {
            if (terminal.kind == Link::Kind::failure) {
                if (!current.empty()) current += ' ';
                current += "FAIL:";
                current += to_string(ctx_.failures[terminal.ref].kind);
            }
            out.push_back(current);
            ++emitted;
            continue;
        }
        // At a solved robot choice only the selected child's branches; every child elsewhere.
        if (choice->kind == ChoiceKind::robot && choice->selected >= 0) {
            stack.push_back(Item{choice->heads[static_cast<std::size_t>(choice->selected)], current.size()});
            continue;
        }
        for (std::size_t k = choice->heads.size(); k-- > 0;) stack.push_back(Item{choice->heads[k], current.size()});
    }
    return false;
}

} // namespace hatp::planner
