#pragma once
// The trial settings (sim/trial_setup.hpp) as command-line options, and reading a whole setup
// from a file: the one place where the CLI meets the setup schema.
#include <string>
#include <vector>

#include "experiments/cli/cli_args.hpp"
#include "sim/setup_file.hpp"
#include "sim/trial_setup.hpp"

namespace walker {

// One option per setting of these sections (all sections when empty), in registry order.
std::vector<OptionSpec> setup_options(const std::vector<std::string>& sections = {});

// The sections that make "the model" rather than an experiment's row: readings, scales,
// controller, physics. Batch commands (reproduce, sweep) take them as overrides for every row.
const std::vector<std::string>& model_sections();

// Sets every option of these sections (all when empty) that args holds; throws UsageError
// naming the option for a value the setting refuses.
void apply_setup_options(const CliArgs& args, TrialSetup& setup, const std::vector<std::string>& sections = {});

// The physics of the physics options in args (profile, dt_s, stepper, contact, servo), for the
// commands that run the model without the controller (stand, replay).
PhysicsSettings physics_from_args(const CliArgs& args);

}  // namespace walker
