#include "acs/controller.hpp"

#include <cmath>

#include "acs/imu_attitude.hpp"
#include "acs/mass_properties.hpp"
#include "acs/so3.hpp"

namespace acs {

ControllerConfig defaultControllerConfig(GainShape gains) {
  ControllerConfig c;
  c.gains = gains;
  if (gains == GainShape::Inertia) {
    constexpr double omega_n = 0.5;  // [rad/s]
    constexpr double zeta = 0.9;
    c.k_q = omega_n * omega_n;
    c.k_w = 2.0 * zeta * omega_n;
  }
  return c;
}

bool validControllerConfig(const ControllerConfig& c) {
  const bool enums =
      (c.error == ErrorKind::Euler || c.error == ErrorKind::Manifold ||
       c.error == ErrorKind::Gimbal) &&
      (c.amgb_refresh == AmgbRefresh::OneHz || c.amgb_refresh == AmgbRefresh::Period) &&
      (c.design_inertia == DesignInertia::Simplified || c.design_inertia == DesignInertia::Full) &&
      (c.gains == GainShape::Scalar || c.gains == GainShape::Inertia);
  const auto inRange = [](double k) { return k > 0.0 && k <= kMaxGain; };  // false for NaN
  const bool gains = inRange(c.k_q) && inRange(c.k_w);
  const bool limit =
      !c.torque_limited || (c.torque_limit_B.allFinite() && (c.torque_limit_B.array() > 0.0).all());
  return enums && gains && limit;
}

void AttitudeController::configure(const ControllerConfig& config) {
  config_ = config;
  J_m_ = config.design_inertia == DesignInertia::Full ? inertiaFull() : inertiaSimplified();
  const Mat3 S = config.gains == GainShape::Inertia ? J_m_ : Mat3::Identity();
  K_q_ = config.k_q * S;
  K_w_ = config.k_w * S;
}

ControlOutput AttitudeController::update(const Quat& q, const Vec3& omega, const Reference& ref,
                                         const GimbalInput& gimbal) const {
  const Mat3 R_BD = q.toRotationMatrix().transpose() * ref.q_ND.toRotationMatrix();
  const Vec3 omega_r = R_BD * ref.omega_DN_D;      // desired rate in B
  const Vec3 alpha_r = R_BD * ref.omega_dot_DN_D;  // desired accel in B

  const Vec3 e_geodesic = minus(q, ref.q_ND);
  const Vec3 e_omega = omega - omega_r;
  Vec3 e_q = e_geodesic;
  if (config_.error == ErrorKind::Euler) {
    // Naive on purpose: component i of the angle difference drives body axis i.
    const Euler321 a = toEuler321(q);
    const Euler321 a_d = toEuler321(ref.q_ND);
    e_q = Vec3(wrap(a.roll - a_d.roll), wrap(a.pitch - a_d.pitch), wrap(a.yaw - a_d.yaw));
  } else if (config_.error == ErrorKind::Gimbal) {
    e_q = gimbalError(gimbal.measured, ref.gimbal_PD, gimbal.amgb_at);
  }

  const Vec3 u_fb = -K_q_ * e_q - K_w_ * e_omega;
  Vec3 u_ff = Vec3::Zero();
  if (config_.feedback_linearization) {
    u_ff = omega.cross(J_m_ * omega) - J_m_ * (omega.cross(omega_r) - alpha_r);
  }
  ControlOutput out;
  out.attitude_error = e_q;
  out.rate_error = e_omega;
  out.error_angle = e_geodesic.norm();
  out.torque_B = limit(u_fb + u_ff);
  return out;
}

Vec3 AttitudeController::rateDamping(const Vec3& omega) const { return limit(-K_w_ * omega); }

Vec3 AttitudeController::limit(const Vec3& u) const {
  if (!config_.torque_limited) {
    return u;
  }
  const Vec3& L = config_.torque_limit_B;
  double scale = 1.0;
  for (int i = 0; i < 3; ++i) {
    if (std::fabs(u[i]) > L[i]) {
      scale = std::fmin(scale, L[i] / std::fabs(u[i]));
    }
  }
  // Scaling keeps the direction; the clamp guarantees rounding never exceeds a limit.
  return (scale * u).cwiseMax(-L).cwiseMin(L);
}

}  // namespace acs
