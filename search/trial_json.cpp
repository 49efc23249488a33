#include "search/trial_json.hpp"

#include <iomanip>
#include <limits>
#include <sstream>

#include "core/support_phase.hpp"
#include "search/result_table.hpp"
#include "sim/measure_registry.hpp"

namespace walker {

nlohmann::ordered_json to_json(const TrialResult& r) {
  nlohmann::ordered_json j;
  j["status"] = to_string(r.status);
  j["fall_cause"] = r.fall_cause;
  for (const Measure& m : measure_registry())
    if (m.scope == MeasureScope::trial) put_number(j, m.name, m.of(r));
  j["steps_taken"] = r.steps_taken;
  j["physics_steps"] = r.physics_steps;
  return j;
}

std::string recording_csv(const TrialRecording& rec) {
  std::ostringstream o;
  o << std::setprecision(std::numeric_limits<double>::max_digits10);
  o << "t_s";
  for (const char* what : {"alpha", "theta", "angle"})
    for (const auto& n : kDofThesisNames) o << ',' << what << '_' << n << "_rad";
  for (int k = 0; k < 8; ++k) o << ",S" << k << "_N";
  o << ",cop_left_N,cop_right_N,torso_x_m,torso_y_m,torso_z_m,tilt_roll_rad,tilt_pitch_rad,stance";
  // Added after the original 56 columns, so that loading by position still works.
  for (const auto& n : kDofThesisNames) o << ",beta_" << n << "_rad";
  o << ",cop_left_x_m,cop_left_y_m,cop_left_z_m,cop_right_x_m,cop_right_y_m,cop_right_z_m,com_x_m,com_y_m,com_z_m"
       ",torso_yaw_rad,support_phase\n";
  for (size_t i = 0; i < rec.t_s.size(); ++i) {
    o << rec.t_s[i];
    for (const auto* series : {&rec.alpha_rad, &rec.theta_rad, &rec.angle_rad})
      for (double v : (*series)[i]) o << ',' << v;
    for (double v : rec.sole_force_N[i]) o << ',' << v;
    o << ',' << rec.lateral_cop_N[i][0] << ',' << rec.lateral_cop_N[i][1];
    for (double v : rec.torso_position_m[i]) o << ',' << v;
    o << ',' << rec.tilt_rad[i][0] << ',' << rec.tilt_rad[i][1] << ',' << rec.stance[i];
    for (double v : rec.beta_rad[i]) o << ',' << v;
    for (const auto& foot : rec.cop_m[i])
      for (double v : foot) o << ',' << v;  // nan: the foot carries nothing
    for (double v : rec.com_m[i]) o << ',' << v;
    o << ',' << rec.torso_yaw_rad[i] << ',' << to_string(static_cast<Stance>(rec.stance[i])) << '\n';
  }
  return o.str();
}

}  // namespace walker
