#include "sim/measure_registry.hpp"

#include <stdexcept>

namespace walker {

namespace {

Measure trial_field(std::string name, std::string unit, std::string how, double TrialResult::*field,
                    bool repeat_column = false) {
  Measure m;
  m.name = std::move(name);
  m.unit = std::move(unit);
  m.how = std::move(how);
  m.field = field;
  m.repeat_column = repeat_column;
  return m;
}

Measure row_measure(std::string name, std::string unit, std::string how, std::string spec_kind) {
  Measure m;
  m.name = std::move(name);
  m.unit = std::move(unit);
  m.how = std::move(how);
  m.scope = MeasureScope::row;
  m.spec_kind = std::move(spec_kind);
  return m;
}

}  // namespace

double Measure::of(const TrialResult& r) const {
  if (field) return r.*field;
  if (derive) return derive(r);
  throw std::logic_error("measure " + name + " is not a trial's");
}

const std::vector<Measure>& measure_registry() {
  static const std::vector<Measure> registry = {
      trial_field("walk_time_s", "s", "from the CPG start (after the settle) to the fall or the end of the trial",
                  &TrialResult::walk_time_s, true),
      trial_field("distance_m", "m", "torso displacement along the start heading (+x), start to end",
                  &TrialResult::distance_m, true),
      trial_field("mean_speed_mps", "m/s", "distance_m / walk_time_s", &TrialResult::mean_speed_mps),
      trial_field("lateral_m", "m", "torso displacement across the start heading (+y)", &TrialResult::lateral_m),
      trial_field("heading_change_rad", "rad", "unwrapped change of the torso's yaw", &TrialResult::heading_change_rad),
      trial_field("turn_radius_m", "m", "radius of the circle fitted to the torso's path; NaN unless |heading change| > 1 rad",
                  &TrialResult::turn_radius_m, true),
      trial_field("cop_variance_N2", "N^2", "variance of the stance foot's lateral CoP c (eq. 15) over the single-support steps",
                  &TrialResult::cop_variance_N2, true),
      trial_field("tilt_roll_rms_rad", "rad", "RMS of the torso roll over the control steps", &TrialResult::tilt_roll_rms_rad),
      trial_field("tilt_pitch_rms_rad", "rad", "RMS of the torso pitch over the control steps", &TrialResult::tilt_pitch_rms_rad),
      trial_field("tilt_roll_max_rad", "rad", "largest |torso roll|", &TrialResult::tilt_roll_max_rad),
      trial_field("tilt_pitch_max_rad", "rad", "largest |torso pitch|", &TrialResult::tilt_pitch_max_rad),
      trial_field("energy_J", "J",
                  "sum over the physics steps from the CPG start and the 13 driven joints of |servo torque x joint rate| dt "
                  "(positive and braking work both count; the settle, the held joints and the contacts do not)",
                  &TrialResult::energy_J),
      trial_field("cost_of_transport", "1",
                  "energy_J / (total mass x gravity_mps2 x |distance_m|): energy per weight and metre walked "
                  "(infinite when the torso did not move)",
                  &TrialResult::cost_of_transport),
      row_measure("sum_force_N", "N", "sum of the eight sole forces, each averaged over the stand's last average_last_s (sim/stand.hpp)", "stand"),
      row_measure("best_frequency", "1",
                  "the row's grid speed that walks the whole trial with the smallest tilt (else the longest walk)",
                  "best_frequency"),
  };
  return registry;
}

const Measure* find_measure(const std::string& name) {
  for (const Measure& m : measure_registry())
    if (m.name == name) return &m;
  return nullptr;
}

std::vector<std::string> measure_names() {
  std::vector<std::string> names;
  for (const Measure& m : measure_registry()) names.push_back(m.name);
  return names;
}

}  // namespace walker
