#pragma once
// Options shared by several subcommands.
#include <iostream>
#include <vector>

#include "experiments/cli_args.hpp"
#include "sim/physics_settings.hpp"

namespace walker {

// --dt_s and --stepper.
std::vector<OptionSpec> physics_options();
PhysicsSettings read_physics(const CliArgs& args);

// Prints the help text and returns true when --help was given.
bool print_help_if_asked(const CliArgs& args, const std::string& usage, const std::string& summary,
                         const std::vector<OptionSpec>& specs);

std::vector<OptionSpec> concat(std::vector<OptionSpec> a, const std::vector<OptionSpec>& b);

}  // namespace walker
