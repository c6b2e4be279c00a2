// The rigid-body plant (sim/README.md, "Plant"): J ω̇ = −ω × (J ω) + u, q̇ = ½ q ⊗ [0, ω], torque
// held over each step, integrated by RKMK4 on the group (attitude advanced through Exp). Uses only
// Eigen and fsw's SO(3) functions, so it builds for the target too.
#pragma once

#include "acs/eigen.hpp"
#include "acs/mass_properties.hpp"

namespace acs::sim {

struct RigidBodyState {
  Quat q_NB = Quat::Identity();
  Vec3 omega_BN_B = Vec3::Zero();  //!< [rad/s]
};

class RigidBodyPlant {
 public:
  explicit RigidBodyPlant(const Mat3& J_B = inertiaFull(), const RigidBodyState& initial = {});

  //! Advances one step of h [s] with the torque held constant.
  void advance(const Vec3& torque_B, double h);

  const RigidBodyState& state() const { return state_; }
  void setState(const RigidBodyState& state) { state_ = state; }
  const Mat3& inertia() const { return J_; }

  //! ω̇ from Euler's equation [rad/s²]; inline, as RK4 takes it four times a step.
  Vec3 angularAcceleration(const Vec3& omega_BN_B, const Vec3& torque_B) const {
    return J_inv_ * (torque_B - omega_BN_B.cross(J_ * omega_BN_B));
  }

 private:
  Mat3 J_;
  Mat3 J_inv_;
  RigidBodyState state_;
};

}  // namespace acs::sim
