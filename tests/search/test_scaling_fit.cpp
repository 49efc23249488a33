#include "search/scaling_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

namespace walker {
namespace {

// Portable standard normal draws (std::normal_distribution differs between libraries).
double normal(std::mt19937_64& g) {
  const double u1 = (static_cast<double>(g() >> 11) + 0.5) * 0x1.0p-53;
  const double u2 = static_cast<double>(g() >> 11) * 0x1.0p-53;
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

std::vector<double> speeds(std::size_t n) {
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) x[i] = 0.05 + 0.4 * static_cast<double>(i) / static_cast<double>(n - 1);
  return x;
}

// y = a x^k with multiplicative log-normal noise of log-sd sigma.
std::vector<double> power_data(const std::vector<double>& x, double a, double k, double sigma, std::uint64_t seed) {
  std::mt19937_64 g(seed);
  std::vector<double> y;
  for (double xi : x) y.push_back(a * std::pow(xi, k) * std::exp(sigma * normal(g)));
  return y;
}

TEST(PowerLaw, ExactDataIsRecoveredExactly) {
  const auto x = speeds(8);
  const auto f = fit_power_law(x, power_data(x, 2.5, 1.7, 0.0, 1));
  EXPECT_NEAR(f.a, 2.5, 1e-12);
  EXPECT_NEAR(f.k, 1.7, 1e-12);
  EXPECT_NEAR(f.r_squared_log, 1.0, 1e-12);
  EXPECT_NEAR(f.check.r_squared, 1.0, 1e-12);
  EXPECT_NEAR(f.se_k, 0.0, 1e-10);
}

TEST(PowerLaw, NoisyExponentWithinItsStandardError) {
  const auto x = speeds(30);
  for (double k : {2.0, 3.0, -0.5}) {
    const auto f = fit_power_law(x, power_data(x, 0.8, k, 0.05, 42));
    EXPECT_NEAR(f.k, k, 4.0 * f.se_k) << k;
    EXPECT_NEAR(f.a, 0.8, 4.0 * f.se_a) << k;
    EXPECT_GT(f.se_k, 0.0);
    EXPECT_LT(f.se_k, 0.05);
    EXPECT_GT(f.r_squared_log, 0.95);
  }
}

TEST(PowerLaw, RepeatedFitsSpreadMatchesTheStandardError) {
  const auto x = speeds(20);
  std::vector<PowerLawFit> fits;
  for (std::uint64_t seed = 0; seed < 200; ++seed) fits.push_back(fit_power_law(x, power_data(x, 1.0, 3.0, 0.1, seed)));
  const ExponentSpread s = exponent_spread(fits);
  EXPECT_EQ(s.n, 200u);
  // Theory: sd(k) = sigma / sqrt(Sxx) of ln x.
  double mx = 0, sxx = 0;
  for (double v : x) mx += std::log(v) / x.size();
  for (double v : x) sxx += (std::log(v) - mx) * (std::log(v) - mx);
  const double sd = 0.1 / std::sqrt(sxx);
  EXPECT_NEAR(s.mean_k, 3.0, 4.0 * sd / std::sqrt(200.0));
  EXPECT_NEAR(s.std_k, sd, 0.2 * sd);
  EXPECT_TRUE(std::isnan(exponent_spread({fits[0]}).std_k));
}

TEST(PowerLaw, ReducedGravityFrequency) {
  // Pendulum-like gait: f = c * g^0.5.
  const std::vector<double> g = {1.62, 3.71, 6.0, 9.81};
  std::vector<double> f;
  for (double gi : g) f.push_back(0.3 * std::sqrt(gi));
  EXPECT_NEAR(fit_power_law(g, f).k, 0.5, 1e-12);
}

TEST(PowerLaw, BadInputsNameTheProblem) {
  EXPECT_THROW(fit_power_law({1, 2}, {1}), std::invalid_argument);
  EXPECT_THROW(fit_power_law({1}, {1}), std::invalid_argument);
  EXPECT_THROW(fit_power_law({2, 2, 2}, {1, 2, 3}), std::invalid_argument);
  try {
    fit_power_law({1, 0, 3}, {1, 2, 3});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("x[1]"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(std::isnan(fit_power_law({1, 2}, {3, 4}).se_k));  // 2 points: no error estimate
}

TEST(ThesisForms, FixedExponents) {
  const auto x = speeds(10);
  std::vector<double> cubic, square;
  for (double v : x) {
    cubic.push_back(4.0 * v * v * v);
    square.push_back(0.7 * v * v);
  }
  const auto f3 = fit_fixed_exponent(x, cubic, 3.0);
  EXPECT_NEAR(f3.scale, 4.0, 1e-12);
  EXPECT_NEAR(f3.check.r_squared, 1.0, 1e-12);
  EXPECT_NEAR(fit_fixed_exponent(x, square, 2.0).scale, 0.7, 1e-12);
  // The wrong law fits worse.
  EXPECT_LT(fit_fixed_exponent(x, cubic, 2.0).check.r_squared, 0.99);
}

TEST(ThesisForms, InverseSquareBase) {
  const std::vector<double> x = {0.8, 1.0, 1.3, 1.7, 2.2};
  std::vector<double> y;
  for (double v : x) y.push_back(std::pow(1.5, 1.0 / (v * v)));
  const auto exact = check_inverse_square_base(x, y, 1.5);
  EXPECT_NEAR(exact.rss, 0.0, 1e-24);
  EXPECT_NEAR(exact.r_squared, 1.0, 1e-12);
  EXPECT_LT(check_inverse_square_base(x, y, 2.0).r_squared, 0.9);
  const auto fit = fit_inverse_square_base(x, y);
  EXPECT_NEAR(fit.base, 1.5, 1e-12);
  EXPECT_NEAR(fit.se_ln_base, 0.0, 1e-10);
}

TEST(Spearman, KnownCases) {
  EXPECT_DOUBLE_EQ(spearman({1, 2, 3, 4, 5}, {1, 8, 27, 64, 125}), 1.0);  // monotone, not linear
  EXPECT_DOUBLE_EQ(spearman({1, 2, 3, 4}, {9, 7, 3, 1}), -1.0);
  EXPECT_NEAR(spearman({1, 2, 2, 3}, {1, 3, 2, 4}), 0.9486832980505138, 1e-15);  // scipy.stats.spearmanr
  // sum d^2 = 2 without ties: 1 - 6*2/(5*24) = 0.9
  EXPECT_NEAR(spearman({1, 2, 3, 4, 5}, {2, 1, 3, 4, 5}), 0.9, 1e-15);
  EXPECT_TRUE(std::isnan(spearman({1, 1, 1}, {1, 2, 3})));
  EXPECT_THROW(spearman({1, 2}, {1, std::nan("")}), std::invalid_argument);
  EXPECT_EQ(average_ranks({10, 20, 20, 5}), (std::vector<double>{2, 3.5, 3.5, 1}));
}

TEST(AgreementShare, Tolerances) {
  const std::vector<double> ours = {10.0, 20.0, 30.0, 0.0};
  const std::vector<double> thesis = {10.5, 25.0, 30.0, 2.0};
  EXPECT_DOUBLE_EQ(agreement_share(ours, thesis, 1.0), 0.5);        // 10 vs 10.5, 30 vs 30
  EXPECT_DOUBLE_EQ(agreement_share(ours, thesis, 0.0, 0.25), 0.75);  // 20 vs 25 is within 25 %
  EXPECT_DOUBLE_EQ(agreement_share(ours, thesis, 2.0), 0.75);
  EXPECT_THROW(agreement_share({}, {}, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace walker
