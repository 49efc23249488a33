#include "experiments/common_options.hpp"

#include <unistd.h>

#include <filesystem>

namespace walker {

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

void require_writable_parent(const std::string& path, const std::string& option) {
  namespace fs = std::filesystem;
  if (path.empty()) throw UsageError(option + ": empty path");
  const fs::path p(path);
  const fs::path parent = p.has_parent_path() ? p.parent_path() : fs::path(".");
  std::error_code ec;
  if (fs::is_directory(p, ec)) throw UsageError(option + ": '" + path + "' is a folder, not a file");
  if (!fs::is_directory(parent, ec)) throw UsageError(option + ": folder '" + parent.string() + "' does not exist");
  if (::access(parent.c_str(), W_OK) != 0) throw UsageError(option + ": folder '" + parent.string() + "' is not writable");
}

}  // namespace walker
