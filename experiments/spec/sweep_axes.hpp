#pragma once
// The rows a spec's "sweep" generates. A sweep node is one of
//   {"<setting>": [v1, v2, ...]}                               a list of values
//   {"<setting>": {"from": a, "to": b, "steps": n, "log": true}}  n values from a to b (log: geometric)
//   {"product": [node, node, ...]}                             every combination, the last varying fastest
//   {"zip": [node, node, ...]}                                 element by element (equal lengths)
// Values stay JSON (numbers, booleans, choice names); the spec reader checks them against the
// settings.
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/config_reader.hpp"

namespace walker {

using SweepRow = std::vector<std::pair<std::string, nlohmann::json>>;

// Throws ConfigError naming the file and JSON path of a malformed node, of a setting swept by
// two nodes of one product or zip (each row would keep only the last value, under a label
// naming both), or of a node that would make more than max_rows rows (checked from the sizes,
// before any row is made).
std::vector<SweepRow> expand_sweep(ConfigReader node, std::size_t max_rows);

// n values from `from` to `to`, evenly spaced, or geometrically when log (needs from, to > 0);
// the ends are exact. n = 1 gives `from` (and needs to == from: a one-step range to elsewhere
// says something else than it runs).
std::vector<double> range_values(double from, double to, int steps, bool log);

}  // namespace walker
