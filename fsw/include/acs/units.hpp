// π and the unit conversions, defined once for every room (SI inside, degrees only at the
// edges: CSV columns named *_deg, plots, and flags that say deg).
#pragma once

namespace acs {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRadPerDeg = kPi / 180.0;
constexpr double kDegPerRad = 180.0 / kPi;

}  // namespace acs
