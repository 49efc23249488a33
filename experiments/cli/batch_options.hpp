#pragma once
// The options reproduce and sweep share: gait, output folder, threads, repeats, quick, resume,
// force, figures, and the model settings that apply to every row.
#include <string>
#include <vector>

#include "experiments/cli/cli_args.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/studies/reproduction.hpp"

namespace walker {

std::vector<OptionSpec> batch_options(const BatchRequest& defaults);

// Fills the request from the parsed options; `argv` and `name` make the command line of the
// report. Throws UsageError naming the option.
void read_batch_options(const CliArgs& args, const Args& argv, const std::string& name, BatchRequest& request);

}  // namespace walker
