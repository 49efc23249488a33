#pragma once
// The REPORT.md section of the ensemble (experiments/studies/ensemble.hpp), read back from what
// `walker reproduce --ensemble N` wrote.
#include <string>

namespace walker {

// The section from <results_dir>/ensemble.json ("" when there is none).
std::string render_ensemble_section(const std::string& results_dir);

}  // namespace walker
