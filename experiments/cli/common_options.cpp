#include "experiments/cli/common_options.hpp"

#include <algorithm>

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

std::vector<std::string> split_only_ids(const std::string& list) {
  std::vector<std::string> ids;
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = list.find(',', begin);
    const std::string id = list.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin);
    if (id.empty()) throw UsageError("--only: an empty id in '" + list + "'");
    if (std::find(ids.begin(), ids.end(), id) != ids.end()) throw UsageError("--only: '" + id + "' given twice");
    ids.push_back(id);
    if (comma == std::string::npos) return ids;
    begin = comma + 1;
  }
}

}  // namespace walker
