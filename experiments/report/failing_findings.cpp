#include "experiments/report/failing_findings.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <tuple>
#include <sstream>

#include "core/number_format.hpp"
#include "search/result_table.hpp"

namespace walker {

namespace {

using ojson = nlohmann::ordered_json;
namespace fs = std::filesystem;

constexpr const char* kWindowFile = "diagnostics/eq17_gain_window.json";
constexpr double kInf = std::numeric_limits<double>::infinity();

// Speeds are written as 1.1, 1.2, ...: a key that groups rows of one speed.
long speed_key(double speed) { return std::lround(speed * 1000.0); }

// The reflexes beside the eq. 17 ankle reflex that the diagnostic sweeps.
struct ReflexSet {
  bool knee = false, sagittal = false;
  bool operator<(const ReflexSet& o) const { return std::tie(knee, sagittal) < std::tie(o.knee, o.sagittal); }
  bool operator==(const ReflexSet& o) const { return knee == o.knee && sagittal == o.sagittal; }
  std::string name() const { return std::string("ankle") + (knee ? "+knee" : "") + (sagittal ? "+sagittal" : ""); }
};

struct GainOutcome {
  double B_ankle;
  double walks_on_share;
};

using Windows = std::map<std::pair<long, ReflexSet>, std::vector<GainOutcome>>;

double smallest_walking_gain(const std::vector<GainOutcome>& g) {
  double lo = kInf;
  for (const auto& x : g)
    if (x.walks_on_share >= 1.0) lo = std::min(lo, x.B_ankle);
  return lo;
}

// The gains that walk on at every start phase as runs of neighbouring grid points ("a – b, c"),
// then "(at some phases: d e)".
std::string window_text(std::vector<GainOutcome> g) {
  std::sort(g.begin(), g.end(), [](const GainOutcome& a, const GainOutcome& b) { return a.B_ankle < b.B_ankle; });
  std::string runs, some;
  for (std::size_t i = 0; i < g.size(); ++i) {
    if (g[i].walks_on_share < 1.0) {
      if (g[i].walks_on_share > 0.0) some += " " + significant_text(g[i].B_ankle);
      continue;
    }
    std::size_t j = i;
    while (j + 1 < g.size() && g[j + 1].walks_on_share >= 1.0) ++j;
    runs += (runs.empty() ? "" : ", ") + significant_text(g[i].B_ankle) + (j > i ? " – " + significant_text(g[j].B_ankle) : "");
    i = j;
  }
  return (runs.empty() ? "none" : runs) + (some.empty() ? "" : " (at some phases:" + some + ")");
}

// One run of the diagnostic: the outcomes over B_ankle for each (speed, reflex set).
struct GainWindows {
  Windows windows;
  std::vector<ReflexSet> sets;
  std::vector<long> speeds;
  double lowest = kInf, highest = -kInf;
  int repeats = 3;
  std::string model;  // the settings it ran on besides the defaults
};

GainWindows read_windows(const fs::path& path) {
  const ojson w = read_json_file(path.string());
  GainWindows g;
  g.repeats = w.value("repeats", 3);
  g.model = w.contains("model") && w["model"].is_string() ? w["model"].get<std::string>() : "the defaults";
  for (const auto& r : w["rows"]) {
    const ojson& v = r["values"];
    const ReflexSet set{v.value("knee", false), v.value("sagittal", false)};
    const long speed = speed_key(v.value("speed", 1.1));
    const double b = v.value("B_ankle", kInf);
    g.windows[{speed, set}].push_back({b, r.value("walks_on_share", 0.0)});
    if (std::find(g.sets.begin(), g.sets.end(), set) == g.sets.end()) g.sets.push_back(set);
    if (std::find(g.speeds.begin(), g.speeds.end(), speed) == g.speeds.end()) g.speeds.push_back(speed);
    g.lowest = std::min(g.lowest, b);
    g.highest = std::max(g.highest, b);
  }
  std::sort(g.sets.begin(), g.sets.end());
  std::sort(g.speeds.begin(), g.speeds.end());
  return g;
}

std::string window_cell(const GainWindows& g, long speed, const ReflexSet& set) {
  const auto it = g.windows.find({speed, set});
  return it == g.windows.end() ? "–" : window_text(it->second);
}

// A row where the thesis walks on (walk time ∞) with the eq. 17 ankle reflex, on flat ground at
// 9.81 m/s², forwards, with no reflex but knee and sagittal beside it: the rows the diagnostic
// can speak for.
struct ThesisRow {
  double B_ankle;
  ReflexSet set;
  bool walks_here;
  int fall_lateral = -1;  // the row's first trial fell: 1 if its torso rolled more than it pitched, else 0
};

// From a trial result: 1 lateral, 0 sagittal, -1 no fall.
int fall_lateral(const ojson& result) {
  if (!result.is_object() || result.value("status", "") == "walking") return -1;
  return result.value("tilt_roll_max_rad", 0.0) > result.value("tilt_pitch_max_rad", 0.0) ? 1 : 0;
}

bool comparable(const ojson& setup) {
  const ojson reflexes = setup.value("reflexes", ojson::object());
  const ojson condition = setup.value("condition", ojson::object());
  if (!reflexes.value("ankle", false)) return false;
  for (const char* other : {"hip", "torso", "turning"})
    if (reflexes.value(other, false)) return false;
  return setup.value("variants", ojson::object()).value("ankle_variant", "") == "eq17" &&
         setup.value("gains", ojson::object()).contains("B_ankle") && condition.value("slope_deg", 0.0) == 0.0 &&
         condition.value("gravity_mps2", 9.81) == 9.81 && !condition.value("backwards", false);
}

std::map<long, std::vector<ThesisRow>> thesis_walking_rows(const std::string& dir) {
  std::map<long, std::vector<ThesisRow>> by_speed;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".json") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& p : files) {
    const ojson t = read_json_file(p.string());
    if (!t.contains("rows") || !t["rows"].is_array() || !t.contains("thesis")) continue;
    for (const auto& r : t["rows"]) {
      const ojson setup = r.value("setup", ojson::object());
      const ojson th = r.value("thesis", ojson::object());
      if (!th.is_object() || th.value("walk_time_s", ojson()) != "inf" || !comparable(setup)) continue;
      const ojson reflexes = setup["reflexes"];
      by_speed[speed_key(setup["condition"].value("speed", 1.1))].push_back(
          {setup["gains"]["B_ankle"].get<double>(), {reflexes.value("knee", false), reflexes.value("sagittal", false)},
           r.value("status", "") == "walking", fall_lateral(r.value("result", ojson()))});
    }
  }
  return by_speed;
}

// The window against the uncertain physical parameters (diagnostics/eq17_window_physics.json):
// one line per setting of them, the first being the base; a column per speed.
std::string render_physics_windows(const std::string& dir) {
  const std::string rel = "diagnostics/eq17_window_physics.json";
  const fs::path path = fs::path(dir) / rel;
  if (!fs::exists(path)) return "";
  const ojson w = read_json_file(path.string());
  std::vector<std::pair<std::string, ojson>> settings;  // label, values besides B_ankle and speed
  std::map<std::pair<std::string, long>, std::vector<GainOutcome>> windows;
  std::vector<long> speeds;
  for (const auto& r : w["rows"]) {
    ojson others = ojson::object();
    for (const auto& [k, v] : r["values"].items())
      if (k != "B_ankle" && k != "speed") others[k] = v;
    std::string label;
    if (settings.empty()) settings.push_back({"", others});
    const ojson& base = settings.front().second;
    for (const auto& [k, v] : others.items())
      if (!base.contains(k) || base[k] != v)
        label += (label.empty() ? "" : ", ") + k + " " + (v.is_number() ? shortest_text(v.get<double>()) : v.dump());
    if (label.empty()) label = "the default model";
    if (settings.front().first.empty()) settings.front().first = label;
    if (std::none_of(settings.begin(), settings.end(), [&](const auto& x) { return x.first == label; }))
      settings.push_back({label, others});
    const long speed = speed_key(r["values"].value("speed", 1.1));
    if (std::find(speeds.begin(), speeds.end(), speed) == speeds.end()) speeds.push_back(speed);
    windows[{label, speed}].push_back({r["values"].value("B_ankle", kInf), r.value("walks_on_share", 0.0)});
  }
  std::sort(speeds.begin(), speeds.end());
  std::ostringstream o;
  o << "The window with the knee and sagittal reflexes against the uncertain physical parameters, one at a "
       "time ([" << rel << "](" << rel << "), `walker sweep "
       "experiments/data/diagnostics/eq17_window_physics.json --fragile_repeats 6 --out " << dir << "/diagnostics`):\n\n"
       "| change |";
  for (long speed : speeds) o << " x" << significant_text(speed / 1000.0) << " |";
  o << "\n|---|";
  for (std::size_t k = 0; k < speeds.size(); ++k) o << "---|";
  o << "\n";
  for (const auto& [label, values] : settings) {
    o << "| " << label << " |";
    for (long speed : speeds) {
      const auto it = windows.find({label, speed});
      o << " " << (it == windows.end() ? "–" : window_text(it->second)) << " |";
    }
    o << "\n";
  }
  o << "\n";
  return o.str();
}

}  // namespace

std::string render_failing_findings(const std::vector<std::pair<std::string, std::string>>& failing,
                                    const std::string& dir) {
  if (failing.empty()) return "";
  std::ostringstream o;
  o << "### The findings that hold under no model, and why\n\n";
  for (const auto& [id, evidence] : failing) o << "- " << id << ": " << evidence << "\n";
  o << "\n";
  const std::string command =
      "walker sweep experiments/data/diagnostics/eq17_gain_window.json --fragile_repeats 6 --out " + dir + "/diagnostics";
  const fs::path window_path = fs::path(dir) / kWindowFile;
  if (!fs::exists(window_path)) {
    o << "(No eq. 17 gain-window diagnostic in " << dir << "/" << kWindowFile << ": `" << command << "` measures it.)\n\n";
    return o.str();
  }
  const GainWindows g = read_windows(window_path);
  const Windows& windows = g.windows;
  const auto thesis = thesis_walking_rows(dir);

  o << "Where the eq. 17 ankle gain B_ankle walks on here at every start phase (the swept gains that do, B_ankle from "
    << significant_text(g.lowest) << " to " << significant_text(g.highest) << " on a log grid, " << g.repeats
    << " start phases, B_knee 200 and B_ankle_bis 1/3 where those reflexes are on; [" << kWindowFile << "]("
    << kWindowFile << "), `" << command << "`), beside the rows where the thesis walks on with that reflex on flat "
    << "ground (their B_ankle, reflexes, and whether they walk on here):\n\n| speed |";
  for (const auto& s : g.sets) o << " " << s.name() << " |";
  o << " the thesis's walks-on rows |\n|---|";
  for (std::size_t k = 0; k < g.sets.size(); ++k) o << "---|";
  o << "---|\n";
  int rows = 0, fall = 0, below = 0, nowhere = 0, untested = 0, lateral = 0, sagittal = 0;
  for (long speed : g.speeds) {
    o << "| x" << significant_text(speed / 1000.0) << " |";
    for (const auto& s : g.sets) o << " " << window_cell(g, speed, s) << " |";
    std::string th;
    const auto it = thesis.find(speed);
    if (it != thesis.end())
      for (const auto& t : it->second) {
        th += (th.empty() ? "" : "; ") + significant_text(t.B_ankle) + " " + t.set.name() + (t.walks_here ? " walks" : " falls");
        ++rows;
        if (t.walks_here) continue;
        ++fall;
        const auto wi = windows.find({speed, t.set});
        if (wi == windows.end()) ++untested;
        else if (!std::isfinite(smallest_walking_gain(wi->second))) ++nowhere;
        else if (t.B_ankle < smallest_walking_gain(wi->second)) ++below;
      }
    o << " " << (th.empty() ? "–" : th) << " |\n";
  }
  for (const auto& [speed, list] : thesis)
    if (std::find(g.speeds.begin(), g.speeds.end(), speed) == g.speeds.end()) {
      rows += static_cast<int>(list.size());
      for (const auto& t : list) fall += !t.walks_here, untested += !t.walks_here;
    }
  o << "\nOf these " << rows << " thesis walks-on rows, " << fall << " fall here: " << below
    << " with a B_ankle below the smallest gain that walks on at their speed with their reflexes, " << nowhere
    << " at a speed and reflex set where no swept gain walks on, " << fall - below - nowhere - untested
    << " inside or above the window";
  if (untested > 0) o << ", " << untested << " at a speed or reflex set the diagnostic did not run";
  for (const auto& [speed, list] : thesis)
    for (const auto& t : list) {
      lateral += !t.walks_here && t.fall_lateral == 1;
      sagittal += !t.walks_here && t.fall_lateral == 0;
    }
  o << ". Where the row's first trial fell, it fell sideways in " << lateral << " and forwards or backwards in "
    << sagittal << " (the torso's largest roll against its largest pitch); the thesis's robot, at x1.3, \"keeps "
       "falling forward or backwards (but not laterally)\" (4.1).\n\n";

  // The same diagnostic on other models (results/diagnostics/<name>/), for comparison.
  std::vector<fs::path> others;
  for (const auto& e : fs::directory_iterator(fs::path(dir) / "diagnostics"))
    if (e.is_directory() && fs::exists(e.path() / "eq17_gain_window.json")) others.push_back(e.path());
  std::sort(others.begin(), others.end());
  for (const auto& other : others) {
    const std::string rel = "diagnostics/" + other.filename().string() + "/eq17_gain_window.json";
    const GainWindows h = read_windows(other / "eq17_gain_window.json");
    o << "The same window on the model of [" << rel << "](" << rel << ") (" << h.model << "):\n\n| speed |";
    for (const auto& s : h.sets) o << " " << s.name() << " |";
    o << "\n|---|";
    for (std::size_t k = 0; k < h.sets.size(); ++k) o << "---|";
    o << "\n";
    for (long speed : h.speeds) {
      o << "| x" << significant_text(speed / 1000.0) << " |";
      for (const auto& s : h.sets) o << " " << window_cell(h, speed, s) << " |";
      o << "\n";
    }
    o << "\n";
  }
  o << render_physics_windows(dir);
  return o.str();
}

}  // namespace walker
