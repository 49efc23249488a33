#include "core/param_spec.hpp"

#include <algorithm>

#include "core/number_format.hpp"

namespace walker {
std::string format_param_help(const ParamSpecList& specs) {
  struct Row {
    std::string name, unit, default_value, range, help;
  };
  std::vector<Row> rows;
  std::size_t name_w = 0, unit_w = 0, default_w = 0, range_w = 0;
  for (const auto& s : specs) {
    Row r{s.name, "[" + s.unit + "]", shortest_text(s.default_value),
          "[" + shortest_text(s.min_value) + ", " + shortest_text(s.max_value) + "]", s.help};
    name_w = std::max(name_w, r.name.size());
    unit_w = std::max(unit_w, r.unit.size());
    default_w = std::max(default_w, r.default_value.size());
    range_w = std::max(range_w, r.range.size());
    rows.push_back(std::move(r));
  }
  std::string out;
  for (const auto& r : rows) {
    out += "  " + padded_text(r.name, name_w) + "  " + padded_text(r.unit, unit_w) + "  " + padded_text(r.default_value, default_w) + "  " +
           padded_text(r.range, range_w) + "  " + r.help;
    // No trailing blanks when the help text is empty.
    while (!out.empty() && out.back() == ' ') out.pop_back();
    out += "\n";
  }
  return out;
}

}  // namespace walker
