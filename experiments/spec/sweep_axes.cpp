#include "experiments/spec/sweep_axes.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "core/number_format.hpp"

namespace walker {

namespace {

// The double nearest to x written with 12 significant digits.
double sweep_rounded_12(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.12g", x);
  return std::strtod(text, nullptr);
}

}  // namespace

std::vector<double> range_values(double from, double to, int steps, bool log) {
  if (steps < 1) throw std::invalid_argument("steps must be >= 1");
  if (steps == 1 && to != from) throw std::invalid_argument("steps 1 gives only 'from'; a range to another 'to' needs steps >= 2");
  if (log && !(from > 0.0 && to > 0.0)) throw std::invalid_argument("a log range needs from > 0 and to > 0");
  std::vector<double> v;
  for (int i = 0; i < steps; ++i) {
    const double u = steps == 1 ? 0.0 : static_cast<double>(i) / (steps - 1);
    double x = log ? std::exp(std::log(from) + u * (std::log(to) - std::log(from))) : from + u * (to - from);
    x = sweep_rounded_12(x);
    if (i == 0) x = from;
    if (i == steps - 1 && steps > 1) x = to;
    v.push_back(x);
  }
  return v;
}

namespace {

// The settings a part of a product or zip sets (every row of it).
std::set<std::string> swept_names(const std::vector<SweepRow>& part) {
  std::set<std::string> names;
  for (const SweepRow& r : part)
    for (const auto& [name, v] : r) names.insert(name);
  return names;
}

}  // namespace

std::vector<double> snapped_125_values(double from, double to) {
  if (!(from > 0.0 && to > 0.0)) throw std::invalid_argument("snap needs from > 0 and to > 0");
  const double lo = std::min(from, to), hi = std::max(from, to);
  std::vector<double> v;
  for (int k = static_cast<int>(std::floor(std::log10(lo))) - 1; k <= static_cast<int>(std::ceil(std::log10(hi))); ++k)
    for (int m : {1, 2, 5}) {
      // Parsed from its text: exactly the double that "2e-05" reads as.
      const double x = std::strtod((std::to_string(m) + "e" + std::to_string(k)).c_str(), nullptr);
      if (x >= lo * (1 - 1e-12) && x <= hi * (1 + 1e-12)) v.push_back(x);
    }
  if (v.empty())
    throw std::invalid_argument("no value 1, 2 or 5 x 10^k lies between " + shortest_text(from) + " and " + shortest_text(to));
  if (from > to) std::reverse(v.begin(), v.end());
  return v;
}

std::vector<SweepRow> expand_sweep(ConfigReader node, std::size_t max_rows) {
  const nlohmann::json& j = node.node();
  if (j.size() != 1)
    throw ConfigError(node.file(), node.path(), "a sweep node has exactly one key: a setting name, \"product\" or \"zip\" (got " +
                      std::to_string(j.size()) + ")");
  const std::string key = j.begin().key();
  if (key == "product" || key == "zip") {
    std::vector<std::vector<SweepRow>> parts;
    for (ConfigReader child : node.children(key)) parts.push_back(expand_sweep(child, max_rows));
    if (parts.empty()) node.fail(key, "needs at least one node");
    std::set<std::string> seen;
    for (std::size_t i = 0; i < parts.size(); ++i)
      for (const std::string& name : swept_names(parts[i]))
        if (!seen.insert(name).second)
          throw ConfigError(node.file(), node.path_of(key) + "[" + std::to_string(i) + "]",
                            "'" + name + "' is swept by two nodes of this " + key +
                                ": each row would run only the last value, under a label naming both");
    std::vector<SweepRow> out;
    if (key == "product") {
      double rows = 1;  // a double: the product of sizes may overflow any integer
      for (const auto& part : parts) rows *= static_cast<double>(part.size());
      if (rows > static_cast<double>(max_rows))
        node.fail(key, "makes " + significant_text(rows, 15) + " rows, more than the " + std::to_string(max_rows) + " a spec may have");
      out = {SweepRow{}};
      for (const auto& part : parts) {
        std::vector<SweepRow> next;
        for (const SweepRow& a : out)
          for (const SweepRow& b : part) {
            SweepRow r = a;
            r.insert(r.end(), b.begin(), b.end());
            next.push_back(std::move(r));
          }
        out = std::move(next);
      }
    } else {
      for (std::size_t i = 1; i < parts.size(); ++i)
        if (parts[i].size() != parts[0].size())
          node.fail(key, "zip needs equal lengths (" + std::to_string(parts[0].size()) + " and " +
                             std::to_string(parts[i].size()) + ")");
      out.resize(parts[0].size());
      for (const auto& part : parts)
        for (std::size_t i = 0; i < part.size(); ++i) out[i].insert(out[i].end(), part[i].begin(), part[i].end());
    }
    return out;
  }
  const nlohmann::json& v = j.begin().value();
  std::vector<SweepRow> out;
  if (v.is_array()) {
    if (v.empty()) node.fail(key, "an empty list of values");
    if (v.size() > max_rows)
      node.fail(key, std::to_string(v.size()) + " values, more than the " + std::to_string(max_rows) + " rows a spec may have");
    node.allow({key});
    for (const auto& x : v) {
      if (!(x.is_number() || x.is_boolean() || x.is_string()))
        node.fail(key, "values are numbers, booleans or choice names, got " + describe_json_value(x));
      out.push_back({{key, x}});
    }
    return out;
  }
  if (!v.is_object()) node.fail(key, "expected a list of values or {\"from\", \"to\", \"steps\", \"log\"}");
  ConfigReader range = node.child(key);
  range.require("from");
  range.require("to");
  // "snap": "1-2-5" picks the round values between from and to instead of `steps` of them.
  const bool snapped = range.has("snap");
  if (snapped && range.has("steps"))
    range.fail("steps", "does nothing beside \"snap\" (the 1, 2, 5 x 10^k between from and to are the values)");
  if (!snapped) range.require("steps");
  const double from = range.number("from", 0, -1e300, 1e300);
  const double to = range.number("to", 0, -1e300, 1e300);
  const int steps = snapped ? 0 : range.integer("steps", 2, 1, 100000);
  const bool log = range.boolean("log", false);
  if (snapped) {
    range.string("snap", "1-2-5", {"1-2-5"});
    if (!log) range.fail("snap", "1-2-5 steps are a log range's: add \"log\": true");
  }
  range.finish();
  if (static_cast<std::size_t>(steps) > max_rows)
    range.fail("steps", std::to_string(steps) + " values, more than the " + std::to_string(max_rows) + " rows a spec may have");
  std::vector<double> values;
  try {
    values = snapped ? snapped_125_values(from, to) : range_values(from, to, steps, log);
  } catch (const std::invalid_argument& e) {
    node.fail(key, e.what());
  }
  if (values.size() > max_rows)
    range.fail("snap", std::to_string(values.size()) + " values, more than the " + std::to_string(max_rows) + " rows a spec may have");
  for (double x : values) out.push_back({{key, x}});
  return out;
}

}  // namespace walker
