#include "search/scaling_fit.hpp"
#include "core/math_constants.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

namespace walker {
namespace {


void check_pairs(const std::vector<double>& x, const std::vector<double>& y, std::size_t min_n, const char* what) {
  if (x.size() != y.size())
    throw std::invalid_argument(std::string(what) + ": series differ in length (" + std::to_string(x.size()) +
                                " vs " + std::to_string(y.size()) + ")");
  if (x.size() < min_n)
    throw std::invalid_argument(std::string(what) + ": needs at least " + std::to_string(min_n) + " points, got " +
                                std::to_string(x.size()));
  for (std::size_t i = 0; i < x.size(); ++i)
    if (!std::isfinite(x[i]) || !std::isfinite(y[i]))
      throw std::invalid_argument(std::string(what) + ": point " + std::to_string(i) + " is not finite");
}

void check_positive(const std::vector<double>& v, const char* series, const char* what) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!(v[i] > 0))
      throw std::invalid_argument(std::string(what) + ": " + series + "[" + std::to_string(i) + "] = " +
                                  std::to_string(v[i]) + " must be > 0 (a logarithm is taken)");
}

double mean(const std::vector<double>& v) {
  return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

}  // namespace

ModelCheck check_model(const std::vector<double>& y, const std::vector<double>& predicted) {
  check_pairs(y, predicted, 1, "check_model");
  ModelCheck c;
  c.predicted = predicted;
  const double my = mean(y);
  double tss = 0.0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    c.residuals.push_back(y[i] - predicted[i]);
    c.rss += c.residuals.back() * c.residuals.back();
    tss += (y[i] - my) * (y[i] - my);
  }
  c.r_squared = tss > 0 ? 1.0 - c.rss / tss : kNaN;
  return c;
}

PowerLawFit fit_power_law(const std::vector<double>& x, const std::vector<double>& y) {
  check_pairs(x, y, 2, "fit_power_law");
  check_positive(x, "x", "fit_power_law");
  check_positive(y, "y", "fit_power_law");
  const std::size_t n = x.size();
  std::vector<double> lx(n), ly(n);
  for (std::size_t i = 0; i < n; ++i) {
    lx[i] = std::log(x[i]);
    ly[i] = std::log(y[i]);
  }
  // Centred sums: accurate even when x spans a narrow range far from 1.
  const double mx = mean(lx), my = mean(ly);
  double sxx = 0.0, sxy = 0.0, syy = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    sxx += (lx[i] - mx) * (lx[i] - mx);
    sxy += (lx[i] - mx) * (ly[i] - my);
    syy += (ly[i] - my) * (ly[i] - my);
  }
  if (!(sxx > 0)) throw std::invalid_argument("fit_power_law: all x are equal, the exponent is undetermined");

  PowerLawFit f;
  f.n = n;
  f.k = sxy / sxx;
  const double ln_a = my - f.k * mx;
  f.a = std::exp(ln_a);
  double sse = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = ly[i] - (ln_a + f.k * lx[i]);
    sse += r * r;
  }
  f.r_squared_log = syy > 0 ? 1.0 - sse / syy : kNaN;
  if (n > 2) {
    const double s2 = sse / static_cast<double>(n - 2);  // residual variance, 2 fitted parameters
    f.se_k = std::sqrt(s2 / sxx);
    f.se_a = f.a * std::sqrt(s2 * (1.0 / static_cast<double>(n) + mx * mx / sxx));
  } else {
    f.se_k = f.se_a = kNaN;
  }
  std::vector<double> pred(n);
  for (std::size_t i = 0; i < n; ++i) pred[i] = f.a * std::pow(x[i], f.k);
  f.check = check_model(y, pred);
  return f;
}

FixedExponentFit fit_fixed_exponent(const std::vector<double>& x, const std::vector<double>& y, double exponent) {
  check_pairs(x, y, 1, "fit_fixed_exponent");
  if (!std::isfinite(exponent)) throw std::invalid_argument("fit_fixed_exponent: exponent must be finite");
  const std::size_t n = x.size();
  std::vector<double> xk(n);
  double num = 0.0, den = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    xk[i] = std::pow(x[i], exponent);
    if (!std::isfinite(xk[i]))
      throw std::invalid_argument("fit_fixed_exponent: x[" + std::to_string(i) + "]^" + std::to_string(exponent) +
                                  " is not finite");
    num += xk[i] * y[i];
    den += xk[i] * xk[i];
  }
  if (!(den > 0)) throw std::invalid_argument("fit_fixed_exponent: all x^k are zero, the scale is undetermined");
  FixedExponentFit f;
  f.exponent = exponent;
  f.scale = num / den;
  for (double& v : xk) v *= f.scale;
  f.check = check_model(y, xk);
  return f;
}

ModelCheck check_inverse_square_base(const std::vector<double>& x, const std::vector<double>& y, double base) {
  check_pairs(x, y, 1, "check_inverse_square_base");
  if (!(base > 0) || !std::isfinite(base)) throw std::invalid_argument("check_inverse_square_base: base must be > 0");
  std::vector<double> pred(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (x[i] == 0) throw std::invalid_argument("check_inverse_square_base: x[" + std::to_string(i) + "] is 0");
    pred[i] = std::pow(base, 1.0 / (x[i] * x[i]));
  }
  return check_model(y, pred);
}

InverseSquareBaseFit fit_inverse_square_base(const std::vector<double>& x, const std::vector<double>& y) {
  check_pairs(x, y, 1, "fit_inverse_square_base");
  check_positive(y, "y", "fit_inverse_square_base");
  const std::size_t n = x.size();
  std::vector<double> t(n), ly(n);
  double stt = 0.0, sty = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (x[i] == 0) throw std::invalid_argument("fit_inverse_square_base: x[" + std::to_string(i) + "] is 0");
    t[i] = 1.0 / (x[i] * x[i]);
    ly[i] = std::log(y[i]);
    stt += t[i] * t[i];
    sty += t[i] * ly[i];
  }
  InverseSquareBaseFit f;
  const double ln_base = sty / stt;
  f.base = std::exp(ln_base);
  if (n > 1) {
    double sse = 0.0;
    for (std::size_t i = 0; i < n; ++i) sse += (ly[i] - ln_base * t[i]) * (ly[i] - ln_base * t[i]);
    f.se_ln_base = std::sqrt(sse / static_cast<double>(n - 1) / stt);  // 1 fitted parameter
  } else {
    f.se_ln_base = kNaN;
  }
  f.check = check_inverse_square_base(x, y, f.base);
  return f;
}

ExponentSpread exponent_spread(const std::vector<PowerLawFit>& fits) {
  if (fits.empty()) throw std::invalid_argument("exponent_spread: no fits given");
  ExponentSpread s;
  s.n = fits.size();
  for (const PowerLawFit& f : fits) s.mean_k += f.k;
  s.mean_k /= static_cast<double>(s.n);
  if (s.n < 2) {
    s.std_k = kNaN;
    return s;
  }
  double ss = 0.0;
  for (const PowerLawFit& f : fits) ss += (f.k - s.mean_k) * (f.k - s.mean_k);
  s.std_k = std::sqrt(ss / static_cast<double>(s.n - 1));
  return s;
}

std::vector<double> average_ranks(const std::vector<double>& v) {
  std::vector<std::size_t> order(v.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
  std::vector<double> rank(v.size());
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j + 1 < order.size() && v[order[j + 1]] == v[order[i]]) ++j;
    const double avg = 0.5 * static_cast<double>(i + j) + 1.0;  // ranks i+1 .. j+1
    for (std::size_t k = i; k <= j; ++k) rank[order[k]] = avg;
    i = j + 1;
  }
  return rank;
}

double spearman(const std::vector<double>& a, const std::vector<double>& b) {
  check_pairs(a, b, 2, "spearman");
  const std::vector<double> ra = average_ranks(a), rb = average_ranks(b);
  const double ma = mean(ra), mb = mean(rb);
  double sab = 0.0, saa = 0.0, sbb = 0.0;
  for (std::size_t i = 0; i < ra.size(); ++i) {
    sab += (ra[i] - ma) * (rb[i] - mb);
    saa += (ra[i] - ma) * (ra[i] - ma);
    sbb += (rb[i] - mb) * (rb[i] - mb);
  }
  if (!(saa > 0) || !(sbb > 0)) return kNaN;
  return sab / std::sqrt(saa * sbb);
}

double agreement_share(const std::vector<double>& ours, const std::vector<double>& theirs, double abs_tol,
                       double rel_tol) {
  check_pairs(ours, theirs, 1, "agreement_share");
  if (!(abs_tol >= 0) || !(rel_tol >= 0)) throw std::invalid_argument("agreement_share: tolerances must be >= 0");
  std::size_t agree = 0;
  for (std::size_t i = 0; i < ours.size(); ++i)
    if (std::abs(ours[i] - theirs[i]) <= std::max(abs_tol, rel_tol * std::abs(theirs[i]))) ++agree;
  return static_cast<double>(agree) / static_cast<double>(ours.size());
}

}  // namespace walker
