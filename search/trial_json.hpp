#pragma once
// TrialResult as a result-table row: NaN becomes null with "<key>_status" beside it.
#include <nlohmann/json.hpp>
#include <string>

#include "sim/trial.hpp"

namespace walker {

nlohmann::ordered_json to_json(const TrialResult& r);

// The recording as CSV: one row per sample, columns named with units.
std::string recording_csv(const TrialRecording& rec);

}  // namespace walker
