// How the reference implementation spells what the example domains call otherwise, shared by the
// oracle tests (2022 and 2023): its attribute, action and dimension names, its Python booleans,
// and its plan cells (`R:COM(salt_added=True) H:move(kitchen) / ...`) in our spelling.
#pragma once

#include "sweep_support.hpp"

#include <hatp/hatp.hpp>

#include <algorithm>
#include <map>
#include <string>
#include <vector>

namespace sweep_test {

// How the reference spells what the examples call otherwise.
struct Vocabulary {
    std::map<std::string, std::string> names;       // attributes and actions
    std::map<std::string, std::string> dimensions;  // reference column -> our sweep header
};

inline Vocabulary cooking_vocabulary() {
    Vocabulary v;
    v.names = {{"at_robot", "at(robot)"},     {"at_human", "at(human)"}, {"at_pasta", "pasta_at"},
               {"salt_added", "salt_in_pot"}, {"pot_fire", "stove"},     {"turn_on_pot_fire", "turn_on_stove"}};
    v.dimensions = {{"at_robot", "at(robot)"},
                    {"at_human", "at(human)"},
                    {"at_pasta", "pasta_at"},
                    {"salt_added", "salt_in_pot"},
                    {"pot_fire", "stove"},
                    {"h_at_pasta", "belief human pasta_at"},
                    {"h_salt_added", "belief human salt_in_pot"},
                    {"h_pot_fire", "belief human stove"},
                    {"starting_agent", "first"}};
    return v;
}

// `inert_dimensions`: the box sweep of 9 dimensions, the two that never reached the reference's
// planner included (the 2023 oracle numbers its 512 problems so).
inline Vocabulary box_vocabulary(bool inert_dimensions = false) {
    Vocabulary v;
    v.names = {{"nb_bucket", "bucket"}, {"at_bucket", "bucket_at"}};
    for (const std::string box : {"box1", "box2", "box3"}) {
        v.names["nb_" + box] = "balls(" + box + ")";
        v.names["stick_" + box] = "sticker(" + box + ")";
        v.names[box + "_sent"] = "sent(" + box + ")";
    }
    v.dimensions = {{"nb_bucket", "bucket"},
                    {"nb_box1", "balls(box1)"},
                    {"nb_box2", "balls(box2)"},
                    {"stick_box1", "sticker(box1)"},
                    {"h_stick_box1", "belief human sticker(box1)"},
                    {"h_nb_box1", "belief human balls(box1)"},
                    {"starting_agent", "first"}};
    if (inert_dimensions) {
        v.dimensions["nb_ball"] = "ball_setting";
        v.dimensions["h_nb_box2"] = "box2_belief_setting";
    }
    return v;
}

inline std::string translate_name(const Vocabulary& v, const std::string& name) {
    const auto found = v.names.find(name);
    return found == v.names.end() ? name : found->second;
}

// Python prints booleans capitalised.
inline std::string translate_value(const std::string& value) {
    if (value == "True") return "true";
    if (value == "False") return "false";
    return value;
}

// One reference step (`R:COM(at_pasta=room)`, `H:move(kitchen)`, `H:WAIT`) in our spelling.
inline std::string translate_step(const Vocabulary& v, const std::string& step) {
    const std::string com = "R:COM(";
    if (step.rfind(com, 0) == 0 && step.back() == ')') {
        std::string out = com;
        const std::vector<std::string> items = split(step.substr(com.size(), step.size() - com.size() - 1), ",");
        for (std::size_t i = 0; i < items.size(); ++i) {
            const std::size_t eq = items[i].find('=');
            if (i > 0) out += ",";
            out += translate_name(v, items[i].substr(0, eq)) + "=" + translate_value(items[i].substr(eq + 1));
        }
        return out + ")";
    }
    const std::size_t colon = step.find(':');
    const std::size_t open = step.find('(');
    if (colon == std::string::npos || open == std::string::npos) return step;
    return step.substr(0, colon + 1) + translate_name(v, step.substr(colon + 1, open - colon - 1)) + step.substr(open);
}

// The branches of a cell, in the cell's order.
inline std::vector<std::string> translate_plans(const Vocabulary& v, const std::string& cell) {
    std::vector<std::string> branches;
    for (const std::string& branch : split(cell, " / ")) {
        std::string out;
        for (const std::string& step : split(branch, " ")) {
            if (!out.empty()) out += " ";
            out += translate_step(v, step);
        }
        branches.push_back(out);
    }
    return branches;
}

inline std::vector<std::string> sorted(std::vector<std::string> plans) {
    std::sort(plans.begin(), plans.end());
    return plans;
}

inline std::string joined(const std::vector<std::string>& plans) {
    std::string out;
    for (const std::string& plan : plans) out += "\n      " + plan;
    return out;
}

// Problem r of our sweep has the reference's numbering and dimension values (differences are listed).
inline void compare_dimensions(const hatp::SweepResult& result, const hatp::SweepRow& row, const Table& oracle,
                        std::size_t r, const Vocabulary& vocabulary, std::vector<std::string>& differences) {
    const std::string where = "problem " + std::to_string(r) + ": ";
    if (oracle.cell(r, "n") != std::to_string(row.index)) differences.push_back(where + "numbering differs");
    for (std::size_t d = 0; d < result.dimension_headers.size(); ++d) {
        std::string reference_column;
        for (const auto& [column, header] : vocabulary.dimensions)
            if (header == result.dimension_headers[d]) reference_column = column;
        const std::string expected = translate_value(oracle.cell(r, reference_column));
        if (reference_column.empty() || expected != row.dimension_values[d])
            differences.push_back(where + result.dimension_headers[d] + " = " + row.dimension_values[d] +
                                  ", reference " + reference_column + " = " + expected);
    }
}

} // namespace sweep_test
