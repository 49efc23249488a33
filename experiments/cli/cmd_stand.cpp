// walker stand: the static force-sum check (thesis 3.1).
#include <cmath>
#include <iostream>

#include "experiments/cli/commands.hpp"
#include "experiments/cli/common_options.hpp"
#include "experiments/cli/setup_options.hpp"
#include "search/result_table.hpp"
#include "sim/stand.hpp"

namespace walker {

int cmd_stand(const Args& argv) {
  const auto specs = concat({OptionSpec::number({"seconds", "s", 10.0, 0.1, 3600, "how long to stand"}),
                             OptionSpec::number({"gravity_mps2", "m/s^2", 9.81, 0.1, 50, "gravity magnitude"}),
                             OptionSpec::number({"slope_deg", "deg", 0.0, -30, 30, "gravity tilt in the sagittal plane"}),
                             OptionSpec::flag("json", "print the result as JSON")},
                            setup_options({"physics"}));
  const CliArgs args(argv, specs);
  if (print_help_if_asked(args, "walker stand [options]",
                          "Stand still in the walk's crouch and report total mass and the eight sole\n"
                          "sensors (mean over the last second). Their sum should be m g.",
                          specs))
    return 0;
  StandOptions o;
  o.seconds = args.number("seconds");
  o.gravity_mps2 = args.number("gravity_mps2");
  o.slope_rad = args.number("slope_deg") * M_PI / 180.0;
  const PhysicsSettings physics = physics_from_args(args);
  const StandResult r = run_stand(hoap2_model(), physics, o);
  if (args.flag("json")) {
    nlohmann::ordered_json j;
    j["total_mass_kg"] = r.total_mass_kg;
    j["weight_N"] = r.weight_N;
    nlohmann::ordered_json sensors;
    for (int k = 0; k < 8; ++k) sensors["S" + std::to_string(k)] = r.sole_force_N[k];
    j["sole_force_N"] = sensors;
    j["sum_force_N"] = r.sum_force_N;
    j["sum_over_weight"] = r.sum_force_N / r.weight_N;
    j["cop_m"] = {r.cop_x_m, r.cop_y_m};
    j["com_m"] = {r.com_x_m, r.com_y_m, r.com_z_m};
    j["finite"] = r.finite;
    j["seconds"] = o.seconds;
    j["physics"] = to_json(physics);
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf("total mass %.4f kg, weight %.3f N\n", r.total_mass_kg, r.weight_N);
    for (int k = 0; k < 8; ++k) std::printf("  S%d %7.3f N%s\n", k, r.sole_force_N[k], k == 3 ? "   (left foot S0-S3)" : k == 7 ? "   (right foot S4-S7)" : "");
    std::printf("sum %.3f N = %.4f m g\n", r.sum_force_N, r.sum_force_N / r.weight_N);
  }
  return r.finite ? 0 : 1;
}

}  // namespace walker
