#pragma once
// The quiet NaN every layer writes for a value that was not measured or does not exist.
#include <limits>

namespace grainwave {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace grainwave
