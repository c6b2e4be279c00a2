// Body rates without gyros (fsw/README.md, "Rate observer"): a constant-gain observer on SO(3)
// whose state (q̂, ω̂) is propagated over each DAP period with the commanded jets' impulse
// through the design inertia, then corrected by the Log of measured versus predicted attitude.
#pragma once

#include <cstdint>

#include "acs/controller.hpp"
#include "acs/eigen.hpp"
#include "acs/jet_selection.hpp"

namespace acs {

struct RateObserverConfig {
  DesignInertia design_inertia = DesignInertia::Simplified;  //!< J_m of the propagation
  //! [rad/s] natural frequency of the estimation error: the CDU noise on ω̂ grows as
  //! ω_n^1.5, the lag behind unmodelled accelerations falls as 1/ω_n
  double omega_n = 1.0;
  double zeta = 0.8;      //!< damping of the estimation error
  double period_s = 0.1;  //!< [s] the DAP period h
};

//! True when 0 < zeta <= 1, omega_n > 0, period_s > 0 and omega_n·period_s <= 0.5 (all finite).
bool validRateObserverConfig(const RateObserverConfig& config);

//! Correction gains per period: q̂ ← q̂⁻ ⊗ Exp(attitude·δ), ω̂ ← ω̂⁻ + (rate / h)·δ.
struct ObserverGains {
  double attitude;  //!< α = 1 - e^{-2ζω_n h}
  double rate;      //!< β = 1 + e^{-2ζω_n h} - 2 e^{-ζω_n h} cos(ω_n h √(1-ζ²))
};

//! The gains that put both poles of the per-axis error at e^{(-ζ ± j√(1-ζ²)) ω_n h}: the
//! error matrix [[1-α, (1-α)h], [-β/h, 1-β]] has z² - (2-α-β) z + (1-α) for polynomial.
ObserverGains observerGains(double omega_n, double zeta, double period_s);

class RateObserver {
 public:
  //! Takes a configuration that validRateObserverConfig accepted, then resets.
  void configure(const RateObserverConfig& config);

  //! Forgets the estimate: the next measurement initializes it.
  void reset();

  //! Advances the estimate over one period, the jets fired from its start with `jets`
  //! (JetSelection::effect; zero when nothing fired): ω̂⁻ = ω̂ + J_m⁻¹(H - h·g),
  //! q̂⁻ = q̂ ⊗ Exp(h ω̂ + J_m⁻¹(M - h²/2·g)), g = ω̂ × J_m ω̂. No-op before initialization.
  void propagate(const JetImpulse& jets);

  //! Corrects with a measured attitude; the first call after reset sets q̂ = q_meas, ω̂ = 0.
  void correct(const Quat& q_meas_NB);

  bool initialized() const { return initialized_; }
  const Quat& attitude() const { return q_; }             //!< q̂_NB
  const Vec3& rate() const { return omega_; }             //!< [rad/s] ω̂_BN_B
  const Vec3& innovation() const { return innovation_; }  //!< [rad] the last δ
  const ObserverGains& gains() const { return gains_; }
  const Mat3& designInertia() const { return J_m_; }             //!< [kg·m²] J_m
  const Mat3& designInertiaInverse() const { return J_m_inv_; }  //!< [1/(kg·m²)]

 private:
  RateObserverConfig config_{};
  ObserverGains gains_{0.0, 0.0};
  Mat3 J_m_ = Mat3::Identity();      //!< [kg·m²]
  Mat3 J_m_inv_ = Mat3::Identity();  //!< [1/(kg·m²)]
  bool initialized_ = false;
  Quat q_ = Quat::Identity();
  Vec3 omega_ = Vec3::Zero();
  Vec3 innovation_ = Vec3::Zero();
};

}  // namespace acs
