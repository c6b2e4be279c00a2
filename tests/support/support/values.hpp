// Numbers every test uses: the flight library's units, the IEEE specials, and distances
// between Eigen objects (NaN-propagating, so a NaN never passes a tolerance). No test
// framework here: the fuzz target and the test tools include it too.
#pragma once

#include <cmath>
#include <limits>

#include "acs/eigen.hpp"
#include "acs/units.hpp"

namespace acs::test {

using acs::kDegPerRad;
using acs::kPi;
using acs::kRadPerDeg;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kEps = std::numeric_limits<double>::epsilon();

//! Largest |a_i - b_i| over the coefficients; NaN if any difference is NaN.
template <typename A, typename B>
double maxAbsDiff(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b) {
  const auto d = (a - b).eval();
  double worst = 0.0;
  for (Eigen::Index i = 0; i < d.size(); ++i) {
    const double e = std::fabs(d.data()[i]);
    if (std::isnan(e)) {
      return kNaN;
    }
    worst = std::fmax(worst, e);
  }
  return worst;
}

//! Largest component difference of two quaternions taken as attitudes (q and -q are one).
inline double attitudeDiff(const Quat& a, const Quat& b) {
  const double same = maxAbsDiff(a.coeffs(), b.coeffs());
  const double flipped = maxAbsDiff(a.coeffs(), -b.coeffs());
  return std::isnan(same) || std::isnan(flipped) ? kNaN : std::fmin(same, flipped);
}

}  // namespace acs::test
