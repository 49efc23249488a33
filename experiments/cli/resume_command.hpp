#pragma once
// The command line that continues an interrupted batch run, for the Ctrl-C message.
#include <string>

#include "experiments/cli/commands.hpp"

namespace walker {

// True for the commands that keep a checkpoint and take --resume (reproduce, sweep, fidelity).
bool command_resumes(const std::string& command);

// "walker <command> <args> --resume" (without --force, with --resume once, each argument
// quoted for a POSIX shell when it needs it); "" for a command that keeps no checkpoint.
std::string resume_command_line(const std::string& command, const Args& args);

}  // namespace walker
