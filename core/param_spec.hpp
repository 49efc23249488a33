#pragma once
// One description per parameter: the same name in code, config, results and --help.
#include <string>
#include <vector>

namespace walker {

struct ParamSpec {
  std::string name;        // e.g. "B_ankle", "slope_deg", "duration_s"
  std::string unit;        // e.g. "rad/N", "deg", "s", "1" for dimensionless
  double default_value;
  double min_value;        // inclusive bounds enforced by the config reader
  double max_value;
  std::string help;        // one line
};

using ParamSpecList = std::vector<ParamSpec>;

// "  name  [unit]  default  range  help" lines, for --help output.
std::string format_param_help(const ParamSpecList& specs);

}  // namespace walker
