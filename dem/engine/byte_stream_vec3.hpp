#pragma once
// The engine's saved states (snapshots, the stress path's state, the case runner's checkpoints)
// write Vec3s by their bytes through common/byte_stream.hpp: Eigen::Vector3d is three doubles
// without padding, though not formally trivially copyable. Include this header, not
// common/byte_stream.hpp alone, where a Vec3 is written or read (without it put<Vec3> does not
// compile).
#include "common/byte_stream.hpp"
#include "dem/contact/contact_law.hpp"

namespace grainwave::common {

static_assert(sizeof(dem::Vec3) == 3 * sizeof(double), "Vec3 must be three doubles");
template <>
inline constexpr bool kCopyableByBytes<dem::Vec3> = true;

}  // namespace grainwave::common
