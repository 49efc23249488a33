#pragma once
// The figure and the report of one table: the measure against the swept parameter (a log axis
// where the setting spans decades), one series per combination of the other swept settings,
// filled markers for rows that walk on and open ones for falls, the thesis's values dashed
// where the table has them, and a note when every trial fell.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/svg_plot.hpp"
#include "experiments/spec/findings.hpp"

namespace walker {

PlotSpec sweep_panel(const nlohmann::ordered_json& table);
std::string render_sweep_figure(const nlohmann::ordered_json& table);

// Markdown for <out>/<id>.md: title, what was run, the table, the figure, the findings.
std::string render_sweep_report(const nlohmann::ordered_json& table, const nlohmann::ordered_json& run_info,
                                const std::vector<Finding>& findings, const std::string& figure_file);

}  // namespace walker
