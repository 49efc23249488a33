#pragma once
// Sagittal ankle reflex (thesis 4.1, eq. 25) on ankle1 (ankle pitch): d(beta)/dt = B4 dc/dt,
// B4 = B_ankle_bis. The thesis: c is "the evolution of the center of mass along the sagittal
// plane". Two readings, both along the ground x axis (the walking direction; while turning the
// robot's sagittal axis drifts from x -- SensorFrame carries no heading):
//
// (a) com_over_support_m (default): c = CoM x - support point x, m. The support point is the
//     load-weighted mean of the two ankle centres, w_f = foot force / both feet's force, so it
//     slides continuously from one ankle to the other through double support (no jump in c when
//     the stance foot changes). In flight (no load) the step is skipped: beta and c_prev hold,
//     and the change over the flight is taken up at the next loaded frame.
//     Sign: beta = +k c. CoM ahead of the support point -> toes down (+ ankle1 = toes down on both
//     legs, HOAP2_MODEL 3), which presses the toes, moves the CoP forward and pushes the body back:
//     negative feedback on the CoM offset (ankle strategy).
// (b) sagittal_cop_N: c = front minus rear sole force summed over both feet, N (0 in flight).
//     Sign: beta = -k c, the sagittal twin of the lateral CoP reflex (core/ankle_reflex.hpp): c > 0
//     means the ground pushes the toes harder; the ankle yields (toes up), keeping the sole flat --
//     negative feedback on c through the contact. (The +k c sign would be positive feedback through
//     the contact: the foot would roll onto its toes.)
//
// Integration as eq. 17: beta += sign k (c - c_prev) from beta = 0 at c_prev = 0 (CoM over the
// support point / centred CoP), no reset. The one beta goes to BOTH ankle1 joints (the thesis
// shows one "ankle1 trajectory"); on the swing foot it only tilts the landing foot by the same
// small angle. k in SI: kScaleSagittalCom x B_ankle_bis (rad/m) or kScaleSagittalCop x B_ankle_bis
// (rad/N).
#include <optional>

#include "core/derivative_reflex.hpp"
#include "core/reflex.hpp"
#include "core/sensor_frame.hpp"

namespace walker {

enum class SagittalSignal { com_over_support_m, sagittal_cop_N };

// Load-weighted ankle x; nullopt when neither foot carries any force.
std::optional<double> sagittal_support_point_x_m(const SensorFrame& frame);

// Signal c of the chosen reading (nullopt for (a) in flight).
std::optional<double> sagittal_signal(SagittalSignal signal, const SensorFrame& frame);

class SagittalReflex : public Reflex {
 public:
  // CoM reading: d(beta) = +k dc; CoP reading: d(beta) = -k dc (see above).
  SagittalReflex(SagittalSignal signal, double k_si)
      : signal_(signal), integrator_(signal == SagittalSignal::com_over_support_m ? k_si : -k_si) {}
  // beta for l_ankle1 and r_ankle1 alike, rad.
  double step(const SensorFrame& frame);
  void step(const ReflexInput& in, ReflexOutput& out) override;
  double beta_rad() const { return integrator_.beta_rad(); }
  void reset() { integrator_.reset(); }

 private:
  SagittalSignal signal_;
  DerivativeReflex integrator_;  // eq. 25
};

// The declaration: switch "sagittal", sagittal_signal, gain B_ankle_bis.
ReflexDecl sagittal_reflex_decl();

const char* to_string(SagittalSignal s);
// "com" | "cop"; throws std::invalid_argument otherwise.
SagittalSignal parse_sagittal_signal(const char* name);

}  // namespace walker
