#include "experiments/report/replays.hpp"

#include "core/output_folder.hpp"
#include "core/output_rank.hpp"

#include <filesystem>
#include <iostream>
#include <limits>

#include "core/config_reader.hpp"
#include "experiments/viewer/viewer_page.hpp"
#include "search/trial_json.hpp"

namespace walker {

ReplayTables parse_replay_tables(const std::string& text) {
  if (text == "none") return ReplayTables::none;
  if (text == "sections") return ReplayTables::sections;
  if (text == "all") return ReplayTables::all;
  throw std::invalid_argument("'" + text + "' is not one of none, sections, all");
}

std::set<std::string> replay_table_ids(ReplayTables which, const std::vector<ExperimentSpec>& specs,
                                       const nlohmann::json& thesis_tables) {
  std::set<std::string> ids, sections;
  if (which == ReplayTables::none) return ids;
  for (const ExperimentSpec& s : specs) {
    if (s.kind == SpecKind::stand) continue;
    std::string section;
    for (const auto& t : thesis_tables)
      if (t.value("id", "") == (s.thesis_table.empty() ? s.id : s.thesis_table)) section = t.value("section", "");
    if (which == ReplayTables::all || sections.insert(section).second) ids.insert(s.id);
  }
  return ids;
}

std::size_t thesis_best_row(const ExperimentSpec& spec, const nlohmann::ordered_json& table) {
  if (spec.kind == SpecKind::best_frequency) return 0;  // the thesis's values are frequencies, not a quality
  const bool longest = spec.measure == "walk_time_s";
  const double inf = std::numeric_limits<double>::infinity();
  std::size_t best = 0;
  double best_key = -inf;
  const auto& rows = table.at("rows");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& v = rows[i]["compare"]["thesis"];
    double x;
    if (v.is_number()) x = v.get<double>();
    else if (v.is_string() && v.get<std::string>() == "inf") x = inf;
    else continue;
    const double key = longest ? x : -x;
    if (key > best_key) best_key = key, best = i;
  }
  return best;
}

nlohmann::ordered_json write_table_replays(const ExperimentSpec& spec, const nlohmann::ordered_json& table,
                                           std::shared_ptr<const LearnedGait> gait, const std::string& out_dir,
                                           const std::string& three_js_path) {
  namespace fs = std::filesystem;
  nlohmann::ordered_json entries = nlohmann::ordered_json::array();
  const fs::path dir = fs::path(out_dir) / "replays";
  std::error_code ec;
  if (this_process_writes() && fs::is_directory(dir, ec))
    for (const auto& f : fs::directory_iterator(dir))
      if (f.path().filename().string().rfind(spec.id + "_row", 0) == 0 && f.path().extension() == ".html") fs::remove(f.path());
  if (spec.kind == SpecKind::stand || table.at("rows").empty()) return entries;
  const std::size_t row = thesis_best_row(spec, table);
  const nlohmann::ordered_json& trow = table["rows"][row];
  // The row's first trial exactly as the table ran it (run_tables writes its whole setup);
  // best_frequency at the speed we found best.
  TrialSetup setup;
  ConfigReader cfg(nlohmann::json::parse(trow.at("setup").dump()), spec.id + " row " + std::to_string(row) + " setup");
  setup.read(cfg);
  cfg.finish();
  if (spec.kind == SpecKind::best_frequency) {
    const auto& ours = trow["compare"]["ours"];
    if (!ours.is_number()) return entries;
    setup.set("speed", ours.get<double>());
  }
  const std::string name = spec.id + "_row" + std::to_string(row) + ".html";
  const std::string why = spec.kind == SpecKind::best_frequency ? "the first row, at our best speed" : "the thesis's best row";
  const std::string label = trow.value("label", "");
  const std::string title = spec.id + " row " + std::to_string(row) + (label.empty() ? "" : " (" + label + ")") + ": " + why;
  make_out_subfolder(dir.string(), "--out");  // inside out_dir, which exists
  const TrialResult r = write_trial_replay((dir / name).string(), title, setup, gait, kReplayHz, three_js_path);
  nlohmann::ordered_json e;
  e["row"] = row;
  e["why"] = why;
  e["file"] = "replays/" + name;
  e["status"] = to_string(r.status);
  e["walk_time_s"] = to_json(r)["walk_time_s"];
  // The replay must be the trial the table counted (same setup, deterministic kernel).
  if (trow.contains("repeats") && !trow["repeats"].empty()) {
    const auto& first = trow["repeats"][0];
    const bool same = first["status"] == e["status"] &&
                      (first["walk_time_s"] == e["walk_time_s"] || (first["walk_time_s"] == "inf" && r.status == TrialStatus::walking));
    if (!same)
      std::cerr << "walker: warning: the replay of " << spec.id << " row " << row << " differs from the table's trial ("
                << first.dump() << " vs " << e["status"] << ")\n";
  }
  entries.push_back(e);
  return entries;
}

}  // namespace walker
