#pragma once
// Least-squares circle through planar points (Kasa's algebraic fit): minimises
// sum (x^2 + y^2 + D x + E y + F)^2. Used for the turn radius (thesis 4.2).
#include <vector>

namespace walker {

struct Circle {
  double cx = 0.0, cy = 0.0, radius_m = 0.0;
  bool ok = false;  // false for fewer than 3 points or collinear points
};

Circle fit_circle(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace walker
