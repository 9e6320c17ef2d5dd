#pragma once
// The width-1 lane kit (dem/contact/lanes.hpp): a lane is a double, a mask a bool.
#include <algorithm>
#include <cmath>

#include "dem/contact/contact_law.hpp"

namespace grainwave::dem::lanes::scalar {

using Lane = double;
using Mask = bool;
inline constexpr int kWidth = 1;

inline Lane splat(double a) {
  return a;
}
inline Lane sqrt(Lane a) {
  return std::sqrt(a);
}
inline Lane min(Lane a, Lane b) {
  return std::min(a, b);
}
inline Lane max(Lane a, Lane b) {
  return std::max(a, b);
}
inline Lane abs(Lane a) {
  return std::abs(a);
}
inline bool any(Mask m) {
  return m;
}
inline Lane select(Mask m, Lane yes, Lane no) {
  return m ? yes : no;
}

#include "dem/contact/lane_vec3.hpp"
// (after the 3-vectors it is written in)
#include "dem/contact/contact_frame_lanes.hpp"

// The engine's 3-vectors to and from lanes.
inline V3 lanes_of(const Vec3& v) {
  return {v.x(), v.y(), v.z()};
}
inline Vec3 vec3_of(const V3& v) {
  return {v.x, v.y, v.z};
}

}  // namespace grainwave::dem::lanes::scalar
