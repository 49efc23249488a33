// walker bench: steps per second and real-time factor, alternatives side by side
// in one run. Medians over --repeats runs; one thread.
#include <algorithm>
#include <chrono>
#include <iostream>

#include "core/walk_csv.hpp"
#include "core/gait_file.hpp"
#include "search/parallel_evaluate.hpp"
#include "search/trial_json.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/cli/common_options.hpp"
#include "search/result_table.hpp"
#include "sim/replay.hpp"
#include "sim/trial_setup.hpp"
#include "core/statistics.hpp"

namespace walker {

int cmd_bench(const Args& argv) {
  const std::vector<OptionSpec> specs = {
      OptionSpec::text("csv", default_walk_csv_path(), "the walk file (replay benchmark)"),
      OptionSpec::whole({"repeats", "1", 5, 1, 100, "runs per setting (median reported; 1 with --quick unless given)"}),
      OptionSpec::whole({"parallel_trials", "1", 16, 2, 1000, "trials in the 1-vs-2-thread speed-up batch"}),
      OptionSpec::flag("quick", "one repeat, short runs (a smoke test, not a measurement)"),
      OptionSpec::text("out", "", "also write the table here (JSON)")};
  const CliArgs args(argv, specs);
  if (print_help_if_asked(args, "walker bench [options]",
                          "Benchmark the physics (open-loop replay of the 26 s walk: sensors, contacts\n"
                          "and servos included) for several stepper/dt settings side by side.",
                          specs))
    return 0;
  if (!args.text("out").empty()) {
    require_output_file(args.text("out"), "--out");
    require_distinct_paths({{"--out", args.text("out")}}, {{"--csv", args.text("csv")}});
  }
  const Trajectory walk = trajectory_from_csv(WalkCsv::read(args.text("csv")));
  const bool quick = args.flag("quick");
  // --quick means one repeat, unless --repeats says otherwise.
  const int repeats = quick && !args.has("repeats") ? 1 : args.integer("repeats");
  struct Setting {
    Stepper stepper;
    int iterations;
    double dt_s;
  };
  std::vector<Setting> settings = {{Stepper::world_step, 20, 0.01},
                                   {Stepper::world_step, 20, 0.005},
                                   {Stepper::world_step, 20, 0.0025},
                                   {Stepper::quick_step, 20, 0.005},
                                   {Stepper::quick_step, 300, 0.0025}};
  if (quick) settings.resize(1);
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  std::printf("%-11s %5s %8s %14s %12s %14s\n", "stepper", "iter", "dt_s", "steps/s", "x real time", "60 s trial [s]");
  for (const auto& s : settings) {
    PhysicsSettings p;
    p.stepper = s.stepper;
    p.quick_step_iterations = s.iterations;
    p.dt_s = s.dt_s;
    std::vector<double> rates;
    for (int r = 0; r < repeats; ++r) {
      const auto t0 = std::chrono::steady_clock::now();
      const ReplayResult res = run_replay(hoap2_model(), p, walk, ReplayOptions{});
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      rates.push_back(res.steps / wall);
    }
    const double steps_per_s = median(rates);
    const double rtf = steps_per_s * p.dt_s;
    std::printf("%-11s %5d %8.5f %14.0f %12.1f %14.3f\n", to_string(s.stepper).c_str(), s.iterations, s.dt_s,
                steps_per_s, rtf, 60.0 / rtf);
    rows.push_back({{"stepper", to_string(s.stepper)}, {"quick_step_iterations", s.iterations}, {"dt_s", s.dt_s},
                    {"median_steps_per_s", steps_per_s}, {"real_time_factor", rtf}, {"repeats", repeats}});
  }
  // The kernel: a 60 s closed-loop trial that walks the whole minute (speed 1.0, hip,
  // ankle and knee reflexes on), default settings.
  const auto gait = load_gait(default_gait_path());
  TrialSetup ts;
  ts.set("speed", 1.0);
  ts.set("duration_s", quick ? 2.0 : 60.0);
  for (const char* reflex : {"hip", "ankle", "knee"}) ts.set(reflex, 1.0);
  std::vector<double> trial_walls;
  TrialResult tr;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    tr = run_trial(hoap2_model(), gait, ts);
    trial_walls.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  const double trial_wall = median(trial_walls);
  std::printf("\n%.0f s trial (%s after %.1f s), dt %.4f s, control %.3f s: median %.3f s wall = %.1fx real time\n",
              ts.number("duration_s"), to_string(tr.status), tr.walk_time_s, ts.number("dt_s"), ts.number("control_dt_s"), trial_wall,
              tr.walk_time_s / trial_wall);

  // Parallel speed-up: the same batch of trials on 1 and 2 threads, results compared bit for bit.
  const int n_par = quick && !args.has("parallel_trials") ? 2 : args.integer("parallel_trials");
  std::vector<ParamRow> prow;
  for (int i = 0; i < n_par; ++i) prow.push_back(ParamRow{{{"start_phase_rad", 0.39 * i}}});
  TrialSetup ps = ts;
  ps.set("duration_s", quick ? 1.0 : 20.0);
  const EvaluateFn fn = [&](const ParamRow& row, std::size_t) {
    TrialSetup s = ps;
    s.set("start_phase_rad", row.values[0].second);
    const TrialResult r = run_trial(hoap2_model(), gait, s);
    Evaluation e;
    e.score = r.walk_time_s;
    e.detail = nlohmann::json::parse(to_json(r).dump());
    return e;
  };
  double wall_by_threads[3] = {0, 0, 0};
  std::vector<Evaluation> by_threads[3];
  for (int threads : {1, 2}) {
    std::vector<double> walls;
    for (int r = 0; r < (quick ? 1 : 3); ++r) {
      const auto t0 = std::chrono::steady_clock::now();
      by_threads[threads] = parallel_evaluate(prow, fn, ParallelOptions{threads, nullptr});
      walls.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    wall_by_threads[threads] = median(walls);
  }
  bool identical = true;
  for (int i = 0; i < n_par; ++i) identical = identical && by_threads[1][i].detail == by_threads[2][i].detail;
  const double speedup = wall_by_threads[1] / wall_by_threads[2];
  std::printf("parallel: %d trials of %.0f s: 1 thread %.3f s, 2 threads %.3f s (medians of %d): speed-up %.2fx; results %s\n",
              n_par, ps.number("duration_s"), wall_by_threads[1], wall_by_threads[2], quick ? 1 : 3, speedup,
              identical ? "bit-identical" : "DIFFER");
  if (!args.text("out").empty()) {
    auto table = new_result_table(make_run_context({{"repeats", repeats}}, to_json(PhysicsSettings{}), 0, 1));
    table["id"] = "bench_physics";
    table["rows"] = rows;
    table["trial"] = {{"duration_s", ts.number("duration_s")}, {"median_wall_s", trial_wall},
                      {"real_time_factor", tr.walk_time_s / trial_wall}, {"status", to_string(tr.status)}};
    table["parallel"] = {{"trials", n_par}, {"wall_1_thread_s", wall_by_threads[1]}, {"wall_2_threads_s", wall_by_threads[2]},
                         {"speedup", speedup}, {"bit_identical", identical}};
    write_result_table(args.text("out"), table);
  }
  return identical ? 0 : 1;
}

}  // namespace walker
