#include "experiments/experiment_spec.hpp"

#include "core/config_reader.hpp"

namespace walker {

const char* to_string(SpecKind k) {
  switch (k) {
    case SpecKind::trials: return "trials";
    case SpecKind::stand: return "stand";
    case SpecKind::best_frequency: return "best_frequency";
    case SpecKind::scaling_law: return "scaling_law";
  }
  return "?";
}

namespace {

const std::vector<std::string> kMeasures = {"walk_time_s", "cop_variance_N2", "turn_radius_m", "mean_speed_mps",
                                            "distance_m", "sum_force_N", "best_frequency"};

}  // namespace

ExperimentSpec read_experiment_spec(const std::string& path) {
  ConfigReader cfg = ConfigReader::from_file(path);
  ExperimentSpec s;
  s.source = cfg.node();
  s.id = cfg.string("id", "");
  if (s.id.empty()) cfg.fail("id", "missing required key");
  const std::string kind = cfg.string("kind", "trials", {"trials", "stand", "best_frequency", "scaling_law"});
  s.kind = kind == "trials" ? SpecKind::trials
         : kind == "stand" ? SpecKind::stand
         : kind == "best_frequency" ? SpecKind::best_frequency
                                    : SpecKind::scaling_law;
  s.about = cfg.string("about", "");
  s.assumptions = cfg.strings("assumptions");
  ConfigReader base = cfg.child("base");
  s.base = read_trial_setup(base);
  s.measure = cfg.string("measure", "walk_time_s", kMeasures);
  s.thesis_key = cfg.string("thesis_key", s.measure);
  s.frequency_grid = cfg.numbers("frequency_grid", {}, 0.05, 5.0);
  if (s.kind == SpecKind::best_frequency && s.frequency_grid.empty())
    cfg.fail("frequency_grid", "a best_frequency spec needs a frequency grid");
  s.quick_duration_s = cfg.number("quick_duration_s", 4.0, 0.1, 600.0);
  for (ConfigReader row : cfg.children("rows")) {
    SpecRow r;
    r.setup = s.base;
    r.label = row.string("label", "");
    for (const auto& [key, value] : row.node().items()) {
      if (key == "label" || key == "variants" || key == "pose" || key == "seconds") continue;
      if (!is_value_name(key)) row.fail(key, "unknown parameter");
      double lo = -1e9, hi = 1e9;
      for (const auto& p : condition_param_specs())
        if (p.name == key) lo = p.min_value, hi = p.max_value;
      for (const auto& p : reflex_param_specs())
        if (p.name == key) lo = p.min_value, hi = p.max_value;
      const double v = row.number(key, 0.0, lo, hi);
      try {
        apply_value(r.setup, key, v);
      } catch (const std::invalid_argument& e) {
        row.fail(key, e.what());
      }
      r.values.emplace_back(key, v);
    }
    ConfigReader variants = row.child("variants");
    for (const auto& [key, value] : variants.node().items()) {
      const std::string v = variants.string(key, "");
      try {
        apply_variant(r.setup, key, v);
      } catch (const std::invalid_argument& e) {
        variants.fail(key, e.what());
      }
    }
    ConfigReader pose = row.child("pose");
    for (const auto& [key, value] : pose.node().items()) {
      int d = -1;
      for (int k = 0; k < kDofCount; ++k)
        if (kDofThesisNames[k] == key) d = k;
      if (d < 0) pose.fail(key, "unknown DOF (use the thesis names, e.g. l_hip2)");
      r.pose_rad[d] = pose.number(key, 0.0, -3.2, 3.2);
      r.pose_set[d] = true;
    }
    r.stand_seconds = row.number("seconds", 5.0, 0.1, 600.0);
    s.rows.push_back(std::move(r));
  }
  if (s.rows.empty()) cfg.fail("rows", "a spec needs at least one row");
  cfg.finish();
  return s;
}

}  // namespace walker
