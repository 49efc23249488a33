// walker replay: the real HOAP-2 walk played open loop on the model.
#include <cmath>
#include <iostream>

#include "core/walk_csv.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/cli/common_options.hpp"
#include "experiments/cli/setup_options.hpp"
#include "sim/replay.hpp"

namespace walker {

int cmd_replay(const Args& argv) {
  const ReplayOptions d;
  const auto specs = concat({OptionSpec::text("csv", default_walk_csv_path(), "the walk file"),
                             OptionSpec::number({"speed", "1", 1.0, 0.05, 5, "time-scale of the file's clock"}),
                             OptionSpec::number({"wait_s", "s", d.wait_s, 0, 60, "hold the zero pose first (Webots sample: 2.5 s)"}),
                             OptionSpec::number({"control_step_s", "s", d.control_step_s, 1e-4, 1, "row sampling (Webots sample: 50 ms)"}),
                             OptionSpec::number({"gravity_mps2", "m/s^2", 9.81, 0.1, 50, "gravity magnitude"}),
                             OptionSpec::number({"slope_deg", "deg", 0.0, -30, 30, "gravity tilt"}),
                             OptionSpec::flag("json", "print the result as JSON")},
                            setup_options({"physics"}));
  const CliArgs args(argv, specs);
  if (print_help_if_asked(args, "walker replay [options]",
                          "Replay the real walk trajectories open loop and report walk time,\n"
                          "distance and whether and when the robot fell.",
                          specs))
    return 0;
  const WalkCsv csv = WalkCsv::read(args.text("csv"));
  ReplayOptions o;
  o.speed = args.number("speed");
  o.wait_s = args.number("wait_s");
  o.control_step_s = args.number("control_step_s");
  o.gravity_mps2 = args.number("gravity_mps2");
  o.slope_rad = args.number("slope_deg") * M_PI / 180.0;
  const PhysicsSettings physics = physics_from_args(args);
  const ReplayResult r = run_replay(hoap2_model(), physics, trajectory_from_csv(csv), o);
  if (args.flag("json")) {
    nlohmann::ordered_json j = {{"csv", csv.path()}, {"speed", o.speed}, {"fell", r.fell},
                                {"fall_time_s", r.fell ? nlohmann::ordered_json(r.fall_time_s) : nlohmann::ordered_json(nullptr)},
                                {"fall_cause", r.fall_cause}, {"played_s", r.played_s},
                                {"file_s", csv.t_s().back()}, {"distance_m", r.distance_m},
                                {"lateral_m", r.lateral_m}, {"final_heading_rad", r.final_heading_rad},
                                {"max_tilt_rad", r.max_tilt_rad}, {"physics", to_json(physics)}};
    std::cout << j.dump(2) << "\n";
  } else if (r.fell) {
    std::printf("fell after %.2f s (%s), %.2f s of the %.2f s file played, distance %.3f m\n", r.fall_time_s,
                r.fall_cause.c_str(), r.played_s, csv.t_s().back(), r.distance_m);
  } else {
    std::printf("walked the whole file (%.2f s) without falling: distance %.3f m, lateral %.3f m, heading %.3f rad\n",
                r.played_s, r.distance_m, r.lateral_m, r.final_heading_rad);
  }
  return 0;
}

}  // namespace walker
