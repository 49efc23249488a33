#include "core/reflex_set.hpp"

#include "core/reflex_registry.hpp"
#include "core/reflex_scales.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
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

// Every reflex setting, off and at its defaults (the thesis's main settings).
SettingValues reflexes() {
  static const auto registry = std::make_shared<const SettingRegistry>(reflex_settings());
  return SettingValues(registry);
}

using Values = std::vector<std::pair<std::string, std::string>>;

SettingValues with(const Values& values, SettingValues v = reflexes()) {
  for (const auto& [name, text] : values) v.set_text(name, text);
  return v;
}

std::vector<ReflexOutput> run(const SettingValues& g, const std::vector<SensorFrame>& frames) {
  SupportPhase support;
  ReflexSet set(g);
  std::vector<ReflexOutput> out;
  for (const SensorFrame& f : frames) {
    const SupportState s = support.update(f);
    out.push_back(set.step(ReflexInput{f, s, std::fmod(2.0 * f.t_s, 6.283185307179586), kDt}));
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
  const auto out = run(reflexes(), frames);
  const ReflexOutput zero{};
  for (const auto& o : out) {
    EXPECT_EQ(std::memcmp(o.beta_rad.data(), zero.beta_rad.data(), sizeof(DofArray)), 0);
    EXPECT_EQ(std::memcmp(&o.hip2_radius_input_G, &zero.hip2_radius_input_G, sizeof(double)), 0);
  }
}

struct ZeroGainCase {
  std::string name;
  Values switch_on;  // on with its thesis gains
  Values zero_gain;  // its gains at 0
};

std::vector<ZeroGainCase> zero_gain_cases() {
  std::vector<ZeroGainCase> cases;
  const std::vector<std::pair<std::string, std::string>> ankle_gain = {{"eq15", "B"}, {"eq16", "B2_eq16"}, {"eq17", "B_ankle"}};
  for (const auto& [v, gain] : ankle_gain)
    for (const char* c : {"foot", "stance", "body", "landing_hold"})
      for (const char* sign : {"fujitsu", "webots"})
        cases.push_back({std::string("ankle_") + v + "_" + c + "_" + sign,
                         {{"ankle", "1"}, {"ankle_variant", v}, {"ankle_c", c}, {"ankle_sign", sign}},
                         {{gain, "0"}}});
  for (const char* v : {"eq18", "eq20", "eq21"})
    cases.push_back({std::string("knee_") + v, {{"knee", "1"}, {"knee_variant", v}}, {{"B_knee_rate", "0"}}});
  for (const char* sig : {"tilt", "rate"})
    cases.push_back({std::string("hip_") + sig, {{"hip", "1"}, {"hip_signal", sig}}, {{"B1", "0"}, {"B2", "0"}}});
  for (const char* sig : {"com", "cop"})
    cases.push_back({std::string("sagittal_") + sig, {{"sagittal", "1"}, {"sagittal_signal", sig}}, {{"B_ankle_bis", "0"}}});
  for (const char* sig : {"tilt", "rate"})
    cases.push_back({std::string("torso_") + sig, {{"torso", "1"}, {"torso_signal", sig}}, {{"B_torso", "0"}}});
  cases.push_back({"turning", {{"turning", "1"}}, {{"alpha_plus_beta_rad", "0"}}});
  return cases;
}

std::string reflex_of(const ZeroGainCase& c) { return c.name.substr(0, c.name.find('_')); }

TEST(ReflexSet, ZeroGainIsBitIdenticalToOff) {
  const auto frames = synthetic_frames(600, 7);
  for (const ZeroGainCase& c : zero_gain_cases()) {
    const SettingValues off = reflexes();
    const SettingValues on = with(c.switch_on);
    const SettingValues zero = with(c.zero_gain, on);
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
    SettingValues base = reflexes();
    for (const ZeroGainCase& other : cases)
      if (reflex_of(other) != reflex_of(c)) base = with(other.switch_on, base);
    const SettingValues zero = with(c.zero_gain, with(c.switch_on, base));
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
    SettingValues g = reflexes();
    for (const ZeroGainCase& c : zero_gain_cases())
      if (reflex_of(c) == name) { g = with(c.switch_on); break; }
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

  // The readings are named: this checks the scales, whatever the defaults are.
  const SettingValues g = with({{"ankle", "1"}, {"ankle_variant", "eq17"}, {"B_ankle", "0.5"}, {"hip", "1"}, {"torso", "1"},
                                {"ankle_c", "foot"}, {"ankle_sign", "fujitsu"}, {"hip_sense", "restore"}});
  ReflexSet set(g);
  const ReflexOutput o = set.step(ReflexInput{f, s, 0.0, kDt});
  EXPECT_NEAR(o.beta_rad[index(Dof::l_ankle2)], -kScaleAnkleEq17 * 0.5 * 20.0 + kScaleHipAnkle * 100.0 * 0.05,
              1e-15);
  EXPECT_NEAR(o.beta_rad[index(Dof::r_ankle2)], kScaleHipAnkle * 100.0 * 0.05, 1e-15);
  EXPECT_NEAR(o.hip2_radius_input_G, -kScaleHipG * 2040.0 * 0.05, 1e-15);
  EXPECT_NEAR(o.beta_rad[index(Dof::torso)], kScaleTorsoTilt * 800.0 * 0.04, 1e-15);

  // A study can move one calibrated scale; only that reflex changes.
  SettingValues doubled = g;
  doubled.set("scale_ankle_eq17", kScaleAnkleEq17Max);
  ReflexSet set2(doubled);
  const ReflexOutput o2 = set2.step(ReflexInput{f, s, 0.0, kDt});
  EXPECT_NEAR(o2.beta_rad[index(Dof::l_ankle2)] - o2.beta_rad[index(Dof::r_ankle2)],
              kScaleAnkleEq17Max / kScaleAnkleEq17 * (o.beta_rad[index(Dof::l_ankle2)] - o.beta_rad[index(Dof::r_ankle2)]),
              1e-15);
  EXPECT_EQ(o2.hip2_radius_input_G, o.hip2_radius_input_G);
}

TEST(ReflexSet, KneeUsesMillisecondDurationAndRateScale) {
  // One landing of the left foot, then its single support: the plateau is rate x delta and
  // lasts B_knee ms.
  const SettingValues g = with({{"knee", "1"}, {"knee_variant", "eq18"}, {"B_knee", "300"}});
  ReflexSet set(g);
  SupportPhase support;
  double peak = 0.0, last_on_s = -1.0;
  for (int i = 0; i < 100; ++i) {
    SensorFrame f;
    f.t_s = i * kDt;
    for (int k = 0; k < 4; ++k) f.sole_force_N[k] = 17.0;  // left foot only
    const ReflexOutput o = set.step(ReflexInput{f, support.update(f), 0.0, kDt});
    const double b = o.beta_rad[index(Dof::l_knee)];
    peak = std::max(peak, b);
    if (b > 0) last_on_s = f.t_s;
  }
  EXPECT_DOUBLE_EQ(peak, kScaleKneeRate * 10.0 * 0.1);
  EXPECT_NEAR(last_on_s, 0.29, 1e-9);  // on for 300 ms from the first frame
}

TEST(ReflexSet, DeterministicAndRebuiltIdentically) {
  const auto frames = synthetic_frames(300, 5);
  SettingValues g = reflexes();
  for (const char* name : {"ankle", "knee", "hip", "sagittal", "torso", "turning"}) g.set(name, 1.0);
  EXPECT_TRUE(bit_identical(run(g, frames), run(g, frames)));
}

TEST(ReflexSet, BuildsOnlyTheReflexesSwitchedOn) {
  EXPECT_EQ(ReflexSet(reflexes()).active_count(), 0u);
  EXPECT_EQ(ReflexSet(with({{"ankle", "1"}, {"torso", "1"}})).active_count(), 2u);
}

TEST(ReflexSet, RejectsNonPositiveDt) {
  ReflexSet set(reflexes());
  SensorFrame f;
  SupportState s;
  EXPECT_THROW(set.step(ReflexInput{f, s, 0.0, 0.0}), std::invalid_argument);
}

TEST(ReflexRegistry, EveryReflexHasASwitchAndOwnsItsSettings) {
  const SettingRegistry registry(reflex_settings());
  for (const ReflexDecl& d : reflex_registry()) {
    const Setting* sw = registry.find(d.name);
    ASSERT_NE(sw, nullptr) << d.name;
    EXPECT_EQ(sw->kind, SettingKind::flag);
    EXPECT_EQ(sw->default_value, 0.0) << d.name << " is off by default";
    for (const Setting& s : d.settings) {
      EXPECT_EQ(s.owner, d.name) << s.name;
      EXPECT_FALSE(s.section.empty()) << s.name;
      EXPECT_FALSE(s.help.empty()) << s.name;
    }
  }
}

TEST(ReflexRegistry, ThesisMainSettingsAreTheDefaults) {
  const SettingValues v = reflexes();
  EXPECT_EQ(v.choice("ankle_variant"), "eq17");  // "we will keep it in our following simulations" (3.3)
  EXPECT_DOUBLE_EQ(v.number("B_ankle"), 1.0 / 30.0);
  EXPECT_EQ(v.choice("knee_variant"), "eq20");
  EXPECT_DOUBLE_EQ(v.number("B_knee_rate"), 10.0);
  EXPECT_DOUBLE_EQ(v.number("delta_knee_s"), 0.1);
  EXPECT_DOUBLE_EQ(v.number("B_knee"), 300.0);
  EXPECT_DOUBLE_EQ(v.number("B1"), 2040.0);
  EXPECT_DOUBLE_EQ(v.number("B2"), 100.0);
  EXPECT_DOUBLE_EQ(v.number("B_torso"), 800.0);
  EXPECT_NEAR(v.number("alpha_plus_beta_rad") * v.number("turn_alpha_share"), 0.13, 1e-15);
}

TEST(ReflexRegistry, ReadingsRestOnAThesisPhrase) {
  for (const Setting& s : reflex_settings()) {
    if (s.section == "readings" || s.section == "scales") {
      EXPECT_FALSE(s.thesis.empty()) << s.name;
    }
  }
}

}  // namespace
}  // namespace walker
