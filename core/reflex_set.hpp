#pragma once
// All reflexes of one trial together: theta = alpha + beta (eq. 14). Builds, in registry
// order, every reflex whose switch is on, and adds their contributions each control step.
//
// A reflex switched off contributes exactly +0.0; a reflex switched on with gain 0 gives the
// bit-identical output (contributions are added onto a +0.0 array, 0 x finite is +-0.0, which
// adds to +0.0), given finite sensor values.
#include <memory>
#include <vector>

#include "core/reflex.hpp"
#include "core/setting_values.hpp"

namespace walker {

class ReflexSet {
 public:
  // `values` holds (at least) every reflex setting (core/reflex_registry.hpp).
  explicit ReflexSet(const SettingValues& values);

  // One control step; in.dt_s > 0 (throws std::invalid_argument otherwise).
  ReflexOutput step(const ReflexInput& in);

  std::size_t active_count() const { return reflexes_.size(); }

 private:
  std::vector<std::unique_ptr<Reflex>> reflexes_;
};

}  // namespace walker
