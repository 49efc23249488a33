#include "experiments/studies/record_spec.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>

#include "core/config_reader.hpp"
#include "core/number_format.hpp"
#include "experiments/spec/experiment_spec.hpp"

namespace walker {

namespace fs = std::filesystem;

namespace {

constexpr std::size_t kMaxLevels = 10000;

// The levels under `key`: a list, or {"from", "to", "step"}.
std::vector<double> read_levels(ConfigReader& cfg, const std::string& key) {
  if (cfg.has(key) && cfg.node().at(key).is_object()) {
    ConfigReader r = cfg.child(key);
    for (const char* k : {"from", "to", "step"}) r.require(k);
    const double from = r.number("from", 0, -1e9, 1e9), to = r.number("to", 0, -1e9, 1e9);
    const double step = r.number("step", 0, -1e9, 1e9);
    if (step == 0 || (step > 0) != (to >= from)) r.fail("step", "must be non-zero and lead from 'from' to 'to'");
    if (std::abs((to - from) / step) > kMaxLevels) r.fail("step", "more than " + std::to_string(kMaxLevels) + " levels");
    return level_range(from, to, step);
  }
  std::vector<double> v = cfg.numbers(key, {}, -1e9, 1e9);
  if (cfg.has(key) && v.empty()) cfg.fail(key, "an empty list");
  return v;
}

// Each level must be a value the level setting takes.
void check_levels(ConfigReader& cfg, const std::string& key, const std::string& setting, const std::vector<double>& levels) {
  for (double v : levels) {
    TrialSetup scratch;
    try {
      scratch.set(setting, v);
    } catch (const std::invalid_argument& e) {
      cfg.fail(key, e.what());
    }
  }
}

// The same level twice would climb it twice.
void require_distinct_levels(ConfigReader& cfg, const std::string& key, const std::vector<double>& levels) {
  for (std::size_t i = 0; i < levels.size(); ++i)
    for (std::size_t k = 0; k < i; ++k)
      if (levels[i] == levels[k])
        throw ConfigError(cfg.file(), cfg.path_of(key) + "[" + std::to_string(i) + "]",
                          shortest_text(levels[i]) + " appears twice (also " + key + "[" + std::to_string(k) + "])");
}

}  // namespace

std::vector<double> level_range(double from, double to, double step) {
  std::vector<double> v;
  for (int i = 0;; ++i) {
    const double x = std::round((from + i * step) * 1e6) / 1e6;
    if (step > 0 ? x > to + 1e-9 : x < to - 1e-9) break;
    v.push_back(x);
  }
  return v;
}

namespace {

// "1.1, 1.15, ... 2" for a long list.
std::string levels_text(const std::vector<double>& v) {
  std::string out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (v.size() > 4 && i == 2) {
      out += ", ...";
      i = v.size() - 1;
    }
    out += (i == 0 ? "" : ", ") + shortest_text(v[i]);
  }
  return out;
}

// Words of `text` in lines of at most `width`, each after `indent`.
std::string wrapped(const std::string& text, std::size_t indent, std::size_t width) {
  std::istringstream words(text);
  std::string out, line, w;
  while (words >> w) {
    if (!line.empty() && indent + line.size() + 1 + w.size() > width) {
      out += line + "\n" + std::string(indent, ' ');
      line.clear();
    }
    line += (line.empty() ? "" : " ") + w;
  }
  return out + line;
}

}  // namespace

std::string record_specs_summary(const std::vector<RecordSpec>& specs) {
  std::size_t id_width = 0;
  for (const RecordSpec& s : specs) id_width = std::max(id_width, s.id.size());
  std::string out;
  for (const RecordSpec& s : specs) {
    const std::string levels = s.level_name.empty()
                                   ? "one optimisation (" + std::to_string(s.budget_factor) + " x budget)"
                                   : s.level_name + " " + levels_text(s.levels) + (s.unit.empty() ? "" : " " + s.unit);
    std::string space = s.space;  // break after the commas
    for (std::size_t at = space.find(','); at != std::string::npos; at = space.find(',', at + 2)) space.insert(at + 1, " ");
    const std::string text = s.title + ": " + levels + "; " + s.reflexes + "; space " + space;
    out += "  " + s.id + std::string(id_width - s.id.size() + 2, ' ') + wrapped(text, id_width + 4, 96) + "\n";
  }
  return out;
}

RecordSpec record_spec_from_json(const nlohmann::json& doc, const std::string& file) {
  if (!doc.is_object()) throw ConfigError(file, "", "a record spec is a JSON object");
  ConfigReader cfg(doc, file);
  cfg.allow({"thesis"});  // optional: declared so that an unknown key's message lists it
  RecordSpec s;
  s.path = file;
  cfg.require("id");
  s.id = cfg.string("id", "");
  if (s.id.empty() || s.id.find_first_of("/\\ ,") != std::string::npos)
    cfg.fail("id", "a non-empty name without '/', spaces or commas (it names the record and its replay)");
  s.order = cfg.integer("order", 0, -1000000, 1000000);
  s.title = cfg.string("title", s.id);
  s.unit = cfg.string("unit", "");
  s.level_name = cfg.string("level_setting", "");
  if (!s.level_name.empty()) {
    const Setting* setting = trial_registry()->find(s.level_name);
    if (!setting || setting->kind != SettingKind::number)
      cfg.fail("level_setting", "'" + s.level_name + "' is not a number setting (walker run --help lists them)");
    cfg.require("levels");
    s.levels = read_levels(cfg, "levels");
    check_levels(cfg, "levels", s.level_name, s.levels);
    require_distinct_levels(cfg, "levels", s.levels);
    s.quick_levels = cfg.has("quick_levels") ? read_levels(cfg, "quick_levels")
                                             : std::vector<double>(s.levels.begin(), s.levels.begin() + std::min<std::size_t>(2, s.levels.size()));
    check_levels(cfg, "quick_levels", s.level_name, s.quick_levels);
    // Not a part of the ladder necessarily: a smoke run may start lower (highest_speed's at 1.0,
    // below its ladder), documented in experiments/README.md.
    require_distinct_levels(cfg, "quick_levels", s.quick_levels);
  } else {
    for (const char* k : {"levels", "quick_levels"})
      if (cfg.has(k)) cfg.fail(k, "levels need a \"level_setting\" (without one the record is one optimisation)");
  }
  s.lower_is_better = cfg.boolean("lower_is_better", false);
  s.base = read_spec_base(cfg);
  // Every level sets the level setting: a base value of it would be overridden at every level.
  if (!s.level_name.empty() && apply_spec_base(TrialSetup{}, s.base, file).is_explicit(s.level_name)) {
    const Setting& st = *trial_registry()->find(s.level_name);
    throw ConfigError(file, "base." + st.section + "." + s.level_name,
                      "does nothing: every level sets " + s.level_name + " (level_setting)");
  }
  s.reflexes = cfg.string("reflexes", "");
  cfg.require("space");
  s.space = cfg.string("space", "");
  ParameterSpace space;
  try {
    space = parse_search_space(s.space);
  } catch (const std::invalid_argument& e) {
    cfg.fail("space", e.what());
  }
  // A gain searched while its reflex is off scores every point the same: an error, not a search.
  const TrialSetup base = apply_spec_base(TrialSetup{}, s.base, file);
  for (const Dimension& dim : space.dimensions())
    if (!base.in_effect(dim.name)) cfg.fail("space", dim.name + " does nothing in the base setup: " + base.why_idle(dim.name));
  s.goal = score_goal_from_string(cfg.string("goal", "walk", {"walk", "tight_turn"}));
  s.budget_factor = static_cast<std::size_t>(cfg.integer("budget_factor", 1, 1, 100));
  s.start_rank = cfg.integer("start_rank", 0, -1000000, 1000000);
  if (cfg.has("thesis")) {
    ConfigReader t = cfg.child("thesis");
    t.require("value");
    s.thesis["value"] = t.number("value", 0, -1e300, 1e300);
    s.thesis["text"] = t.string("text", "");
  }
  cfg.finish();
  return s;
}

RecordSpec read_record_spec(const std::string& path) { return record_spec_from_json(load_json_file(path), path); }

std::vector<RecordSpec> load_record_specs(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw ConfigError(dir, "", "no such records folder");
  std::vector<std::string> files;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec))
    if (e.is_regular_file() && e.path().extension() == ".json") files.push_back(e.path().string());
  if (files.empty()) throw ConfigError(dir, "", "no record specs (<id>.json) in this folder");
  std::sort(files.begin(), files.end());
  std::vector<RecordSpec> specs;
  for (const std::string& f : files) {
    specs.push_back(read_record_spec(f));
    if (specs.back().id != fs::path(f).stem().string())
      throw ConfigError(f, "id", "expected '" + fs::path(f).stem().string() + "' (the file name)");
  }
  std::stable_sort(specs.begin(), specs.end(), [](const RecordSpec& a, const RecordSpec& b) { return a.order < b.order; });
  return specs;
}

RecordDef record_def(const RecordSpec& spec, bool quick, const TrialSetup& model) {
  RecordDef d;
  d.id = spec.id;
  d.title = spec.title;
  d.unit = spec.unit;
  d.level_name = spec.level_name;
  d.levels = spec.level_name.empty() ? std::vector<double>{std::numeric_limits<double>::quiet_NaN()}
                                     : quick ? spec.quick_levels : spec.levels;
  d.lower_is_better = spec.lower_is_better;
  d.base = apply_spec_base(model, spec.base, spec.path);
  d.space = spec.space;
  d.goal = spec.goal;
  d.budget_factor = spec.budget_factor;
  d.thesis = spec.thesis;
  d.reflexes = spec.reflexes;
  d.start_rank = spec.start_rank;
  return d;
}

std::vector<RecordDef> record_defs(const std::vector<RecordSpec>& specs, bool quick, const TrialSetup& model) {
  std::vector<RecordDef> defs;
  for (const RecordSpec& s : specs) defs.push_back(record_def(s, quick, model));
  return defs;
}

}  // namespace walker
