#include "acs/reference.hpp"

#include <cmath>

#include "acs/so3.hpp"

namespace acs {

namespace {
// Peaks of the quintic s(tau) = 10tau³ - 15tau⁴ + 6tau⁵: s' = 15/8, s'' = 10/sqrt(3).
constexpr double kQuinticPeakRate = 15.0 / 8.0;
constexpr double kQuinticPeakAccel = 5.773502691896257645;
constexpr double kMinSlewAngle = 1e-12;  //!< [rad] below this a slew is a step
}  // namespace

bool validReferenceConfig(const ReferenceConfig& c) {
  if (c.kind == ReferenceKind::Step) {
    return true;
  }
  return c.kind == ReferenceKind::Slew && std::isfinite(c.slew_rate_max) &&
         std::isfinite(c.slew_accel_max) && c.slew_rate_max > 0.0 && c.slew_accel_max > 0.0;
}

void ReferenceGenerator::command(const Reference& target, const Quat& q_now, double t_s) {
  target_ = target;
  duration_s_ = 0.0;
  if (config_.kind != ReferenceKind::Slew) {
    return;
  }
  const Vec3 rotation = minus(target.q_ND, q_now);  // from now to target, in the start frame
  angle_ = rotation.norm();
  if (angle_ < kMinSlewAngle) {
    return;
  }
  q_start_ = q_now;
  axis_ = rotation / angle_;
  t_start_s_ = t_s;
  duration_s_ = std::fmax(kQuinticPeakRate * angle_ / config_.slew_rate_max,
                          std::sqrt(kQuinticPeakAccel * angle_ / config_.slew_accel_max));
}

Reference ReferenceGenerator::at(double t_s) const {
  const double elapsed = t_s - t_start_s_;
  if (duration_s_ <= 0.0 || elapsed >= duration_s_) {
    return target_;
  }
  const double T = duration_s_;
  const double tau = std::fmax(elapsed, 0.0) / T;
  const double tau2 = tau * tau;
  const double s = tau2 * tau * (10.0 - 15.0 * tau + 6.0 * tau2);
  const double s_dot = 30.0 * tau2 * (1.0 - 2.0 * tau + tau2) / T;
  const double s_ddot = 60.0 * tau * (1.0 - 3.0 * tau + 2.0 * tau2) / (T * T);
  Reference r;
  r.q_ND = q_start_ * Exp(angle_ * s * axis_);
  r.omega_DN_D = angle_ * s_dot * axis_;
  r.omega_dot_DN_D = angle_ * s_ddot * axis_;
  return r;
}

}  // namespace acs
