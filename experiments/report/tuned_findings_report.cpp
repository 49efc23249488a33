#include "experiments/report/tuned_findings_report.hpp"

#include <filesystem>
#include <map>
#include <sstream>

#include "core/number_format.hpp"
#include "search/result_table.hpp"

namespace walker {

namespace {

using ojson = nlohmann::ordered_json;

std::string gains_text(const ojson& best) {
  std::string out;
  for (const auto& [k, v] : best.items()) out += (out.empty() ? "" : ", ") + k + " " + significant_text(v.get<double>(), 3);
  return out;
}

}  // namespace

std::string ensemble_document_path(const std::string& dir) {
  for (const std::string& p : {dir + "/ensemble.json", dir + "/ensemble/ensemble.json"})
    if (std::filesystem::exists(p)) return p;
  return "";
}

std::string render_tuned_findings_section(const std::string& dir, const std::vector<Finding>& at_thesis_gains) {
  const std::string path = dir + "/finding_searches.json";
  if (!std::filesystem::exists(path)) return "";
  const ojson s = read_json_file(path);
  std::map<std::string, std::string> robots;  // finding -> "k/n"
  const std::string ens = ensemble_document_path(dir);
  if (!ens.empty())
    for (const auto& f : read_json_file(ens)["findings"])
      robots[f["id"].get<std::string>()] = std::to_string(f.value("members_holding", 0)) + "/" + std::to_string(f.value("members_run", 0));
  const ojson& models = s["models"];
  std::ostringstream o;
  o << "## The findings three ways: the thesis's gains, gains tuned for this robot, and the ensemble\n\n"
    << "Produced by `" << s.value("command", "walker findings") << "`" << (s.value("quick", false) ? " (**--quick**: a smoke version)" : "")
    << ": each finding stated as searches in [experiments/data/studies/finding_searches.json](../experiments/data/studies/finding_searches.json) "
    << "(which reflexes, which condition, which outcome makes the claim hold), " << s.value("budget", 0) << " evaluations each, "
    << s.value("trials", 0) << " trials. A search's \"falls\" means that it found no gains in its space that walk on at every "
    << "check phase: weaker evidence than a \"walks on\", as a larger budget might find some. Every winner runs again with "
    << "`walker run --config " << path << "#/models/<m>/findings/<f>/searches/<s>/best_setup`.\n\n";
  o << "| finding | at the thesis's gains | robots holding it at the thesis's gains |";
  for (const auto& m : models) o << " tuned: " << m["model"].get<std::string>() << " |";
  o << "\n|---|---|---|";
  for (std::size_t i = 0; i < models.size(); ++i) o << "---|";
  o << "\n";
  std::map<std::string, int> held;
  for (const Finding& f : at_thesis_gains) {
    o << "| " << f.section << ": " << f.claim << " | " << f.verdict << " | " << (robots.count(f.id) ? robots[f.id] : "–") << " |";
    for (const auto& m : models) {
      std::string cell = "–";
      for (const auto& x : m["findings"])
        if (x["finding"] == f.id) {
          cell = x["verdict"].get<std::string>();
          if (cell == "holds") ++held[m["model"].get<std::string>()];
        }
      o << " " << cell << " |";
    }
    o << "\n";
  }
  o << "\nWith tuned gains:";
  for (const auto& m : models)
    o << " " << m["model"].get<std::string>() << " " << held[m["model"].get<std::string>()] << " of " << at_thesis_gains.size()
      << " findings hold (" << m.value("findings_searched", 0) << " searched);";
  o << " the goal is 11 of 14, or a search that refutes each finding that does not hold (below).\n\n";
  o << "### The searches\n\n| model | finding | search | claimed | winner | check phases (walk time, s) | holds |\n|---|---|---|---|---|---|---|\n";
  for (const auto& m : models)
    for (const auto& f : m["findings"]) {
      if (!f.contains("searches")) continue;
      for (const auto& x : f["searches"]) {
        std::string times;
        for (const auto& t : x["check_walk_time_s"]) times += (times.empty() ? "" : " ") + significant_text(t.get<double>(), 3);
        if (x.contains("reference_median_walk_time_s"))
          times += " (median " + significant_text(x["median_walk_time_s"].get<double>(), 3) + " vs " +
                   significant_text(x["reference_median_walk_time_s"].get<double>(), 3) + " without)";
        o << "| " << m["model"].get<std::string>() << " | " << f["finding"].get<std::string>() << " | " << x["id"].get<std::string>()
          << " | " << x["outcome_claimed"].get<std::string>() << " | " << gains_text(x["best"]) << " | " << times << " | "
          << (x.value("holds", false) ? "yes" : "**no**") << " |\n";
      }
    }
  o << "\nNot searched, and why: ";
  bool first = true;
  for (const auto& f : models.at(0)["findings"])
    if (f.contains("why")) {
      o << (first ? "" : "; ") << f["finding"].get<std::string>() << ": " << f["why"].get<std::string>();
      first = false;
    }
  o << ".\n";
  return o.str();
}

}  // namespace walker
