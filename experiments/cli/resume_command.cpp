#include "experiments/cli/resume_command.hpp"

namespace walker {
namespace {

std::string shell_quoted(const std::string& a) {
  if (!a.empty() && a.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-_./=,:+@%") ==
                        std::string::npos)
    return a;
  std::string q = "'";
  for (char c : a) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

bool command_resumes(const std::string& command) {
  return command == "reproduce" || command == "sweep" || command == "fidelity";
}

std::string resume_command_line(const std::string& command, const Args& args) {
  if (!command_resumes(command)) return "";
  std::string line = "walker " + command;
  bool has_resume = false;
  for (const auto& a : args) {
    if (a == "--force") continue;  // the checkpoint is what we want to keep
    if (a == "--resume") has_resume = true;
    line += " " + shell_quoted(a);
  }
  return has_resume ? line : line + " --resume";
}

}  // namespace walker
