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

// `--only a,b`: the ids in order; an empty id ("", "a,,b", "a,"), or an id given twice, is a
// UsageError naming --only.
std::vector<std::string> split_only_ids(const std::string& list);

// A command's own output folder (`--out DIR`): it may be missing, but then its parent must
// exist; it must not be a file; it must be writable. Creates nothing: call it before any work,
// and make_out_folder() when there is something to write. Throws UsageError naming the option.
void require_out_folder(const std::string& dir, const std::string& option);

// Creates the output folder checked by require_out_folder (only the folder itself, never its
// parents) and returns dir.
const std::string& make_out_folder(const std::string& dir, const std::string& option);

}  // namespace walker
