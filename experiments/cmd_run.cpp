// walker run: one closed-loop trial. With no reflex switched on it runs open loop
// (CPG only).
#include <cmath>
#include <iostream>

#include "core/config_reader.hpp"
#include "experiments/commands.hpp"
#include "experiments/common_options.hpp"
#include "experiments/trial_options.hpp"
#include "experiments/trial_setup.hpp"
#include "experiments/viewer_page.hpp"
#include "search/result_table.hpp"
#include "search/trial_json.hpp"

namespace walker {

int cmd_run(const Args& argv) {
  std::vector<OptionSpec> specs = {
      OptionSpec::text("config", "", "JSON file with condition/reflexes/variants/gains (CLI options override it)"),
      OptionSpec::text("gait", default_gait_path(), "learned gait file"),
      OptionSpec::text("record", "", "write the time series: FILE.json the recording (experiments/RECORDING.md), else CSV"),
      OptionSpec::number({"record_hz", "Hz", 50, 0.1, 1000, "recording rate (rounded to whole control steps)"}),
      OptionSpec::text("view", "", "write the replay page of this trial (as walker view) to this HTML file"),
      OptionSpec::text("three_js", default_three_js_path(), "three.js inlined by --view (Debian libjs-three)"),
      OptionSpec::flag("json", "print the TrialResult as JSON"),
      OptionSpec::number({"control_dt_s", "s", TrialOptions{}.control_dt_s, 1e-4, 0.1, "controller step"})};
  for (const auto& p : condition_param_specs()) specs.push_back(OptionSpec::number(p));
  for (const auto& name : reflex_switch_names()) specs.push_back(OptionSpec::flag(name, "switch on " + name));
  for (const char* v : {"ankle_variant", "knee_variant", "sagittal_signal", "torso_signal"})
    specs.push_back(OptionSpec::text(v, "", "eq15|eq16|eq17, eq18|eq20|eq21, com|cop, tilt|rate"));
  for (const auto& p : reflex_param_specs()) specs.push_back(OptionSpec::number(p));
  specs.push_back(OptionSpec::number({"alpha_plus_beta_rad", "rad", 0.0, 0.0, 1.0, "turning, alpha/beta = 0.13/0.11"}));
  specs = concat(specs, physics_options());
  const CliArgs args(argv, specs);
  if (print_help_if_asked(args, "walker run [options]",
                          "Run one trial: CPG (learned walk) + the reflexes switched on, under one\n"
                          "condition, until a fall or duration_s. Gains are in thesis units.",
                          specs))
    return 0;
  TrialSetup setup;
  if (!args.text("config").empty()) {
    ConfigReader cfg = ConfigReader::from_file(args.text("config"));
    setup = read_trial_setup(cfg);
    cfg.finish();
  }
  try {
    for (const auto& p : condition_param_specs())
      if (args.has(p.name)) apply_value(setup, p.name, args.number(p.name));
    for (const auto& p : reflex_param_specs())
      if (args.has(p.name)) apply_value(setup, p.name, args.number(p.name));
    for (const auto& name : reflex_switch_names())
      if (args.flag(name)) apply_value(setup, name, 1.0);
    if (args.has("alpha_plus_beta_rad")) apply_value(setup, "alpha_plus_beta_rad", args.number("alpha_plus_beta_rad"));
    for (const char* v : {"ankle_variant", "knee_variant", "sagittal_signal", "torso_signal"})
      if (args.has(v)) apply_variant(setup, v, args.text(v));
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  TrialOptions options = default_trial_options();
  if (args.has("dt_s") || args.has("stepper")) options.physics = read_physics(args);
  options.control_dt_s = args.number("control_dt_s");
  const std::string record = args.text("record"), view = args.text("view");
  options.record = !record.empty() || !view.empty();
  options.record_dt_s = 1.0 / args.number("record_hz");
  if (options.record_dt_s < options.control_dt_s * (1 - 1e-9))
    throw UsageError("--record_hz: at most the control rate, " + std::to_string(1.0 / options.control_dt_s) + " Hz");
  const bool record_json = record.size() > 5 && record.compare(record.size() - 5, 5, ".json") == 0;
  const std::string three_js = view.empty() ? "" : load_three_js(args.text("three_js"));  // fail before the trial
  const auto gait = load_gait(args.text("gait"));
  const TrialResult r = run_trial(hoap2_model(), gait, setup.condition, setup.gains, options);
  if (r.recording) {
    std::string title = "walker run";
    for (const auto& a : argv) title += " " + a;
    nlohmann::ordered_json s = nlohmann::ordered_json::parse(to_json(setup).dump());
    s["control_dt_s"] = options.control_dt_s;
    if (!record.empty() && !record_json) write_text_atomic(record, recording_csv(*r.recording));
    if (record_json || !view.empty()) {
      const std::string doc = recording_document(*r.recording, r, s, to_json(options.physics), title).dump();
      if (record_json) write_text_atomic(record, doc + "\n");
      if (!view.empty()) write_text_atomic(view, viewer_page_html(doc, three_js));
    }
  }
  if (args.flag("json")) {
    nlohmann::ordered_json j;
    j["setup"] = to_json(setup);
    j["physics"] = to_json(options.physics);
    j["result"] = to_json(r);
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf("%s after %.2f s%s: distance %.3f m (%.3f m/s), heading %.3f rad, CoP variance %.0f N^2, energy %.1f J\n",
                to_string(r.status), r.walk_time_s,
                r.status == TrialStatus::fell ? (" (" + r.fall_cause + ")").c_str() : "", r.distance_m,
                r.mean_speed_mps, r.heading_change_rad, r.cop_variance_N2, r.energy_J);
  }
  return r.status == TrialStatus::diverged ? 1 : 0;
}

}  // namespace walker
