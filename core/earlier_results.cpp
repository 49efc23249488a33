#include "core/earlier_results.hpp"

#include <sys/stat.h>

#include <fstream>
#include <sstream>

#include "core/config_reader.hpp"
#include "core/usage_error.hpp"

namespace walker {

int result_quick_marker(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return -1;
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  try {
    const nlohmann::json doc = parse_json_text(text.str(), path);
    for (const nlohmann::json* j : {&doc, doc.is_object() && doc.contains("settings") ? &doc["settings"] : nullptr})
      if (j && j->is_object() && j->contains("quick") && (*j)["quick"].is_boolean()) return (*j)["quick"].get<bool>() ? 1 : 0;
    return -1;
  } catch (const std::exception&) {
    return -1;  // not a result of this workbench: no marker
  }
}

void require_no_earlier_results(const std::vector<std::string>& paths, bool force, bool quick, const std::string& option) {
  if (force) return;
  for (const std::string& p : paths) {
    struct stat st {};
    if (::lstat(p.c_str(), &st) != 0) continue;
    if (quick && result_quick_marker(p) == 0)
      throw UsageError(option + ": '" + p + "' holds a full run's result, which this --quick run would replace by a quick one; "
                       "add --force to replace it, or choose another " + option);
    throw UsageError(option + ": '" + p + "' holds the result of an earlier run; add --force to replace it, or choose another " +
                     option);
  }
}

}  // namespace walker
