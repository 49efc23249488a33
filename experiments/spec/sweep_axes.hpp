#pragma once
// The rows a spec's "sweep" generates. A sweep node is one of
//   {"<setting>": [v1, v2, ...]}                               a list of values
//   {"<setting>": {"from": a, "to": b, "steps": n, "log": true}}  n values from a to b (log: geometric)
//   {"<setting>": {"from": a, "to": b, "log": true, "snap": "1-2-5"}}  the values 1, 2, 5 x 10^k in [a, b]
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
// the ends are exact, the values between rounded to 12 significant digits, so that they are the
// numbers they print as (1e-4, not 9.999999999999991e-05: labels, tables, configs). n = 1 gives
// `from` (and needs to == from: a one-step range to elsewhere says something else than it runs).
std::vector<double> range_values(double from, double to, int steps, bool log);

// Every 1, 2 or 5 x 10^k within [from, to] (both > 0), from `from`'s end towards `to`'s; throws
// std::invalid_argument when there is none.
std::vector<double> snapped_125_values(double from, double to);

}  // namespace walker
