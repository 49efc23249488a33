#pragma once
// Every measured quantity, declared once: its name (the same in the trial JSON, the result
// tables, a spec's "measure" and the objective's wire format), its unit, how it is computed, and
// whether it is one trial's (read from a TrialResult) or one table row's (computed by the table
// runner for the spec kinds stand and best_frequency). The trial JSON (search/trial_json.hpp),
// the tables' per-repeat columns (experiments/studies/table_runner.cpp), the spec's measure
// choices (experiments/spec/experiment_spec.cpp) and the wire format of the gain objective
// (experiments/studies/gain_objective.cpp) iterate this list; none names a measure.
//
// Adding a measure is one declaration in measure_registry.cpp plus its computation: either a
// function of the other fields (`derive`), or, when it needs the trial's loop, a TrialResult
// field that run_trial (sim/trial.cpp) fills (`field`).
#include <string>
#include <vector>

#include "sim/trial.hpp"

namespace walker {

enum class MeasureScope { trial, row };

struct Measure {
  std::string name;
  std::string unit;
  std::string how;                              // how it is computed, one line
  MeasureScope scope = MeasureScope::trial;
  double TrialResult::*field = nullptr;         // trial: filled by run_trial (travels on the wire)...
  double (*derive)(const TrialResult&) = nullptr;  // ...or computed from the other fields
  bool repeat_column = false;                   // trial: a column of every repeat in result tables
  std::string spec_kind;                        // row: the spec kind whose runner computes it

  // A trial measure's value in `r` (throws std::logic_error for a row measure).
  double of(const TrialResult& r) const;
};

// In the order of the trial JSON: the trial measures, then the row measures.
const std::vector<Measure>& measure_registry();

// nullptr if no measure has this name.
const Measure* find_measure(const std::string& name);

// Every measure's name, in registry order (a spec's "measure" choices).
std::vector<std::string> measure_names();

}  // namespace walker
