// Metrics (sim/README.md, "Metrics") on synthetic trajectories whose values are known in
// closed form.
#include <cmath>
#include <cstdio>

#include "acs/sim/metrics.hpp"
#include "acs/so3.hpp"
#include "support/rotations.hpp"

#include "support/check.hpp"  // last: it includes CppUTest

using namespace acs;
using acs::sim::deviationFromArc;
using acs::sim::MetricsAccumulator;
using acs::test::axisAngle;  // (angle, axis), by Eigen's AngleAxis: no Exp
using acs::test::negated;

TEST_GROUP(Metrics){};

TEST(Metrics, DeviationIsZeroOnTheArcAndTheOffsetOffIt) {
  const Vec3 z = Vec3::UnitZ();
  const Quat q_d = axisAngle(2.0, z);
  for (double s : {0.0, 0.5, 1.3, 2.0}) {
    DOUBLES_EQUAL(0.0, deviationFromArc(axisAngle(s, z), Quat::Identity(), q_d), 1e-12);
    // Perpendicular offset δ from the point at s: the closest point is the one at s.
    const Quat off = axisAngle(s, z) * axisAngle(0.3, Vec3::UnitX());
    DOUBLES_EQUAL(0.3, deviationFromArc(off, Quat::Identity(), q_d), 1e-12);
  }
  // Beyond the end of the arc the end point is closest.
  DOUBLES_EQUAL(0.4, deviationFromArc(axisAngle(2.4, z), Quat::Identity(), q_d), 1e-12);
  DOUBLES_EQUAL(0.25, deviationFromArc(axisAngle(-0.25, z), Quat::Identity(), q_d), 1e-12);
  // Either sign of either quaternion is the same arc.
  DOUBLES_EQUAL(0.3,
                deviationFromArc(negated(axisAngle(1.0, z) * axisAngle(0.3, Vec3::UnitX())),
                                 Quat::Identity(), negated(q_d)),
                1e-12);
}

TEST(Metrics, EigenaxisRestToRestHasUnitPathRatio) {
  // θ(t) = Θ (1 - cos(π t / T)) / 2 about one axis; rows at h, torque |u| = 2 N·m.
  const double Theta = 1.2;
  const double T = 10.0;
  const double h = 0.01;
  const int N = 1000;
  const Vec3 axis = Vec3(1.0, 2.0, -2.0) / 3.0;
  const Quat q_d = axisAngle(Theta, axis);
  MetricsAccumulator m(Quat::Identity(), q_d, h);
  for (int k = 0; k <= N; ++k) {
    const double t = k * h;
    const double theta = 0.5 * Theta * (1.0 - std::cos(kPi * t / T));
    const double rate = 0.5 * Theta * kPi / T * std::sin(kPi * t / T);
    m.add(t, axisAngle(theta, axis), rate * axis, Vec3(0.0, 2.0, 0.0), k == N);
  }
  const sim::Metrics r = m.result();
  // Angles in degrees to rounding: 10× the measured 1.4e-14° (initial) and 2.3e-14° (deviation).
  DOUBLES_EQUAL(Theta * kDegPerRad, r.initial_angle_deg, 1.5e-13);
  DOUBLES_EQUAL(0.0, r.final_error_deg, 1e-9);
  CHECK_TRUE(r.path_ratio.has_value());
  // The trapezoid rule on |ω| = f(t) errs by (h²/12)(f'(T) − f'(0)) = −(h²/12) Θ (π/T)²
  // (Euler–Maclaurin), so the ratio is 1 − (πh/T)²/12 = 1 − 8.2247e-7; the next term, of
  // h⁴, is 1.4e-13, and the sum's rounding a few 1e-14.
  const double trapezoid = 1.0 - std::pow(kPi * h / T, 2) / 12.0;
  DOUBLES_EQUAL(trapezoid, *r.path_ratio, 1e-12);  // 7× the residual measured, 1.4e-13
  DOUBLES_EQUAL(0.0, r.max_deviation_deg, 2.5e-13);
  DOUBLES_EQUAL(2.0, r.peak_torque_Nm, 1e-15);
  // The last row's torque is not applied; the sum of 1000 terms rounds to 6.8e-13 (10× that).
  DOUBLES_EQUAL(4.0 * N * h, r.effort, 7e-12);
  // Settles when θ > 0.98 Θ: 1 - cos(πt/T) > 1.96 → t > T acos(-0.96) / π.
  CHECK_TRUE(r.settle_s.has_value());
  const double t_settle = T * std::acos(-0.96) / kPi;
  CHECK_TRUE(*r.settle_s >= t_settle && *r.settle_s < t_settle + h);
}

TEST(Metrics, SettleIsTheLastEntryBelowAndEmptyWhenItLeaves) {
  const Quat q_d = axisAngle(1.0, Vec3::UnitY());
  const double errors[] = {1.0, 0.5, 0.01, 0.5, 0.015, 0.001};  // threshold 0.02
  MetricsAccumulator settles(Quat::Identity(), q_d, 1.0);
  MetricsAccumulator leaves(Quat::Identity(), q_d, 1.0);
  for (int k = 0; k < 6; ++k) {
    const Quat q = axisAngle(1.0 - errors[k], Vec3::UnitY());
    settles.add(k, q, Vec3::Zero(), Vec3::Zero(), k == 5);
    leaves.add(k, k == 5 ? Quat::Identity() : q, Vec3::Zero(), Vec3::Zero(), k == 5);
  }
  CHECK_TRUE(settles.result().settle_s.has_value());
  DOUBLES_EQUAL(4.0, *settles.result().settle_s, 0.0);
  CHECK_FALSE(leaves.result().settle_s.has_value());
}

TEST(Metrics, ZeroInitialAngleHasNoPathRatio) {
  MetricsAccumulator m(Quat::Identity(), Quat::Identity(), 0.02);
  m.add(0.0, Quat::Identity(), Vec3::Zero(), Vec3::Zero(), true);
  CHECK_FALSE(m.result().path_ratio.has_value());
}
