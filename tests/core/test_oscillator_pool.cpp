#include "core/oscillator_pool.hpp"

#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "core/gait_file.hpp"

namespace walker {
namespace {

constexpr double kTwoPi = 2.0 * M_PI;

// A known signal: offset + three harmonics of Omega with their own phases.
struct KnownSignal {
  double omega = 2.5;
  double offset = 0.4;
  double amp[3] = {1.0, 0.6, 0.3};
  double phase[3] = {0.0, 1.0, 2.0};
  double operator()(double t) const {
    double v = offset;
    for (int i = 0; i < 3; ++i) v += amp[i] * std::cos((i + 1) * omega * t + phase[i]);
    return v;
  }
};

class PoolLearnsKnownSignal : public ::testing::Test {
 protected:
  void SetUp() override {
    // Initial guesses 12-20 % off the true harmonics: frequencies must be learned.
    pool_ = std::make_unique<OscillatorPool>(PoolSettings{}, std::vector<double>{2.1, 5.8, 8.4});
    const TimeSignal f = [this](double t) { return sig_(t); };
    const TimeSignal clock = [this](double t) { return std::fmod(sig_.omega * t, kTwoPi); };
    const double dt = 0.005;
    const long steps = std::lround(200.0 / dt);
    for (long k = 0; k < steps; ++k) pool_->step(k * dt, dt, f, clock);
  }
  KnownSignal sig_;
  std::unique_ptr<OscillatorPool> pool_;
};

TEST_F(PoolLearnsKnownSignal, FrequenciesWithinOnePercent) {
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(pool_->oscillator(i).omega_rad_s / ((i + 1) * sig_.omega), 1.0, 0.01) << "oscillator " << i;
}

TEST_F(PoolLearnsKnownSignal, AmplitudesAndOffsetWithinOnePercent) {
  // A negative amplitude is the same component locked half a turn away.
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(std::abs(pool_->oscillator(i).alpha) / sig_.amp[i], 1.0, 0.01) << "oscillator " << i;
  EXPECT_NEAR(pool_->offset() / sig_.offset, 1.0, 0.01);
}

TEST_F(PoolLearnsKnownSignal, LearnedPhasesReproduceTheSignal) {
  // Phases (eq. 10, 13) in the gait-file form must give back the waveform vs the clock.
  DofGait g;
  g.offset_rad = pool_->offset();
  for (int i = 0; i < 3; ++i) {
    const PoolOscillator& o = pool_->oscillator(i);
    g.oscillators.push_back({o.omega_rad_s, o.alpha, o.phi_rad});
  }
  double worst = 0.0;
  for (int j = 0; j < 200; ++j) {
    const double t = j / 200.0 * kTwoPi / sig_.omega;  // one period, clock phase = omega t
    worst = std::max(worst, std::abs(g.angle_at_phase_rad(sig_.omega * t) - sig_(t)));
  }
  EXPECT_LT(worst, 0.01);  // 0.5 % of the ~2 peak-to-peak
}

TEST(OscillatorPool, RejectsBadInitialFrequencies) {
  EXPECT_THROW(OscillatorPool(PoolSettings{}, {}), std::invalid_argument);
  EXPECT_THROW(OscillatorPool(PoolSettings{}, {2.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(OscillatorPool(PoolSettings{}, {3.0, 2.0}), std::invalid_argument);
}

TEST(OscillatorPool, OutputIsOffsetPlusWeightedX) {
  OscillatorPool pool(PoolSettings{}, {1.0, 2.0});
  const TimeSignal f = [](double t) { return 0.5 + std::cos(t); };
  const TimeSignal clock = [](double t) { return std::fmod(t, kTwoPi); };
  for (int k = 0; k < 500; ++k) pool.step(k * 0.01, 0.01, f, clock);
  double expect = pool.offset();
  for (int i = 0; i < pool.size(); ++i) expect += pool.oscillator(i).alpha * pool.oscillator(i).x;
  EXPECT_DOUBLE_EQ(pool.output(), expect);
}

}  // namespace
}  // namespace walker
