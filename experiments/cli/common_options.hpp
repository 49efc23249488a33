#pragma once
// Helpers shared by several subcommands.
#include <iostream>
#include <string>
#include <vector>

#include "core/earlier_results.hpp"
#include "core/output_folder.hpp"
#include "experiments/cli/cli_args.hpp"

namespace walker {

// Prints the help text and returns true when --help was given.
bool print_help_if_asked(const CliArgs& args, const std::string& usage, const std::string& summary,
                         const std::vector<OptionSpec>& specs);

std::vector<OptionSpec> concat(std::vector<OptionSpec> a, const std::vector<OptionSpec>& b);

// `--only a,b`: the ids in order; an empty id ("", "a,,b", "a,"), or an id given twice, is a
// UsageError naming --only.
std::vector<std::string> split_only_ids(const std::string& list);

}  // namespace walker
