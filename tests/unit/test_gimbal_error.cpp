// The AGC's gimbal-angle error (fsw/README.md, "The gimbal error"): AMGB against the
// gimbal-rate to body-rate Jacobian of R(q_PB) = Ry(IGA) Rz(MGA) Rx(OGA) taken by finite
// differences of the elementary rotation matrices; the error against the Log map, to first
// order and at large errors; KALCMANU's steered reference against the eigenaxis path; the
// component's AMGB refresh and its refusal on the ideal vehicle.
#include <cmath>
#include <cstdint>
#include <random>

#include "acs/component.hpp"
#include "acs/csm_gains.hpp"
#include "acs/csm_vehicle.hpp"
#include "acs/imu_attitude.hpp"
#include "acs/reference.hpp"
#include "acs/so3.hpp"
#include "support/rotations.hpp"

#include "support/check.hpp"  // last: it includes CppUTest

using acs::ComponentConfig;
using acs::ErrorKind;
using acs::Gimbal231;
using acs::kRadPerDeg;
using acs::Mat3;
using acs::Quat;
using acs::Vec3;
using acs::test::rotX;
using acs::test::rotY;
using acs::test::rotZ;

namespace {

constexpr double kCount = 2.0 * acs::kPi / 32768.0;  //!< [rad] one CDU count

//! R(q_PB) from the elementary matrices, the angles in the CDUs' order (outer, inner, middle).
Mat3 gimbalMatrix(const Vec3& cdu) { return rotY(cdu[1]) * rotZ(cdu[2]) * rotX(cdu[0]); }

//! The vector of a skew-symmetric matrix.
Vec3 vee(const Mat3& m) { return Vec3(m(2, 1), m(0, 2), m(1, 0)); }

//! Column j of the body-rate Jacobian: vee(Rᵀ dR/dg_j) by central differences.
Mat3 bodyJacobian(const Vec3& cdu) {
  constexpr double h = 1e-6;
  const Mat3 R = gimbalMatrix(cdu);
  Mat3 J;
  for (int j = 0; j < 3; ++j) {
    const Vec3 step = h * Vec3::Unit(j);
    const Mat3 dR = (gimbalMatrix(cdu + step) - gimbalMatrix(cdu - step)) / (2.0 * h);
    J.col(j) = vee(R.transpose() * dR);
  }
  return J;
}

Gimbal231 anglesOf(const Vec3& cdu) { return Gimbal231{cdu[1], cdu[2], cdu[0]}; }

//! The rotation vector of R (angle below π), from its trace and skew part.
Vec3 rotationVector(const Mat3& R) {
  const double angle = std::acos(std::fmax(-1.0, std::fmin(1.0, 0.5 * (R.trace() - 1.0))));
  const Vec3 v = vee(R - R.transpose()) / 2.0;  // sin(angle) · axis
  return angle < 1e-12 ? v : v * (angle / std::sin(angle));
}

//! Random CDU angles with |MGA| <= 60°, KALCMANU's planning limit.
Vec3 randomAngles(std::mt19937& rng) {
  std::uniform_real_distribution<double> any(-acs::kPi, acs::kPi);
  std::uniform_real_distribution<double> middle(-60.0 * kRadPerDeg, 60.0 * kRadPerDeg);
  return Vec3(any(rng), any(rng), middle(rng));
}

}  // namespace

TEST_GROUP(GimbalError){};

TEST(GimbalError, AmgbIsTheBodyRateJacobianOfTheGimbalAngles) {
  std::mt19937 rng(22);
  for (int i = 0; i < 500; ++i) {
    const Vec3 cdu = i == 0 ? Vec3::Zero() : randomAngles(rng);
    // Central differences at h = 1e-6: truncation ~h² and rounding ~eps/h, both below 1e-9.
    CHECK_CLOSE(bodyJacobian(cdu), acs::amgb(anglesOf(cdu)), 1e-9);
  }
  // Near lock the inner gimbal's column turns into the outer's: sin(MGA) -> 1, cos(MGA) -> 0.
  const Vec3 near_lock(0.3, -1.2, 89.0 * kRadPerDeg);
  CHECK_CLOSE(bodyJacobian(near_lock), acs::amgb(anglesOf(near_lock)), 1e-9);
}

TEST(GimbalError, AgreesWithTheLogMapToFirstOrder) {
  // |e_gimbal - Log(R_d^T R)| <= C·|Δ|² for differences Δ of size s: the bound shrinks as the
  // square, so the ratio to s shrinks with s (first-order agreement).
  std::mt19937 rng(55);
  std::normal_distribution<double> normal;
  for (double size : {0.1, 0.03, 0.01, 1e-3, 1e-4}) {
    double worst = 0.0;
    for (int i = 0; i < 200; ++i) {
      const Vec3 desired = randomAngles(rng);
      const Vec3 direction = Vec3(normal(rng), normal(rng), normal(rng)).normalized();
      const Vec3 measured = desired + size * direction;
      const Vec3 e_gimbal =
          acs::gimbalError(anglesOf(measured), anglesOf(desired), anglesOf(measured));
      const Vec3 e_log = rotationVector(gimbalMatrix(desired).transpose() * gimbalMatrix(measured));
      worst = std::fmax(worst, (e_gimbal - e_log).norm());
    }
    // C = 2 covers the second derivatives of R over |MGA| <= 60° + 0.1 rad (1/cos ≈ 2.3 at most
    // in the Hessian of the chart, halved by the Taylor factor); rounding adds ~1e-15.
    CHECK_AT_MOST(worst, 2.0 * size * size + 1e-14);
  }
}

TEST(GimbalError, DiffersFromTheLogMapAtLargeErrors) {
  // Desired at zero, measured IGA = OGA = 90°: R = Ry(90°) Rx(90°), a 120° rotation
  // (cos(θ/2) = cos²(45°) = 1/2) about (1, 1, -1)/√3; the gimbal error is AMGB·(90°, 90°, 0)
  // = (π/2, 0, -π/2) at OGA = 90°, |e| = π/√2 = 127°.
  const double a = acs::kPi / 2.0;
  const Vec3 measured(a, a, 0.0);
  const Vec3 e_gimbal =
      acs::gimbalError(anglesOf(measured), anglesOf(Vec3::Zero()), anglesOf(measured));
  CHECK_CLOSE(Vec3(a, 0.0, -a), e_gimbal, 1e-15);
  const Vec3 e_log = rotationVector(gimbalMatrix(measured));
  CHECK_CLOSE(Vec3(1.0, 1.0, -1.0).normalized() * (2.0 * acs::kPi / 3.0), e_log, 1e-12);
  // 35° apart in direction, 7° in size (|difference| = 1.31 rad): not the rotation there.
  CHECK_AT_LEAST((e_gimbal - e_log).norm(), 1.3);
}

TEST(GimbalError, WrapsTheDifferencesTheShortWay) {
  // OGA 179° measured against -179° desired: 2° short of it (-2°), not 358° past it.
  const Gimbal231 measured{0.0, 0.0, 179.0 * kRadPerDeg};
  const Gimbal231 desired{0.0, 0.0, -179.0 * kRadPerDeg};
  CHECK_CLOSE(Vec3(-2.0 * kRadPerDeg, 0.0, 0.0), acs::gimbalError(measured, desired, measured),
              1e-14);
}

namespace {

//! A 0.5°/s trapezoid (0.05°/s²) slew of `angle` about `axis` from q_0, commanded at t0_s.
struct Kalcmanu {
  Quat q_0 = acs::test::euler321Deg(20.0, -15.0, 70.0);
  Vec3 axis = Vec3(0.3, -0.8, 0.5).normalized();
  double angle = 60.0 * kRadPerDeg;
  double t0_s = 3.7;
  acs::ReferenceGenerator gen;
  Kalcmanu() {
    gen.configure(acs::csm::referenceConfig());
    acs::Reference target;
    target.q_ND = q_0 * acs::test::axisAngle(angle, axis);
    gen.command(target, q_0, t0_s);
  }
  //! The angle along the path at `elapsed`: ½αt², coast at ω, ½α(T - t)² from the end.
  double travelled(double elapsed) const {
    const double w = 0.5 * kRadPerDeg;
    const double a = 0.05 * kRadPerDeg;
    const double ramp = w / a;                 // 10 s
    const double duration = angle / w + ramp;  // 130 s
    if (elapsed <= ramp) {
      return 0.5 * a * elapsed * elapsed;
    }
    if (elapsed >= duration - ramp) {
      const double left = std::fmax(duration - elapsed, 0.0);
      return angle - 0.5 * a * left * left;
    }
    return 0.5 * a * ramp * ramp + w * (elapsed - ramp);
  }
  Quat onPath(double elapsed) const { return q_0 * acs::test::axisAngle(travelled(elapsed), axis); }
};

Vec3 cduVector(const Gimbal231& g) { return Vec3(g.outer, g.inner, g.middle); }

//! The reference the component flies for the gimbal kind: at(t), steered.
acs::Reference steered(const acs::ReferenceGenerator& gen, double t_s, const Quat& q_NP) {
  acs::Reference r = gen.at(t_s);
  gen.steer(t_s, q_NP, r);
  return r;
}

}  // namespace

TEST(GimbalError, KalcmanuIsOnTheEigenaxisPathAtEachSecond) {
  const Kalcmanu k;
  const Quat q_NP = acs::test::euler321Deg(-40.0, 10.0, 26.0);
  DOUBLES_EQUAL(130.0, k.gen.slewDuration(), 1e-9);
  for (int second = 0; second <= 131; ++second) {
    const acs::Reference r = steered(k.gen, k.t0_s + second, q_NP);
    const Quat expected = k.onPath(second);
    // Within one CDU count (the resolution the DAP compares it with) of the geodesic.
    CHECK_AT_MOST(acs::angleBetween(expected, r.q_ND), kCount);
    // Its gimbal angles are those of its attitude on the platform.
    CHECK_CLOSE(gimbalMatrix(cduVector(r.gimbal_PD)),
                (q_NP.conjugate() * r.q_ND).toRotationMatrix(), 1e-12);
  }
  // Between whole seconds the chords leave the path by at most α·(1 s)²/8 = 0.00625° on the
  // ramps (linear against ½αt²), plus the chart's curvature over 0.5°: below one count.
  double worst = 0.0;
  for (int tenth = 0; tenth <= 1310; ++tenth) {
    const double elapsed = 0.1 * tenth;
    worst = std::fmax(
        worst, acs::angleBetween(k.onPath(elapsed), steered(k.gen, k.t0_s + elapsed, q_NP).q_ND));
  }
  CHECK_AT_MOST(worst, 0.0065 * kRadPerDeg);
  CHECK_AT_LEAST(worst, 0.005 * kRadPerDeg);  // the ramps' chord error is there: it is stepped
}

TEST(GimbalError, KalcmanuInterpolatesLinearlyWithinEachSecond) {
  // Between two whole seconds the desired angles move by equal increments per 0.1 s (the
  // DAP's DELCDU), and between seconds the increment changes: stepped once a second.
  const Kalcmanu k;
  const Quat q_NP = Quat::Identity();
  const auto angles = [&](double elapsed) {
    return cduVector(steered(k.gen, k.t0_s + elapsed, q_NP).gimbal_PD);
  };
  for (int second : {0, 4, 9, 60, 125}) {
    const Vec3 first = angles(second + 0.1) - angles(second);
    for (int tenth = 1; tenth < 10; ++tenth) {
      const double t = second + 0.1 * tenth;
      CHECK_CLOSE(first, angles(t + 0.1) - angles(t), 1e-12);
    }
  }
  // During the ramp the path's angle grows by 2.5α in second 2 and 3.5α in second 3: the
  // increments per 0.1 s differ by α/10 = 0.0005° along the path, at least 0.0002° in the
  // angles (AMGB's largest singular value is below 2.5).
  const Vec3 second2 = angles(2.1) - angles(2.0);
  const Vec3 second3 = angles(3.1) - angles(3.0);
  CHECK_AT_LEAST((second3 - second2).norm(), 0.0002 * kRadPerDeg);
}

namespace {

acs::ImuSample sampleAt(std::uint64_t step, const Vec3& counts) {
  acs::ImuSample s;
  s.run = 1;
  s.step = step;
  s.t_s = static_cast<double>(step) * 0.1;
  s.oga_cnt = static_cast<std::int32_t>(counts[0]);
  s.iga_cnt = static_cast<std::int32_t>(counts[1]);
  s.mga_cnt = static_cast<std::int32_t>(counts[2]);
  s.valid = true;
  return s;
}

//! The attitude error the csm component reports over 26 steps of drifting gimbal angles,
//! holding the first attitude, against the expected one with AMGB evaluated at the angles of
//! step `amgbStep(k)`; returns the worst difference from the other refresh's expectation.
double checkRefresh(acs::AmgbRefresh refresh, int (*amgbStep)(int)) {
  ComponentConfig c;
  c.controller = acs::csm::controllerConfig(ErrorKind::Gimbal);
  c.controller.amgb_refresh = refresh;
  c.reference = acs::csm::referenceConfig();
  c.csm.q_NP = acs::test::euler321Deg(-40.0, 10.0, 26.0);
  acs::CsmDapComponent dap;
  CHECK(dap.configure(c) == acs::Status::Ok);
  const Vec3 start(1200.0, -3000.0, 2500.0);  // counts: OGA, IGA, MGA
  const Vec3 drift(40.0, -25.0, 60.0);        // counts per step
  const auto counts = [&](int k) { return start + k * drift; };
  double other = 0.0;
  for (int k = 0; k <= 25; ++k) {
    const acs::ImuSample s = sampleAt(static_cast<std::uint64_t>(k), counts(k));
    const auto out = dap.step(&s, nullptr);
    const Vec3 difference = (counts(k) - start) * kCount;  // measured minus the hold's angles
    const Vec3 expected = bodyJacobian(counts(amgbStep(k)) * kCount) * difference;
    const Vec3 each_period = bodyJacobian(counts(k) * kCount) * difference;
    CHECK_CLOSE(expected, out.telemetry.attitude_error, 1e-9);
    other = std::fmax(other, (each_period - expected).norm());
  }
  return other;
}

}  // namespace

TEST(GimbalError, TheComponentEvaluatesAmgbOnceASecond) {
  // Steps 0-9 use the angles of step 0, 10-19 those of step 10, 20-25 those of step 20; by
  // step 9 the 1 Hz matrix is 0.1° of MGA and 0.04° of OGA behind, which the law sees.
  const double lag = checkRefresh(acs::AmgbRefresh::OneHz, [](int k) { return 10 * (k / 10); });
  CHECK_AT_LEAST(lag, 1e-6);
}

TEST(GimbalError, TheComponentCanEvaluateAmgbEveryPeriod) {
  DOUBLES_EQUAL(0.0, checkRefresh(acs::AmgbRefresh::Period, [](int k) { return k; }), 0.0);
}

TEST(GimbalError, TheIdealVehicleRefusesTheGimbalKind) {
  ComponentConfig c;
  c.controller.error = ErrorKind::Gimbal;
  acs::AttitudeControlComponent ideal;
  CHECK(ideal.configure(c) == acs::Status::InvalidVehicle);
  c.controller.error = ErrorKind::Manifold;
  CHECK(ideal.configure(c) == acs::Status::Ok);
  // An AMGB refresh the law does not know is refused with the controller.
  c.controller.amgb_refresh = static_cast<acs::AmgbRefresh>(2);
  CHECK(ideal.configure(c) == acs::Status::InvalidController);
}
