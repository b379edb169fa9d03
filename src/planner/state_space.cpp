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

// A state is interned as three words: (truth, belief), (robot's agenda, human's agenda) and
// (armed, turn, inactivity counts), which hash and compare in three steps.
void StateSpace::clear() {
    constexpr std::size_t table = SearchWorkspace::max_kept_table, bytes = SearchWorkspace::max_kept_bytes;
    vectors_.clear(table, bytes);
    calls_.clear(table, bytes);
    lists_.clear(table, bytes);
    states_.clear(table, bytes);
    if (list_length_.capacity() * sizeof(std::uint32_t) > bytes) std::vector<std::uint32_t>().swap(list_length_);
    list_length_.clear();
    const std::int64_t sentinel[2] = {-1, -1};
    empty_list_ = ListId{lists_.intern(sentinel, 2)};
    list_length_.push_back(0);
}

StateKey StateSpace::decode(StateId state) const {
    const auto seq = states_.get(state.value);
    const auto word = [&](std::size_t k) { return static_cast<std::uint64_t>(seq[k]); };
    StateKey key{};
    key.truth = static_cast<std::uint32_t>(word(0));
    key.belief = static_cast<std::uint32_t>(word(0) >> 32);
    key.agenda[0] = ListId{static_cast<std::uint32_t>(word(1))};
    key.agenda[1] = ListId{static_cast<std::uint32_t>(word(1) >> 32)};
    key.armed = static_cast<std::uint32_t>(word(2));
    key.turn = static_cast<int>((word(2) >> 32) & 0xff);
    key.inactive[0] = static_cast<int>((word(2) >> 40) & 0xff);
    key.inactive[1] = static_cast<int>((word(2) >> 48) & 0xff);
    return key;
}

StateId StateSpace::intern_state(const StateKey& key) {
    const auto small = [](int value) { return static_cast<std::uint64_t>(static_cast<std::uint8_t>(value)); };
    const std::uint64_t words[3] = {
        key.truth | static_cast<std::uint64_t>(key.belief) << 32,
        key.agenda[0].value | static_cast<std::uint64_t>(key.agenda[1].value) << 32,
        key.armed | small(key.turn) << 32 | small(key.inactive[0]) << 40 | small(key.inactive[1]) << 48};
    const std::int64_t seq[3] = {static_cast<std::int64_t>(words[0]), static_cast<std::int64_t>(words[1]),
                                 static_cast<std::int64_t>(words[2])};
    return StateId{states_.intern(seq, 3)};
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
    if (*held == static_cast<std::int64_t>(id)) return;
    if (*held >= 0) vectors_.load_changed(static_cast<std::uint32_t>(*held), id, buffer);
    else vectors_.load(id, buffer);
    *held = id;
}

} // namespace hatp::planner
