#pragma once
// Small statistics shared by the learning, the tables and the bench.
#include <algorithm>
#include <vector>

#include "core/math_constants.hpp"

namespace walker {

// The median (the mean of the middle two for an even count); NaN for none.
inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? kNaN : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace walker
