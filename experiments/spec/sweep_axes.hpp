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

// Throws ConfigError naming the file and JSON path of a malformed node.
std::vector<SweepRow> expand_sweep(ConfigReader node);

// n values from `from` to `to`, evenly spaced, or geometrically when log (needs from, to > 0);
// the ends are exact. n = 1 gives `from`.
std::vector<double> range_values(double from, double to, int steps, bool log);

}  // namespace walker
