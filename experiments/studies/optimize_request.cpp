#include "experiments/studies/optimize_request.hpp"

#include <algorithm>
#include <sstream>

#include "core/config_reader.hpp"
#include "core/usage_error.hpp"
#include "sim/setup_file.hpp"

namespace walker {

namespace {

const Setting& condition_spec(const std::string& name) { return *trial_registry()->find(name); }

void replace_list(OptimizeSettings& s, const std::string& name, const std::vector<double>& values) {
  for (auto& l : s.lists)
    if (l.first == name) {
      l.second = values;
      return;
    }
  s.lists.push_back({name, values});
}

}  // namespace

const std::vector<std::string>& optimize_condition_lists() {
  static const std::vector<std::string> l = {"speed", "slope_deg", "gravity_mps2", "amplitude", "start_phase_rad"};
  return l;
}

void check_condition_values(const std::string& name, const std::vector<double>& values, const std::string& where) {
  const Setting& p = condition_spec(name);
  for (double x : values)
    if (x < p.min_value || x > p.max_value) {
      std::ostringstream m;
      m << where << ": " << x << " is outside [" << p.min_value << ", " << p.max_value << "] " << p.unit;
      throw UsageError(m.str());
    }
}

void set_condition_list(OptimizeSettings& s, const std::string& name, const std::vector<double>& values,
                        const std::string& where) {
  if (values.empty()) throw UsageError(where + ": empty list");
  check_condition_values(name, values, where);
  replace_list(s, name, values);
}

void read_optimize_config(const std::string& path, OptimizeSettings& s) {
  read_optimize_config_doc(load_json_file(path), path, s);
}

void read_optimize_config_doc(const nlohmann::json& doc, const std::string& file, OptimizeSettings& s) {
  ConfigReader cfg(doc, file);
  if (cfg.child("condition").has("duration_s"))
    cfg.child("condition").fail("duration_s", "set search_duration_s and final_duration_s instead");
  s.base = read_trial_setup(cfg, s.base);
  // Optional keys are declared, so that an unknown key's message lists them all.
  cfg.allow({"space"});
  ConfigReader lists = cfg.child("conditions");
  lists.allow(optimize_condition_lists());
  for (const auto& name : optimize_condition_lists()) {
    const Setting& p = condition_spec(name);
    if (!lists.has(name)) continue;
    const std::vector<double> values = lists.numbers(name, {}, p.min_value, p.max_value);
    // An empty list would leave the default condition in place; a repeated value weigh one twice.
    if (values.empty()) lists.fail(name, "an empty list (leave the key out for the default)");
    for (std::size_t i = 0; i < values.size(); ++i)
      if (std::find(values.begin(), values.begin() + static_cast<long>(i), values[i]) != values.begin() + static_cast<long>(i))
        throw ConfigError(file, lists.path_of(name) + "[" + std::to_string(i) + "]", "the value appears twice");
    replace_list(s, name, values);
  }
  if (cfg.has("space")) {
    if (cfg.node().at("space").is_array()) {
      std::string text;
      for (ConfigReader d : cfg.children("space")) {
        std::ostringstream item;
        item.precision(17);
        item << d.string("name", "") << ":" << d.number("lower", 0, -1e300, 1e300) << ":"
             << d.number("upper", 0, -1e300, 1e300) << ":" << d.string("scale", "linear", {"linear", "log"});
        text += (text.empty() ? "" : ",") + item.str();
      }
      s.space = text;
    } else {
      s.space = cfg.string("space", kThreeGainSpace);
    }
    try {
      parse_search_space(s.space);
    } catch (const std::invalid_argument& e) {
      cfg.fail("space", e.what());
    }
  }
  s.budget = cfg.integer("budget", static_cast<int>(s.budget), 1, 100000);
  s.seed = cfg.integer("seed", static_cast<int>(s.seed), 0, 2147483647);
  s.threads = cfg.integer("threads", static_cast<int>(s.threads), 0, 256);
  s.finalists = cfg.integer("finalists", static_cast<int>(s.finalists), 1, 100);
  s.local_starts = cfg.integer("local_starts", static_cast<int>(s.local_starts), 1, 64);
  s.global_fraction = cfg.number("global_fraction", s.global_fraction, 0.0, 1.0);
  s.aggregate = cfg.string("aggregate", s.aggregate, {"mean", "min"});
  s.goal = cfg.string("goal", s.goal, {"walk", "tight_turn"});
  s.search_duration_s = cfg.number("search_duration_s", s.search_duration_s, 0.1, 3600);
  s.final_duration_s = cfg.number("final_duration_s", s.final_duration_s, 0.1, 3600);
  s.check_phases = cfg.numbers("check_phases_rad", s.check_phases, -6.2832, 6.2832);
  if (cfg.has("check_phases_rad") && s.check_phases.empty()) cfg.fail("check_phases_rad", "an empty list");
  s.start_from_base = cfg.boolean("start_from_base", s.start_from_base);
  cfg.finish();
}

GainSearchSpec make_gain_search_spec(const OptimizeSettings& s) {
  GainSearchSpec spec;
  spec.base = s.base;
  try {
    spec.space = parse_search_space(s.space);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--space: ") + e.what());
  }
  try {
    spec.aggregate = aggregate_from_string(s.aggregate);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--aggregate: ") + e.what());
  }
  try {
    spec.score.goal = score_goal_from_string(s.goal);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--goal: ") + e.what());
  }
  for (const auto& [name, values] : s.lists)
    for (const Dimension& dim : spec.space.dimensions())
      if (dim.name == name) throw UsageError("--space: '" + name + "' is searched and also given as a condition list");
  // Searching a setting that acts on nothing would score every point the same.
  for (const Dimension& dim : spec.space.dimensions())
    if (!s.base.in_effect(dim.name))
      throw UsageError("--space: searching " + dim.name + " does nothing: " + why_ineffective(s.base, dim.name));
  require_effective(s.base);
  try {
    s.base.check_consistent();
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--") + e.what());
  }
  spec.conditions = condition_product(s.lists);
  spec.search_duration_s = s.search_duration_s;
  spec.final_duration_s = s.final_duration_s;
  spec.finalists = static_cast<std::size_t>(s.finalists);
  spec.check_phases_rad = s.check_phases;
  spec.optimizer.budget = static_cast<std::size_t>(s.budget);
  spec.optimizer.seed = static_cast<std::uint64_t>(s.seed);
  spec.optimizer.threads = static_cast<int>(s.threads);
  spec.optimizer.local_starts = static_cast<std::size_t>(s.local_starts);
  spec.optimizer.global_fraction = s.global_fraction;
  if (s.start_from_base) {
    std::vector<double> v;
    for (const Dimension& dim : spec.space.dimensions()) v.push_back(std::clamp(s.base.number(dim.name), dim.lower, dim.upper));
    spec.optimizer.initial_points = {spec.space.make_row(v)};
  }
  return spec;
}

nlohmann::ordered_json optimize_settings_json(const OptimizeSettings& s) {
  nlohmann::ordered_json settings;
  settings["base"] = s.base.to_json();
  nlohmann::ordered_json lists;
  for (const auto& [name, values] : s.lists) lists[name] = values;
  settings["condition_lists"] = lists;
  settings["space"] = s.space;
  settings["budget"] = s.budget;
  settings["aggregate"] = s.aggregate;
  settings["goal"] = s.goal;
  settings["search_duration_s"] = s.search_duration_s;
  settings["final_duration_s"] = s.final_duration_s;
  settings["finalists"] = s.finalists;
  settings["check_phases_rad"] = s.check_phases;
  settings["local_starts"] = s.local_starts;
  settings["global_fraction"] = s.global_fraction;
  settings["start_from_base"] = s.start_from_base;
  return settings;
}

}  // namespace walker
