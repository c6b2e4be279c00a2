#include "acs/rcs.hpp"

namespace acs::rcs {

JetTable nominalJets(double station_m) {
  JetTable jets{};
  const double tilt = kPlumeTiltDeg * kRadPerDeg;
  for (int q = 0; q < kQuads; ++q) {
    const double phi = kQuadAngleDeg[q] * kRadPerDeg;
    const Vec3 e_r(0.0, std::cos(phi), std::sin(phi));   // radial, outward
    const Vec3 e_t(0.0, -std::sin(phi), std::cos(phi));  // tangential, +x right-handed
    const Vec3 d0[kJetsPerQuad] = {Vec3::UnitX(), -Vec3::UnitX(), e_t, -e_t};
    for (int n = 1; n <= kJetsPerQuad; ++n) {
      Jet& j = jets[static_cast<std::size_t>(jetIndex(q, n))];
      j.r_B = station_m * Vec3::UnitX() + kRadius_m * e_r;
      j.d_B = std::cos(tilt) * d0[n - 1] - std::sin(tilt) * e_r;
    }
  }
  return jets;
}

}  // namespace acs::rcs
