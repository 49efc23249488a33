#pragma once
// What a reflex is to the controller: a unit that, every control step, adds its beta to the
// CPG trajectories (theta = alpha + beta, eq. 14) and may feed an input back to the CPG.
// Each reflex declares itself once (ReflexDecl): its switch, its variants and readings, its
// gains in thesis units with their ranges and defaults, its thesis-to-SI scales, and how to
// build it from the values. core/reflex_registry.cpp lists the declarations, one line each;
// the CLI options, --help, config reading, result JSON and sweep names all come from there.
#include <functional>
#include <memory>
#include <string>

#include "core/dof.hpp"
#include "core/sensor_frame.hpp"
#include "core/setting.hpp"
#include "core/setting_values.hpp"
#include "core/support_phase.hpp"

namespace walker {

struct ReflexInput {
  const SensorFrame& frame;
  const SupportState& support;   // SupportPhase::update of this same frame
  double left_hip1_phase_rad;    // 0 = left leg fully forward (core/turning.hpp)
  double dt_s;                   // the control step, > 0
};

struct ReflexOutput {
  DofArray beta_rad{};               // added to alpha (eq. 14)
  double hip2_radius_input_G = 0.0;  // eq. 22, for the hip2 limit cycle (eq. 23-24)
};

class Reflex {
 public:
  virtual ~Reflex() = default;
  // Adds this reflex's contribution to `out` (contributions on the same DOF add).
  virtual void step(const ReflexInput& in, ReflexOutput& out) = 0;
};

struct ReflexDecl {
  std::string name;     // the switch: "ankle"; also the CLI flag --ankle
  std::string summary;  // one line with the thesis section and equations
  SettingList settings; // variants (section "variants"), gains ("gains"), scales ("scales")
  // Builds the reflex from the values (of every setting; it reads its own).
  std::function<std::unique_ptr<Reflex>(const SettingValues&)> make;
};

}  // namespace walker
