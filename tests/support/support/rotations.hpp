// Rotations built independently of acs/so3.hpp, as the expected side of tests: elementary
// rotation matrices and Rodrigues' formula written out, and quaternions from Eigen's
// AngleAxis products. One argument order everywhere: angle first, then the axis.
#pragma once

#include <Eigen/Geometry>
#include <cmath>

#include "support/values.hpp"

namespace acs::test {

//! Rotation by angle_rad about axis (normalized here), as Eigen's AngleAxis makes it.
inline Quat axisAngle(double angle_rad, const Vec3& axis) {
  return Quat(Eigen::AngleAxisd(angle_rad, axis.normalized()));
}

//! The 3-2-1 (yaw, then pitch, then roll) attitude Rz(yaw) Ry(pitch) Rx(roll), by Eigen.
inline Quat euler321(double roll_rad, double pitch_rad, double yaw_rad) {
  return Quat(Eigen::AngleAxisd(yaw_rad, Vec3::UnitZ()) *
              Eigen::AngleAxisd(pitch_rad, Vec3::UnitY()) *
              Eigen::AngleAxisd(roll_rad, Vec3::UnitX()));
}

inline Quat euler321Deg(double roll_deg, double pitch_deg, double yaw_deg) {
  return euler321(roll_deg * kRadPerDeg, pitch_deg * kRadPerDeg, yaw_deg * kRadPerDeg);
}

//! The same attitude as the other sign of its quaternion.
inline Quat negated(const Quat& q) { return Quat(-q.coeffs()); }

//! Elementary rotations, written out (no Eigen geometry).
inline Mat3 rotX(double a) {
  Mat3 m;
  m << 1.0, 0.0, 0.0, 0.0, std::cos(a), -std::sin(a), 0.0, std::sin(a), std::cos(a);
  return m;
}
inline Mat3 rotY(double a) {
  Mat3 m;
  m << std::cos(a), 0.0, std::sin(a), 0.0, 1.0, 0.0, -std::sin(a), 0.0, std::cos(a);
  return m;
}
inline Mat3 rotZ(double a) {
  Mat3 m;
  m << std::cos(a), -std::sin(a), 0.0, std::sin(a), std::cos(a), 0.0, 0.0, 0.0, 1.0;
  return m;
}

//! Rz(yaw) Ry(pitch) Rx(roll) from the elementary matrices.
inline Mat3 euler321Matrix(double roll_rad, double pitch_rad, double yaw_rad) {
  return rotZ(yaw_rad) * rotY(pitch_rad) * rotX(roll_rad);
}

//! [a]x: crossMatrix(a) * b = a × b.
inline Mat3 crossMatrix(const Vec3& a) {
  Mat3 m;
  m << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return m;
}

//! Rodrigues: R = I + sin(t) K + (1 - cos(t)) K², K = [a]x for the unit axis a of phi.
inline Mat3 rodrigues(const Vec3& phi) {
  const double angle = phi.norm();
  if (angle == 0.0) {
    return Mat3::Identity();
  }
  const Mat3 K = crossMatrix(phi / angle);
  return Mat3::Identity() + std::sin(angle) * K + (1.0 - std::cos(angle)) * K * K;
}

}  // namespace acs::test
