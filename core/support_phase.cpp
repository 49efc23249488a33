#include "core/support_phase.hpp"

#include <stdexcept>

namespace walker {

namespace {

Stance stance_from(const std::array<bool, 2>& loaded) {
  if (loaded[0] && loaded[1]) return Stance::double_support;
  if (loaded[0]) return Stance::left;
  if (loaded[1]) return Stance::right;
  return Stance::none;
}

}  // namespace

SupportPhase::SupportPhase(const SupportPhaseConfig& config) {
  if (!(config.body_weight_N > 0.0))
    throw std::invalid_argument("SupportPhase: body_weight_N must be > 0");
  if (!(config.off_fraction >= 0.0 && config.off_fraction < config.on_fraction))
    throw std::invalid_argument("SupportPhase: need 0 <= off_fraction < on_fraction");
  on_N_ = config.on_fraction * config.body_weight_N;
  off_N_ = config.off_fraction * config.body_weight_N;
}

void SupportPhase::reset() { state_ = SupportState{}; }

SupportState SupportPhase::update(const SensorFrame& frame) {
  SupportState next = state_;
  next.t_s = frame.t_s;
  next.events = SupportEvents{};
  for (Side side : {Side::left, Side::right}) {
    const int i = foot_index(side);
    const double f = foot_force_N(frame, side);
    next.force_N[i] = f;
    // Hysteresis: a loaded foot stays loaded until it drops below the lower threshold.
    next.loaded[i] = state_.loaded[i] ? (f >= off_N_) : (f >= on_N_);
    if (next.loaded[i] && !state_.loaded[i]) {
      next.events.landed[i] = true;
      next.last_landing_t_s[i] = frame.t_s;
    }
    if (!next.loaded[i] && state_.loaded[i]) next.events.lifted[i] = true;
  }
  next.stance = stance_from(next.loaded);
  if (next.stance != state_.stance) {
    switch (next.stance) {
      case Stance::left:
      case Stance::right: {
        const int i = next.stance == Stance::left ? 0 : 1;
        next.events.single_support_start[i] = true;
        next.single_support_start_t_s[i] = frame.t_s;
        break;
      }
      case Stance::double_support: next.events.double_support_start = true; break;
      case Stance::none: next.events.flight_start = true; break;
    }
  }
  state_ = next;
  return state_;
}

const ParamSpecList& support_phase_param_specs() {
  static const ParamSpecList specs = {
      {"support_on_fraction", "1", 0.15, 0.01, 1.0,
       "foot becomes loaded when its 4-sensor force sum reaches this fraction of m g"},
      {"support_off_fraction", "1", 0.05, 0.0, 0.99,
       "loaded foot becomes unloaded below this fraction of m g (must be < support_on_fraction)"},
  };
  return specs;
}

const char* to_string(Stance s) {
  switch (s) {
    case Stance::none: return "none";
    case Stance::left: return "left";
    case Stance::right: return "right";
    case Stance::double_support: return "double";
  }
  return "?";
}

}  // namespace walker
