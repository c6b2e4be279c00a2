// The csm vehicle's gain set and slew reference (fsw/README.md, "The csm gain set"): PD gains
// shaped by the design inertia, sized so that the law stays linear, inside the jets'
// authority, over the errors a 0.5°/s slew brings.
#pragma once

#include "acs/controller.hpp"
#include "acs/eigen.hpp"
#include "acs/reference.hpp"
#include "acs/units.hpp"

namespace acs::csm {

constexpr double kSlewRate = 0.5 * kRadPerDeg;    //!< [rad/s] KALCMANU's 0.5°/s
constexpr double kSlewAccel = 0.05 * kRadPerDeg;  //!< [rad/s²]
constexpr double kZeta = 0.9;                     //!< damping of the tracking error

//! ω_n that gives a rate error of the whole slew rate half of the acceleration left after
//! the slew's feedforward, on the axis with the least: with K = k·J_m,
//! 2ζω_n·ω_s = ½ min_i (L_i / J_ii - α_s), so ω_n = min_i (L_i / J_ii - α_s) / (4ζω_s).
double naturalFrequency(const Vec3& authority_B, const Mat3& J_m, double slew_rate,
                        double slew_accel, double zeta);

//! The couples' authority about each body axis of the nominal jets [N·m] (1796, 1810, 1810).
Vec3 authority_B();

//! The csm PD: inertia-shaped gains k_q = ω_n², k_w = 2ζω_n of naturalFrequency for the
//! nominal authority and the simplified inertia, feedback linearization on, the torque
//! limited to the authority per axis; `kind` as asked.
ControllerConfig controllerConfig(ErrorKind kind);

//! Trapezoidal eigenaxis slews at kSlewRate and kSlewAccel.
ReferenceConfig referenceConfig();

}  // namespace acs::csm
