#pragma once
// results/REPORT.md: every table side by side with the thesis, agreement summaries,
// the thesis's qualitative findings checked against our rows, and figures.
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "experiments/spec/findings.hpp"

namespace walker {

// Writes the SVG figures into figures_dir; returns their file names (relative).
std::vector<std::string> write_report_figures(const TablesById& tables, const std::string& figures_dir);

// A second run's tables shown beside ours (e.g. today's model before the fidelity study).
struct BesideTables {
  std::string label;  // "converged physics, foot CoP"
  TablesById tables;
  std::vector<Finding> findings;
};

std::string render_report(const TablesById& tables, const std::vector<std::string>& table_order,
                          const nlohmann::ordered_json& run_info, const std::vector<Finding>& findings,
                          const std::vector<std::string>& figures, const std::string& extra_markdown = "",
                          const BesideTables* beside = nullptr);

}  // namespace walker
