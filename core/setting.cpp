#include "core/setting.hpp"

#include <algorithm>

#include "core/number_format.hpp"

namespace walker {

Setting Setting::number(std::string name, std::string unit, double default_value, double min_value,
                        double max_value, std::string help) {
  Setting s;
  s.name = std::move(name);
  s.kind = SettingKind::number;
  s.unit = std::move(unit);
  s.default_value = default_value;
  s.min_value = min_value;
  s.max_value = max_value;
  s.help = std::move(help);
  return s;
}

Setting Setting::flag(std::string name, bool default_value, std::string help) {
  Setting s;
  s.name = std::move(name);
  s.kind = SettingKind::flag;
  s.unit = "0/1";
  s.default_value = default_value ? 1.0 : 0.0;
  s.max_value = 1.0;
  s.help = std::move(help);
  return s;
}

Setting Setting::choice(std::string name, std::vector<std::string> choices, std::size_t default_index,
                        std::string help) {
  Setting s;
  s.name = std::move(name);
  s.kind = SettingKind::choice;
  s.unit = "choice";
  s.choices = std::move(choices);
  s.default_value = static_cast<double>(default_index);
  s.max_value = static_cast<double>(s.choices.size()) - 1.0;
  s.integer = true;
  s.help = std::move(help);
  return s;
}

int Setting::choice_index(const std::string& value) const {
  const auto it = std::find(choices.begin(), choices.end(), value);
  return it == choices.end() ? -1 : static_cast<int>(it - choices.begin());
}

std::string Setting::choice_list() const {
  std::string out;
  for (const auto& c : choices) out += (out.empty() ? "" : "|") + c;
  return out;
}

std::string setting_value_text(const Setting& s, double value) {
  switch (s.kind) {
    case SettingKind::number: return shortest_text(value);
    case SettingKind::flag: return value != 0.0 ? "true" : "false";
    case SettingKind::choice: {
      const auto i = static_cast<std::size_t>(value);
      return i < s.choices.size() ? s.choices[i] : "?";
    }
  }
  return "?";
}

std::string format_setting_help(const SettingList& settings) {
  struct Row {
    std::string name, unit, default_value, range, help;
  };
  std::vector<Row> rows;
  std::size_t name_w = 0, unit_w = 0, default_w = 0, range_w = 0;
  for (const auto& s : settings) {
    Row r;
    r.name = s.name;
    r.unit = "[" + s.unit + "]";
    r.default_value = setting_value_text(s, s.default_value);
    if (s.kind == SettingKind::number)
      r.range = "[" + shortest_text(s.min_value) + ", " + shortest_text(s.max_value) + "]";
    else if (s.kind == SettingKind::choice)
      r.range = s.choice_list();
    r.help = s.help + (s.owner.empty() || s.kind == SettingKind::flag ? "" : " (needs --" + s.owner + ")");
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
    while (!out.empty() && out.back() == ' ') out.pop_back();
    out += "\n";
  }
  return out;
}

}  // namespace walker
