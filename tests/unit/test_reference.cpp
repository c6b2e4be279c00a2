// References (fsw/README.md, "Reference"): the step, and the rest-to-rest eigenaxis slew
// checked against its own geometry (geodesic, numerical derivatives of the angle) and its
// limits.
#include <cmath>

#include "acs/reference.hpp"
#include "acs/so3.hpp"
#include "support/rotations.hpp"

#include "support/check.hpp"  // last: it includes CppUTest

using acs::Quat;
using acs::Reference;
using acs::ReferenceConfig;
using acs::ReferenceGenerator;
using acs::ReferenceKind;
using acs::Vec3;
using acs::test::axisAngle;
using acs::test::kEps;
using acs::test::kInf;
using acs::test::kNaN;
using acs::test::negated;

namespace {

ReferenceConfig slewConfig(double rate_max, double accel_max) {
  ReferenceConfig c{};
  c.kind = ReferenceKind::Slew;
  c.slew_rate_max = rate_max;
  c.slew_accel_max = accel_max;
  return c;
}

ReferenceConfig defaultSlew() {
  const ReferenceConfig defaults{};
  return slewConfig(defaults.slew_rate_max, defaults.slew_accel_max);
}

//! A slew from q_0 by `angle` about the unit `axis`, commanded at t0_s.
struct SlewCase {
  ReferenceConfig config;
  Quat q_0;
  Vec3 axis;
  double angle;  // [rad]
  double t0_s;
  bool rate_bound;  // which limit sets the duration (worked out by hand below)

  Quat target() const { return q_0 * axisAngle(angle, axis); }
  ReferenceGenerator commanded() const {
    ReferenceGenerator gen;
    gen.configure(config);
    Reference r;
    r.q_ND = target();
    gen.command(r, q_0, t0_s);
    return gen;
  }
  //! T = max(15 θ / (8 ω_max), sqrt((10/√3) θ / α_max)) for the quintic.
  double duration() const {
    return std::fmax(15.0 * angle / (8.0 * config.slew_rate_max),
                     std::sqrt(10.0 / std::sqrt(3.0) * angle / config.slew_accel_max));
  }
};

// Defaults (20°/s, 4°/s²), 1.2 rad: T_rate = 6.4 s < T_accel = 10.0 s.
// 0.05 rad/s, 1 rad/s², 1.2 rad: T_rate = 45 s > T_accel = 2.6 s.
// 1 rad/s, 2 rad/s², 2.5 rad from a non-identity start, late: T_rate = 4.7 s > T_accel = 2.7 s.
const SlewCase kSlews[] = {
    {defaultSlew(), Quat::Identity(), Vec3(1, 2, -0.5).normalized(), 1.2, 0.0, false},
    {slewConfig(0.05, 1.0), axisAngle(0.8, Vec3::UnitY()), Vec3::UnitX(), 1.2, 3.7, true},
    {slewConfig(1.0, 2.0), axisAngle(2.0, Vec3(-0.3, 0.4, 0.87).normalized()),
     Vec3(0.6, -0.64, 0.48).normalized(), 2.5, 123.45, true},
};

//! Angle travelled at t: |q_d(t) ⊖ q_0|, measured from the quaternions.
double travelled(const ReferenceGenerator& gen, const SlewCase& s, double t) {
  return acs::minus(gen.at(t).q_ND, s.q_0).norm();
}

}  // namespace

TEST_GROUP(Reference){};

TEST(Reference, StepReturnsTheTargetAtAllTimes) {
  ReferenceGenerator gen;
  gen.configure(ReferenceConfig{});
  Reference target;
  target.q_ND = axisAngle(2.0, Vec3(0.0, 0.6, 0.8));
  target.omega_DN_D = Vec3(0.01, 0.0, -0.02);
  target.omega_dot_DN_D = Vec3(0.0, 0.003, 0.0);
  gen.command(target, Quat::Identity(), 2.0);
  DOUBLES_EQUAL(0.0, gen.slewDuration(), 0.0);
  for (double t : {0.0, 2.0, 2.02, 1e4}) {
    const Reference r = gen.at(t);
    CHECK(r.q_ND.coeffs() == target.q_ND.coeffs());
    CHECK(r.omega_DN_D == target.omega_DN_D);
    CHECK(r.omega_dot_DN_D == target.omega_dot_DN_D);
  }
}

TEST(Reference, SlewDurationIsTheSlowerOfTheRateAndAccelerationBounds) {
  for (const SlewCase& s : kSlews) {
    const double T_rate = 15.0 * s.angle / (8.0 * s.config.slew_rate_max);
    CHECK(s.rate_bound == (T_rate >= s.duration()));  // the table's comment holds
    DOUBLES_EQUAL(s.duration(), s.commanded().slewDuration(), 4.0 * kEps * s.duration());
    // The target as -q is the same attitude: the same (shortest) slew.
    ReferenceGenerator gen;
    gen.configure(s.config);
    Reference r;
    r.q_ND = negated(s.target());
    gen.command(r, s.q_0, s.t0_s);
    DOUBLES_EQUAL(s.duration(), gen.slewDuration(), 4.0 * kEps * s.duration());
  }
}

TEST(Reference, SlewStartsAtRestAtTheStartAndEndsExactlyAtTheTarget) {
  for (const SlewCase& s : kSlews) {
    const ReferenceGenerator gen = s.commanded();
    const Reference start = gen.at(s.t0_s);
    CHECK_CLOSE(s.q_0.coeffs(), start.q_ND.coeffs(), 2.0 * kEps);
    CHECK(start.omega_DN_D == Vec3::Zero());
    CHECK(start.omega_dot_DN_D == Vec3::Zero());
    const Quat target = s.target();
    for (double after : {1e-9, 100.0}) {
      const Reference end = gen.at(s.t0_s + s.duration() + after);
      CHECK(end.q_ND.coeffs() == target.coeffs());
      CHECK(end.omega_DN_D == Vec3::Zero());
      CHECK(end.omega_dot_DN_D == Vec3::Zero());
    }
    // At t0 + T itself the elapsed time may round just below T, and 1 µs before the end the
    // angle left is ~ θ'''·dt³/6 ≈ 1e-18: the target to rounding either way.
    for (double before : {0.0, 1e-6}) {
      const Reference end = gen.at(s.t0_s + s.duration() - before);
      DOUBLES_EQUAL(0.0, acs::minus(end.q_ND, target).norm(), 1e-14);
    }
  }
}

TEST(Reference, SlewStaysOnTheGeodesicAndMovesForward) {
  constexpr int kSamples = 2000;
  for (const SlewCase& s : kSlews) {
    const ReferenceGenerator gen = s.commanded();
    double previous = 0.0;
    for (int i = 0; i <= kSamples; ++i) {
      const double t = s.t0_s + s.duration() * i / kSamples;
      const Vec3 e = acs::minus(gen.at(t).q_ND, s.q_0);
      // Parallel to the axis to rounding of the products and Log (angles <= pi).
      DOUBLES_EQUAL(0.0, e.cross(s.axis).norm(), 1e-14);
      CHECK(e.dot(s.axis) >= previous - 1e-14);
      CHECK(e.dot(s.axis) <= s.angle + 1e-14);
      previous = e.dot(s.axis);
    }
  }
}

TEST(Reference, SlewRatesAreTheDerivativesOfTheAngleInD) {
  // Central differences of the measured angle. Tolerances: the truncation bounds of the
  // quintic (|s'''| <= 60/T³, |s''''| <= 360/T⁴) plus the rounding of the angles (a few
  // 1e-16 rad) divided by 2h and h²/4.
  constexpr double kH1 = 1e-4;  // [s] rate: truncation θ |s'''| h²/6
  constexpr double kH2 = 1e-3;  // [s] acceleration: truncation θ |s''''| h²/12
  constexpr int kSamples = 200;
  for (const SlewCase& s : kSlews) {
    const ReferenceGenerator gen = s.commanded();
    const double T = s.duration();
    const double rate_tol = 10.0 * s.angle / (T * T * T) * kH1 * kH1 + 1e-11;
    const double accel_tol = 30.0 * s.angle / (T * T * T * T) * kH2 * kH2 + 1e-8;
    for (int i = 1; i < kSamples; ++i) {
      const double t = s.t0_s + T * i / kSamples;
      const Reference r = gen.at(t);
      // Rate in D: the body-fixed increment of q_d across t, which is about the fixed axis.
      const Vec3 rate_D = acs::minus(gen.at(t + kH1).q_ND, gen.at(t - kH1).q_ND) / (2.0 * kH1);
      CHECK_CLOSE(rate_D, r.omega_DN_D, rate_tol);
      const double accel =
          (travelled(gen, s, t + kH2) - 2.0 * travelled(gen, s, t) + travelled(gen, s, t - kH2)) /
          (kH2 * kH2);
      CHECK_CLOSE(Vec3(accel * s.axis), r.omega_dot_DN_D, accel_tol);
    }
  }
}

TEST(Reference, SlewRespectsItsRateAndAccelerationLimits) {
  // Peaks of the quintic are at tau = 1/2 (rate) and (3 - √3)/6 (acceleration); 20000 steps
  // put a sample within 2.5e-5 of each, so the binding limit is reached to ~1e-8.
  constexpr int kSamples = 20000;
  for (const SlewCase& s : kSlews) {
    const ReferenceGenerator gen = s.commanded();
    double peak_rate = 0.0;
    double peak_accel = 0.0;
    for (int i = 0; i <= kSamples; ++i) {
      const Reference r = gen.at(s.t0_s + s.duration() * i / kSamples);
      peak_rate = std::fmax(peak_rate, r.omega_DN_D.norm());
      peak_accel = std::fmax(peak_accel, r.omega_dot_DN_D.norm());
    }
    CHECK(peak_rate <= s.config.slew_rate_max * (1.0 + 1e-12));
    CHECK(peak_accel <= s.config.slew_accel_max * (1.0 + 1e-12));
    const double binding =
        s.rate_bound ? peak_rate / s.config.slew_rate_max : peak_accel / s.config.slew_accel_max;
    DOUBLES_EQUAL(1.0, binding, 1e-6);
  }
}

TEST(Reference, ZeroAngleSlewIsAStep) {
  const Quat q_now = axisAngle(0.9, Vec3(0.0, 0.0, 1.0));
  for (const Quat& same : {q_now, negated(q_now)}) {  // -q is the same attitude
    ReferenceGenerator gen;
    gen.configure(defaultSlew());
    Reference target;
    target.q_ND = same;
    gen.command(target, q_now, 5.0);
    DOUBLES_EQUAL(0.0, gen.slewDuration(), 0.0);
    for (double t : {5.0, 5.02, 50.0}) {
      const Reference r = gen.at(t);
      CHECK(r.q_ND.coeffs() == same.coeffs());
      CHECK(r.omega_DN_D == Vec3::Zero() && r.omega_dot_DN_D == Vec3::Zero());
    }
  }
}

TEST_GROUP(ReferenceConfig){};

TEST(ReferenceConfig, AcceptsDefaults) {
  CHECK(acs::validReferenceConfig(ReferenceConfig{}));
  CHECK(acs::validReferenceConfig(defaultSlew()));
}

TEST(ReferenceConfig, RejectsBadSlewLimits) {
  for (double ReferenceConfig::*limit :
       {&ReferenceConfig::slew_rate_max, &ReferenceConfig::slew_accel_max}) {
    for (double value : {0.0, -0.0, -1.0, kNaN, kInf, -kInf}) {
      ReferenceConfig c{ReferenceKind::Slew};
      c.*limit = value;
      CHECK_FALSE(acs::validReferenceConfig(c));
    }
  }
}

TEST(ReferenceConfig, RejectsAnUnknownKind) {
  ReferenceConfig c{};
  c.kind = static_cast<ReferenceKind>(2);
  CHECK_FALSE(acs::validReferenceConfig(c));
}
