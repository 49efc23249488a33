#pragma once
// Helpers shared by several subcommands.
#include <iostream>
#include <string>
#include <vector>

#include "experiments/cli_args.hpp"

namespace walker {

// Prints the help text and returns true when --help was given.
bool print_help_if_asked(const CliArgs& args, const std::string& usage, const std::string& summary,
                         const std::vector<OptionSpec>& specs);

std::vector<OptionSpec> concat(std::vector<OptionSpec> a, const std::vector<OptionSpec>& b);

// An output file's folder must exist: a mistyped path is an error (UsageError naming the
// option), never a folder created somewhere. Checked before any work.
void require_writable_parent(const std::string& path, const std::string& option);

}  // namespace walker
