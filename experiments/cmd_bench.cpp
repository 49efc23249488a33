// walker bench: steps per second and real-time factor, alternatives side by side
// in one run. Medians over --repeats runs; one thread.
#include <algorithm>
#include <chrono>
#include <iostream>

#include "core/walk_csv.hpp"
#include "experiments/commands.hpp"
#include "experiments/common_options.hpp"
#include "search/result_table.hpp"
#include "sim/replay.hpp"

namespace walker {

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : (v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]));
}

}  // namespace

int cmd_bench(const Args& argv) {
  const std::vector<OptionSpec> specs = {
      OptionSpec::text("csv", default_walk_csv_path(), "the walk file (replay benchmark)"),
      OptionSpec::number({"repeats", "1", 5, 1, 100, "runs per setting (median reported)"}),
      OptionSpec::text("out", "", "also write the table here (JSON)")};
  const CliArgs args(argv, specs);
  if (print_help_if_asked(args, "walker bench [options]",
                          "Benchmark the physics (open-loop replay of the 26 s walk: sensors, contacts\n"
                          "and servos included) for several stepper/dt settings side by side.",
                          specs))
    return 0;
  const Trajectory walk = trajectory_from_csv(WalkCsv::read(args.text("csv")));
  const int repeats = static_cast<int>(args.number("repeats"));
  struct Setting {
    Stepper stepper;
    int iterations;
    double dt_s;
  };
  const std::vector<Setting> settings = {{Stepper::world_step, 20, 0.01},
                                         {Stepper::world_step, 20, 0.005},
                                         {Stepper::world_step, 20, 0.0025},
                                         {Stepper::quick_step, 20, 0.005},
                                         {Stepper::quick_step, 300, 0.0025}};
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
  if (!args.text("out").empty()) {
    auto table = new_result_table(make_run_context({{"repeats", repeats}}, to_json(PhysicsSettings{}), 0, 1));
    table["id"] = "bench_physics";
    table["rows"] = rows;
    write_result_table(args.text("out"), table);
  }
  return 0;
}

}  // namespace walker
