// References (fsw/README.md, "Reference"): the step, and the rest-to-rest eigenaxis slew
// checked against its own geometry (geodesic, numerical derivatives of the angle) and its
// limits; the trapezoidal profile against its closed form.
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

// ---- Trapezoidal rate profile: constant acceleration, coast, constant deceleration ----------
namespace {

using acs::SlewProfile;

//! The closed form of a trapezoid of angle Θ under the limits (w, a).
struct Trapezoid {
  double angle;  // [rad]
  double w;      // [rad/s] rate limit
  double a;      // [rad/s²]
  bool coasts() const { return angle >= w * w / a; }
  double peak() const { return coasts() ? w : std::sqrt(angle * a); }
  double ramp() const { return peak() / a; }
  double duration() const { return coasts() ? angle / w + w / a : 2.0 * ramp(); }
  double travelled(double t) const {
    const double to_go = duration() - t;
    if (t <= ramp()) {
      return 0.5 * a * t * t;
    }
    if (to_go <= ramp()) {
      return angle - 0.5 * a * to_go * to_go;
    }
    return 0.5 * a * ramp() * ramp() + peak() * (t - ramp());
  }
  double rate(double t) const { return std::fmin(peak(), a * std::fmin(t, duration() - t)); }
};

ReferenceConfig trapezoidConfig(double w, double a) {
  ReferenceConfig c = slewConfig(w, a);
  c.profile = SlewProfile::Trapezoid;
  return c;
}

//! A trapezoidal slew by `angle` about `axis` from q_0, commanded at t0_s.
struct TrapezoidCase {
  Trapezoid shape;
  Quat q_0;
  Vec3 axis;
  double t0_s;
  ReferenceGenerator commanded() const {
    ReferenceGenerator gen;
    gen.configure(trapezoidConfig(shape.w, shape.a));
    Reference r;
    r.q_ND = q_0 * axisAngle(shape.angle, axis);
    gen.command(r, q_0, t0_s);
    return gen;
  }
};

constexpr double kDeg = acs::kRadPerDeg;
// The CSM's slew (0.5°/s, 0.05°/s²) over trial 6's 129° (coasts), over 3° (coasts for 0.5 s
// at most: w²/a = 5°, so 3° is a triangle) and one at the study's limits over 150° (coasts:
// w²/a = 100°).
const TrapezoidCase kTrapezoids[] = {
    {{129.0 * kDeg, 0.5 * kDeg, 0.05 * kDeg}, Quat::Identity(), Vec3(1, -2, 0.7).normalized(), 0.0},
    {{3.0 * kDeg, 0.5 * kDeg, 0.05 * kDeg}, axisAngle(0.4, Vec3::UnitZ()), Vec3::UnitY(), 12.3},
    {{150.0 * kDeg, 20.0 * kDeg, 4.0 * kDeg},
     axisAngle(-1.0, Vec3(0, 0.6, 0.8)),
     Vec3::UnitX(),
     7.0},
};

}  // namespace

TEST_GROUP(TrapezoidSlew){};

TEST(TrapezoidSlew, DefaultProfileIsTheQuintic) {
  CHECK(ReferenceConfig{}.profile == SlewProfile::Quintic);
  ReferenceConfig c = defaultSlew();
  c.profile = static_cast<SlewProfile>(2);
  CHECK_FALSE(acs::validReferenceConfig(c));
  CHECK(acs::validReferenceConfig(trapezoidConfig(0.5 * kDeg, 0.05 * kDeg)));
}

TEST(TrapezoidSlew, DurationIsTheClosedForm) {
  // 129° at 0.5°/s and 0.05°/s²: θ/ω + ω/α = 258 + 10 = 268 s.
  DOUBLES_EQUAL(268.0, kTrapezoids[0].commanded().slewDuration(), 1e-12);
  // 3°: a triangle, T = 2 sqrt(θ/α) = 2 sqrt(60) s.
  CHECK_FALSE(kTrapezoids[1].shape.coasts());
  DOUBLES_EQUAL(2.0 * std::sqrt(60.0), kTrapezoids[1].commanded().slewDuration(), 1e-12);
  // 150° at 20°/s and 4°/s²: 7.5 + 5 = 12.5 s.
  DOUBLES_EQUAL(12.5, kTrapezoids[2].commanded().slewDuration(), 1e-13);
}

TEST(TrapezoidSlew, AngleRateAndAccelerationFollowTheClosedForm) {
  constexpr int kSamples = 5000;
  for (const TrapezoidCase& c : kTrapezoids) {
    const ReferenceGenerator gen = c.commanded();
    const Trapezoid& s = c.shape;
    const double T = s.duration();
    for (int i = 0; i <= kSamples; ++i) {
      const double t = T * (i + 0.37) / (kSamples + 1);  // never on a phase boundary
      const Reference r = gen.at(c.t0_s + t);
      // The angle from the quaternions: rounding of Exp, the products and Log (~1e-15 rad);
      // the rates and accelerations are products of a few numbers (a few ulps).
      DOUBLES_EQUAL(s.travelled(t), acs::minus(r.q_ND, c.q_0).dot(c.axis), 1e-14);
      DOUBLES_EQUAL(0.0, acs::minus(r.q_ND, c.q_0).cross(c.axis).norm(), 1e-14);
      CHECK_CLOSE(Vec3(s.rate(t) * c.axis), r.omega_DN_D, 8.0 * kEps * s.peak());
      const double accel = t < s.ramp() ? s.a : (T - t < s.ramp() ? -s.a : 0.0);
      CHECK_CLOSE(Vec3(accel * c.axis), r.omega_dot_DN_D, 4.0 * kEps * s.a);
    }
  }
}

TEST(TrapezoidSlew, PeakRateIsTheLimitOrTheTrianglesApex) {
  constexpr int kSamples = 20000;
  for (const TrapezoidCase& c : kTrapezoids) {
    const ReferenceGenerator gen = c.commanded();
    double peak = 0.0;
    double peak_accel = 0.0;
    for (int i = 0; i <= kSamples; ++i) {
      const Reference r = gen.at(c.t0_s + c.shape.duration() * i / kSamples);
      peak = std::fmax(peak, r.omega_DN_D.norm());
      peak_accel = std::fmax(peak_accel, r.omega_dot_DN_D.norm());
    }
    // Coasting, the limit is held exactly; a triangle peaks at sqrt(θα) < ω at T/2, which
    // the even sample count hits (to the rounding of T/2).
    DOUBLES_EQUAL(c.shape.peak(), peak, 8.0 * kEps * c.shape.peak());
    CHECK(peak <= c.shape.w * (1.0 + 4.0 * kEps));
    DOUBLES_EQUAL(c.shape.a, peak_accel, 4.0 * kEps * c.shape.a);
  }
  CHECK(kTrapezoids[1].shape.peak() < kTrapezoids[1].shape.w);
}

TEST(TrapezoidSlew, RateIsContinuousAcrossEveryPhaseBoundary) {
  // Across an edge the rate changes by at most α·2ε (the acceleration jumps, the rate does
  // not); the angle by at most peak·2ε.
  constexpr double kDt = 1e-7;  // [s]
  for (const TrapezoidCase& c : kTrapezoids) {
    const ReferenceGenerator gen = c.commanded();
    const Trapezoid& s = c.shape;
    for (double edge : {s.ramp(), s.duration() - s.ramp()}) {
      const Reference before = gen.at(c.t0_s + edge - kDt);
      const Reference after = gen.at(c.t0_s + edge + kDt);
      DOUBLES_EQUAL(0.0, (after.omega_DN_D - before.omega_DN_D).norm(),
                    2.0 * kDt * s.a * (1.0 + 1e-6) + 1e-15);
      DOUBLES_EQUAL(0.0, acs::minus(after.q_ND, before.q_ND).norm(),
                    2.0 * kDt * s.peak() * (1.0 + 1e-6) + 1e-14);
    }
  }
}

TEST(TrapezoidSlew, StartsAtRestAndEndsExactlyAtTheTarget) {
  for (const TrapezoidCase& c : kTrapezoids) {
    const ReferenceGenerator gen = c.commanded();
    const Reference start = gen.at(c.t0_s);
    CHECK_CLOSE(c.q_0.coeffs(), start.q_ND.coeffs(), 2.0 * kEps);
    CHECK(start.omega_DN_D == Vec3::Zero());
    const Quat target = c.q_0 * axisAngle(c.shape.angle, c.axis);
    for (double after : {1e-9, 50.0}) {
      const Reference end = gen.at(c.t0_s + c.shape.duration() + after);
      CHECK(end.q_ND.coeffs() == target.coeffs());
      CHECK(end.omega_DN_D == Vec3::Zero() && end.omega_dot_DN_D == Vec3::Zero());
    }
    // dt before the end the angle left is ½α·dt² and the rate left α·dt (dt itself carries
    // the rounding of t0 + T - dt: ~ 1e-7 relative at T ~ 268 s).
    constexpr double kDt = 1e-6;  // [s]
    const Reference last = gen.at(c.t0_s + c.shape.duration() - kDt);
    DOUBLES_EQUAL(0.5 * c.shape.a * kDt * kDt, acs::minus(last.q_ND, target).norm(), 1e-14);
    DOUBLES_EQUAL(c.shape.a * kDt, last.omega_DN_D.norm(), 1e-6 * c.shape.a * kDt);
  }
}
