#pragma once
// How `walker records` and `walker scaling-laws` spend their trials (experiments/FAST_STUDIES.md).
//   full: every level / speed optimised with the whole budget, as the studies ran first;
//   fast: fewer and shorter-lived trials for the same questions - carried gains probed before a
//         ladder level is optimised, search evaluations stopped once they cannot beat the
//         incumbent, speeds climbed per seed from the neighbour's optimum (see the commands).
// Both are deterministic and independent of the thread count; `full` stays for comparison.
#include <string>

namespace walker {

enum class StudyStrategy { full, fast };

std::string to_string(StudyStrategy s);  // "full" | "fast"
// Throws ConfigError naming the option (what(): "--strategy: ...") for anything else.
StudyStrategy study_strategy_from_string(const std::string& s);

}  // namespace walker
