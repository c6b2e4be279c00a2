// The rate observer (fsw/README.md, "Rate observer"). The truth is a rigid body with the
// design inertia, integrated here by RK4 one jet tick at a time (the torque is constant
// within a tick), read through the CDU counts as the IMU would; bounds come from the
// observer's own error matrix, computed here from the gain formulas.
#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>

#include "acs/cdu.hpp"
#include "acs/imu_attitude.hpp"
#include "acs/jet_selection.hpp"
#include "acs/mass_properties.hpp"
#include "acs/rate_observer.hpp"
#include "acs/so3.hpp"
#include "acs/units.hpp"

// clang-format off
#include <CppUTest/TestHarness.h>  // last: its operator new macro breaks Eigen
// clang-format on

using acs::JetImpulse;
using acs::kPi;
using acs::kRadPerDeg;
using acs::Mat3;
using acs::ObserverGains;
using acs::OnTicks;
using acs::Quat;
using acs::RateObserver;
using acs::RateObserverConfig;
using acs::Vec3;
namespace rcs = acs::rcs;

namespace {

constexpr double kH = rcs::kPeriod_s;
constexpr double kCount = 2.0 * kPi / 32768.0;  //!< [rad]

//! The platform alignment the CSM study flies with: 3-2-1 (-40°, 10°, 26°).
Quat realigned() {
  return acs::fromEuler321(acs::Euler321{-40.0 * kRadPerDeg, 10.0 * kRadPerDeg, 26.0 * kRadPerDeg});
}

//! A rigid body of inertia J under the jets of a table: (q_NB, ω_BN_B).
class Truth {
 public:
  Truth(const Quat& q, const Vec3& omega) : q_(q), omega_(omega) {}

  //! One DAP period, each jet on from its start for its ticks: RK4 per tick.
  void advance(const OnTicks& ticks, const acs::JetTorques& torques) {
    for (int tick = 0; tick < rcs::kTicksPerPeriod; ++tick) {
      Vec3 torque = Vec3::Zero();
      for (std::size_t j = 0; j < ticks.size(); ++j) {
        torque += tick < ticks[j] ? torques[j] : Vec3::Zero();
      }
      rk4(torque, rcs::kTick_s);
    }
  }
  const Quat& q() const { return q_; }
  const Vec3& omega() const { return omega_; }

 private:
  struct Rate {
    Eigen::Vector4d q_dot;
    Vec3 omega_dot;
  };
  Rate f(const Eigen::Vector4d& q, const Vec3& w, const Vec3& torque) const {
    const Quat qq(q[3], q[0], q[1], q[2]);  // Eigen's coeffs() order is (x, y, z, w)
    const Quat dq = qq * Quat(0.0, w.x(), w.y(), w.z());
    return Rate{0.5 * dq.coeffs(), J_inv_ * (torque - w.cross(J_ * w))};
  }
  void rk4(const Vec3& torque, double dt) {
    const Eigen::Vector4d q0 = q_.coeffs();
    const Rate k1 = f(q0, omega_, torque);
    const Rate k2 = f(q0 + 0.5 * dt * k1.q_dot, omega_ + 0.5 * dt * k1.omega_dot, torque);
    const Rate k3 = f(q0 + 0.5 * dt * k2.q_dot, omega_ + 0.5 * dt * k2.omega_dot, torque);
    const Rate k4 = f(q0 + dt * k3.q_dot, omega_ + dt * k3.omega_dot, torque);
    q_.coeffs() = q0 + dt / 6.0 * (k1.q_dot + 2.0 * k2.q_dot + 2.0 * k3.q_dot + k4.q_dot);
    q_.normalize();
    omega_ += dt / 6.0 * (k1.omega_dot + 2.0 * k2.omega_dot + 2.0 * k3.omega_dot + k4.omega_dot);
  }
  Mat3 J_ = acs::inertiaSimplified();
  Mat3 J_inv_ = acs::inertiaSimplified().inverse();
  Quat q_;
  Vec3 omega_;
};

//! What the IMU reports for a true attitude: q_NP ⊗ q_PB of the rounded gimbal counts.
Quat measured(const Quat& q_NB, const Quat& q_NP) {
  const acs::Gimbal231 g = acs::toGimbal231(q_NP.conjugate() * q_NB);
  acs::ImuSample s;
  s.oga_cnt = acs::cdu::count(g.outer);
  s.iga_cnt = acs::cdu::count(g.inner);
  s.mga_cnt = acs::cdu::count(g.middle);
  s.valid = true;
  Quat q;
  CHECK(acs::imuAttitude(s, q_NP, q) == acs::ImuStatus::Ok);
  return q;
}

//! The per-axis estimation error (attitude, rate) evolves as e⁺ = M e - K n.
struct ErrorModel {
  Eigen::Matrix2d M;
  Eigen::Vector2d K;
  explicit ErrorModel(const ObserverGains& g) {
    M << 1.0 - g.attitude, (1.0 - g.attitude) * kH, -g.rate / kH, 1.0 - g.rate;
    K << g.attitude, g.rate / kH;
  }
  //! Σ_k |rate part of M^k K|: the rate error per unit of bounded measurement noise [1/s].
  double rateNoiseGain() const {
    Eigen::Vector2d x = K;
    double sum = 0.0;
    for (int k = 0; k < 2000; ++k) {  // |z| = 0.92 per period: 0.92^2000 < 1e-72, and no subnormals
      sum += std::fabs(x[1]);
      x = M * x;
    }
    return sum;
  }
  //! Largest |rate part of M^k (1, 0)ᵀ|: rate error per unit of initial attitude error.
  double rateFromInitialAttitude() const {
    Eigen::Vector2d x(1.0, 0.0);
    double peak = 0.0;
    for (int k = 0; k < 2000; ++k) {
      x = M * x;
      peak = std::fmax(peak, std::fabs(x[1]));
    }
    return peak;
  }
  //! RMS rate error per unit RMS of white measurement noise [1/s]: √(Σ_k (M^k K)_rate²).
  double rateWhiteNoiseGain() const {
    Eigen::Vector2d x = K;
    double sum = 0.0;
    for (int k = 0; k < 2000; ++k) {
      sum += x[1] * x[1];
      x = M * x;
    }
    return std::sqrt(sum);
  }
};

RateObserver defaultObserver() {
  RateObserver o;
  o.configure(RateObserverConfig{});
  return o;
}

//! Runs truth and observer together for `periods`, the jets of `ticks(k)` fired at period k;
//! returns the largest |ω̂ - ω| from period `from` on and reports its RMS.
template <typename Ticks>
double rateErrorRun(Truth& truth, RateObserver& o, const Quat& q_NP, int periods, int from,
                    const Ticks& ticks, const char* what) {
  const acs::JetTorques torques = acs::jetTorques(rcs::nominalJets());
  double worst = 0.0;
  double sum2 = 0.0;
  int n = 0;
  for (int k = 0; k < periods; ++k) {
    o.correct(measured(truth.q(), q_NP));
    if (k >= from) {
      const double e = (o.rate() - truth.omega()).norm();
      worst = std::fmax(worst, e);
      sum2 += e * e;
      ++n;
    }
    const OnTicks on = ticks(k);
    truth.advance(on, torques);
    o.propagate(acs::jetImpulse(on, torques));
  }
  std::printf("\n  %s: |w_est - w| max %.3g deg/s, rms %.3g deg/s over %d periods", what,
              worst / kRadPerDeg, std::sqrt(sum2 / n) / kRadPerDeg, n);
  return worst;
}

OnTicks noJets(int) { return OnTicks{}; }

}  // namespace

TEST_GROUP(ObserverGains){};

TEST(ObserverGains, PolesAreWhereTheFormulasPutThem) {
  // Eigenvalues of M, from its trace and determinant, against z = e^{(-ζ ± j√(1-ζ²)) ω_n h}.
  const double cases[][3] = {
      {1.0, 0.8, 0.1}, {0.4, 0.8, 0.1}, {2.0, 0.5, 0.1}, {0.3, 1.0, 0.1}, {4.0, 0.7, 0.05}};
  for (const auto& c : cases) {
    const double omega_n = c[0];
    const double zeta = c[1];
    const double h = c[2];
    const ObserverGains g = acs::observerGains(omega_n, zeta, h);
    const double trace = 2.0 - g.attitude - g.rate;
    const double det = 1.0 - g.attitude;
    const std::complex<double> root = std::sqrt(std::complex<double>(trace * trace - 4.0 * det));
    const std::complex<double> z = 0.5 * (trace + root);
    const std::complex<double> expected = std::exp(
        std::complex<double>(-zeta * omega_n * h, omega_n * h * std::sqrt(1.0 - zeta * zeta)));
    // The square root of a discriminant near 0 (ζ = 1) loses half the digits: 1e-7.
    DOUBLES_EQUAL(0.0, std::abs(z - expected) * (zeta < 1.0 ? 1.0 : 0.0), 1e-12);
    DOUBLES_EQUAL(std::abs(expected), std::abs(z), 1e-7);
    CHECK(std::abs(z) < 1.0);  // stable
    CHECK(std::abs(0.5 * (trace - root)) < 1.0);
  }
}

TEST(ObserverGains, DefaultsAndComanchesReading) {
  // ω_n = 1 rad/s, ζ = 0.8, h = 0.1 s: α = 1 - e^{-0.16}, poles at |z| = e^{-0.08}.
  const RateObserverConfig c{};
  const ObserverGains g = acs::observerGains(c.omega_n, c.zeta, c.period_s);
  DOUBLES_EQUAL(1.0 - std::exp(-0.16), g.attitude, 1e-15);
  DOUBLES_EQUAL(0.1479, g.attitude, 1e-4);
  DOUBLES_EQUAL(0.00923, g.rate, 1e-5);
  CHECK(defaultObserver().gains().attitude == g.attitude);
  // Comanche055's steady gains, 0.064 and 0.0016 a cycle, read as 2ζω_n h and ω_n² h² of
  // ω_n = 0.4 rad/s, ζ = 0.8; the exact pole placement gives 0.062 and 0.00155.
  const ObserverGains comanche = acs::observerGains(0.4, 0.8, 0.1);
  DOUBLES_EQUAL(0.064, comanche.attitude, 0.003);
  DOUBLES_EQUAL(0.0016, comanche.rate, 0.0001);
}

TEST(ObserverGains, TheObserversErrorFollowsTheErrorMatrix) {
  // Exact measurements (no counts), a coast about the principal y axis, the estimate started
  // with a rate error: the per-axis error of the observer is M^k e_0. Nonlinear terms are
  // O(|e|²) ~ 1e-8 of the error at these sizes; the gyroscopic term vanishes about y.
  RateObserver o = defaultObserver();
  const ErrorModel model(o.gains());
  const Vec3 omega(0.0, 0.01, 0.0);
  Truth truth(Quat::Identity(), omega);
  o.correct(truth.q());  // ω̂ = 0: the error is (0, 0.01) on y
  Eigen::Vector2d e(0.0, omega.y());
  for (int k = 0; k < 200; ++k) {
    truth.advance(OnTicks{}, acs::JetTorques{});
    o.propagate(JetImpulse{});
    o.correct(truth.q());
    e = model.M * e;
    DOUBLES_EQUAL(e[1], truth.omega().y() - o.rate().y(), 1e-8 * omega.y());
    DOUBLES_EQUAL(0.0, o.rate().x(), 1e-15);
    DOUBLES_EQUAL(0.0, o.rate().z(), 1e-15);
  }
}

TEST_GROUP(RateObserver){};

TEST(RateObserver, StartsFromTheFirstMeasurementAtRestAndResets) {
  RateObserver o = defaultObserver();
  CHECK_FALSE(o.initialized());
  JetImpulse kick;
  kick.impulse_B = Vec3(100.0, 0.0, 0.0);
  o.propagate(kick);  // nothing to propagate yet
  CHECK(o.rate() == Vec3::Zero());
  const Quat q = acs::Exp(Vec3(0.3, -0.2, 1.0));
  o.correct(q);
  CHECK(o.initialized());
  CHECK(o.attitude().coeffs() == q.coeffs());
  CHECK(o.rate() == Vec3::Zero());
  CHECK(o.innovation() == Vec3::Zero());
  o.propagate(kick);
  CHECK(o.rate().x() > 0.0);
  // The innovation is the rotation from the prediction to the measurement.
  const Quat predicted = o.attitude();
  const Quat q_meas = q * acs::Exp(Vec3(0.0, 1e-3, 0.0));
  o.correct(q_meas);
  DOUBLES_EQUAL(0.0, (acs::minus(q_meas, predicted) - o.innovation()).norm(), 1e-15);
  o.reset();
  CHECK_FALSE(o.initialized());
  CHECK(o.rate() == Vec3::Zero());
}

TEST(RateObserver, AtRestTheRateStaysZero) {
  // The counts never change, so after the first sample the innovation is the rounding of
  // q̂⁻¹ ⊗ q_meas (~1e-16 rad); times β/h over 600 periods: below 1e-13 rad/s.
  RateObserver o = defaultObserver();
  Truth truth(acs::Exp(Vec3(0.4, -1.1, 0.25)), Vec3::Zero());
  const double worst = rateErrorRun(truth, o, realigned(), 600, 0, noJets, "at rest");
  CHECK(worst <= 1e-13);
}

TEST(RateObserver, DuringAHalfDegreePerSecondCoastTheErrorStaysWithinTheNoiseBound) {
  // Each measurement is within 1.5 counts of the truth (geodesic). The error is linear in
  // that noise with the same scalar filter on each axis, so after the start-up transient
  // |ω̂ - ω| <= Σ_k |(M^k K)_rate| · 1.5 counts, plus 10 % for what the linear model leaves
  // out (the gyroscopic term's second order, the products of small errors).
  RateObserver o = defaultObserver();
  const ErrorModel model(o.gains());
  const double bound = 1.1 * model.rateNoiseGain() * 1.5 * kCount;
  // The start-up error (ω̂ = 0 against 0.5°/s) decays as e^{-ζω_n t}: below 1e-9 of itself
  // after 30 s.
  const Vec3 omega = 0.5 * kRadPerDeg * Vec3(0.3, -0.8, 0.52).normalized();
  for (const Quat& q_NP : {Quat::Identity(), realigned()}) {
    RateObserver run = o;
    Truth truth(acs::Exp(Vec3(0.2, 0.1, -0.3)), omega);
    const double worst = rateErrorRun(truth, run, q_NP, 3000, 300, noJets, "0.5 deg/s coast");
    // For comparison: three independent uniform count errors (variance count²/12 each) as
    // white noise would give an RMS of |ω̂ - ω| of the white-noise gain times count/2.
    std::printf("\n  bound %.3g deg/s; white-noise prediction of the rms %.3g deg/s",
                bound / kRadPerDeg, model.rateWhiteNoiseGain() * kCount / 2.0 / kRadPerDeg);
    CHECK(worst <= bound);
    CHECK(worst > 0.0);  // the counts do move
  }
}

TEST(RateObserver, ThroughAPulseTrainTheErrorStaysWithinTheNoiseBound) {
  // From rest (so the start-up rate is exact), 10 s of pitch and yaw pulses accelerating at
  // ~0.05°/s², then a coast: the jets' impulse is fed forward, so the error stays within the
  // noise bound above plus the response to the first sample's attitude error (<= 1.5 counts
  // times the largest rate part of M^k (1, 0)ᵀ).
  RateObserver o = defaultObserver();
  const ErrorModel model(o.gains());
  const double bound =
      1.1 * (model.rateNoiseGain() + model.rateFromInitialAttitude()) * 1.5 * kCount;
  acs::JetSelector selector;
  CHECK(selector.configure(acs::JetSelectionConfig{}, rcs::nominalJets()) ==
        acs::JetSelectionStatus::Ok);
  const Vec3 demand = acs::inertiaSimplified() * (0.05 * kRadPerDeg * Vec3(0.0, 0.6, -0.8));
  const auto ticks = [&](int k) {
    acs::JetSelection out;
    CHECK(selector.select(k < 100 ? demand : Vec3::Zero(), out) == acs::JetSelectionStatus::Ok);
    return out.on_ticks;
  };
  Truth truth(acs::Exp(Vec3(-0.5, 0.2, 0.1)), Vec3::Zero());
  const double worst = rateErrorRun(truth, o, realigned(), 400, 0, ticks, "pulse train");
  CHECK(worst <= bound);
  CHECK(truth.omega().norm() > 0.4 * kRadPerDeg);  // the train did accelerate to ~0.5°/s
}

TEST(RateObserver, ASinglePulseIsSeenWithinOnePeriod) {
  // At rest and converged, one 40-tick pitch couple. The prediction carries J_m⁻¹ H at once;
  // the correction then moves ω̂ by (β/h)·δ, with |δ| <= 3 counts (1.5 in the estimate
  // before the pulse, 1.5 in the new measurement; the prediction itself is exact here but for
  // the gyroscopic torque during the pulse, ~1e-8 rad/s: 1 % of margin).
  RateObserver o = defaultObserver();
  const acs::JetTorques torques = acs::jetTorques(rcs::nominalJets());
  Truth truth(acs::Exp(Vec3(0.1, 0.7, -0.2)), Vec3::Zero());
  for (int k = 0; k < 50; ++k) {
    o.correct(measured(truth.q(), realigned()));
    o.propagate(JetImpulse{});
  }
  o.correct(measured(truth.q(), realigned()));
  OnTicks pulse{};
  pulse[static_cast<std::size_t>(rcs::jetIndex(0, 1))] = 40;  // A1
  pulse[static_cast<std::size_t>(rcs::jetIndex(2, 2))] = 40;  // C2
  truth.advance(pulse, torques);
  o.propagate(acs::jetImpulse(pulse, torques));
  o.correct(measured(truth.q(), realigned()));
  const Vec3 dw = truth.omega();  // 40 ticks · 1796 N·m / 90358 kg·m²: 5.0e-4 rad/s
  const double bound = 1.01 * o.gains().rate / kH * 3.0 * kCount;
  std::printf("\n  one pulse: dw %.3g deg/s, error after one period %.3g deg/s (bound %.3g)",
              dw.norm() / kRadPerDeg, (o.rate() - dw).norm() / kRadPerDeg, bound / kRadPerDeg);
  CHECK((o.rate() - dw).norm() <= bound);
  CHECK(bound < 0.15 * dw.norm());  // so at least 85 % of the pulse is in the estimate
}

TEST(RateObserver, ExactMeasurementsOfAPulseGiveItsRateAtOnce) {
  // Without quantization the prediction is the whole story: one 40-tick pitch couple from
  // rest gives ω̂ = J_m⁻¹ H and q̂ = q ⊗ Exp(J_m⁻¹ M) at the period's end. What the
  // prediction leaves out is the gyroscopic torque during the pulse (ω_y ω_z (J_z - J_y) ~
  // 2e-4 N·m: ~1e-9 rad/s); a moment taken as h·H instead of M would be off by
  // J⁻¹ T τ²/2 = 6e-6 rad and 6e-7 rad/s after the correction.
  RateObserver o = defaultObserver();
  const acs::JetTorques torques = acs::jetTorques(rcs::nominalJets());
  Truth truth(acs::Exp(Vec3(0.3, -0.4, 0.9)), Vec3::Zero());
  o.correct(truth.q());
  OnTicks pulse{};
  pulse[static_cast<std::size_t>(rcs::jetIndex(0, 1))] = 40;  // A1
  pulse[static_cast<std::size_t>(rcs::jetIndex(2, 2))] = 40;  // C2
  truth.advance(pulse, torques);
  o.propagate(acs::jetImpulse(pulse, torques));
  o.correct(truth.q());
  CHECK((o.rate() - truth.omega()).norm() <= 1e-8);
  CHECK(acs::angleBetween(o.attitude(), truth.q()) <= 1e-9);
}

TEST(RateObserver, ExactMeasurementsOfAFastTumbleAreTrackedToTheHeldGyroscopicTerm) {
  // 2°/s (KALCMANU's fastest) about a skew axis, torque-free: ω precesses under
  // g = ω × J_m ω (~35 N·m, 4e-4 rad/s² on y). The observer holds g over each period, which
  // misses (h²/2)|d(J⁻¹g)/dt| ~ 1e-7 rad/s a period, a lag of ~(2ζ/ω_n)·1e-6 rad/s²: about
  // 2e-6 rad/s. Bound 1e-5 rad/s; no gyroscopic term (or its sign flipped) leaves
  // (2ζ/ω_n)·|J⁻¹g| ~ 6e-4 rad/s.
  RateObserver o = defaultObserver();
  Truth truth(acs::Exp(Vec3(-0.2, 0.5, 0.1)),
              2.0 * kRadPerDeg * Vec3(0.6, -0.5, 0.62).normalized());
  double worst = 0.0;
  for (int k = 0; k < 600; ++k) {
    o.correct(truth.q());
    if (k >= 300) {  // the start-up error (ω̂ = 0) is below 1e-10 of itself after 30 s
      worst = std::fmax(worst, (o.rate() - truth.omega()).norm());
    }
    truth.advance(OnTicks{}, acs::JetTorques{});
    o.propagate(JetImpulse{});
  }
  std::printf("\n  2 deg/s tumble, exact measurements: |w_est - w| max %.3g rad/s", worst);
  CHECK(worst <= 1e-5);
}

TEST(RateObserver, ConfigurationsOutsideTheDesignRangeAreRefused) {
  CHECK(acs::validRateObserverConfig(RateObserverConfig{}));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (double zeta : {0.0, -0.5, 1.01, nan}) {
    RateObserverConfig c;
    c.zeta = zeta;
    CHECK_FALSE(acs::validRateObserverConfig(c));
  }
  for (double omega_n : {0.0, -1.0, 5.01, nan, inf}) {
    RateObserverConfig c;
    c.omega_n = omega_n;
    CHECK_FALSE(acs::validRateObserverConfig(c));
  }
  for (double period : {0.0, -0.1, nan, inf}) {
    RateObserverConfig c;
    c.period_s = period;
    CHECK_FALSE(acs::validRateObserverConfig(c));
  }
  RateObserverConfig c;
  c.design_inertia = static_cast<acs::DesignInertia>(2);
  CHECK_FALSE(acs::validRateObserverConfig(c));
  c = RateObserverConfig{};
  c.zeta = 1.0;
  c.omega_n = 5.0;  // ω_n h = 0.5: the edge is in
  CHECK(acs::validRateObserverConfig(c));
}
