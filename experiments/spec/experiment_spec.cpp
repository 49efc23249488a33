#include "experiments/spec/experiment_spec.hpp"

#include <algorithm>
#include <map>
#include <set>

#include "core/config_reader.hpp"
#include "core/number_format.hpp"
#include "core/reflex_registry.hpp"
#include "experiments/spec/findings.hpp"
#include "experiments/spec/sweep_axes.hpp"
#include "sim/measure_registry.hpp"

namespace walker {

const char* to_string(SpecKind k) {
  switch (k) {
    case SpecKind::trials: return "trials";
    case SpecKind::stand: return "stand";
    case SpecKind::best_frequency: return "best_frequency";
  }
  return "?";
}

const std::vector<std::string>& spec_measures() {
  static const std::vector<std::string> m = measure_names();
  return m;
}

const std::vector<std::string>& reserved_table_ids() {
  static const std::vector<std::string> ids = {"REPORT",        "records",   "fidelity", "scaling_laws",
                                               "physics_study", "reproduce", "ensemble", "finding_searches"};
  return ids;
}

namespace {

// Starts with a letter or digit: a leading '.' would hide the outputs (and '..' leave the folder).
bool valid_id(const std::string& id) {
  if (id.empty() || id.size() > 100 || !std::isalnum(static_cast<unsigned char>(id[0]))) return false;
  for (char c : id)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) return false;
  return true;
}

std::string id_in_lower_case(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Text that goes into one Markdown table cell or heading: no '|' (a column break) and no line
// break or other control character.
bool one_line_cell(const std::string& text) {
  for (char c : text)
    if (c == '|' || static_cast<unsigned char>(c) < 0x20 || c == 0x7f) return false;
  return true;
}

// The settings a stand row reads: the physics that the stand runs under and the gravity vector;
// everything else (the CPG, the reflexes, the condition's speed...) never acts in a stand.
bool read_by_stand(const Setting& s) {
  return (s.section == "physics" && s.name != "sensor_delay_steps") || s.name == "gravity_mps2" || s.name == "slope_deg";
}

// A row's values that its kind never reads: a stand reads read_by_stand(); best_frequency sets
// the speed from its grid.
std::string unread_by_kind(SpecKind kind, const std::string& name) {
  if (kind == SpecKind::stand && !read_by_stand(*trial_registry()->find(name)))
    return "a stand spec reads only the physics, gravity_mps2 and slope_deg settings (and a row's pose and seconds)";
  if (kind == SpecKind::best_frequency && name == "speed") return "a best_frequency spec sets the speed from its frequency_grid";
  return "";
}

// The trials a row runs, as a key: every setting's value and, for a stand, the pose and the
// seconds; -0.0 read as 0.0 (the same trial).
std::vector<double> row_trial_key(const TrialSetup& t, const SpecRow& row, SpecKind kind) {
  std::vector<double> key;
  for (const Setting& st : t.registry().settings()) key.push_back(t.value(st.name) + 0.0);
  if (kind == SpecKind::stand) {
    for (int d = 0; d < kDofCount; ++d) key.push_back(row.pose_set[d] ? row.pose_rad[d] + 0.0 : -1e300);
    key.push_back(row.stand_seconds);
  }
  return key;
}

// "B_ankle=0.2, knee=true"
std::string auto_label(const std::vector<std::pair<std::string, double>>& values) {
  std::string out;
  for (const auto& [name, v] : values)
    out += (out.empty() ? "" : ", ") + name + "=" + setting_value_text(*trial_registry()->find(name), v);
  return out.empty() ? "base" : out;
}

// Checks one value against its setting and returns it as stored (choices as their index).
double checked_value(ConfigReader& row, const std::string& key, const nlohmann::json& value) {
  if (!trial_registry()->find(key)) row.fail(key, "unknown setting (walker run --help lists them)");
  TrialSetup scratch;
  try {
    scratch.set_json(key, value);
  } catch (const std::invalid_argument& e) {
    row.fail(key, e.what());
  }
  return scratch.value(key);
}

std::string swept_list(const ExperimentSpec& s) {
  std::string list;
  for (const std::string& n : s.swept) list += (list.empty() ? "" : ", ") + n;
  return list.empty() ? "none" : list;
}

// "figure": {"x": a swept number setting, "series": a swept setting or a list of them, "log_x":
// bool}, each checked against the rows; kept as written.
nlohmann::json read_spec_figure(ConfigReader f, const ExperimentSpec& s) {
  auto swept = [&](const std::string& n) { return std::find(s.swept.begin(), s.swept.end(), n) != s.swept.end(); };
  std::string x;
  if (f.has("x")) {
    x = f.string("x", "");
    const Setting* st = trial_registry()->find(x);
    if (!swept(x) || !st || st->kind != SettingKind::number)
      f.fail("x", "'" + x + "' is not a number setting the rows vary (they vary: " + swept_list(s) + ")");
  }
  std::vector<std::string> series;
  if (f.has("series")) {
    series = f.node().at("series").is_array() ? f.strings("series") : std::vector<std::string>{f.string("series", "")};
    for (const std::string& n : series) {
      if (!swept(n)) f.fail("series", "'" + n + "' is not a setting the rows vary (they vary: " + swept_list(s) + ")");
      if (n == x) f.fail("series", "'" + n + "' is the x axis already");
    }
  }
  const bool log_x = f.boolean("log_x", false);
  if (log_x && f.has("log_x")) {
    if (x.empty()) f.fail("log_x", "name the x setting too (\"x\")");
    for (const SpecRow& r : s.rows)
      for (const auto& [name, v] : r.values)
        if (name == x && !(v > 0.0)) f.fail("log_x", "a log axis needs " + x + " > 0 (row '" + r.label + "' has " + shortest_text(v) + ")");
  }
  return f.node();
}

}  // namespace

nlohmann::json read_spec_base(ConfigReader& cfg) {
  ConfigReader base = cfg.child("base");
  TrialSetup check;
  check.read(base);
  return base.node();
}

TrialSetup apply_spec_base(const TrialSetup& model, const nlohmann::json& base, const std::string& file) {
  TrialSetup s = model;
  ConfigReader reader(base.is_object() ? base : nlohmann::json::object(), file);
  s.read(reader);
  return s;
}

ExperimentSpec experiment_spec_from_json(const nlohmann::json& doc, const std::string& file) {
  ConfigReader cfg(doc, file);
  // The optional sections, declared up front so that an unknown key's message lists them too.
  cfg.allow({"thesis", "sweep", "findings", "figure"});
  ExperimentSpec s;
  s.path = file;
  s.source = cfg.node();
  cfg.require("id");
  s.id = cfg.string("id", "");
  if (!valid_id(s.id))
    cfg.fail("id", "use letters, digits, '_', '-' and '.' only, starting with a letter or digit (it names the output files)");
  for (const std::string& r : reserved_table_ids())
    if (id_in_lower_case(s.id) == id_in_lower_case(r))
      cfg.fail("id", "'" + s.id + "' is reserved: it names a file the commands write beside the tables (" + r + ".*)");
  s.title = cfg.string("title", "");
  if (!one_line_cell(s.title)) cfg.fail("title", "one line without '|' (it heads the table in the report)");
  const std::string kind = cfg.string("kind", "trials", {"trials", "stand", "best_frequency"});
  s.kind = kind == "trials" ? SpecKind::trials : kind == "stand" ? SpecKind::stand : SpecKind::best_frequency;
  s.about = cfg.string("about", "");
  s.assumptions = cfg.strings("assumptions");
  s.base = read_spec_base(cfg);
  s.measure = cfg.string("measure", "walk_time_s", spec_measures());
  // A trial's measure needs trials; a row's, the kind whose runner computes it.
  const Measure& measure = *find_measure(s.measure);
  const std::string needs = measure.scope == MeasureScope::trial ? "trials" : measure.spec_kind;
  if (kind != needs)
    cfg.fail("measure", s.measure + " is computed only in specs of kind " + needs + " (this spec's kind is " + kind + ")");
  s.repeats = cfg.integer("repeats", 0, 0, 64);
  if (cfg.has("thesis")) {
    ConfigReader t = cfg.child("thesis");
    t.require("table");
    s.thesis_table = t.string("table", "");
    s.thesis_key_given = t.has("key");
    s.thesis_key = t.string("key", s.measure);
  }
  s.frequency_grid = cfg.numbers("frequency_grid", {}, 0.05, 5.0);
  if (s.kind == SpecKind::best_frequency && s.frequency_grid.empty())
    cfg.fail("frequency_grid", "a best_frequency spec needs a frequency grid");
  if (s.kind != SpecKind::best_frequency && cfg.has("frequency_grid"))
    cfg.fail("frequency_grid", "does nothing: only a best_frequency spec has a frequency grid");
  s.quick_duration_s = cfg.number("quick_duration_s", 4.0, 0.1, 600.0);
  s.ensemble = cfg.integer("ensemble", 0, 0, 1000);

  for (ConfigReader row : cfg.children("rows")) {
    SpecRow r;
    r.label = row.string("label", "");
    if (!one_line_cell(r.label)) row.fail("label", "one line without '|' (it is a cell of the report's Markdown table)");
    if (s.kind != SpecKind::stand)
      for (const char* stand_only : {"pose", "seconds"})
        if (row.has(stand_only)) row.fail(stand_only, "does nothing: only the rows of a stand spec have a pose and seconds");
    if (row.has("thesis_value")) {
      const nlohmann::json& tv = row.node().at("thesis_value");
      if (!(tv.is_number() || tv == "inf")) row.fail("thesis_value", "a number or \"inf\"");
      r.thesis_value = tv;
      row.allow({"thesis_value"});
    }
    for (const auto& [key, value] : row.node().items()) {
      if (key == "label" || key == "thesis_value" || key == "pose" || key == "seconds") continue;
      row.allow({key});
      r.values.emplace_back(key, checked_value(row, key, value));
    }
    ConfigReader pose = row.child("pose");
    for (const auto& [key, value] : pose.node().items()) {
      int d = -1;
      for (int k = 0; k < kDofCount; ++k)
        if (kDofThesisNames[k] == key) d = k;
      if (d < 0) pose.fail(key, "unknown DOF (use the thesis names, e.g. l_hip2)");
      r.pose_rad[d] = pose.number(key, 0.0, -3.2, 3.2);
      r.pose_set[d] = true;
    }
    r.stand_seconds = row.number("seconds", 5.0, 0.1, 600.0);
    s.rows.push_back(std::move(r));
  }
  if (s.rows.size() > kMaxSpecRows)
    cfg.fail("rows", std::to_string(s.rows.size()) + " rows, more than the " + std::to_string(kMaxSpecRows) + " a spec may have");
  if (cfg.has("sweep")) {
    const std::size_t room = kMaxSpecRows - s.rows.size();
    const std::vector<SweepRow> sweep_rows = expand_sweep(cfg.child("sweep"), room);
    if (sweep_rows.size() > room)
      cfg.fail("sweep", std::to_string(sweep_rows.size()) + " rows after " + std::to_string(s.rows.size()) +
                            " explicit ones: more than the " + std::to_string(kMaxSpecRows) + " a spec may have");
    for (const SweepRow& generated : sweep_rows) {
      SpecRow r;
      ConfigReader where = cfg.child("sweep");
      for (const auto& [key, value] : generated) r.values.emplace_back(key, checked_value(where, key, value));
      s.rows.push_back(std::move(r));
    }
  }
  if (s.rows.empty()) cfg.fail("rows", "a spec needs at least one row (\"rows\" or \"sweep\")");
  std::set<std::string> labels;
  for (std::size_t i = 0; i < s.rows.size(); ++i) {
    SpecRow& r = s.rows[i];
    if (r.label.empty()) r.label = auto_label(r.values);
    if (!labels.insert(r.label).second)
      throw ConfigError(file, "rows[" + std::to_string(i) + "].label", "label '" + r.label + "' appears twice");
    for (const auto& [name, v] : r.values)
      if (std::find(s.swept.begin(), s.swept.end(), name) == s.swept.end()) s.swept.push_back(name);
  }
  if (cfg.has("figure")) s.figure = read_spec_figure(cfg.child("figure"), s);
  if (cfg.has("findings")) {
    s.findings = cfg.node().at("findings");
    cfg.allow({"findings"});
    validate_findings(s.findings, s, file);
  }
  cfg.finish();
  // Every row must run, and nothing the spec sets may be idle: a row's own value that does
  // nothing in that row, or a base value that does nothing in every row, is an error.
  std::vector<TrialSetup> setups;
  for (std::size_t i = 0; i < s.rows.size(); ++i) setups.push_back(row_setup(s, i, TrialSetup{}));
  // A row's value its kind never reads would be labelled as if it changed the row.
  for (std::size_t i = 0; i < s.rows.size(); ++i)
    for (const auto& [name, v] : s.rows[i].values)
      if (const std::string why = unread_by_kind(s.kind, name); !why.empty())
        throw ConfigError(file, "rows[" + std::to_string(i) + "]." + name, "does nothing: " + why);
  // Two rows that run the same trials (B_ankle 0 and -0.0) are one row under two labels.
  std::map<std::vector<double>, std::size_t> trials;
  for (std::size_t i = 0; i < s.rows.size(); ++i) {
    const auto [it, fresh] = trials.emplace(row_trial_key(setups[i], s.rows[i], s.kind), i);
    if (!fresh)
      throw ConfigError(file, "rows[" + std::to_string(i) + "]",
                        "row '" + s.rows[i].label + "' runs the same trials as rows[" + std::to_string(it->second) + "] ('" +
                            s.rows[it->second].label + "')");
  }
  const TrialSetup base_only = apply_spec_base(TrialSetup{}, s.base, file);
  for (const Setting& st : trial_registry()->settings()) {
    if (!base_only.is_explicit(st.name)) continue;
    if (const std::string why = unread_by_kind(s.kind, st.name); !why.empty())
      throw ConfigError(file, "base." + st.section + "." + st.name, "does nothing: " + why);
    const bool acts = std::any_of(setups.begin(), setups.end(), [&](const TrialSetup& t) { return t.in_effect(st.name); });
    if (!acts)
      throw ConfigError(file, "base." + st.section + "." + st.name,
                        "does nothing in any row (" + setups.front().why_idle(st.name) + ")");
  }
  return s;
}

void check_thesis_column(const ExperimentSpec& spec, const nlohmann::json& thesis_tables) {
  if (spec.thesis_table.empty()) return;
  const nlohmann::json* table = nullptr;
  for (const auto& t : thesis_tables)
    if (t.is_object() && t.value("id", std::string()) == spec.thesis_table) table = &t;
  if (!table) throw ConfigError(spec.path, "thesis.table", "'" + spec.thesis_table + "' is not a thesis table");
  const nlohmann::json& rows = table->contains("rows") && table->at("rows").is_array() ? table->at("rows") : nlohmann::json::array();
  // Row i is set beside thesis row i: another row count would compare rows that do not belong together.
  if (rows.size() != spec.rows.size())
    throw ConfigError(spec.path, "thesis.table",
                      "thesis table '" + spec.thesis_table + "' has " + std::to_string(rows.size()) + " rows, this spec " +
                          std::to_string(spec.rows.size()) + " (row i is set beside thesis row i)");
  bool any = false;
  for (const auto& r : rows) any = any || (r.is_object() && r.contains(spec.thesis_key));
  if (!any) {
    std::set<std::string> keys;
    for (const auto& r : rows)
      if (r.is_object())
        for (const auto& [k, v] : r.items()) keys.insert(k);
    std::string list;
    for (const auto& k : keys) list += (list.empty() ? "" : ", ") + k;
    throw ConfigError(spec.path, spec.thesis_key_given ? "thesis.key" : "thesis",
                      "no row of thesis table '" + spec.thesis_table + "' has \"" + spec.thesis_key + "\" (its keys: " + list + ")");
  }
}

std::string spec_reflexes(const ExperimentSpec& spec) {
  std::vector<TrialSetup> rows;
  for (std::size_t i = 0; i < spec.rows.size(); ++i) rows.push_back(row_setup(spec, i, TrialSetup{}));
  std::string out;
  for (const ReflexDecl& d : reflex_registry()) {
    std::size_t on = 0;
    std::vector<std::string> variants;
    for (const TrialSetup& r : rows) {
      if (!r.flag(d.name)) continue;
      ++on;
      for (const Setting& st : d.settings)
        if (st.section == "variants") {
          const std::string v = r.choice(st.name);
          if (std::find(variants.begin(), variants.end(), v) == variants.end()) variants.push_back(v);
        }
    }
    if (on == 0) continue;
    std::string item = d.name;
    for (std::size_t k = 0; k < variants.size(); ++k) item += (k == 0 ? " " : "/") + variants[k];
    if (on < rows.size()) item += " (" + std::to_string(on) + " of " + std::to_string(rows.size()) + " rows)";
    out += (out.empty() ? "" : ", ") + item;
  }
  return out.empty() ? "none" : out;
}

ExperimentSpec read_experiment_spec(const std::string& path) {
  return experiment_spec_from_json(load_json_file(path), path);
}

TrialSetup row_setup(const ExperimentSpec& spec, std::size_t row, const TrialSetup& model) {
  TrialSetup s = apply_spec_base(model, spec.base, spec.path);
  const SpecRow& r = spec.rows.at(row);
  for (const auto& [name, v] : r.values) s.set(name, v);
  for (const auto& [name, v] : r.values)
    if (!s.in_effect(name))
      throw ConfigError(spec.path, "rows[" + std::to_string(row) + "]." + name,
                        "does nothing in row '" + r.label + "': " + s.why_idle(name));
  try {
    s.check_consistent();
  } catch (const std::invalid_argument& e) {
    throw ConfigError(spec.path, "rows[" + std::to_string(row) + "]", e.what());
  }
  return s;
}

}  // namespace walker
