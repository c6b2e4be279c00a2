// SO(3) on unit quaternions (fsw/README.md, "Conventions"): Exp, Log, minus, 3-2-1 Euler
// angles, 2-3-1 gimbal angles, wrap.
// Small free functions with explicit small-angle branches, shared by fsw and sim.
#pragma once

#include "acs/eigen.hpp"
#include "acs/units.hpp"

namespace acs {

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

//! 3-2-1 angles of q with the gimbal-lock rule (fsw/README.md, "Conventions"); always finite.
Euler321 toEuler321(const Quat& q);

//! Unit quaternion of 3-2-1 angles (any real values).
Quat fromEuler321(const Euler321& e);

//! Gimbal angles of an inertial platform, inner-middle-outer (a 2-3-1 set):
//! R(q_PB) = Ry(inner) Rz(middle) Rx(outer), platform frame P to body B.
struct Gimbal231 {
  double inner;   //!< [rad] IGA, about the platform's y, in (-pi, pi]
  double middle;  //!< [rad] MGA, about z, in [-pi/2, pi/2]; +-pi/2 is gimbal lock
  double outer;   //!< [rad] OGA, about the body's x, in (-pi, pi]
};

//! Gimbal angles of q_PB; at lock (|sin MGA| >= 1 - 1e-12) outer = 0 and the whole rotation
//! about y goes into inner, as toEuler321 does with roll. Always finite.
Gimbal231 toGimbal231(const Quat& q_PB);

//! Unit quaternion q_PB of gimbal angles (any real values).
Quat fromGimbal231(const Gimbal231& g);

//! Cross-product matrix: skew(a) b = a × b.
Mat3 skew(const Vec3& a);

}  // namespace acs
