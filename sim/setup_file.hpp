#pragma once
// A trial setup read from a document (a file, or one inside a larger file), and the check that
// every setting given explicitly acts: a value that does nothing is an error, never ignored.
#include <string>

#include "sim/trial_setup.hpp"

namespace walker {

// Why an explicit setting does nothing ("the ankle reflex is off", "it acts only with
// ankle_variant eq17, not eq15"); empty when it acts.
std::string why_ineffective(const TrialSetup& setup, const std::string& name);

// Throws UsageError for the first explicit setting that does nothing, as
// "<prefix><name> does nothing: <why>"; prefix "--" for options.
void require_effective(const TrialSetup& setup, const std::string& prefix = "--");

// A setup document: FILE, or FILE#/json/pointer for one inside a larger file (a table row's
// "setup", an optimisation's "best_setup"). Strict; throws ConfigError naming the file and path.
TrialSetup read_setup_file(const std::string& reference, TrialSetup base = {});

}  // namespace walker
