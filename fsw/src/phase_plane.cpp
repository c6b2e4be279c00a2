#include "acs/phase_plane.hpp"

#include <algorithm>
#include <cmath>

namespace acs::phase_plane {

double deadband(JetLaw law) {
  switch (law) {
    case JetLaw::PhasePlane:
      return kDeadbandNarrow;
    case JetLaw::PhasePlaneWide:
      return kDeadbandWide;
    case JetLaw::Pd:
      break;
  }
  return 0.0;
}

double rateChange(double e, double w, double db) {
  // The attitude beyond the deadband, signed; the rate that brings it back along the switch
  // line, at most the rate line's.
  const double beyond = e > db ? e - db : (e < -db ? e + db : 0.0);
  const double target = -std::clamp(kSwitchSlope * beyond, -kRateLine, kRateLine);
  // Where the state heads at its rate with the switch line's lead: past it, fire toward it.
  const double sigma = e + w / kSwitchSlope;
  double dw = 0.0;
  if (sigma > db) {
    dw = std::min(target - w, 0.0);
  } else if (sigma < -db) {
    dw = std::max(target - w, 0.0);
  }
  // Outside the rate lines, whatever the attitude: back to the rate line.
  if (dw == 0.0 && std::fabs(w) > kRateLine + kRateHysteresis) {
    dw = std::copysign(kRateLine, w) - w;
  }
  return dw;
}

std::int32_t onTicks(double dw, double accel) {
  if (!(std::isfinite(dw) && std::isfinite(accel) && accel > 0.0)) {
    return 0;
  }
  const double ticks = std::fabs(dw) / accel / rcs::kTick_s;
  if (ticks < 0.5 * rcs::kMinOnTicks) {
    return 0;  // nearer no firing than the shortest
  }
  const double clamped = std::clamp(std::floor(ticks + 0.5), static_cast<double>(rcs::kMinOnTicks),
                                    static_cast<double>(rcs::kTicksPerPeriod));
  const auto on = static_cast<std::int32_t>(clamped);
  return dw > 0.0 ? on : -on;
}

}  // namespace acs::phase_plane
