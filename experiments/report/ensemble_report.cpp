#include "experiments/report/ensemble_report.hpp"

#include <filesystem>
#include <sstream>

#include "core/number_format.hpp"
#include "search/result_table.hpp"

namespace walker {

namespace {

using ojson = nlohmann::ordered_json;

std::string num(const ojson& v, int digits = 3) { return v.is_number() ? significant_text(v.get<double>(), digits) : "–"; }

}  // namespace

std::string render_ensemble_section(const std::string& dir) {
  const std::string path = dir + "/ensemble.json";
  if (!std::filesystem::exists(path)) return "";
  const ojson e = read_json_file(path);
  std::ostringstream o;
  const ojson& members = e["members"];
  o << "## The tables over an ensemble of plausible robots\n\n"
    << "Every row also ran under " << members.size() << " robots drawn once by a fixed-seed Latin hypercube from the "
    << "stated ranges of the uncertain parameters ([experiments/data/studies/ensemble.json](../experiments/data/studies/ensemble.json), "
    << "seed " << e["design"].value("seed", 0) << "; " << e.value("trials", 0) << " trials"
    << (e.value("quick", false) ? ", **quick**" : "") << "). A row's walks-on probability is the mean of the robots' "
    << "walks-on shares over their start phases, with a 90 % Wilson interval over the robots (column \"robots\" of "
    << "each table below). Any robot's trial runs again with `walker run --config <table>#/rows/<r>/setup` and that "
    << "robot's options.\n\n";
  const bool weighted = e.contains("weighting");
  o << "| robot | options |" << (weighted ? " log-likelihood (calibration) | weight |" : "") << "\n|---|---|"
    << (weighted ? "---|---|" : "") << "\n";
  for (std::size_t m = 0; m < members.size(); ++m) {
    o << "| " << members[m]["id"].get<std::string>() << " | `" << members[m]["options"].get<std::string>() << "` |";
    if (weighted) o << " " << num(e["weighting"]["log_likelihood"][m]) << " | " << num(e["weighting"]["weight"][m]) << " |";
    o << "\n";
  }
  if (weighted) {
    const ojson& w = e["weighting"];
    const ojson& s = e["heldout_scores"];
    o << "\n**Weighting** (stated before the run): " << w.value("text", "") << "\n\nOn " << w.value("calibration_rows", 0)
      << " calibration rows the weights give " << num(w["effective_members"]) << " effective robots. The predictions on the "
      << s["weighted_ensemble"].value("rows", 0) << " held-out rows with a walks-on verdict:\n\n"
      << "| prediction | Brier score | log loss |\n|---|---|---|\n";
    const std::pair<const char*, const char*> names[] = {{"weighted_ensemble", "the weighted ensemble"},
                                                         {"unweighted_ensemble", "the unweighted ensemble"},
                                                         {"default_model", "the deterministic default model"},
                                                         {"base_rate", "the base rate"}};
    for (const auto& [k, label] : names)
      o << "| " << label << (std::string(k) == "base_rate" ? " (" + num(s["base_rate_value"]) + ")" : "") << " | "
        << num(s[k]["brier"]) << " | " << num(s[k]["log_loss"]) << " |\n";
    const double b = s["weighted_ensemble"]["brier"].get<double>();
    bool below = true;
    for (const char* k : {"unweighted_ensemble", "default_model", "base_rate"}) below = below && b < s[k]["brier"].get<double>();
    o << "\nGoal (held-out Brier ≤ 0.15 and below every reference): **" << (b <= 0.15 && below ? "met" : "not met") << "**.\n\n";
    o << "What the calibration tables say of each uncertain parameter (weighted by the robots' likelihoods):\n\n"
      << "| parameter | prior 5 / 50 / 95 % | posterior mean | posterior 5 / 50 / 95 % |\n|---|---|---|---|\n";
    for (const auto& p : e["posterior"]) {
      auto q = [&](const ojson& a) { return num(a[0], 4) + " / " + num(a[1], 4) + " / " + num(a[2], 4); };
      o << "| " << p["name"].get<std::string>() << " | " << q(p["prior_q05_q50_q95"]) << " | " << num(p["posterior_mean"], 4)
        << " | " << q(p["posterior_q05_q50_q95"]) << " |\n";
    }
  }
  if (!e["findings"].empty()) {
    o << "\nThe thesis's findings over the robots (the share of robots under which each holds, at the thesis's gains):\n\n"
      << "| finding | robots where it holds |\n|---|---|\n";
    for (const auto& f : e["findings"])
      o << "| " << f.value("claim", f.value("id", "")) << " | " << f.value("members_holding", 0) << "/" << f.value("members_run", 0)
        << " |\n";
  }
  return o.str();
}

}  // namespace walker
