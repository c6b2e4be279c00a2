// The coupling data units (CDUs) that read the IMU's gimbal angles: one count is 2⁻¹⁵
// revolution (fsw/README.md, "The CSM vehicle: IMU").
#pragma once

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

}  // namespace acs::cdu
