// What the search precomputes from a domain's IR once, so that a step costs what it changes.
//
// - Situation assessment (planning.md §5): the observable instances grouped by where they are
//   observed, when that is a fixed place (`observable at kitchen`) or an agent (`at robot`), so
//   that assessing a belief copies the instances at the human's place instead of evaluating every
//   instance's location; only locations that are real expressions are evaluated.
// - Method selection: a task's methods whose guard starts with `p == c` (a parameter compared
//   with a constant), indexed by c, so that refining `prepare(box7)` tries the methods for box7
//   and those without such a test, in declaration order, and not the other N.
// - The observation rules' tables (which instances situation assessment may update, which are
//   refutable or hidden, which constants are agents) and each agent's triggers in order.
// - Readable instances: the instances any task or action of the domain can read (guards, `done`,
//   subtask arguments, preconditions, effects, cost expressions). A minimal communication never contains another
//   one (aligning it changes nothing the comparison reads, so a set without it is smaller), so the
//   communication search leaves the others out and finds exactly the same set.
// - The domain's expressions and effects compiled for the evaluator (planner/program.hpp).
#pragma once

#include "planner/program.hpp"
#include "semantics/ir.hpp"

#include <cstdint>
#include <unordered_map>
#include <vector>

namespace hatp::planner {

class DomainIndex {
public:
    explicit DomainIndex(const ir::Domain& domain);

    // ---- situation assessment
    // Observable instances observed at the place with this ConstId (empty when none).
    const std::vector<ir::InstanceId>& observed_at(ir::Value place) const {
        static const std::vector<ir::InstanceId> none;
        return place >= 0 && static_cast<std::size_t>(place) < at_place_.size() ? at_place_[static_cast<std::size_t>(place)]
                                                                                 : none;
    }
    // ... observed where agent `role` is (`observable at robot`).
    const std::vector<ir::InstanceId>& observed_with(int role) const { return with_agent_[static_cast<std::size_t>(role)]; }
    // ... whose location must be evaluated (an expression, or the position attribute's own value).
    const std::vector<ir::InstanceId>& observed_elsewhere() const { return elsewhere_; }
    // Where an instance of the first two kinds is observed: a place (>= 0), an agent
    // (`agent_location(role)`), or `no_fixed_location` (not observable, or observed elsewhere).
    static constexpr ir::Value no_fixed_location = -1;
    static constexpr ir::Value agent_location(int role) { return -2 - role; }
    ir::Value fixed_location(ir::InstanceId instance) const { return fixed_location_[static_cast<std::size_t>(instance)]; }

    // The instances situation assessment may update (observable with a location, or the position
    // attribute), in order; per entry of that list, whether it is X4 refutable.
    const std::vector<ir::InstanceId>& observable() const { return observable_; }
    const std::vector<std::uint8_t>& refutable() const { return refutable_; }
    bool any_refutable() const { return any_refutable_; }
    // X1: not learned by watching.
    bool hidden(ir::InstanceId instance) const { return hidden_[static_cast<std::size_t>(instance)] != 0; }
    // The agent role a constant names (ir::robot, ir::human), or -1.
    int role_of(ir::Value constant) const {
        return constant >= 0 && constant < static_cast<ir::Value>(role_of_constant_.size())
                   ? role_of_constant_[static_cast<std::size_t>(constant)]
                   : -1;
    }

    // ---- triggers (X2): each agent's, in declaration order
    const std::vector<std::int32_t>& triggers_of(int agent) const { return triggers_of_[static_cast<std::size_t>(agent)]; }

    // ---- method selection
    // The methods of `task` worth trying for the call with these arguments, in declaration
    // order, into `out`; false when the task has no index (try them all).
    bool candidate_methods(std::int32_t task, const ir::Value* args, std::size_t count,
                           std::vector<std::uint32_t>& out) const;

    // Whether every argument of method `method`'s body reads no state (only constants, the task's
    // parameters, `self` and quantified variables): the calls it pushes then depend on the task's
    // call alone (Refiner caches them).
    bool body_reads_no_state(std::int32_t task, std::uint32_t method) const {
        return pure_bodies_[static_cast<std::size_t>(task)][method] != 0;
    }

    // ---- communication
    bool readable(ir::InstanceId instance) const { return readable_[static_cast<std::size_t>(instance)] != 0; }

    // ---- evaluation
    const Program& program() const { return program_; }

private:
    Program program_;
    std::vector<std::vector<ir::InstanceId>> at_place_;
    std::vector<std::vector<ir::InstanceId>> with_agent_;
    std::vector<ir::InstanceId> elsewhere_;
    std::vector<ir::Value> fixed_location_;
    std::vector<ir::InstanceId> observable_;
    std::vector<std::uint8_t> refutable_;
    bool any_refutable_ = false;
    std::vector<std::uint8_t> hidden_;       // per instance
    std::vector<int> role_of_constant_;      // ConstId -> ir::robot, ir::human or -1
    std::vector<std::int32_t> triggers_of_[2];
    std::vector<std::vector<std::uint8_t>> pure_bodies_;  // per task, per method

    struct MethodSelection {
        std::int32_t param = -1;  // -1: no index
        std::vector<std::uint32_t> always;  // methods without a test on `param`
        std::unordered_map<ir::Value, std::vector<std::uint32_t>> by_value;
    };
    std::vector<MethodSelection> selection_;  // per task

    std::vector<std::uint8_t> readable_;  // per instance
};

} // namespace hatp::planner
