#include "sim/circle_fit.hpp"

#include <Eigen/Dense>
#include <cmath>

namespace walker {

Circle fit_circle(const std::vector<double>& x, const std::vector<double>& y) {
  Circle c;
  const size_t n = std::min(x.size(), y.size());
  if (n < 3) return c;
  // Centre the data first for conditioning.
  double mx = 0, my = 0;
  for (size_t i = 0; i < n; ++i) mx += x[i], my += y[i];
  mx /= n, my /= n;
  Eigen::MatrixXd A(n, 3);
  Eigen::VectorXd b(n);
  for (size_t i = 0; i < n; ++i) {
    const double u = x[i] - mx, v = y[i] - my;
    A(i, 0) = u, A(i, 1) = v, A(i, 2) = 1.0;
    b(i) = -(u * u + v * v);
  }
  const Eigen::Vector3d s = A.colPivHouseholderQr().solve(b);
  const double r2 = 0.25 * (s(0) * s(0) + s(1) * s(1)) - s(2);
  if (!std::isfinite(r2) || r2 <= 0) return c;
  c.cx = mx - 0.5 * s(0);
  c.cy = my - 0.5 * s(1);
  c.radius_m = std::sqrt(r2);
  c.ok = std::isfinite(c.radius_m);
  return c;
}

}  // namespace walker
