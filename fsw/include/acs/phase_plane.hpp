// The AGC's phase-plane jet law (fsw/README.md, "The phase-plane jet law"): per control axis,
// the attitude and rate errors decide a rate change by the deadband, the switch lines and the
// rate lines, and the rate change an on-time of the axis' couple. Each line here is one line
// of that section; the constants are the law's, in this one place.
#pragma once

#include <cstdint>

#include "acs/rcs.hpp"
#include "acs/units.hpp"

namespace acs {

//! How the csm's jets are fired: the PD's torque through the jet selection, or the phase plane
//! with the narrow (±0.5°) or the wide (±5°) deadband.
enum class JetLaw : std::uint8_t { Pd, PhasePlane, PhasePlaneWide };

namespace phase_plane {

constexpr double kDeadbandNarrow = 0.5 * kRadPerDeg;  //!< [rad] ± attitude deadband
constexpr double kDeadbandWide = 5.0 * kRadPerDeg;    //!< [rad]
constexpr double kSwitchSlope = 0.6;                  //!< [1/s] the switch lines' slope
constexpr double kRateLine = 0.4 * kRadPerDeg;        //!< [rad/s] the rate the law drives to
constexpr double kRateHysteresis = 0.1 * kRadPerDeg;  //!< [rad/s] rate lines at ±(0.4 + 0.1)°/s

//! The deadband of a phase-plane law [rad] (0 for the PD, which has none).
double deadband(JetLaw law);

//! The rate change [rad/s] the phase plane asks of one axis for attitude error e [rad] and
//! rate error w [rad/s] (both e and w with the PD's sign: the law drives them to zero).
double rateChange(double e, double w, double deadband);

//! The signed on-time [ticks] of the axis' couple (+: its plus couple) for a rate change
//! dw [rad/s] with the couple's angular acceleration accel [rad/s²]: |dw| / accel, nothing
//! below half the minimum on-time, then clamped to [kMinOnTicks, kTicksPerPeriod]; 0 when
//! either is not finite or accel is not positive.
std::int32_t onTicks(double dw, double accel);

}  // namespace phase_plane
}  // namespace acs
