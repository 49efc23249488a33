#include "experiments/studies/sanity.hpp"

#include <cmath>

#include "core/math_constants.hpp"
#include "core/number_format.hpp"
#include "experiments/studies/gain_objective.hpp"

namespace walker {

SanityDesign read_sanity_design(ConfigReader& cfg) {
  SanityDesign d;
  cfg.require("text");
  d.text = cfg.string("text", "");
  d.speed = cfg.number("speed", 1.0, 0.05, 5.0);
  d.repeats = cfg.integer("repeats", 3, 1, 64);
  d.duration_s = cfg.number("duration_s", 60.0, 0.1, 3600.0);
  d.tilt_ratio_max = cfg.number("tilt_ratio_max", 1.1, 1.0, 10.0);
  cfg.require("reflexes");
  for (ConfigReader r : cfg.children("reflexes")) {
    SanityReflex x;
    r.require("reflex");
    x.reflex = r.string("reflex", "");
    const Setting* s = trial_registry()->find(x.reflex);
    if (!s || s->kind != SettingKind::flag || s->section != "reflexes") r.fail("reflex", "'" + x.reflex + "' is not a reflex");
    x.plane = r.string("plane", "", {"", "roll", "pitch"});
    d.reflexes.push_back(x);
  }
  return d;
}

SanityVerdict check_sanity(const SanityDesign& d, const TrialSetup& model, std::shared_ptr<const LearnedGait> gait,
                           int threads, double duration_s) {
  // Setups: the open loop, then each reflex alone, each at every phase.
  std::vector<TrialSetup> setups;
  const std::size_t per = static_cast<std::size_t>(d.repeats);
  for (std::size_t r = 0; r <= d.reflexes.size(); ++r)
    for (std::size_t k = 0; k < per; ++k) {
      TrialSetup s = model;
      s.set("speed", d.speed);
      s.set("duration_s", duration_s > 0.0 ? duration_s : d.duration_s);
      s.set("start_phase_rad", kTwoPi * static_cast<double>(k) / static_cast<double>(per));
      if (r > 0) s.set(d.reflexes[r - 1].reflex, 1.0);
      setups.push_back(s);
    }
  TrialContext ctx;
  ctx.gait = std::move(gait);
  const std::vector<TrialResult> res = run_trials(setups, ctx, threads);
  SanityVerdict v;
  v.trials = res.size();
  auto walked = [](const TrialResult& t) { return t.status == TrialStatus::walking; };
  auto tilt = [](const TrialResult& t, const std::string& plane) {
    return plane == "roll" ? t.tilt_roll_rms_rad : t.tilt_pitch_rms_rad;
  };
  nlohmann::ordered_json open = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < per; ++k) open.push_back(res[k].walk_time_s);
  v.detail["open_loop_walk_time_s"] = open;
  nlohmann::ordered_json per_reflex = nlohmann::ordered_json::object();
  for (std::size_t r = 0; r < d.reflexes.size(); ++r) {
    const SanityReflex& x = d.reflexes[r];
    int standing = 0, toppled = 0, both = 0;
    double tilt_on = 0.0, tilt_off = 0.0;
    nlohmann::ordered_json times = nlohmann::ordered_json::array();
    for (std::size_t k = 0; k < per; ++k) {
      const TrialResult& off = res[k];
      const TrialResult& on = res[(r + 1) * per + k];
      times.push_back(on.walk_time_s);
      if (!walked(off)) continue;
      ++standing;
      if (!walked(on)) {
        ++toppled;
        continue;
      }
      if (!x.plane.empty()) {
        ++both;
        tilt_on += tilt(on, x.plane);
        tilt_off += tilt(off, x.plane);
      }
    }
    nlohmann::ordered_json j;
    j["walk_time_s"] = times;
    if (toppled > 0)
      v.failures.push_back(x.reflex + ": falls at " + std::to_string(toppled) + " of the " + std::to_string(standing) +
                           " phases where the open loop walks on");
    if (both > 0) {
      const double ratio = tilt_on / tilt_off;
      j["tilt_plane"] = x.plane;
      j["tilt_rms_ratio"] = ratio;
      if (ratio > d.tilt_ratio_max)
        v.failures.push_back(x.reflex + ": grows the " + x.plane + " sway it answers (RMS tilt x" + fixed_text(ratio, 2) +
                             " the open loop's; at most x" + fixed_text(d.tilt_ratio_max, 2) + ")");
    }
    per_reflex[x.reflex] = j;
  }
  v.detail["reflexes"] = per_reflex;
  v.passed = v.failures.empty();
  return v;
}

}  // namespace walker
