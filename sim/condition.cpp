#include "sim/condition.hpp"

namespace walker {

nlohmann::json to_json(const Condition& c) {
  return {{"speed", c.speed}, {"backwards", c.backwards}, {"amplitude", c.amplitude},
          {"slope_deg", c.slope_deg}, {"gravity_mps2", c.gravity_mps2}, {"duration_s", c.duration_s},
          {"start_phase_rad", c.start_phase_rad}};
}

}  // namespace walker
