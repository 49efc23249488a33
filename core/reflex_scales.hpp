#pragma once
// Thesis gain -> SI, in ONE place. Every reflex equation is evaluated with SI signals
// (N, rad, rad/s, m, s) and the gain as the thesis writes it; then
//     beta_SI = scale x (equation with the thesis gain),
// i.e. the SI gain the reflex units receive is  k = scale x thesis gain.
// The thesis states the units of almost none of its gains (thesis_tables.json: "partly unstated").
// Each scale below is either DERIVED (units follow from the thesis text or the robot model; a
// constant) or a CALIBRATION (one value chosen by an argument over the whole thesis, never fitted
// to a table row). A calibration is also a setting (scale_*, section "scales") whose range is what
// its argument allows, so a study can move it; its default is the value the argument picks.

namespace walker {

// --- Ankle roll, lateral CoP (thesis 3.3). c in N (core/ankle_reflex.hpp: four readings).

// eq. 15, DERIVED = 1 -> B in rad/N. The thesis's sensors read newtons (3.1: S4 = 19 ... sum 68 N
// for 7 kg) and beta is a joint angle in rad, whatever c is made of. Checks, per reading of c:
// body (F_right - F_left, swinging between about -70 and +70 N each step): B = 1/10000 gives a
// stance-synchronised trim of up to 0.007 rad, B = 1/1000 0.07 rad and B = 1/500 0.14 rad, where
// the thesis walks on, walks 38 s and falls in 2 s; Fig. 13's difference "of the order of 0.015
// radians" includes the jiggings. foot (one sole's right minus left, tens of N, 100-150 N at
// impacts): 0.003-0.015 rad at 1/10000; the contact loop (~20 kN/m per corner, lever 0.031 m ->
// dc/d(roll) ~ 2.5e3 N/rad) has loop gain ~0.25 there and ~5 at 1/500.
inline constexpr double kScaleAnkleEq15 = 1.0;

// eq. 16, DERIVED = 1 -> B2_eq16 in rad*s/N: same c and beta as eq. 15, divided by (t - t0) in s.
inline constexpr double kScaleAnkleEq16 = 1.0;

// eq. 17, CALIBRATION 4.5e-4 rad/N per thesis unit, range [4e-4, 5e-4]. Integrated exactly from
// c = 0, eq. 17 is beta = B3 c, the same loop as eq. 15 (for every reading of c), so the same SI
// loop gain must destabilise both. eq. 15 still walks at 1/1000 rad/N (38 s) and falls at 1/500
// (2 s); eq. 17 walks at B3 = 2 and falls at 5. B3 = 5 -> >= 1/500 and B3 = 2 -> <= 1/1000
// bracket the scale in [4e-4, 5e-4]. Consequences: the high-speed sweet spots B_ankle = 1/5..1/3
// map to 0.9e-4..1.5e-4 rad/N, eq. 15's own sweet spot (1/10000..1/7000). Not explained: eq. 17
// still walks at B3 = 1/1000 (4.5e-7 rad/N), where eq. 15 at a similar SI gain walks 20 s.
inline constexpr double kScaleAnkleEq17 = 4.5e-4;
inline constexpr double kScaleAnkleEq17Min = 4e-4;
inline constexpr double kScaleAnkleEq17Max = 5e-4;

// --- Knee (thesis 3.4, eq. 18/20/21).

// Rate B, CALIBRATION 0.1 rad/s per thesis unit, range [0.05, 0.3]. Read as rad/s, the thesis's
// B = 10 with delta = 0.1 s makes a 1 rad plateau: on the planted leg (hip and ankle pitch
// unchanged) that pitches the torso back by ~1 rad (57 deg) for eps + delta = 0.2-0.8 s, and
// doubles the gait's own knee excursion (0.70 -> 1.22 rad in the reference CSV). The thesis robot
// survives such settings for 20-40 s and calls the reflex "softening the landing", so the plateau
// must be a fraction of the gait's knee swing: 0.05-0.3 rad (3-17 deg) at B = 10, delta = 0.1 s;
// 0.1 gives 0.1 rad (5.7 deg) at a 1 rad/s ramp, which the servo (P = 10/s, 5 rad/s) follows.
// The default is the range's low end, 0.05, chosen by the fidelity study (results/fidelity.json,
// model m052; before it: 0.1).
inline constexpr double kScaleKneeRate = 0.05;
inline constexpr double kScaleKneeRateMin = 0.05;
inline constexpr double kScaleKneeRateMax = 0.3;

// Duration eps = B_knee, DERIVED = 1e-3 s/ms: the tables give it in ms ("duration of reflex [ms]").
inline constexpr double kKneeDurationSecondsPerMs = 1e-3;

// --- Gyroscope-driven gains (hip 3.5, torso 4.4).

// The thesis's "value returned by the gyroscope", CALIBRATION 1e-3 rad per thesis unit (as if
// the gyro value were in mrad), range [5e-4, 1.04e-3]. Evidence: eq. 26 with B_torso = 800 and
// the tilt in rad would bend the waist by 40 rad for a 3 deg slope; with 1e-3 the torso bends
// forward by 0.8 x the backward lean, and the thesis raises B_torso to 900 and 960 for 4 and 5
// deg -- a rad/rad gain creeping up to, never past, 1 = full compensation, so the unit is at most
// 1/960 = 1.04e-3; below 5e-4, 800 would compensate less than 40 % of the lean. eq. 22 with
// B1 = 2040 and the tilt in rad would add ~100 to the radius of a unit limit cycle; with 1e-3,
// G = 2.04 x tilt, a few percent for tilts of 0.02-0.05 rad (radius ~ 1 + G/2), and B1 = 3000
// (9 s) is simply a stronger modulation. The same sensor and code path feed B1, B2 and B_torso,
// so they share this one unit (setting scale_gyro).
inline constexpr double kThesisGyroUnit_rad = 1e-3;
inline constexpr double kThesisGyroUnitMin_rad = 5e-4;
inline constexpr double kThesisGyroUnitMax_rad = 1.0 / 960.0;
inline constexpr double kScaleHipG = kThesisGyroUnit_rad;       // eq. 22: G per (B1 x rad)
inline constexpr double kScaleHipAnkle = kThesisGyroUnit_rad;   // ankle2 counter-tilt: rad per (B2 x rad)
inline constexpr double kScaleTorsoTilt = kThesisGyroUnit_rad;  // eq. 26: rad per (B_torso x rad)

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

}  // namespace walker
