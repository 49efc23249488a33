#include "experiments/common_options.hpp"

namespace walker {

std::vector<OptionSpec> physics_options() {
  const PhysicsSettings defaults;
  return {OptionSpec::number({"dt_s", "s", defaults.dt_s, 1e-5, 0.05, "physics step"}),
          OptionSpec::text("stepper", to_string(defaults.stepper), "world_step or quick_step"),
          OptionSpec::number({"quick_step_iterations", "1", 20, 1, 1000, "iterations of dWorldQuickStep"})};
}

PhysicsSettings read_physics(const CliArgs& args) {
  PhysicsSettings p;
  p.dt_s = args.number("dt_s");
  p.quick_step_iterations = static_cast<int>(args.number("quick_step_iterations"));
  try {
    p.stepper = stepper_from_string(args.text("stepper"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--stepper: ") + e.what());
  }
  return p;
}

bool print_help_if_asked(const CliArgs& args, const std::string& usage, const std::string& summary,
                         const std::vector<OptionSpec>& specs) {
  if (!args.help()) return false;
  std::cout << format_help(usage, summary, specs);
  return true;
}

std::vector<OptionSpec> concat(std::vector<OptionSpec> a, const std::vector<OptionSpec>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace walker
