// An independent truth for the plant tests: adaptive Dormand–Prince 5(4) on the plain ODE in
// R⁷, q̇ = ½ q ⊗ [0, ω] written out by hand, J ω̇ = −ω × Jω + u, its invariants, and the
// tumbles the plant tests start from. Shares no code with sim/.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace acs::test {

using State7 = Eigen::Matrix<double, 7, 1>;  //!< [qw, qx, qy, qz, wx, wy, wz]

inline State7 toState7(const Eigen::Quaterniond& q_NB, const Eigen::Vector3d& omega_BN_B) {
  State7 x;
  x << q_NB.w(), q_NB.x(), q_NB.y(), q_NB.z(), omega_BN_B;
  return x;
}

//! The attitude of a truth state, normalized (the plain ODE lets |q| drift).
inline Eigen::Quaterniond attitudeOf(const State7& x) {
  return Eigen::Quaterniond(x[0], x[1], x[2], x[3]).normalized();
}

inline Eigen::Vector3d rateOf(const State7& x) { return x.tail<3>(); }

//! The angular momentum in N, H_N = R(q_NB) J ω, conserved torque-free.
inline Eigen::Vector3d momentum_N(const Eigen::Matrix3d& J, const Eigen::Quaterniond& q_NB,
                                  const Eigen::Vector3d& omega_BN_B) {
  return q_NB * (J * omega_BN_B);
}

//! The kinetic energy ½ ωᵀ J ω, conserved torque-free.
inline double kineticEnergy(const Eigen::Matrix3d& J, const Eigen::Vector3d& omega_BN_B) {
  return 0.5 * omega_BN_B.dot(J * omega_BN_B);
}

//! The plant's fastest tumble, |ω| = 0.5 rad/s off every axis.
inline Eigen::Vector3d fastTumbleRate() {
  return Eigen::Vector3d(0.3, -0.25, 0.3).normalized() * 0.5;
}

//! A slow tumble off every axis, at the rates a CSM slew reaches (about 1 °/s) [rad/s].
inline Eigen::Vector3d slowTumbleRate() { return Eigen::Vector3d(0.012, -0.009, 0.015); }

inline State7 rigidBodyRate(const State7& s, const Eigen::Matrix3d& J, const Eigen::Matrix3d& J_inv,
                            const Eigen::Vector3d& u) {
  const double w = s[0], x = s[1], y = s[2], z = s[3];
  const double p = s[4], q = s[5], r = s[6];
  State7 d;
  d[0] = 0.5 * (-x * p - y * q - z * r);
  d[1] = 0.5 * (w * p + y * r - z * q);
  d[2] = 0.5 * (w * q + z * p - x * r);
  d[3] = 0.5 * (w * r + x * q - y * p);
  const Eigen::Vector3d omega(p, q, r);
  d.tail<3>() = J_inv * (u - omega.cross(J * omega));
  return d;
}

//! Integrates over [0, T] with the torque held, to a mixed tolerance tol per step.
inline State7 integrateDopri(State7 s, double T, const Eigen::Matrix3d& J, const Eigen::Vector3d& u,
                             double tol) {
  const Eigen::Matrix3d J_inv = J.inverse();
  const auto f = [&](const State7& x) { return rigidBodyRate(x, J, J_inv, u); };
  double t = 0.0;
  double h = T / 4.0;
  State7 k1 = f(s);
  for (int guard = 0; guard < 100000 && t < T; ++guard) {
    h = std::min(h, T - t);
    const State7 k2 = f(s + h * (1.0 / 5.0) * k1);
    const State7 k3 = f(s + h * (3.0 / 40.0 * k1 + 9.0 / 40.0 * k2));
    const State7 k4 = f(s + h * (44.0 / 45.0 * k1 - 56.0 / 15.0 * k2 + 32.0 / 9.0 * k3));
    const State7 k5 = f(s + h * (19372.0 / 6561.0 * k1 - 25360.0 / 2187.0 * k2 +
                                 64448.0 / 6561.0 * k3 - 212.0 / 729.0 * k4));
    const State7 k6 = f(s + h * (9017.0 / 3168.0 * k1 - 355.0 / 33.0 * k2 + 46732.0 / 5247.0 * k3 +
                                 49.0 / 176.0 * k4 - 5103.0 / 18656.0 * k5));
    const State7 next = s + h * (35.0 / 384.0 * k1 + 500.0 / 1113.0 * k3 + 125.0 / 192.0 * k4 -
                                 2187.0 / 6784.0 * k5 + 11.0 / 84.0 * k6);
    const State7 k7 = f(next);
    const State7 err = h * (71.0 / 57600.0 * k1 - 71.0 / 16695.0 * k3 + 71.0 / 1920.0 * k4 -
                            17253.0 / 339200.0 * k5 + 22.0 / 525.0 * k6 - 1.0 / 40.0 * k7);
    const double scale =
        tol * (1.0 + std::max(s.cwiseAbs().maxCoeff(), next.cwiseAbs().maxCoeff()));
    const double ratio = err.cwiseAbs().maxCoeff() / scale;
    if (ratio <= 1.0) {
      t += h;
      s = next;
      k1 = k7;
    }
    h *= std::clamp(0.9 * std::pow(std::max(ratio, 1e-10), -0.2), 0.2, 5.0);
  }
  return s;
}

}  // namespace acs::test
