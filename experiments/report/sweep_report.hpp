#pragma once
// The figure and the report of one table: the measure against a swept number setting (the
// spec's "figure": {"x"}, else the first swept number setting with more than two values, else
// the first), a log axis where it spans decades (or as "log_x" says), one series per
// combination of the other swept settings that vary at one x (or of "series"), each with its own
// colour and dash and one legend entry; filled markers for rows that walk on, open ones for
// falls (explained once in the legend), the thesis's values dashed where the table has them, and
// a note when every trial fell, when series are left out or when rows share a point.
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
