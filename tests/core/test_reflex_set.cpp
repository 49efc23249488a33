#include "core/reflex_set.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace walker {
namespace {

constexpr double kDt = 0.01;

// A deterministic, gait-like stream of frames: feet alternately loaded (with double support and
// the odd flight), noisy corner forces, tilts, gyro, CoM and ankle positions.
std::vector<SensorFrame> synthetic_frames(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> noise(-1.0, 1.0);
  std::vector<SensorFrame> frames;
  for (int i = 0; i < n; ++i) {
    SensorFrame f;
    f.t_s = i * kDt;
    const double phase = std::fmod(f.t_s, 1.0);  // 1 s stride
    const double left_load = phase < 0.45 ? 1.0 : (phase < 0.55 ? (0.55 - phase) / 0.1 : 0.0);
    const double right_load = phase >= 0.5 ? 1.0 : (phase > 0.4 ? (phase - 0.4) / 0.1 : 0.0);
    const bool flight = i % 97 == 50;
    for (int k = 0; k < 4; ++k) {
      f.sole_force_N[k] = flight ? 0.0 : left_load * (17.0 + 8.0 * noise(rng));
      f.sole_force_N[4 + k] = flight ? 0.0 : right_load * (17.0 + 8.0 * noise(rng));
    }
    f.tilt_roll_rad = 0.04 * noise(rng);   // both signs
    f.tilt_pitch_rad = 0.03 * noise(rng);
    f.gyro_rad_s = {0.2 * noise(rng), 0.2 * noise(rng), 0.1 * noise(rng)};
    f.com_m = {0.1 * f.t_s + 0.02 * noise(rng), 0.02 * noise(rng), 0.25};
    f.foot_position_m[0] = {0.1 * f.t_s - 0.03, 0.039, 0.04};
    f.foot_position_m[1] = {0.1 * f.t_s + 0.03, -0.039, 0.04};
    frames.push_back(f);
  }
  return frames;
}

std::vector<ReflexOutput> run(const ReflexGains& g, const std::vector<SensorFrame>& frames,
                              const ReflexScales& scales = ReflexScales{}) {
  SupportPhase support;
  ReflexSet set(g, scales);
  std::vector<ReflexOutput> out;
  for (const SensorFrame& f : frames) {
    const SupportState s = support.update(f);
    out.push_back(set.step(f, s, std::fmod(2.0 * f.t_s, 6.283185307179586), kDt));
  }
  return out;
}

bool bit_identical(const std::vector<ReflexOutput>& a, const std::vector<ReflexOutput>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    if (std::memcmp(a[i].beta_rad.data(), b[i].beta_rad.data(), sizeof(DofArray)) != 0) return false;
    if (std::memcmp(&a[i].hip2_radius_input_G, &b[i].hip2_radius_input_G, sizeof(double)) != 0)
      return false;
  }
  return true;
}

bool any_nonzero(const std::vector<ReflexOutput>& a) {
  for (const auto& o : a) {
    if (o.hip2_radius_input_G != 0.0) return true;
    for (double v : o.beta_rad)
      if (v != 0.0) return true;
  }
  return false;
}

TEST(ReflexSet, AllOffIsExactlyPositiveZero) {
  const auto frames = synthetic_frames(400, 1);
  const auto out = run(ReflexGains{}, frames);
  const ReflexOutput zero{};
  for (const auto& o : out) {
    EXPECT_EQ(std::memcmp(o.beta_rad.data(), zero.beta_rad.data(), sizeof(DofArray)), 0);
    EXPECT_EQ(std::memcmp(&o.hip2_radius_input_G, &zero.hip2_radius_input_G, sizeof(double)), 0);
  }
}

struct ZeroGainCase {
  std::string name;
  std::function<void(ReflexGains&)> switch_on;    // on with its thesis gains
  std::function<void(ReflexGains&)> zero_gain;    // same, with gain 0
};

std::vector<ZeroGainCase> zero_gain_cases() {
  std::vector<ZeroGainCase> cases;
  for (AnkleVariant v : {AnkleVariant::eq15_proportional, AnkleVariant::eq16_stance_decay,
                         AnkleVariant::eq17_derivative})
    cases.push_back({std::string("ankle_") + to_string(v),
                     [v](ReflexGains& g) { g.ankle_on = true; g.ankle_variant = v; },
                     [](ReflexGains& g) { g.B = 0.0; g.B2_eq16 = 0.0; g.B_ankle = 0.0; }});
  for (KneeVariant v : {KneeVariant::eq18_step, KneeVariant::eq20_ramp, KneeVariant::eq21_sigmoid})
    cases.push_back({std::string("knee_") + to_string(v),
                     [v](ReflexGains& g) { g.knee_on = true; g.knee_variant = v; },
                     [](ReflexGains& g) { g.B_knee_rate = 0.0; }});
  cases.push_back({"hip", [](ReflexGains& g) { g.hip_on = true; },
                   [](ReflexGains& g) { g.B1 = 0.0; g.B2 = 0.0; }});
  for (SagittalSignal s : {SagittalSignal::com_over_support_m, SagittalSignal::sagittal_cop_N})
    cases.push_back({std::string("sagittal_") + to_string(s),
                     [s](ReflexGains& g) { g.sagittal_on = true; g.sagittal_signal = s; },
                     [](ReflexGains& g) { g.B_ankle_bis = 0.0; }});
  for (TorsoSignal s : {TorsoSignal::tilt_pitch_rad, TorsoSignal::gyro_pitch_rate_rad_s})
    cases.push_back({std::string("torso_") + to_string(s),
                     [s](ReflexGains& g) { g.torso_on = true; g.torso_signal = s; },
                     [](ReflexGains& g) { g.B_torso = 0.0; }});
  cases.push_back({"turning", [](ReflexGains& g) { g.turning_on = true; },
                   [](ReflexGains& g) { g.turn_alpha_rad = 0.0; g.turn_beta_rad = 0.0; }});
  return cases;
}

TEST(ReflexSet, ZeroGainIsBitIdenticalToOff) {
  const auto frames = synthetic_frames(600, 7);
  for (const ZeroGainCase& c : zero_gain_cases()) {
    ReflexGains off;
    ReflexGains on = off;
    c.switch_on(on);
    ReflexGains zero = on;
    c.zero_gain(zero);
    const auto out_on = run(on, frames);
    EXPECT_TRUE(any_nonzero(out_on)) << c.name << ": the case must exercise the reflex";
    EXPECT_TRUE(bit_identical(run(zero, frames), run(off, frames))) << c.name;
  }
}

TEST(ReflexSet, ZeroGainIsBitIdenticalToOffAlongsideOtherReflexes) {
  // Every other reflex on at its thesis gains; the one under test on with gain 0 vs off.
  const auto frames = synthetic_frames(600, 11);
  const auto cases = zero_gain_cases();
  for (const ZeroGainCase& c : cases) {
    ReflexGains base;
    for (const ZeroGainCase& other : cases)
      if (other.name.substr(0, 4) != c.name.substr(0, 4)) other.switch_on(base);
    ReflexGains zero = base;
    c.switch_on(zero);
    c.zero_gain(zero);
    EXPECT_TRUE(bit_identical(run(zero, frames), run(base, frames))) << c.name;
  }
}

TEST(ReflexSet, EachReflexWritesOnlyItsJoints) {
  const auto frames = synthetic_frames(300, 3);
  const std::vector<std::pair<std::string, std::set<Dof>>> expected = {
      {"ankle", {Dof::l_ankle2, Dof::r_ankle2}},     {"knee", {Dof::l_knee, Dof::r_knee}},
      {"hip", {Dof::l_ankle2, Dof::r_ankle2}},       {"sagittal", {Dof::l_ankle1, Dof::r_ankle1}},
      {"torso", {Dof::torso}},                       {"turning", {Dof::r_hip3}}};
  for (const auto& [name, dofs] : expected) {
    ReflexGains g;
    for (const ZeroGainCase& c : zero_gain_cases())
      if (c.name.rfind(name, 0) == 0) { c.switch_on(g); break; }
    std::set<Dof> written;
    bool wrote_G = false;
    for (const ReflexOutput& o : run(g, frames)) {
      for (int i = 0; i < kDofCount; ++i)
        if (o.beta_rad[i] != 0.0) written.insert(static_cast<Dof>(i));
      wrote_G = wrote_G || o.hip2_radius_input_G != 0.0;
    }
    EXPECT_EQ(written, dofs) << name;
    EXPECT_EQ(wrote_G, name == "hip") << name;
  }
}

TEST(ReflexSet, AppliesScalesToThesisGains) {
  SensorFrame f;
  f.sole_force_N = {5, 15, 15, 5, 0, 0, 0, 0};  // left foot, c = +20 N
  f.tilt_roll_rad = 0.05;
  f.tilt_pitch_rad = -0.04;
  SupportPhase support;
  const SupportState s = support.update(f);

  ReflexGains g;
  g.ankle_on = true;
  g.ankle_variant = AnkleVariant::eq17_derivative;
  g.B_ankle = 0.5;
  g.hip_on = true;
  g.torso_on = true;
  ReflexSet set(g);
  const ReflexOutput o = set.step(f, s, 0.0, kDt);
  EXPECT_NEAR(o.beta_rad[index(Dof::l_ankle2)], -kScaleAnkleEq17 * 0.5 * 20.0 + kScaleHipAnkle * 100.0 * 0.05,
              1e-15);
  EXPECT_NEAR(o.beta_rad[index(Dof::r_ankle2)], kScaleHipAnkle * 100.0 * 0.05, 1e-15);
  EXPECT_NEAR(o.hip2_radius_input_G, -kScaleHipG * 2040.0 * 0.05, 1e-15);
  EXPECT_NEAR(o.beta_rad[index(Dof::torso)], kScaleTorsoTilt * 800.0 * 0.04, 1e-15);

  // A study can override one scale; only that reflex changes.
  ReflexScales doubled;
  doubled.ankle_eq17 *= 2.0;
  ReflexSet set2(g, doubled);
  const ReflexOutput o2 = set2.step(f, s, 0.0, kDt);
  EXPECT_NEAR(o2.beta_rad[index(Dof::l_ankle2)] - o2.beta_rad[index(Dof::r_ankle2)],
              2.0 * (o.beta_rad[index(Dof::l_ankle2)] - o.beta_rad[index(Dof::r_ankle2)]), 1e-15);
  EXPECT_EQ(o2.hip2_radius_input_G, o.hip2_radius_input_G);
}

TEST(ReflexSet, KneeUsesMillisecondDurationAndRateScale) {
  ReflexGains g;
  g.B_knee = 300.0;
  const KneeProfile p = knee_profile_si(g, ReflexScales{});
  EXPECT_DOUBLE_EQ(p.duration_s, 0.3);
  EXPECT_DOUBLE_EQ(p.rate_rad_s, kScaleKneeRate * 10.0);
  EXPECT_DOUBLE_EQ(p.delta_s, 0.1);
}

TEST(ReflexSet, DeterministicAndResettable) {
  const auto frames = synthetic_frames(300, 5);
  ReflexGains g;
  for (const ZeroGainCase& c : zero_gain_cases()) c.switch_on(g);
  EXPECT_TRUE(bit_identical(run(g, frames), run(g, frames)));

  SupportPhase support;
  ReflexSet set(g);
  std::vector<ReflexOutput> first, second;
  for (const auto& f : frames) first.push_back(set.step(f, support.update(f), 0.0, kDt));
  set.reset();
  support.reset();
  for (const auto& f : frames) second.push_back(set.step(f, support.update(f), 0.0, kDt));
  EXPECT_TRUE(bit_identical(first, second));
}

TEST(ReflexSet, RejectsNonPositiveDt) {
  ReflexSet set(ReflexGains{});
  EXPECT_THROW(set.step(SensorFrame{}, SupportState{}, 0.0, 0.0), std::invalid_argument);
}

TEST(ReflexGains, DefaultsAllOff) {
  const ReflexGains g;
  EXPECT_FALSE(g.ankle_on || g.knee_on || g.hip_on || g.sagittal_on || g.torso_on || g.turning_on);
}

TEST(ReflexGains, ParamSpecsNamesDefaultsRanges) {
  const ReflexGains d;
  std::set<std::string> names;
  for (const ParamSpec& s : reflex_param_specs()) {
    EXPECT_TRUE(names.insert(s.name).second) << "duplicate " << s.name;
    const double* member = reflex_gain_by_name(d, s.name);
    ASSERT_NE(member, nullptr) << s.name;
    EXPECT_EQ(*member, s.default_value) << s.name;
    EXPECT_LE(s.min_value, s.default_value) << s.name;
    EXPECT_LE(s.default_value, s.max_value) << s.name;
    EXPECT_FALSE(s.unit.empty()) << s.name;
    EXPECT_FALSE(s.help.empty()) << s.name;
  }
  for (const char* n : {"B", "B2_eq16", "B_ankle", "B_knee_rate", "delta_knee_s", "B_knee",
                        "k_knee", "B1", "B2", "B_ankle_bis", "B_torso", "turn_alpha_rad",
                        "turn_beta_rad"})
    EXPECT_EQ(names.count(n), 1u) << n;
  EXPECT_EQ(reflex_gain_by_name(d, "B3"), nullptr);  // one name: B_ankle
}

TEST(ReflexGains, ThesisMainSettings) {
  const ReflexGains d;
  EXPECT_EQ(d.ankle_variant, AnkleVariant::eq17_derivative);
  EXPECT_DOUBLE_EQ(d.B_ankle, 1.0 / 30.0);
  EXPECT_EQ(d.B_knee_rate, 10.0);
  EXPECT_EQ(d.delta_knee_s, 0.1);
  EXPECT_EQ(d.B_knee, 300.0);
  EXPECT_EQ(d.B1, 2040.0);
  EXPECT_EQ(d.B2, 100.0);
  EXPECT_DOUBLE_EQ(d.B_ankle_bis, 1.0 / 3.0);
  EXPECT_EQ(d.B_torso, 800.0);
  EXPECT_EQ(d.sagittal_signal, SagittalSignal::com_over_support_m);
}

TEST(ReflexGains, SetByNameAndJson) {
  ReflexGains g;
  *reflex_gain_by_name(g, "B_knee") = 150.0;
  g.knee_on = true;
  const nlohmann::json j = to_json(g);
  EXPECT_EQ(j.at("B_knee").get<double>(), 150.0);
  EXPECT_EQ(j.at("knee_on").get<bool>(), true);
  EXPECT_EQ(j.at("ankle_variant").get<std::string>(), "eq17");
  EXPECT_EQ(j.at("knee_variant").get<std::string>(), "eq20");
  EXPECT_EQ(j.at("sagittal_signal").get<std::string>(), "com");
  EXPECT_EQ(j.at("torso_signal").get<std::string>(), "tilt");
  for (const ParamSpec& s : reflex_param_specs()) EXPECT_TRUE(j.contains(s.name)) << s.name;
  EXPECT_EQ(to_json(ReflexScales{}).at("ankle_eq17").get<double>(), kScaleAnkleEq17);
}

}  // namespace
}  // namespace walker
