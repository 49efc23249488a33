#pragma once
// Thesis gain -> SI, in ONE place. Every reflex equation is evaluated with SI signals
// (N, rad, rad/s, m, s) and the gain as the thesis writes it; then
//     beta_SI = scale x (equation with the thesis gain),
// i.e. the SI gain the reflex units receive is  k = scale x thesis gain.
// The thesis states the units of almost none of its gains (thesis_tables.json: "partly unstated").
// Each scale below is either DERIVED (units follow from the thesis text or the robot model) or a
// CALIBRATION (one value chosen by an argument over the whole thesis, never fitted to a table row).
// The integrator may revise the calibrations: change the constant here, or override a field of
// ReflexScales for a study; results record the scales used (to_json below).
#include <nlohmann/json.hpp>

namespace walker {

// --- Ankle roll, lateral CoP (thesis 3.3). c = right-side minus left-side sole force, N.

// eq. 15, DERIVED = 1 -> B in rad/N. The thesis's sensors read newtons (3.1: S4 = 19 ... sum 68 N
// for 7 kg) and beta is a joint angle in rad. Checks: the sweet spot B = 1/10000 rad/N with the
// stance-foot |c| of tens of N up to ~100-150 N at impacts gives 0.003-0.015 rad, "of the order of
// 0.015 rad" (Fig. 13, which includes the jiggings); the foot-contact loop (ODE soft contact,
// ~20 kN/m per corner, lever 0.031 m -> dc/d(roll) ~ 2.5e3 N/rad) has loop gain ~0.25 at 1/10000
// and ~5 at 1/500, where the thesis falls within 2 s.
inline constexpr double kScaleAnkleEq15 = 1.0;

// eq. 16, DERIVED = 1 -> B2_eq16 in rad*s/N: same c and beta as eq. 15, divided by (t - t0) in s.
inline constexpr double kScaleAnkleEq16 = 1.0;

// eq. 17, CALIBRATION = 4.5e-4 -> rad/N per thesis unit. Integrated exactly from c = 0, eq. 17 is
// beta = B3 * c, the same loop as eq. 15, so the same SI loop gain must destabilise both. eq. 15
// still walks at 1/1000 rad/N (38 s) and falls at 1/500 (2 s); eq. 17 walks at B3 = 2 and falls at
// 5. B3 = 5 -> >= 1/500 and B3 = 2 -> <= 1/1000 bracket the scale in [4e-4, 5e-4]; 4.5e-4 is the
// middle. Consequences: the high-speed sweet spots B_ankle = 1/5..1/3 map to 0.9e-4..1.5e-4 rad/N,
// eq. 15's own sweet spot (1/10000..1/7000); B_ankle = 2 reaches the +-0.436 rad roll limit only at
// |c| ~ 480 N, never in walking. Not explained: eq. 17 still helps at B3 = 1/1000 (4.5e-7 rad/N),
// where eq. 15 at a similar SI gain does little; the thesis's low end does not fit any one scale.
inline constexpr double kScaleAnkleEq17 = 4.5e-4;

// --- Knee (thesis 3.4, eq. 18/20/21).

// Rate B, CALIBRATION = 0.1 -> rad/s per thesis unit. Read as rad/s, the thesis's B = 10 with
// delta = 0.1 s makes a 1 rad plateau: on the planted leg (hip and ankle pitch unchanged) that
// pitches the torso back by ~1 rad (57 deg) for eps + delta = 0.2-0.8 s, and doubles the gait's own
// knee excursion (0.70 -> 1.22 rad in the reference CSV). The thesis robot survives such settings
// for 20-40 s and calls the reflex "softening the landing", so the plateau must be a fraction of
// the gait's knee swing; 0.1 gives a 0.1 rad (5.7 deg) plateau at a 1 rad/s ramp, which the servo
// (P = 10/s, 5 rad/s) follows. Bounds: still within the knee range 0..2.27 rad (1.22 + 0.1).
inline constexpr double kScaleKneeRate = 0.1;

// Duration eps = B_knee, DERIVED = 1e-3 s/ms: the tables give it in ms ("duration of reflex [ms]").
inline constexpr double kKneeDurationSecondsPerMs = 1e-3;

// --- Gyroscope-driven gains (hip 3.5, torso 4.4).

// The thesis's "value returned by the gyroscope", CALIBRATION = 1e-3 rad per thesis unit (as if
// the gyro value were in mrad). Evidence: eq. 26 with B_torso = 800 and the tilt in rad would bend
// the waist by 40 rad for a 3 deg slope; with 1e-3 the torso bends forward by 0.8 x the backward
// lean, and the thesis raises B_torso to 900 and 960 for 4 and 5 deg -- a rad/rad gain creeping up
// to, never past, 1 = full compensation. eq. 22 with B1 = 2040 and the tilt in rad would add ~100
// to the radius of a unit limit cycle; with 1e-3, G = 2.04 x tilt, a few percent for tilts of
// 0.02-0.05 rad (radius ~ 1 + G/2), and B1 = 3000 (9 s) is simply a stronger modulation. The same
// sensor and code path feed B1, B2 and B_torso, so they share this one unit.
inline constexpr double kThesisGyroUnit_rad = 1e-3;
inline constexpr double kScaleHipG = kThesisGyroUnit_rad;       // eq. 22: G per (B1 x rad)
inline constexpr double kScaleHipAnkle = kThesisGyroUnit_rad;   // ankle2 counter-tilt: rad per (B2 x rad)
inline constexpr double kScaleTorsoTilt = kThesisGyroUnit_rad;  // eq. 26 on tilt pitch: rad per (B_torso x rad)
inline constexpr double kScaleTorsoRate = kThesisGyroUnit_rad;  // eq. 26 on pitch rate: rad per (B_torso x rad/s)

// --- Sagittal ankle pitch (thesis 4.1, eq. 25).

// Reading (a), CoM relative to the support point, DERIVED = 1 -> B_ankle_bis in rad/m. B = 1/3 with
// a CoM excursion of +-3-5 cm over the support foot gives 0.01-0.017 rad, a few hundredths of a
// rad as an ankle correction should be; nothing in the thesis asks for another unit.
inline constexpr double kScaleSagittalCom = 1.0;

// Reading (b), sagittal CoP front-minus-rear force in N, DERIVED = h / (m g) m/N, so that B_ankle_bis
// keeps its rad/m meaning: under the weight m g a CoP shift p from the sole centre gives
// front - rear = m g p / h, h = half the sensor span along x (touch plate 0.094 m, HOAP2_MODEL 6),
// m = 7 kg (thesis 3.1).
inline constexpr double kSolePlateHalfLength_m = 0.047;
inline constexpr double kThesisBodyWeight_N = 7.0 * 9.81;
inline constexpr double kScaleSagittalCop = kSolePlateHalfLength_m / kThesisBodyWeight_N;  // 6.84e-4

// --- Turning (thesis 4.2): DERIVED = 1, the thesis gives alpha + beta in rad.
inline constexpr double kScaleTurning = 1.0;

// The scales a ReflexSet uses; defaults are the constants above. Override fields for studies.
struct ReflexScales {
  double ankle_eq15 = kScaleAnkleEq15;
  double ankle_eq16 = kScaleAnkleEq16;
  double ankle_eq17 = kScaleAnkleEq17;
  double knee_rate = kScaleKneeRate;
  double hip_G = kScaleHipG;
  double hip_ankle = kScaleHipAnkle;
  double sagittal_com = kScaleSagittalCom;
  double sagittal_cop = kScaleSagittalCop;
  double torso_tilt = kScaleTorsoTilt;
  double torso_rate = kScaleTorsoRate;
  double turning = kScaleTurning;
};

inline nlohmann::json to_json(const ReflexScales& s) {
  return nlohmann::json{{"ankle_eq15", s.ankle_eq15},     {"ankle_eq16", s.ankle_eq16},
                        {"ankle_eq17", s.ankle_eq17},     {"knee_rate", s.knee_rate},
                        {"hip_G", s.hip_G},               {"hip_ankle", s.hip_ankle},
                        {"sagittal_com", s.sagittal_com}, {"sagittal_cop", s.sagittal_cop},
                        {"torso_tilt", s.torso_tilt},     {"torso_rate", s.torso_rate},
                        {"turning", s.turning}};
}

}  // namespace walker
