// Eigen for flight code: fixed-size types only, and a failed Eigen assertion traps
// instead of printing through stdio. Every fsw header includes Eigen through this one.
#pragma once

namespace acs {
//! Called when an Eigen assertion fails; traps, needs no heap and no stdio.
[[noreturn]] void onEigenAssertFailure() noexcept;
}  // namespace acs

// Release builds (NDEBUG) keep Eigen's default: no assertions.
#if !defined(eigen_assert) && !defined(NDEBUG)
#define eigen_assert(x) ((x) ? static_cast<void>(0) : ::acs::onEigenAssertFailure())
#endif

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace acs {
using Vec3 = Eigen::Matrix<double, 3, 1>;
using Mat3 = Eigen::Matrix<double, 3, 3>;
using Quat = Eigen::Quaternion<double>;  //!< Hamilton, constructed (w, x, y, z)
}  // namespace acs
