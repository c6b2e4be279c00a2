#include "acs/sim/plant.hpp"

#include <Eigen/LU>

#include "acs/so3.hpp"

namespace acs::sim {

namespace {
// dexp⁻¹ of the right-trivialized rotation vector, truncated after the term RK4 needs:
// Θ̇ = ω + ½ Θ × ω + (1/12) Θ × (Θ × ω).
inline Vec3 dexpInv(const Vec3& theta, const Vec3& omega) {
  const Vec3 c = theta.cross(omega);
  return omega + 0.5 * c + theta.cross(c) / 12.0;
}
}  // namespace

RigidBodyPlant::RigidBodyPlant(const Mat3& J_B, const RigidBodyState& initial)
    : J_(J_B), J_inv_(J_B.inverse()), state_(initial) {}

void RigidBodyPlant::advance(const Vec3& torque, double h) {
  // RKMK4: q(t + τ) = q₀ ⊗ Exp(Θ(τ)), with Θ and ω integrated together by classical RK4.
  const Vec3& w0 = state_.omega_BN_B;
  const Vec3 a1 = angularAcceleration(w0, torque);
  const Vec3 k1 = h * w0;

  const Vec3 w2 = w0 + 0.5 * h * a1;
  const Vec3 a2 = angularAcceleration(w2, torque);
  const Vec3 k2 = h * dexpInv(0.5 * k1, w2);

  const Vec3 w3 = w0 + 0.5 * h * a2;
  const Vec3 a3 = angularAcceleration(w3, torque);
  const Vec3 k3 = h * dexpInv(0.5 * k2, w3);

  const Vec3 w4 = w0 + h * a3;
  const Vec3 a4 = angularAcceleration(w4, torque);
  const Vec3 k4 = h * dexpInv(k3, w4);

  const Vec3 theta = (k1 + 2.0 * k2 + 2.0 * k3 + k4) / 6.0;
  state_.q_NB = (state_.q_NB * Exp(theta)).normalized();  // unit to rounding, no drift
  state_.omega_BN_B = w0 + (h / 6.0) * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
}

}  // namespace acs::sim
