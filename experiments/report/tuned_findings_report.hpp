#pragma once
// REPORT.md's section on the findings three ways: at the thesis's gains (this run), with gains
// tuned for this robot (walker findings: <dir>/finding_searches.json) and over the ensemble of
// plausible robots (<dir>/ensemble.json or <dir>/ensemble/ensemble.json).
#include <string>
#include <vector>

#include "experiments/spec/findings.hpp"

namespace walker {

// "" when there is no finding_searches.json.
std::string render_tuned_findings_section(const std::string& results_dir, const std::vector<Finding>& at_thesis_gains);

// The ensemble document a report reads: <dir>/ensemble.json, else <dir>/ensemble/ensemble.json ("" if none).
std::string ensemble_document_path(const std::string& results_dir);

}  // namespace walker
