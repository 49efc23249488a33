// walker physics-study: choose the stepper and dt by measurement (sim/README.md).
// For each setting: standing force sum over 10 s, the open-loop replay outcome,
// and steps per second, against the finest world_step run as the reference.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>

#include "core/walk_csv.hpp"
#include "core/gait_file.hpp"
#include "sim/trial.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/cli/common_options.hpp"
#include "search/result_table.hpp"
#include "sim/replay.hpp"
#include "sim/stand.hpp"

namespace walker {

int cmd_physics_study(const Args& argv) {
  const std::vector<OptionSpec> specs = {
      OptionSpec::text("csv", default_walk_csv_path(), "the walk file"),
      OptionSpec::text("out", "results/physics_study.json", "result table"),
      OptionSpec::flag("quick", "a short smoke version (two settings, 2 s stand)")};
  const CliArgs args(argv, specs);
  if (print_help_if_asked(args, "walker physics-study [options]",
                          "Compare dWorldStep and dWorldQuickStep at several steps: standing force sum,\n"
                          "replay outcome at speed 1.0 and 1.2, and steps per second.",
                          specs))
    return 0;
  const bool quick = args.flag("quick");
  require_output_file(args.text("out"), "--out");
  require_distinct_paths({{"--out", args.text("out")}}, {{"--csv", args.text("csv")}});
  const Trajectory walk = trajectory_from_csv(WalkCsv::read(args.text("csv")));
  const auto gait = load_gait(default_gait_path());
  struct Setting {
    Stepper stepper;
    int iterations;
    double dt_s;
  };
  std::vector<Setting> settings;
  if (quick) {
    settings = {{Stepper::world_step, 20, 0.01}, {Stepper::world_step, 20, 0.005}};
  } else {
    for (double dt : {0.02, 0.01, 0.005, 0.0025, 0.00125}) settings.push_back({Stepper::world_step, 20, dt});
    for (int it : {20, 300})
      for (double dt : {0.005, 0.0025}) settings.push_back({Stepper::quick_step, it, dt});
  }
  const std::vector<double> speeds = quick ? std::vector<double>{1.0} : std::vector<double>{1.0, 1.2};
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (const auto& s : settings) {
    PhysicsSettings p;
    p.stepper = s.stepper;
    p.quick_step_iterations = s.iterations;
    p.dt_s = s.dt_s;
    StandOptions so;
    so.seconds = quick ? 2.0 : 10.0;
    const auto t0 = std::chrono::steady_clock::now();
    const StandResult st = run_stand(hoap2_model(), p, so);
    const double stand_wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    nlohmann::ordered_json row = {{"stepper", to_string(s.stepper)}, {"quick_step_iterations", s.iterations},
                                  {"dt_s", s.dt_s}, {"stand_sum_over_weight", st.sum_force_N / st.weight_N},
                                  {"stand_com_z_m", st.com_z_m},
                                  {"stand_steps_per_s", st.steps / stand_wall}};
    nlohmann::ordered_json replays = nlohmann::ordered_json::array();
    for (double speed : speeds) {
      ReplayOptions ro;
      ro.speed = speed;
      const auto t1 = std::chrono::steady_clock::now();
      const ReplayResult r = run_replay(hoap2_model(), p, walk, ro);
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
      replays.push_back({{"speed", speed}, {"fell", r.fell}, {"fall_time_s", r.fall_time_s},
                         {"fall_cause", r.fall_cause}, {"distance_m", r.distance_m},
                         {"lateral_m", r.lateral_m}, {"steps_per_s", r.steps / wall},
                         {"real_time_factor", r.steps * p.dt_s / wall}});
    }
    row["replay"] = replays;
    // Closed-loop trials (CPG, and CPG + hip, ankle and knee reflexes) must agree too.
    nlohmann::ordered_json trials = nlohmann::ordered_json::array();
    for (const auto& [speed, reflexes] : std::vector<std::pair<double, bool>>{{1.0, false}, {1.1, false}, {1.1, true}}) {
      TrialSetup ts;
      ts.set("speed", speed);
      ts.set("duration_s", quick ? 3.0 : 60.0);
      if (reflexes)
        for (const char* reflex : {"hip", "ankle", "knee"}) ts.set(reflex, 1.0);
      ts.set("dt_s", s.dt_s);
      ts.set("stepper", s.stepper == Stepper::world_step ? 0.0 : 1.0);
      if (s.stepper == Stepper::quick_step) ts.set("quick_step_iterations", s.iterations);
      ts.set("control_dt_s", std::max(0.01, s.dt_s));
      const auto t2 = std::chrono::steady_clock::now();
      const TrialResult tr = run_trial(hoap2_model(), gait, ts);
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t2).count();
      trials.push_back({{"speed", speed}, {"reflexes", reflexes ? "hip+ankle+knee" : "none"}, {"status", to_string(tr.status)},
                        {"walk_time_s", tr.walk_time_s}, {"distance_m", tr.distance_m},
                        {"real_time_factor", tr.physics_steps * p.dt_s / wall}});
      std::fprintf(stderr, "   trial x%.1f %-15s %s %.2f s, %.3f m, %.0fx real time\n", speed,
                   reflexes ? "hip+ankle+knee" : "none", to_string(tr.status), tr.walk_time_s, tr.distance_m,
                   tr.physics_steps * p.dt_s / wall);
    }
    row["trials"] = trials;
    std::fprintf(stderr, "%-10s it=%3d dt=%.5f stand sum/mg=%.4f", to_string(s.stepper).c_str(), s.iterations,
                 s.dt_s, st.sum_force_N / st.weight_N);
    for (const auto& r : replays)
      std::fprintf(stderr, " | x%.1f fell=%d t=%.2f d=%.3f %.0f steps/s", r["speed"].get<double>(),
                   r["fell"].get<bool>() ? 1 : 0, r["fall_time_s"].get<double>(), r["distance_m"].get<double>(),
                   r["steps_per_s"].get<double>());
    std::fprintf(stderr, "\n");
    rows.push_back(row);
  }
  nlohmann::json config = {{"quick", quick}, {"csv", args.text("csv")}};
  auto table = new_result_table(make_run_context(config, to_json(PhysicsSettings{}), 0, 1));
  table["id"] = "physics_study";
  table["rows"] = rows;
  write_result_table(args.text("out"), table);
  std::cout << "wrote " << args.text("out") << "\n";
  return 0;
}

}  // namespace walker
