#pragma once
// The REPORT.md section of the fidelity study (experiments/studies/fidelity_study.hpp), read back
// from what the study wrote.
#include <string>

namespace walker {

// The section from <results_dir>/fidelity.json ("" when there is none).
std::string render_fidelity_section(const std::string& results_dir);

}  // namespace walker
