#include "experiments/report/table_trials.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "core/config_reader.hpp"
#include "core/usage_error.hpp"
#include "core/number_format.hpp"
#include "sim/measure_registry.hpp"

namespace walker {

namespace {

using ojson = nlohmann::ordered_json;
constexpr double kTrialsNaN = std::numeric_limits<double>::quiet_NaN();

// A cell of one trial before the columns are known.
struct TrialCell {
  TrialCellType type = TrialCellType::number;
  double number = kTrialsNaN;
  std::string text;
};
using TrialLine = std::map<std::string, TrialCell>;

// A measured number as tables write it: a number, "inf" (walked the whole trial), or null with
// an optional "<key>_status" ("nan", "inf", "-inf").
double table_number(const ojson& holder, const std::string& key) {
  const auto it = holder.find(key);
  if (it == holder.end() || it->is_null()) {
    const auto st = holder.find(key + "_status");
    if (st != holder.end() && st->is_string()) {
      const std::string s = st->get<std::string>();
      if (s == "inf") return std::numeric_limits<double>::infinity();
      if (s == "-inf") return -std::numeric_limits<double>::infinity();
    }
    return kTrialsNaN;
  }
  if (it->is_number()) return it->get<double>();
  if (it->is_string() && it->get<std::string>() == "inf") return std::numeric_limits<double>::infinity();
  return kTrialsNaN;
}

TrialCell number_cell(double v) {
  TrialCell c;
  c.number = v;
  return c;
}

TrialCell text_cell(const std::string& s) {
  TrialCell c;
  c.type = TrialCellType::text;
  c.text = s;
  return c;
}

// A row's setup as settings (name -> cell); `where` names it in errors.
TrialLine setup_cells(const ojson& setup, const std::string& file, const std::string& where) {
  if (!setup.is_object()) throw ConfigError(file, where, "missing or not an object (not a table of this workbench)");
  TrialLine out;
  for (const auto& [section, values] : setup.items()) {
    if (!values.is_object()) throw ConfigError(file, where + "." + section, "not an object");
    for (const auto& [name, v] : values.items()) {
      const Setting* s = trial_registry()->find(name);
      if (!s) throw ConfigError(file, where + "." + section + "." + name, "unknown setting");
      TrialCell c;
      if (s->kind == SettingKind::number && v.is_number()) {
        c.number = v.get<double>();
      } else if (s->kind == SettingKind::flag && v.is_boolean()) {
        c.type = TrialCellType::flag;
        c.number = v.get<bool>() ? 1.0 : 0.0;
      } else if (s->kind == SettingKind::choice && v.is_string()) {
        c = text_cell(v.get<std::string>());
      } else {
        throw ConfigError(file, where + "." + section + "." + name, "a value of the wrong type: " + v.dump());
      }
      out[name] = c;
    }
  }
  return out;
}

const ojson& table_member(const ojson& obj, const std::string& key, const std::string& file, const std::string& where) {
  const auto it = obj.find(key);
  if (it == obj.end()) throw ConfigError(file, where.empty() ? key : where + "." + key, "missing (not a table of this workbench)");
  return *it;
}

std::string table_row_path(std::size_t i) { return "rows[" + std::to_string(i) + "]"; }

bool is_measure_name(const std::string& key) { return find_measure(key) != nullptr; }

// One trial per repeat (trials), per grid speed (best_frequency) or per row (stand).
std::vector<std::pair<std::size_t, ojson>> trials_of_row(const ojson& row, const std::string& kind,
                                                         const std::string& file, const std::string& at) {
  std::vector<std::pair<std::size_t, ojson>> out;
  if (kind == "stand") {
    const ojson& result = table_member(row, "result", file, at);
    if (!result.is_object()) throw ConfigError(file, at + ".result", "not an object");
    ojson t = result;
    if (row.contains("status")) t["status"] = row["status"];
    out.emplace_back(0, t);
    return out;
  }
  const ojson& list = table_member(row, kind == "best_frequency" ? "sweep" : "repeats", file, at);
  if (!list.is_array() || list.empty())
    throw ConfigError(file, at + (kind == "best_frequency" ? ".sweep" : ".repeats"), "missing or empty");
  for (std::size_t k = 0; k < list.size(); ++k) {
    if (!list[k].is_object())
      throw ConfigError(file, at + (kind == "best_frequency" ? ".sweep[" : ".repeats[") + std::to_string(k) + "]",
                        "not an object");
    out.emplace_back(k, list[k]);
  }
  return out;
}

std::string table_kind(const ojson& table, const std::string& file) {
  if (!table.is_object() || !table.contains("rows") || !table["rows"].is_array() || !table.contains("id")) {
    std::string what = "not a result table of walker reproduce or walker sweep (no id and rows)";
    if (table.is_object() && table.contains("history") && table.contains("best"))
      what = "an optimisation's output, not a table of trials (its winner: #/best_setup)";
    throw ConfigError(file, "", what);
  }
  const std::string kind = table.value("kind", "trials");
  if (kind != "trials" && kind != "stand" && kind != "best_frequency")
    throw ConfigError(file, "kind", "'" + kind + "' is no table kind (trials, stand, best_frequency)");
  return kind;
}

}  // namespace

ojson read_table_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path, "", std::string("cannot read it (") + std::strerror(errno) + ")");
  std::ostringstream text;
  text << in.rdbuf();
  try {
    return ojson::parse(text.str());
  } catch (const nlohmann::json::exception& e) {
    throw ConfigError(path, "", std::string("not JSON (") + e.what() + ")");
  }
}

const TrialColumn* TrialTable::find(const std::string& name) const {
  for (const TrialColumn& c : columns)
    if (c.name == name) return &c;
  return nullptr;
}

TrialTable table_trials(const ojson& table, const std::string& file) {
  TrialTable out;
  out.kind = table_kind(table, file);
  out.id = table.value("id", "");
  out.measure = table.value("measure", "walk_time_s");
  const std::string thesis_column = "thesis_" + out.measure;
  bool any_thesis = table.contains("thesis");
  std::vector<TrialLine> lines;
  std::vector<std::string> measured;  // non-registry numbers (stand rows), in order of appearance
  std::set<std::string> measured_seen;
  const ojson& rows = table["rows"];
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const ojson& row = rows[i];
    const std::string at = table_row_path(i);
    if (!row.is_object()) throw ConfigError(file, at, "not an object");
    const TrialLine settings = setup_cells(table_member(row, "setup", file, at), file, at + ".setup");
    const std::string label = row.value("label", "");
    double thesis = kTrialsNaN;
    if (row.contains("compare") && row["compare"].is_object()) {
      thesis = table_number(row["compare"], "thesis");
      any_thesis = any_thesis || !row["compare"].value("thesis", ojson()).is_null();
    }
    for (const auto& [k, t] : trials_of_row(row, out.kind, file, at)) {
      TrialLine line = settings;
      line["row"] = number_cell(static_cast<double>(i));
      line["label"] = text_cell(label);
      line["trial"] = number_cell(static_cast<double>(k));
      line["status"] = text_cell(t.value("status", row.value("status", "")));
      if (t.contains("fall_cause") && t["fall_cause"].is_string()) line["fall_cause"] = text_cell(t["fall_cause"].get<std::string>());
      line[thesis_column] = number_cell(thesis);
      if (out.kind == "trials") line["start_phase_rad"] = number_cell(table_number(t, "start_phase_rad"));
      if (out.kind == "best_frequency") line["speed"] = number_cell(table_number(t, "speed"));
      for (const auto& [key, v] : t.items()) {
        if (key == "status" || key == "fall_cause" || key == "start_phase_rad" || key == "speed") continue;
        if (key.size() > 7 && key.compare(key.size() - 7, 7, "_status") == 0) continue;
        if (!(v.is_number() || v.is_null() || v == "inf")) continue;
        if (!is_measure_name(key) && measured_seen.insert(key).second) measured.push_back(key);
        line[key] = number_cell(table_number(t, key));
      }
      lines.push_back(std::move(line));
    }
  }
  out.trials = lines.size();

  std::vector<std::pair<std::string, TrialCellType>> names = {
      {"row", TrialCellType::number}, {"label", TrialCellType::text}, {"trial", TrialCellType::number},
      {"status", TrialCellType::text}, {"fall_cause", TrialCellType::text}};
  auto held_by_any = [&](const std::string& name) {
    for (const TrialLine& l : lines)
      if (l.count(name)) return true;
    return false;
  };
  if (!held_by_any("fall_cause")) names.pop_back();
  for (const Measure& m : measure_registry())
    if (held_by_any(m.name)) names.push_back({m.name, TrialCellType::number});
  for (const std::string& n : measured) names.push_back({n, TrialCellType::number});
  if (any_thesis) names.push_back({thesis_column, TrialCellType::number});
  for (const Setting& s : trial_registry()->settings())
    if (held_by_any(s.name))
      names.push_back({s.name, s.kind == SettingKind::number ? TrialCellType::number
                               : s.kind == SettingKind::flag ? TrialCellType::flag
                                                             : TrialCellType::text});
  for (const auto& [name, type] : names) {
    TrialColumn c;
    c.name = name;
    c.type = type;
    for (const TrialLine& l : lines) {
      const auto it = l.find(name);
      const bool here = it != l.end();
      c.present.push_back(here);
      if (type == TrialCellType::text) c.texts.push_back(here ? it->second.text : std::string());
      else c.numbers.push_back(here ? it->second.number : kTrialsNaN);
    }
    out.columns.push_back(std::move(c));
  }
  return out;
}

namespace {

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char ch : s) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return q + "\"";
}

std::string csv_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return shortest_text(v);
}

}  // namespace

std::string trials_csv(const TrialTable& t) {
  std::ostringstream o;
  for (std::size_t c = 0; c < t.columns.size(); ++c) o << (c ? "," : "") << csv_field(t.columns[c].name);
  o << "\n";
  for (std::size_t r = 0; r < t.trials; ++r) {
    for (std::size_t c = 0; c < t.columns.size(); ++c) {
      const TrialColumn& col = t.columns[c];
      if (c) o << ",";
      if (!col.present[r]) continue;
      if (col.type == TrialCellType::text) o << csv_field(col.texts[r]);
      else if (col.type == TrialCellType::flag) o << (col.numbers[r] != 0.0 ? "true" : "false");
      else o << csv_number(col.numbers[r]);
    }
    o << "\n";
  }
  return o.str();
}

TrialSetup table_trial_setup(const ojson& table, std::size_t row, std::size_t trial, const std::string& file) {
  const std::string kind = table_kind(table, file);
  const ojson& rows = table["rows"];
  if (row >= rows.size())
    throw ConfigError(file, "rows", "the table has " + std::to_string(rows.size()) + " rows, not row " + std::to_string(row));
  const std::string at = table_row_path(row);
  const ojson& r = rows[row];
  if (!r.is_object()) throw ConfigError(file, at, "not an object");
  const auto trials = trials_of_row(r, kind, file, at);
  if (trial >= trials.size())
    throw ConfigError(file, at + (kind == "best_frequency" ? ".sweep" : ".repeats"),
                      "row " + std::to_string(row) + " has " + std::to_string(trials.size()) + " trials (0 to " +
                          std::to_string(trials.size() - 1) + "), not " + std::to_string(trial));
  const ojson& setup = table_member(r, "setup", file, at);
  if (!setup.is_object()) throw ConfigError(file, at + ".setup", "not an object");
  ConfigReader cfg(nlohmann::json::parse(setup.dump()), file + "#/rows/" + std::to_string(row) + "/setup");
  TrialSetup s = read_trial_setup(cfg);
  cfg.finish();
  const ojson& t = trials[trial].second;
  const std::string key = kind == "best_frequency" ? "speed" : kind == "trials" ? "start_phase_rad" : "";
  if (!key.empty()) {
    const double v = table_number(t, key);
    try {
      s.set(key, v);
    } catch (const std::invalid_argument& e) {
      throw ConfigError(file, at + (kind == "best_frequency" ? ".sweep[" : ".repeats[") + std::to_string(trial) + "]." + key,
                        e.what());
    }
  }
  return s;
}

TrialSetup read_table_trial(const std::string& reference, std::size_t trial) {
  static const std::regex row_ref(R"(^(.+)#/rows/([0-9]+)(/setup)?$)");
  std::smatch m;
  if (!std::regex_match(reference, m, row_ref))
    throw UsageError("--repeat picks a trial of a table row: give --config TABLE.json#/rows/N/setup (got '" + reference + "')");
  const std::string file = m[1].str();
  const ojson table = read_table_file(file);
  return table_trial_setup(table, std::stoul(m[2].str()), trial, file);
}

}  // namespace walker
