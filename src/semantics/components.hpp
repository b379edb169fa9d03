// Strongly connected components of a small directed graph (the checker's task-call graphs), for
// the whole-file lints: a cycle lies inside one component, and what a node reaches is the union
// over the components after its own, so both lints stay linear in the size of the graph.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

namespace hatp::sema {

struct Components {
    std::vector<std::int32_t> of;   // node -> its component
    std::int32_t count = 0;         // numbered so that every edge goes to a component of a number <= its own
    std::vector<char> cyclic;       // component -> it holds a cycle (two nodes, or a node calling itself)
};

// Tarjan's algorithm with an explicit stack (deep call chains do not recurse).
inline Components strongly_connected_components(const std::vector<std::vector<std::int32_t>>& successors) {
    const auto n = static_cast<std::int32_t>(successors.size());
    Components result;
    result.of.assign(static_cast<std::size_t>(n), -1);
    std::vector<std::int32_t> index(static_cast<std::size_t>(n), -1), low(static_cast<std::size_t>(n), 0);
    std::vector<char> on_stack(static_cast<std::size_t>(n), 0);
    std::vector<std::int32_t> stack;
    struct Frame {
        std::int32_t node;
        std::size_t next = 0;
    };
    std::vector<Frame> calls;
    std::int32_t counter = 0;
    for (std::int32_t start = 0; start < n; ++start) {
        if (index[static_cast<std::size_t>(start)] >= 0) continue;
        calls.push_back({start});
        index[static_cast<std::size_t>(start)] = low[static_cast<std::size_t>(start)] = counter++;
        stack.push_back(start);
        on_stack[static_cast<std::size_t>(start)] = 1;
        while (!calls.empty()) {
            Frame& frame = calls.back();
            const auto v = static_cast<std::size_t>(frame.node);
            if (frame.next < successors[v].size()) {
                const std::int32_t w = successors[v][frame.next++];
                const auto wi = static_cast<std::size_t>(w);
                if (index[wi] < 0) {
                    index[wi] = low[wi] = counter++;
                    stack.push_back(w);
                    on_stack[wi] = 1;
                    calls.push_back({w});
                } else if (on_stack[wi]) {
                    low[v] = std::min(low[v], index[wi]);
                }
                continue;
            }
            if (low[v] == index[v]) {
                const std::int32_t component = result.count++;
                std::size_t size = 0;
                for (;;) {
                    const std::int32_t w = stack.back();
                    stack.pop_back();
                    on_stack[static_cast<std::size_t>(w)] = 0;
                    result.of[static_cast<std::size_t>(w)] = component;
                    ++size;
                    if (w == frame.node) break;
                }
                bool self_loop = false;
                for (const std::int32_t w : successors[v]) self_loop = self_loop || w == frame.node;
                result.cyclic.push_back(size > 1 || self_loop ? 1 : 0);
            }
            const std::int32_t finished = frame.node;
            calls.pop_back();
            if (!calls.empty()) {
                const auto parent = static_cast<std::size_t>(calls.back().node);
                low[parent] = std::min(low[parent], low[static_cast<std::size_t>(finished)]);
            }
        }
    }
    return result;
}

}  // namespace hatp::sema
