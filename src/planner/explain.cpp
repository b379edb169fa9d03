// What the planner says about its alternatives and failures beyond the search itself: the
// methods that produced an alternative (PolicyNode::methods, as method trails interned during
// refinement), and why a branch ends in IDL (what each agent waits for) or UNRESOLVED (what keeps
// the robot from telling). Members of Search (search.hpp); only the trail bookkeeping runs on the
// search's path, the explanations only where a branch fails.
#include "planner/search.hpp"

#include <string>
#include <vector>

namespace hatp::planner {

using ir::Value;

std::uint32_t Search::extend_trail(std::uint32_t trail, std::int32_t task, std::size_t method) {
    const auto existing = method_trails_.get(trail);
    trail_scratch_.assign(existing.begin(), existing.end());
    trail_scratch_.push_back(task);
    trail_scratch_.push_back(static_cast<std::int64_t>(method));
    return method_trails_.intern(trail_scratch_.data(), trail_scratch_.size());
}

std::vector<std::string> Search::trail_names(std::uint32_t trail) const {
    std::vector<std::string> names;
    const auto pairs = method_trails_.get(trail);
    for (std::size_t k = 0; k + 1 < pairs.size(); k += 2) {
        const auto& task = domain_.tasks[static_cast<std::size_t>(pairs[k])];
        names.push_back(task.name + "." + task.methods[static_cast<std::size_t>(pairs[k + 1])].name);
    }
    return names;
}

// Only called when a branch ends in IDL, so it may refine again (into its own buffer).
std::string Search::inactivity_reason(int agent, const Key& key, const std::vector<Value>& truth,
                                      const std::vector<Value>& belief) {
    const std::vector<Value>& view = agent == ir::robot ? truth : belief;
    const char* whose = agent == ir::robot ? "the true state" : "its belief";
    std::vector<Alt> alts;
    try {
        refine(agent, view, key.agenda[agent], false, alts);
    } catch (const RuntimeError& e) {
        return "cannot refine its agenda (" + e.message + ")";
    }
    std::string reasons;
    std::size_t shown = 0;
    for (const Alt& alt : alts) {
        std::string reason;
        switch (alt.kind) {
        case AltKind::empty:
        case AltKind::both_empty: reason = "has nothing left to do"; break;
        case AltKind::error: reason = "meets an error (" + messages_[static_cast<std::size_t>(alt.error)] + ")"; break;
        case AltKind::no_method: {
            const std::uint32_t call = head(alt.list);
            const std::int32_t target = load_call(call).second;
            const auto& task = domain_.tasks[static_cast<std::size_t>(target)];
            std::string guards;
            for (const auto& method : task.methods) guards += (guards.empty() ? "`" : ", `") + method.name + "`";
            reason = "waits for task `" + call_text(call) + "`, which has no applicable method" +
                     (guards.empty() ? std::string() : " in " + std::string(whose) + " (guards of " + guards + " false)");
            break;
        }
        case AltKind::action: {
            const std::uint32_t call = head(alt.list);
            reason = "waits for `" + call_text(call) + "`, whose precondition is false in " + whose;
            break;
        }
        }
        if (reasons.find(reason) != std::string::npos) continue;
        if (++shown > 3) {
            reasons += ", …";
            break;
        }
        reasons += (reasons.empty() ? "" : ", or ") + reason;
    }
    return reasons.empty() ? "has no alternative" : reasons;
}

std::string Search::unresolved_reason(const std::vector<Value>& truth, const std::vector<Value>& belief) const {
    if (!domain_.channel.exists) return "the domain has no `communicate` declaration";
    std::string excluded, included;
    for (std::size_t i = 0; i < truth.size() && i < belief.size(); ++i) {
        if (truth[i] == belief[i]) continue;
        const bool communicable = i < domain_.channel.about_instance.size() && domain_.channel.about_instance[i];
        std::string& list = communicable ? included : excluded;
        list += (list.empty() ? "`" : ", `") + domain_.instances[i].text + "`";
    }
    if (!excluded.empty())
        return "the `communicate` declaration's `about` list excludes " + excluded +
               (included.empty() ? std::string() : " (communicating " + included + " is not enough)");
    if (!included.empty()) return "communicating " + included + " does not remove the difference";
    return "the human's belief does not diverge in any attribute the robot may tell";
}

} // namespace hatp::planner
