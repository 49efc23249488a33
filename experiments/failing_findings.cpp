#include "experiments/failing_findings.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <limits>
#include <map>
#include <tuple>
#include <sstream>

#include "search/result_table.hpp"

namespace walker {

namespace {

using ojson = nlohmann::ordered_json;
namespace fs = std::filesystem;

constexpr const char* kWindowFile = "diagnostics/eq17_gain_window.json";
constexpr double kInf = std::numeric_limits<double>::infinity();

std::string num(double v) {
  std::ostringstream o;
  o << std::setprecision(3) << v;
  return o.str();
}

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

// "a – b" over the gains that walk on at every start phase, "(at some phases: c)" beside them.
std::string window_text(std::vector<GainOutcome> g) {
  std::sort(g.begin(), g.end(), [](const GainOutcome& a, const GainOutcome& b) { return a.B_ankle < b.B_ankle; });
  std::vector<double> all, some;
  for (const auto& x : g) {
    if (x.walks_on_share >= 1.0) all.push_back(x.B_ankle);
    else if (x.walks_on_share > 0.0) some.push_back(x.B_ankle);
  }
  std::string s = all.empty() ? "none" : all.size() == 1 ? num(all[0]) : num(all.front()) + " – " + num(all.back());
  if (!some.empty()) {
    s += " (at some phases:";
    for (double b : some) s += " " + num(b);
    s += ")";
  }
  return s;
}

// A row where the thesis walks on (walk time ∞) with the eq. 17 ankle reflex, on flat ground at
// 9.81 m/s², forwards, with no reflex but knee and sagittal beside it: the rows the diagnostic
// can speak for.
struct ThesisRow {
  double B_ankle;
  ReflexSet set;
  bool walks_here;
};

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
           r.value("status", "") == "walking"});
    }
  }
  return by_speed;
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
      "walker sweep experiments/diagnostics/eq17_gain_window.json --fragile_repeats 6 --out " + dir + "/diagnostics";
  const fs::path window_path = fs::path(dir) / kWindowFile;
  if (!fs::exists(window_path)) {
    o << "(No eq. 17 gain-window diagnostic in " << dir << "/" << kWindowFile << ": `" << command << "` measures it.)\n\n";
    return o.str();
  }
  const ojson w = read_json_file(window_path.string());
  Windows windows;
  std::vector<ReflexSet> sets;
  std::vector<long> speeds;
  double lowest = kInf, highest = -kInf;
  for (const auto& r : w["rows"]) {
    const ojson& v = r["values"];
    const ReflexSet set{v.value("knee", false), v.value("sagittal", false)};
    const long speed = speed_key(v.value("speed", 1.1));
    const double b = v.value("B_ankle", kInf);
    windows[{speed, set}].push_back({b, r.value("walks_on_share", 0.0)});
    if (std::find(sets.begin(), sets.end(), set) == sets.end()) sets.push_back(set);
    if (std::find(speeds.begin(), speeds.end(), speed) == speeds.end()) speeds.push_back(speed);
    lowest = std::min(lowest, b);
    highest = std::max(highest, b);
  }
  std::sort(sets.begin(), sets.end());
  std::sort(speeds.begin(), speeds.end());
  const auto thesis = thesis_walking_rows(dir);

  o << "Where the eq. 17 ankle gain B_ankle walks on here at every start phase (the swept gains that do, B_ankle from "
    << num(lowest) << " to " << num(highest) << " on a log grid, " << w.value("repeats", 3)
    << " start phases, B_knee 200 and B_ankle_bis 1/3 where those reflexes are on; [" << kWindowFile << "]("
    << kWindowFile << "), `" << command << "`), beside the rows where the thesis walks on with that reflex on flat "
    << "ground (their B_ankle, reflexes, and whether they walk on here):\n\n| speed |";
  for (const auto& s : sets) o << " " << s.name() << " |";
  o << " the thesis's walks-on rows |\n|---|";
  for (std::size_t k = 0; k < sets.size(); ++k) o << "---|";
  o << "---|\n";
  int rows = 0, fall = 0, below = 0, nowhere = 0, untested = 0;
  for (long speed : speeds) {
    o << "| x" << num(speed / 1000.0) << " |";
    for (const auto& s : sets) o << " " << window_text(windows[{speed, s}]) << " |";
    std::string th;
    const auto it = thesis.find(speed);
    if (it != thesis.end())
      for (const auto& t : it->second) {
        th += (th.empty() ? "" : "; ") + num(t.B_ankle) + " " + t.set.name() + (t.walks_here ? " walks" : " falls");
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
    if (std::find(speeds.begin(), speeds.end(), speed) == speeds.end()) {
      rows += static_cast<int>(list.size());
      for (const auto& t : list) fall += !t.walks_here, untested += !t.walks_here;
    }
  o << "\nOf these " << rows << " thesis walks-on rows, " << fall << " fall here: " << below
    << " with a B_ankle below the smallest gain that walks on at their speed with their reflexes, " << nowhere
    << " at a speed and reflex set where no swept gain walks on, " << fall - below - nowhere - untested
    << " inside or above the window";
  if (untested > 0) o << ", " << untested << " at a speed or reflex set the diagnostic did not run";
  o << ".\n\n";
  return o.str();
}

}  // namespace walker
