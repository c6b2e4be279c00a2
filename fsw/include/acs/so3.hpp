// SO(3) on unit quaternions (SPEC §2): Exp, Log, minus, 3-2-1 Euler angles, wrap.
// Small free functions with explicit small-angle branches, shared by fsw and sim.
#pragma once

#include "acs/eigen.hpp"

namespace acs {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegPerRad = 180.0 / kPi;

//! 3-2-1 (yaw-pitch-roll) Euler angles: R = Rz(yaw) Ry(pitch) Rx(roll).
struct Euler321 {
  double roll;   //!< [rad] in (-pi, pi]
  double pitch;  //!< [rad] in [-pi/2, pi/2]
  double yaw;    //!< [rad] in (-pi, pi]
};

//! Unit quaternion of the rotation vector phi [rad]: [cos(|phi|/2), sin(|phi|/2) phi/|phi|].
Quat Exp(const Vec3& phi);

//! Rotation vector of q, norm <= pi; q and -q give the same result.
Vec3 Log(const Quat& q);

//! q ⊖ q_d = Log(q_d⁻¹ ⊗ q): the rotation from D to B, same coordinates in B and D.
Vec3 minus(const Quat& q, const Quat& q_d);

//! Geodesic angle between two attitudes [rad], in [0, pi].
double angleBetween(const Quat& a, const Quat& b);

//! Maps an angle into (-pi, pi].
double wrap(double angle);

//! 3-2-1 angles of q with the gimbal-lock rule of SPEC §2; always finite.
Euler321 toEuler321(const Quat& q);

//! Unit quaternion of 3-2-1 angles (any real values).
Quat fromEuler321(const Euler321& e);

//! Cross-product matrix: skew(a) b = a × b.
Mat3 skew(const Vec3& a);

}  // namespace acs
