#pragma once
// Support-phase detector from the sole force sensors: which foot carries the robot, and the
// events the reflexes are timed on (landing = t0 of eq. 16; start of single support = t0 of the
// knee reflex, eq. 18-21).
//
// Per foot, "loaded" is a hysteresis on that foot's force sum (4 corners, N):
//   unloaded -> loaded   when force >= on_fraction  x body weight,
//   loaded   -> unloaded when force <  off_fraction x body weight.
// Defaults 0.15 / 0.05 of m g (10.3 N / 3.4 N for 7 kg): a foot in the air reads exactly 0, a
// stance foot 30-70 N (thesis 3.1: 68 N standing on one foot), so the band rejects brushing
// contacts and sensor ripple during the load transfer of double support without delaying a real
// landing by more than a control step.
#include <array>
#include <limits>

#include "core/param_spec.hpp"
#include "core/sensor_frame.hpp"

namespace walker {

constexpr int foot_index(Side s) { return static_cast<int>(s); }  // left 0, right 1

// "Never happened": -inf, so t - t0 is +inf and eq. 16 gives 0 before a foot's first landing.
inline constexpr double kNever_s = -std::numeric_limits<double>::infinity();

enum class Stance { none, left, right, double_support };

struct SupportPhaseConfig {
  double body_weight_N = 7.0 * 9.81;  // m g (thesis 3.1: 7 kg); pass the model's own
  double on_fraction = 0.15;          // of body weight: foot becomes loaded at or above
  double off_fraction = 0.05;         // of body weight: foot becomes unloaded below
};

// What happened in this update (all false when nothing changed).
struct SupportEvents {
  std::array<bool, 2> landed{};                // foot went unloaded -> loaded
  std::array<bool, 2> lifted{};                // foot went loaded -> unloaded
  std::array<bool, 2> single_support_start{};  // stance became single on this foot
  bool double_support_start = false;           // stance became double
  bool flight_start = false;                   // stance became none after some contact
};

struct SupportState {
  double t_s = 0.0;
  Stance stance = Stance::none;
  std::array<bool, 2> loaded{};
  std::array<double, 2> force_N{};
  std::array<double, 2> last_landing_t_s{kNever_s, kNever_s};
  std::array<double, 2> single_support_start_t_s{kNever_s, kNever_s};
  SupportEvents events;

  // True when this foot's last landing is at least as recent as the other foot's (and it has
  // landed): the "landing leg" of the thesis's knee reflex.
  bool landed_last(Side s) const {
    const int i = foot_index(s), o = 1 - i;
    return last_landing_t_s[i] != kNever_s && last_landing_t_s[i] >= last_landing_t_s[o];
  }
};

class SupportPhase {
 public:
  // Throws std::invalid_argument unless body_weight_N > 0 and 0 <= off_fraction < on_fraction.
  explicit SupportPhase(const SupportPhaseConfig& config = {});

  // One control step. The first frame after construction/reset treats every foot already loaded
  // as landing at that frame's time (the robot is set down at the start of a trial).
  SupportState update(const SensorFrame& frame);

  const SupportState& state() const { return state_; }
  void reset();

  double on_threshold_N() const { return on_N_; }
  double off_threshold_N() const { return off_N_; }

 private:
  double on_N_;
  double off_N_;
  SupportState state_;
};

// support_on_fraction, support_off_fraction.
const ParamSpecList& support_phase_param_specs();

const char* to_string(Stance s);

}  // namespace walker
