// walker run: one closed-loop trial. With no reflex switched on it runs open loop
// (CPG only); with no option at all, the learned walk at its own speed.
#include <cmath>
#include <iostream>

#include "core/config_reader.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/cli/common_options.hpp"
#include "experiments/cli/setup_options.hpp"
#include "experiments/report/table_trials.hpp"
#include "experiments/viewer/viewer_page.hpp"
#include "core/gait_file.hpp"
#include "search/result_table.hpp"
#include "search/trial_json.hpp"

namespace walker {

int cmd_run(const Args& argv) {
  std::vector<OptionSpec> specs = {
      OptionSpec::text("config", "", "a setup file, FILE or FILE#/json/pointer (options given here override it)"),
      OptionSpec::whole({"repeat", "1", 0, 0, 4096,
                         "with --config TABLE.json#/rows/N/setup: the row's trial K as the table ran it (its start phase)"}),
      OptionSpec::text("gait", default_gait_path(), "learned gait file"),
      OptionSpec::text("record", "", "write the time series: FILE.json the recording (experiments/RECORDING.md), else CSV"),
      OptionSpec::number({"record_hz", "Hz", 50, 0.1, 1000, "recording rate (rounded to whole control steps)"}),
      OptionSpec::text("view", "", "write the replay page of this trial (as walker view) to this HTML file"),
      OptionSpec::text("three_js", default_three_js_path(), "three.js inlined by --view (Debian libjs-three)"),
      OptionSpec::flag("json", "print the setup and the result as JSON (the setup reads back with --config)")};
  specs = concat(specs, setup_options());
  const CliArgs args(argv, specs);
  if (print_help_if_asked(args, "walker run [options]",
                          "Run one trial: the CPG (learned walk) plus the reflexes switched on, under one\n"
                          "condition, until a fall or duration_s. Gains are in thesis units. Every\n"
                          "option below is a setting of the one setup schema (sim/trial_setup.hpp).\n"
                          "A table row's trials: --config TABLE.json#/rows/N/setup runs its first start\n"
                          "phase, --repeat K adds the row's trial K as the table ran it.",
                          specs))
    return 0;
  TrialSetup setup;
  if (args.has("repeat")) {
    if (args.text("config").empty()) throw UsageError("--repeat needs the table row: --config TABLE.json#/rows/N/setup");
    setup = read_table_trial(args.text("config"), static_cast<std::size_t>(args.integer("repeat")));
  } else if (!args.text("config").empty()) {
    setup = read_setup_file(args.text("config"));
  }
  apply_setup_options(args, setup);
  require_effective(setup);
  try {
    setup.check_consistent();
  } catch (const std::invalid_argument& e) {
    if (args.text("config").empty()) throw UsageError(std::string("--") + e.what());
    throw UsageError(std::string(e.what()) + " (the setup of --config " + args.text("config") + " with the options)");
  }
  const std::string record_path = args.text("record"), view = args.text("view");
  if (!record_path.empty()) require_output_file(record_path, "--record");
  if (!view.empty()) require_output_file(view, "--view");
  const std::string config = args.text("config");
  require_distinct_paths({{"--record", record_path}, {"--view", view}},
                         {{"--config", config.substr(0, config.find('#'))}, {"--gait", args.text("gait")},
                          {"--three_js", view.empty() ? "" : args.text("three_js")}});
  if (args.has("record_hz") && record_path.empty() && view.empty())
    throw UsageError("--record_hz does nothing without --record or --view");
  RecordOptions record;
  record.record = !record_path.empty() || !view.empty();
  record.record_dt_s = 1.0 / args.number("record_hz");
  const double control_dt_s = setup.controller().control_dt_s;
  // The default 50 Hz records every control step where the control rate is lower (webots32:
  // 31.25 Hz); a rate asked for explicitly must be reachable.
  if (record.record && args.has("record_hz") && record.record_dt_s < control_dt_s * (1 - 1e-9))
    throw UsageError("--record_hz: at most the control rate, " + std::to_string(1.0 / control_dt_s) + " Hz");
  const bool record_json = record_path.size() > 5 && record_path.compare(record_path.size() - 5, 5, ".json") == 0;
  const std::string three_js = view.empty() ? "" : load_three_js(args.text("three_js"));  // fail before the trial
  const auto gait = load_gait(args.text("gait"));
  const TrialResult r = run_trial(hoap2_model(), gait, setup, record);
  if (r.recording) {
    if (!record_path.empty() && !record_json) write_text_atomic(record_path, recording_csv(*r.recording));
    if (record_json || !view.empty()) {
      std::string title = "walker run";
      for (const auto& a : argv) title += " " + a;
      const std::string doc = recording_document(*r.recording, r, setup, title).dump();
      if (record_json) write_text_atomic(record_path, doc + "\n");
      if (!view.empty()) write_text_atomic(view, viewer_page_html(doc, three_js));
    }
  }
  if (args.flag("json")) {
    nlohmann::ordered_json j;
    j["setup"] = setup.to_json();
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
