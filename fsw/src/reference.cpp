#include "acs/reference.hpp"

#include <cmath>

#include "acs/imu_attitude.hpp"
#include "acs/so3.hpp"

namespace acs {

namespace {
// Peaks of the quintic s(tau) = 10tau³ - 15tau⁴ + 6tau⁵: s' = 15/8, s'' = 10/sqrt(3).
constexpr double kQuinticPeakRate = 15.0 / 8.0;
constexpr double kQuinticPeakAccel = 5.773502691896257645;
constexpr double kMinSlewAngle = 1e-12;    //!< [rad] below this a slew is a step
constexpr double kSteeringPeriod_s = 1.0;  //!< KALCMANU's new desired angles, once a second

//! The angles a fraction f in [0, 1] of the way from `from` to `to`, each the short way.
Gimbal231 interpolate(const Gimbal231& from, const Gimbal231& to, double f) {
  return Gimbal231{wrap(from.inner + f * wrap(to.inner - from.inner)),
                   from.middle + f * (to.middle - from.middle),
                   wrap(from.outer + f * wrap(to.outer - from.outer))};
}
}  // namespace

bool validReferenceConfig(const ReferenceConfig& c) {
  if (c.profile != SlewProfile::Quintic && c.profile != SlewProfile::Trapezoid) {
    return false;
  }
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
  const double w = config_.slew_rate_max;
  const double a = config_.slew_accel_max;
  if (config_.profile == SlewProfile::Trapezoid) {
    // Reaches the rate limit when the angle covers both ramps (w²/a); else a triangle.
    const bool coasts = angle_ >= w * w / a;
    ramp_s_ = coasts ? w / a : std::sqrt(angle_ / a);
    duration_s_ = coasts ? angle_ / w + w / a : 2.0 * ramp_s_;
    return;
  }
  duration_s_ = std::fmax(kQuinticPeakRate * angle_ / w, std::sqrt(kQuinticPeakAccel * angle_ / a));
}

Reference ReferenceGenerator::at(double t_s) const {
  const double elapsed = t_s - t_start_s_;
  if (duration_s_ <= 0.0 || elapsed >= duration_s_) {
    return target_;
  }
  const Travel t = travel(elapsed);
  Reference r;
  r.q_ND = q_start_ * Exp(t.angle * axis_);
  r.omega_DN_D = t.rate * axis_;
  r.omega_dot_DN_D = t.accel * axis_;
  return r;
}

// Out of line: one copy of both profiles for at() and pathAttitude() (target code size).
[[gnu::noinline]] ReferenceGenerator::Travel ReferenceGenerator::travel(double elapsed) const {
  return config_.profile == SlewProfile::Trapezoid ? trapezoid(elapsed) : quintic(elapsed);
}

Quat ReferenceGenerator::pathAttitude(double elapsed) const {
  return elapsed >= duration_s_ ? target_.q_ND : q_start_ * Exp(travel(elapsed).angle * axis_);
}

void ReferenceGenerator::steer(double t_s, const Quat& q_NP, Reference& r) const {
  const double elapsed = std::fmax(t_s - t_start_s_, 0.0);
  if (duration_s_ > 0.0 && elapsed < duration_s_) {
    const double second = kSteeringPeriod_s * std::floor(elapsed / kSteeringPeriod_s);
    const Gimbal231 from = gimbalAngles(q_NP, pathAttitude(second));
    const Gimbal231 to = gimbalAngles(q_NP, pathAttitude(second + kSteeringPeriod_s));
    r.gimbal_PD = interpolate(from, to, (elapsed - second) / kSteeringPeriod_s);
  } else {
    r.gimbal_PD = gimbalAngles(q_NP, r.q_ND);
  }
  r.q_ND = q_NP * fromGimbal231(r.gimbal_PD);
}

ReferenceGenerator::Travel ReferenceGenerator::quintic(double elapsed) const {
  const double T = duration_s_;
  const double tau = std::fmax(elapsed, 0.0) / T;
  const double tau2 = tau * tau;
  const double s = tau2 * tau * (10.0 - 15.0 * tau + 6.0 * tau2);
  const double s_dot = 30.0 * tau2 * (1.0 - 2.0 * tau + tau2) / T;
  const double s_ddot = 60.0 * tau * (1.0 - 3.0 * tau + 2.0 * tau2) / (T * T);
  Travel along{};
  along.angle = angle_ * s;
  along.rate = angle_ * s_dot;
  along.accel = angle_ * s_ddot;
  return along;
}

//! θ = ½αt² while accelerating, ½αt_a² + ω_p(t - t_a) while coasting, Θ - ½α(T - t)² while
//! decelerating, with t_a the ramp time and ω_p = α·t_a the peak rate.
ReferenceGenerator::Travel ReferenceGenerator::trapezoid(double elapsed) const {
  const double a = config_.slew_accel_max;
  const double t = std::fmax(elapsed, 0.0);
  const double t_a = ramp_s_;
  const double to_go = duration_s_ - t;
  if (t <= t_a) {
    return Travel{0.5 * a * t * t, a * t, a};
  }
  if (to_go <= t_a) {
    return Travel{angle_ - 0.5 * a * to_go * to_go, a * to_go, -a};
  }
  const double peak = a * t_a;
  return Travel{0.5 * a * t_a * t_a + peak * (t - t_a), peak, 0.0};
}

}  // namespace acs
