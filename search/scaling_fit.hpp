#pragma once
// Fitting speed-parameter laws to optimised gains, and comparing series.
//
//  - fit_power_law: y = a * x^k by least squares on (ln x, ln y), with standard
//    errors. Also the reduced-gravity analysis, best frequency f = a * g^k (same
//    code: x = g, y = f; a pendulum-like gait gives k near 0.5).
//  - the thesis's forms: B_ankle_bis ~ x^2 and B_ankle ~ x^3 (fit_fixed_exponent),
//    B_knee = base^(1/x^2) (check_inverse_square_base / fit_inverse_square_base).
//  - exponent_spread: mean +- std of k over repeated fits (e.g. one per seed).
//  - spearman and agreement_share: our walk times against the thesis's.
//
// Inputs are checked: equal lengths, enough points, finite values, and x, y > 0
// where logarithms are taken. Errors are std::invalid_argument naming the index.
#include <cstddef>
#include <vector>

namespace walker {

// How well predictions match data, in the original (linear) units of y.
struct ModelCheck {
  std::vector<double> predicted;
  std::vector<double> residuals;  // y - predicted
  double rss = 0.0;               // sum of squared residuals
  // 1 - rss / sum((y - mean y)^2). Can be negative for a model worse than the
  // mean (possible for fixed-form models); NaN when all y are equal.
  double r_squared = 0.0;
};

ModelCheck check_model(const std::vector<double>& y, const std::vector<double>& predicted);

struct PowerLawFit {
  double a = 0.0, k = 0.0;
  double se_a = 0.0, se_k = 0.0;  // standard errors; NaN with only 2 points. se_a by the delta method (a * se of ln a)
  double r_squared_log = 0.0;     // R^2 of the straight line in log-log space
  ModelCheck check;               // the fitted curve against y in linear space
  std::size_t n = 0;
};

// Needs >= 2 points, x > 0, y > 0, and x not all equal.
PowerLawFit fit_power_law(const std::vector<double>& x, const std::vector<double>& y);

// y = c * x^k with k fixed (e.g. 2 for B_ankle_bis, 3 for B_ankle): c by least
// squares in linear space, c = sum(x^k y) / sum(x^2k).
struct FixedExponentFit {
  double scale = 0.0;  // c
  double exponent = 0.0;
  ModelCheck check;
};
FixedExponentFit fit_fixed_exponent(const std::vector<double>& x, const std::vector<double>& y, double exponent);

// y = base^(1/x^2): the thesis's knee law. Needs x != 0 and base > 0.
ModelCheck check_inverse_square_base(const std::vector<double>& x, const std::vector<double>& y, double base);

// Best base: ln y = ln(base) / x^2 is a line through the origin in t = 1/x^2, so
// ln base = sum(t ln y) / sum(t^2) (least squares on ln y; needs y > 0).
struct InverseSquareBaseFit {
  double base = 0.0;
  double se_ln_base = 0.0;  // NaN with a single point
  ModelCheck check;         // linear space
};
InverseSquareBaseFit fit_inverse_square_base(const std::vector<double>& x, const std::vector<double>& y);

// Mean and sample standard deviation (n - 1) of the exponents of repeated fits.
struct ExponentSpread {
  double mean_k = 0.0;
  double std_k = 0.0;  // NaN for a single fit
  std::size_t n = 0;
};
ExponentSpread exponent_spread(const std::vector<PowerLawFit>& fits);

// Ranks 1..n, tied values sharing the average of their ranks.
std::vector<double> average_ranks(const std::vector<double>& v);

// Spearman's rho: the Pearson correlation of the average ranks. Needs >= 2
// finite pairs; NaN when either series is constant.
double spearman(const std::vector<double>& a, const std::vector<double>& b);

// Share of pairs (0..1) with |ours - theirs| <= max(abs_tol, rel_tol * |theirs|).
// E.g. walk times agreeing within 1 s or 10 %. Needs >= 1 finite pair.
double agreement_share(const std::vector<double>& ours, const std::vector<double>& theirs, double abs_tol,
                       double rel_tol = 0.0);

}  // namespace walker
