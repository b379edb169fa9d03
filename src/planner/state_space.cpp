#include "planner/state_space.hpp"

#include <utility>
#include <vector>

namespace hatp::planner {

using ir::Value;

namespace {

InternerStorage take(SearchWorkspace* workspace, InternerStorage SearchWorkspace::*slot) {
    return workspace ? std::move(workspace->*slot) : InternerStorage{};
}

} // namespace

StateSpace::StateSpace(const ir::Domain& domain, SearchWorkspace* workspace)
    : domain_(domain),
      vectors_(take(workspace, &SearchWorkspace::chunks), take(workspace, &SearchWorkspace::vectors)),
      calls_(take(workspace, &SearchWorkspace::calls)),
      lists_(take(workspace, &SearchWorkspace::lists)),
      states_(take(workspace, &SearchWorkspace::states)),
      list_length_(SearchWorkspace::take(workspace, &SearchWorkspace::list_lengths)) {
    const std::int64_t sentinel[2] = {-1, -1};
    empty_list_ = ListId{lists_.intern(sentinel, 2)};
    list_length_.push_back(0);
}

void StateSpace::release_to(SearchWorkspace& workspace) {
    auto [chunks, vectors] = vectors_.release();
    SearchWorkspace::keep(workspace.chunks, std::move(chunks));
    SearchWorkspace::keep(workspace.vectors, std::move(vectors));
    SearchWorkspace::keep(workspace.calls, calls_.release());
    SearchWorkspace::keep(workspace.lists, lists_.release());
    SearchWorkspace::keep(workspace.states, states_.release());
    SearchWorkspace::keep(workspace.list_lengths, std::move(list_length_));
}

StateKey StateSpace::decode(StateId state) const {
    const auto seq = states_.get(state.value);
    StateKey key{};
    key.truth = static_cast<std::uint32_t>(seq[0]);
    key.belief = static_cast<std::uint32_t>(seq[1]);
    key.agenda[0] = ListId{static_cast<std::uint32_t>(seq[2])};
    key.agenda[1] = ListId{static_cast<std::uint32_t>(seq[3])};
    key.turn = static_cast<int>(seq[4]);
    key.inactive[0] = static_cast<int>(seq[5]);
    key.inactive[1] = static_cast<int>(seq[6]);
    key.armed = static_cast<std::uint32_t>(seq[7]);
    return key;
}

StateId StateSpace::intern_state(const StateKey& key) {
    const std::int64_t seq[8] = {key.truth, key.belief,      key.agenda[0].value, key.agenda[1].value,
                                 key.turn,  key.inactive[0], key.inactive[1],     key.armed};
    return StateId{states_.intern(seq, 8)};
}

CallId StateSpace::intern_call(bool is_action, std::int32_t target, const Value* args, std::size_t count) {
    std::int64_t buffer[17];
    std::vector<std::int64_t> many;
    std::int64_t* out = buffer;
    if (count + 1 > 17) {
        many.resize(count + 1);
        out = many.data();
    }
    out[0] = static_cast<std::int64_t>(target) * 2 + (is_action ? 1 : 0);
    for (std::size_t k = 0; k < count; ++k) out[k + 1] = args[k];
    return CallId{calls_.intern(out, count + 1)};
}

ListId StateSpace::cons(CallId call, ListId rest) {
    const std::int64_t cell[2] = {call.value, rest.value};
    const std::size_t before = lists_.size();
    const ListId id{lists_.intern(cell, 2)};
    if (lists_.size() != before) list_length_.push_back(list_length_[rest.value] + 1);
    return id;
}

std::string StateSpace::call_text(CallId call) const {
    const auto seq = calls_.get(call.value);
    const bool is_action = (seq[0] & 1) != 0;
    const auto target = static_cast<std::size_t>(seq[0] >> 1);
    const auto& params = is_action ? domain_.actions[target].params : domain_.tasks[target].params;
    std::string text = is_action ? domain_.actions[target].name : domain_.tasks[target].name;
    text += '(';
    for (std::size_t k = 1; k < seq.size(); ++k) {
        if (k > 1) text += ',';
        text += k - 1 < params.size() ? domain_.value_text(params[k - 1].type, seq[k]) : std::to_string(seq[k]);
    }
    text += ')';
    return text;
}

std::string StateSpace::step_text(int agent, CallId call) const {
    return (agent == ir::robot ? "R:" : "H:") + call_text(call);
}

void StateSpace::load_into(std::uint32_t id, std::vector<Value>& buffer, std::int64_t* held) {
    if (*held >= 0 && buffer.size() == vectors_.get(id).size() &&
        vectors_.differences(static_cast<std::uint32_t>(*held), id, buffer.size() / 8 + 16, loaded_changes_)) {
        const auto values = vectors_.get(id);
        for (const auto i : loaded_changes_) buffer[i] = values[i];
    } else {
        vectors_.load(id, buffer);
    }
    *held = id;
}

} // namespace hatp::planner
