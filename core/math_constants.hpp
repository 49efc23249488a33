#pragma once
// Constants that several files need, defined once (exactly as each file had them).
#include <cmath>
#include <limits>

namespace walker {

inline constexpr double kTwoPi = 2.0 * M_PI;
inline constexpr double kDegPerRad = 180.0 / M_PI;
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace walker
