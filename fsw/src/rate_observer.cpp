#include "acs/rate_observer.hpp"

#include <cmath>

#include "acs/mass_properties.hpp"
#include "acs/so3.hpp"

namespace acs {

namespace {
constexpr double kMaxOmegaNPeriod = 0.5;  //!< ω_n h: a tenth of the Nyquist rate and below
}  // namespace

bool validRateObserverConfig(const RateObserverConfig& c) {
  const bool inertia =
      c.design_inertia == DesignInertia::Simplified || c.design_inertia == DesignInertia::Full;
  // Written so that NaN fails every comparison.
  return inertia && c.zeta > 0.0 && c.zeta <= 1.0 && c.omega_n > 0.0 && c.period_s > 0.0 &&
         std::isfinite(c.period_s) && c.omega_n * c.period_s <= kMaxOmegaNPeriod;
}

ObserverGains observerGains(double omega_n, double zeta, double h) {
  const double decay = std::exp(-zeta * omega_n * h);              // |z| of both poles
  const double turn = omega_n * h * std::sqrt(1.0 - zeta * zeta);  // arg z
  return ObserverGains{1.0 - decay * decay, 1.0 + decay * decay - 2.0 * decay * std::cos(turn)};
}

void RateObserver::configure(const RateObserverConfig& config) {
  config_ = config;
  gains_ = observerGains(config.omega_n, config.zeta, config.period_s);
  J_m_ = config.design_inertia == DesignInertia::Full ? inertiaFull() : inertiaSimplified();
  J_m_inv_ = J_m_.inverse();
  reset();
}

void RateObserver::reset() {
  initialized_ = false;
  q_ = Quat::Identity();
  omega_ = Vec3::Zero();
  innovation_ = Vec3::Zero();
}

void RateObserver::propagate(const JetImpulse& jets) {
  if (!initialized_) {
    return;
  }
  const double h = config_.period_s;
  const Vec3 g = omega_.cross(J_m_ * omega_);  // gyroscopic torque, held over the period
  const Vec3 turn = h * omega_ + J_m_inv_ * (jets.moment_B - 0.5 * h * h * g);
  omega_ += J_m_inv_ * (jets.impulse_B - h * g);
  q_ = q_ * Exp(turn);
}

void RateObserver::correct(const Quat& q_meas) {
  if (!initialized_) {
    q_ = q_meas;  // reset() left ω̂ = 0 and δ = 0
    initialized_ = true;
    return;
  }
  innovation_ = minus(q_meas, q_);  // Log(q̂⁻⁻¹ ⊗ q_meas), in the predicted body frame
  q_ = (q_ * Exp(gains_.attitude * innovation_)).normalized();
  omega_ += (gains_.rate / config_.period_s) * innovation_;
}

}  // namespace acs
