#pragma once
// The fidelity section's "fails under every model, and why": the findings that hold under no
// model of the study, and the measured eq. 17 gain window (experiments/data/diagnostics/
// eq17_gain_window.json, run by `walker sweep ... --out results/diagnostics`) beside the gains the
// thesis walked on with at each speed.
#include <string>
#include <utility>
#include <vector>

namespace walker {

// `failing`: (finding id, the chosen model's evidence) for each finding that holds nowhere.
// Reads the window table and the thesis tables from results_dir; "" when there is nothing to say.
std::string render_failing_findings(const std::vector<std::pair<std::string, std::string>>& failing,
                                    const std::string& results_dir);

}  // namespace walker
