// The PD law term by term, against values worked here from its equations (fsw/README.md,
// "Control law") with rotations built by Eigen's AngleAxis and Rodrigues' formula (not by
// acs::so3).
#include <cmath>
#include <limits>
#include <random>

#include "acs/controller.hpp"
#include "acs/mass_properties.hpp"
#include "support/inputs.hpp"
#include "support/rotations.hpp"

#include "support/check.hpp"  // last: it includes CppUTest

using acs::AttitudeController;
using acs::ControllerConfig;
using acs::ControlOutput;
using acs::DesignInertia;
using acs::ErrorKind;
using acs::GainShape;
using acs::kPi;
using acs::Mat3;
using acs::Quat;
using acs::Reference;
using acs::Vec3;
using acs::test::axisAngle;
using acs::test::euler321;
using acs::test::kInf;
using acs::test::kNaN;
using acs::test::negated;
using acs::test::restAt;
using acs::test::rodrigues;

namespace {

// Torques are sums of a few products of gains (<= 1e5) with angles and rates: relative
// rounding of a few 1e-16 per operation; 1e-13 of the magnitude leaves a margin of ~100.
constexpr double kRelTol = 1e-13;

//! The mass properties, typed in from the vehicle's figures (not read from the code).
Mat3 specInertia(DesignInertia which) {
  if (which == DesignInertia::Simplified) {
    return Vec3(40482.07, 90358.43, 98637.07).asDiagonal();
  }
  Mat3 j;
  j << 40823.16, -1537.81, 3179.30, -1537.81, 90593.60, -128.58, 3179.30, -128.58, 98742.98;
  return j;
}

ControllerConfig config(ErrorKind error, bool fl, DesignInertia inertia = DesignInertia::Simplified,
                        GainShape gains = GainShape::Scalar) {
  ControllerConfig c = acs::defaultControllerConfig(gains);
  c.error = error;
  c.feedback_linearization = fl;
  c.design_inertia = inertia;
  return c;
}

ControlOutput update(const ControllerConfig& c, const Quat& q, const Vec3& omega,
                     const Reference& ref) {
  CHECK(acs::validControllerConfig(c));
  return acs::test::lawOutput(c, q, omega, ref);
}

const DesignInertia kInertias[] = {DesignInertia::Simplified, DesignInertia::Full};
const ErrorKind kKinds[] = {ErrorKind::Euler, ErrorKind::Manifold};

}  // namespace

TEST_GROUP(Controller){};

TEST(Controller, MassPropertiesAreTheSpecs) {
  for (DesignInertia which : kInertias) {
    const Mat3 J = which == DesignInertia::Full ? acs::inertiaFull() : acs::inertiaSimplified();
    CHECK(J == specInertia(which));
  }
}

TEST(Controller, DefaultGainsAreTheStudys) {
  const ControllerConfig scalar = acs::defaultControllerConfig(GainShape::Scalar);
  DOUBLES_EQUAL(50000.0, scalar.k_q, 0.0);
  DOUBLES_EQUAL(100000.0, scalar.k_w, 0.0);
  const double omega_n = 0.5;  // [rad/s]
  const double zeta = 0.9;
  const ControllerConfig inertia = acs::defaultControllerConfig(GainShape::Inertia);
  DOUBLES_EQUAL(omega_n * omega_n, inertia.k_q, 1e-16);     // 0.25
  DOUBLES_EQUAL(2.0 * zeta * omega_n, inertia.k_w, 1e-16);  // 0.9
  // The study's default configuration: manifold, FL on, simplified inertia, no limit.
  const ControllerConfig c{};
  CHECK(c.error == ErrorKind::Manifold && c.feedback_linearization && !c.torque_limited);
  CHECK(c.design_inertia == DesignInertia::Simplified && c.gains == GainShape::Scalar);
}

TEST(Controller, FeedbackTermWithScalarGains) {
  const Vec3 phi(0.1, -0.2, 0.05);  // [rad] attitude of B relative to D = N
  const Vec3 omega(0.01, -0.02, 0.03);
  for (DesignInertia inertia : kInertias) {  // the design inertia does not enter u_fb
    const ControlOutput out = update(config(ErrorKind::Manifold, false, inertia),
                                     axisAngle(phi.norm(), phi), omega, restAt(Quat::Identity()));
    CHECK_CLOSE_REL(phi, out.attitude_error, kRelTol);
    CHECK_CLOSE_REL(omega, out.rate_error, kRelTol);
    DOUBLES_EQUAL(phi.norm(), out.error_angle, kRelTol * phi.norm());
    CHECK_CLOSE_REL(Vec3(-50000.0 * phi - 100000.0 * omega), out.torque_B, kRelTol);
  }
}

TEST(Controller, FeedbackTermWithInertiaGains) {
  const Vec3 phi(-0.3, 0.15, 0.2);
  const Vec3 omega(0.02, 0.01, -0.04);
  for (DesignInertia inertia : kInertias) {
    const ControlOutput out =
        update(config(ErrorKind::Manifold, false, inertia, GainShape::Inertia),
               axisAngle(phi.norm(), phi), omega, restAt(Quat::Identity()));
    const Mat3 J = specInertia(inertia);
    CHECK_CLOSE_REL(Vec3(-0.25 * J * phi - 0.9 * J * omega), out.torque_B, kRelTol);
  }
}

TEST(Controller, FeedbackLinearizationTerm) {
  const Quat q_ND = axisAngle(1.1, Vec3(1.0, -2.0, 0.5));
  const Vec3 delta = 0.4 * Vec3(0.3, 0.9, -0.2).normalized();  // B relative to D
  const Quat q_NB = q_ND * axisAngle(delta.norm(), delta);
  const Mat3 R_DB = rodrigues(delta);
  const Vec3 omega(0.05, -0.03, 0.08);
  Reference ref = restAt(q_ND);
  ref.omega_DN_D = Vec3(0.02, 0.04, -0.01);
  ref.omega_dot_DN_D = Vec3(0.003, -0.002, 0.001);

  // Worked here from the law: omega_r = R^T R_d omega_d = R_DB^T omega_d, alpha_r likewise.
  const Vec3 omega_r = R_DB.transpose() * ref.omega_DN_D;
  const Vec3 alpha_r = R_DB.transpose() * ref.omega_dot_DN_D;
  const Vec3 u_fb = -50000.0 * delta - 100000.0 * (omega - omega_r);
  for (DesignInertia inertia : kInertias) {
    const Mat3 J = specInertia(inertia);
    const Vec3 u_ff = omega.cross(J * omega) - J * (omega.cross(omega_r) - alpha_r);
    const ControlOutput on = update(config(ErrorKind::Manifold, true, inertia), q_NB, omega, ref);
    const ControlOutput off = update(config(ErrorKind::Manifold, false, inertia), q_NB, omega, ref);
    CHECK_CLOSE_REL(delta, on.attitude_error, kRelTol);
    CHECK_CLOSE_REL(Vec3(omega - omega_r), on.rate_error, kRelTol);
    CHECK_CLOSE_REL(u_fb, off.torque_B, kRelTol);
    CHECK_CLOSE_REL(Vec3(u_fb + u_ff), on.torque_B, kRelTol);
    // The feedforward term on its own, so it is not hidden under the larger u_fb.
    CHECK_CLOSE_REL(u_ff, Vec3(on.torque_B - off.torque_B), kRelTol);
  }
}

TEST(Controller, EulerErrorWrapsEachAngleDifferenceOntoItsOwnAxis) {
  // roll and yaw differences cross +-pi; all three differ so a permutation would show.
  const Quat q = euler321(3.0, 0.3, -3.1);
  const Quat q_d = euler321(-3.0, -0.4, 3.1);
  const Vec3 e_expected(6.0 - 2.0 * kPi, 0.7, 2.0 * kPi - 6.2);
  const ControlOutput out = update(config(ErrorKind::Euler, false), q, Vec3::Zero(), restAt(q_d));
  // Angles recovered by atan2/asin of products of the quaternion: a few ulps each.
  CHECK_CLOSE(e_expected, out.attitude_error, 1e-14);
  CHECK_CLOSE(Vec3(-50000.0 * e_expected), out.torque_B, 50000.0 * 1e-14);
  // error_angle stays the geodesic one whatever the error kind: acos((tr R_DB - 1) / 2).
  const Mat3 R_DB = q_d.toRotationMatrix().transpose() * q.toRotationMatrix();
  DOUBLES_EQUAL(std::acos((R_DB.trace() - 1.0) / 2.0), out.error_angle, 1e-12);
}

TEST(Controller, TorqueLimitBoundsEveryAxisAndKeepsDirection) {
  ControllerConfig limited = config(ErrorKind::Manifold, true, DesignInertia::Full);
  limited.torque_limited = true;
  limited.torque_limit_B = Vec3(2000.0, 3000.0, 5000.0);
  const Vec3& L = limited.torque_limit_B;
  ControllerConfig free = limited;
  free.torque_limited = false;

  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  int limited_cases = 0;
  for (int i = 0; i < 200; ++i) {
    // Errors from 0 to ~1 rad and rates to ~0.1 rad/s: torques from 0 to ~1e5 N·m.
    const double scale = i / 200.0;
    const Vec3 phi = scale * Vec3(uniform(rng), uniform(rng), uniform(rng));
    const Vec3 omega = 0.1 * scale * Vec3(uniform(rng), uniform(rng), uniform(rng));
    const Quat q = phi.norm() > 0.0 ? axisAngle(phi.norm(), phi) : Quat::Identity();
    const Vec3 u = update(free, q, omega, restAt(Quat::Identity())).torque_B;
    const Vec3 u_lim = update(limited, q, omega, restAt(Quat::Identity())).torque_B;
    const double ratio = (u.cwiseAbs().array() / L.array()).maxCoeff();
    if (ratio <= 1.0) {
      CHECK(u_lim == u);  // inside the limit: untouched, bit for bit
      continue;
    }
    ++limited_cases;
    CHECK((u_lim.cwiseAbs().array() <= L.array()).all());
    // Scaled by min_i L_i / |u_i| = 1 / ratio: parallel, same sense, binding axis at its limit.
    CHECK_CLOSE_REL(Vec3(u / ratio), u_lim, kRelTol);
    DOUBLES_EQUAL(1.0, (u_lim.cwiseAbs().array() / L.array()).maxCoeff(), 1e-15);
  }
  CHECK(limited_cases > 50);  // the sample really exercised the limit
}

TEST(Controller, RateDampingIsMinusKwOmegaUnderTheLimit) {
  const Vec3 omega(0.2, -0.05, 0.01);
  for (GainShape gains : {GainShape::Scalar, GainShape::Inertia}) {
    ControllerConfig c = config(ErrorKind::Manifold, true, DesignInertia::Full, gains);
    AttitudeController law;
    law.configure(c);
    const Mat3 S = gains == GainShape::Scalar ? Mat3::Identity() : specInertia(DesignInertia::Full);
    const Vec3 u = -c.k_w * S * omega;
    CHECK_CLOSE_REL(u, law.rateDamping(omega), kRelTol);
    c.torque_limited = true;
    c.torque_limit_B = 0.5 * u.cwiseAbs();  // every axis saturated, the x axis binding hardest
    law.configure(c);
    const Vec3 u_lim = law.rateDamping(omega);
    CHECK((u_lim.cwiseAbs().array() <= c.torque_limit_B.array()).all());
    CHECK_CLOSE_REL(Vec3(0.5 * u), u_lim, kRelTol);
  }
}

TEST(Controller, EulerLawIsFiniteExactlyAtGimbalLock) {
  const Vec3 omega(0.1, -0.2, 0.05);
  Reference moving;
  moving.omega_DN_D = Vec3(0.01, 0.02, -0.03);
  moving.omega_dot_DN_D = Vec3(-0.001, 0.002, 0.0);
  for (double pitch : {kPi / 2, -kPi / 2}) {
    for (double roll : {0.0, 0.7, -2.9}) {
      const Quat locked = euler321(roll, pitch, 1.3 - roll);
      const Quat free = euler321(-roll, 0.2, 0.4);
      const Quat pairs[][2] = {{locked, free}, {free, locked}, {locked, locked}};
      for (const auto& pair : pairs) {
        for (DesignInertia inertia : kInertias) {
          moving.q_ND = pair[1];
          const ControlOutput out =
              update(config(ErrorKind::Euler, true, inertia), pair[0], omega, moving);
          CHECK(out.attitude_error.allFinite() && out.torque_B.allFinite());
          CHECK((out.attitude_error.cwiseAbs().array() <= kPi).all());
        }
      }
    }
  }
}

TEST(Controller, TorqueIsInvariantUnderQuaternionSign) {
  // Every formula is even in q and in q_d (rotation matrices, Euler angles) or takes one
  // representative of +-q (Log), so the results are exactly equal.
  std::mt19937 rng(3);
  std::normal_distribution<double> normal;
  const auto randomQuat = [&] {
    return Quat(normal(rng), normal(rng), normal(rng), normal(rng)).normalized();
  };
  for (int i = 0; i < 100; ++i) {
    const Quat q = randomQuat();
    Reference ref = restAt(i % 10 == 0 ? euler321(0.3, kPi / 2, -1.0) : randomQuat());
    ref.omega_DN_D = 0.1 * Vec3(normal(rng), normal(rng), normal(rng));
    ref.omega_dot_DN_D = 0.01 * Vec3(normal(rng), normal(rng), normal(rng));
    const Vec3 omega = 0.1 * Vec3(normal(rng), normal(rng), normal(rng));
    Reference ref_neg = ref;
    ref_neg.q_ND = negated(ref.q_ND);
    for (ErrorKind kind : kKinds) {
      const ControllerConfig c = config(kind, true, DesignInertia::Full);
      const ControlOutput base = update(c, q, omega, ref);
      for (const ControlOutput& flipped :
           {update(c, negated(q), omega, ref), update(c, q, omega, ref_neg),
            update(c, negated(q), omega, ref_neg)}) {
        CHECK(flipped.attitude_error == base.attitude_error);
        CHECK(flipped.torque_B == base.torque_B);
        CHECK(flipped.error_angle == base.error_angle);
      }
    }
  }
}

TEST(Controller, TorqueIsInvariantUnderQuaternionSignAtAHalfTurnError) {
  // q_d^-1 q with w = 0 exactly: the error is a half turn, e.g. a target commanded as the
  // quaternion [0, 1, 0, 0] from the identity. The torque must not depend on the sign.
  const Quat half_turns[] = {Quat(0.0, 1.0, 0.0, 0.0), Quat(0.0, 0.0, 0.6, 0.8)};
  for (const Quat& q_d : half_turns) {
    for (ErrorKind kind : kKinds) {
      const ControllerConfig c = config(kind, true);
      const Vec3 u = update(c, Quat::Identity(), Vec3::Zero(), restAt(q_d)).torque_B;
      const Vec3 u_neg = update(c, Quat::Identity(), Vec3::Zero(), restAt(negated(q_d))).torque_B;
      CHECK(u == u_neg);
    }
  }
}

TEST_GROUP(ControllerConfig){};

TEST(ControllerConfig, DefaultsAndBoundaryGainsAreValid) {
  for (GainShape gains : {GainShape::Scalar, GainShape::Inertia}) {
    ControllerConfig c = acs::defaultControllerConfig(gains);
    CHECK(acs::validControllerConfig(c));  // including torque_limit_B = 0 while unlimited
    c.k_q = acs::kMaxGain;
    c.k_w = std::numeric_limits<double>::denorm_min();
    CHECK(acs::validControllerConfig(c));
  }
}

TEST(ControllerConfig, RejectsBadGains) {
  const double bad[] = {kNaN, 0.0, -0.0, -1.0, -kInf, kInf, std::nextafter(acs::kMaxGain, kInf)};
  for (double ControllerConfig::*gain : {&ControllerConfig::k_q, &ControllerConfig::k_w}) {
    for (double value : bad) {
      ControllerConfig c{};
      c.*gain = value;
      CHECK_FALSE(acs::validControllerConfig(c));
    }
  }
}

TEST(ControllerConfig, RejectsBadTorqueLimits) {
  ControllerConfig c{};
  c.torque_limited = true;
  c.torque_limit_B = Vec3(1.0, 2.0, 3.0);
  CHECK(acs::validControllerConfig(c));
  for (int axis = 0; axis < 3; ++axis) {
    for (double value : {0.0, -0.0, -5.0, kNaN, kInf}) {
      ControllerConfig bad = c;
      bad.torque_limit_B[axis] = value;
      CHECK_FALSE(acs::validControllerConfig(bad));
    }
  }
}

TEST(ControllerConfig, RejectsUnknownEnumerators) {
  ControllerConfig error{};
  error.error = static_cast<ErrorKind>(3);
  ControllerConfig refresh{};
  refresh.amgb_refresh = static_cast<acs::AmgbRefresh>(2);
  ControllerConfig inertia{};
  inertia.design_inertia = static_cast<DesignInertia>(2);
  ControllerConfig gains{};
  gains.gains = static_cast<GainShape>(2);
  for (const ControllerConfig& c : {error, refresh, inertia, gains}) {
    CHECK_FALSE(acs::validControllerConfig(c));
  }
}
