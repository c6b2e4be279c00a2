// The coupling data units (CDUs) that read the IMU's gimbal angles: one count is 2⁻¹⁵
// revolution (fsw/README.md, "The CSM vehicle: IMU").
#pragma once

#include <cmath>
#include <cstdint>

#include "acs/units.hpp"

namespace acs::cdu {

constexpr std::int32_t kCountsPerRev = 32768;
constexpr std::int32_t kMinCount = -16384;
constexpr std::int32_t kMaxCount = 16383;
constexpr double kRadPerCount = 2.0 * kPi / kCountsPerRev;  //!< [rad] 0.010986°

//! The angle a count stands for [rad].
constexpr double angle(std::int32_t count) { return count * kRadPerCount; }

//! True for a count a CDU can report.
constexpr bool inRange(std::int32_t count) { return count >= kMinCount && count <= kMaxCount; }

//! The count a CDU reports for an angle [rad]: the nearest count (a tie rounds away from
//! zero), modulo one revolution, in [kMinCount, kMaxCount] (+π reads as -16384). A
//! non-finite angle, which toGimbal231 never gives, reads as 0.
inline std::int32_t count(double angle_rad) {
  if (!std::isfinite(angle_rad)) {
    return 0;
  }
  // Reduced first (the IEEE remainder is exact) so that the conversion cannot overflow.
  const double n = std::round(std::remainder(angle_rad, 2.0 * kPi) / kRadPerCount);
  const auto c = static_cast<std::int32_t>(n);  // in [-16384, 16384]
  return c > kMaxCount ? c - kCountsPerRev : c;
}

}  // namespace acs::cdu
