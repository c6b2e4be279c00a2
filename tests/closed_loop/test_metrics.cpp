// Metrics (SPEC §6.1) on synthetic trajectories whose values are known in closed form.
#include <cmath>

#include "acs/sim/metrics.hpp"
#include "acs/so3.hpp"

#include <CppUTest/TestHarness.h>

using namespace acs;
using acs::sim::deviationFromArc;
using acs::sim::MetricsAccumulator;

namespace {
// Rotation about a unit axis, written without Exp.
Quat axisAngle(const Vec3& axis, double angle) {
  Quat q(std::cos(0.5 * angle), 0.0, 0.0, 0.0);
  q.vec() = std::sin(0.5 * angle) * axis;
  return q;
}
}  // namespace

TEST_GROUP(Metrics){};

TEST(Metrics, DeviationIsZeroOnTheArcAndTheOffsetOffIt) {
  const Vec3 z = Vec3::UnitZ();
  const Quat q_d = axisAngle(z, 2.0);
  for (double s : {0.0, 0.5, 1.3, 2.0}) {
    DOUBLES_EQUAL(0.0, deviationFromArc(axisAngle(z, s), Quat::Identity(), q_d), 1e-12);
    // Perpendicular offset δ from the point at s: the closest point is the one at s.
    const Quat off = axisAngle(z, s) * axisAngle(Vec3::UnitX(), 0.3);
    DOUBLES_EQUAL(0.3, deviationFromArc(off, Quat::Identity(), q_d), 1e-12);
  }
  // Beyond the end of the arc the end point is closest.
  DOUBLES_EQUAL(0.4, deviationFromArc(axisAngle(z, 2.4), Quat::Identity(), q_d), 1e-12);
  DOUBLES_EQUAL(0.25, deviationFromArc(axisAngle(z, -0.25), Quat::Identity(), q_d), 1e-12);
  // Either sign of either quaternion is the same arc.
  DOUBLES_EQUAL(
      0.3,
      deviationFromArc(Quat(-(axisAngle(z, 1.0) * axisAngle(Vec3::UnitX(), 0.3)).coeffs()),
                       Quat::Identity(), Quat(-q_d.coeffs())),
      1e-12);
}

TEST(Metrics, EigenaxisRestToRestHasUnitPathRatio) {
  // θ(t) = Θ (1 - cos(π t / T)) / 2 about one axis; rows at h, torque |u| = 2 N·m.
  const double Theta = 1.2;
  const double T = 10.0;
  const double h = 0.01;
  const int N = 1000;
  const Vec3 axis = Vec3(1.0, 2.0, -2.0) / 3.0;
  const Quat q_d = axisAngle(axis, Theta);
  MetricsAccumulator m(Quat::Identity(), q_d, h);
  for (int k = 0; k <= N; ++k) {
    const double t = k * h;
    const double theta = 0.5 * Theta * (1.0 - std::cos(kPi * t / T));
    const double rate = 0.5 * Theta * kPi / T * std::sin(kPi * t / T);
    m.add(t, axisAngle(axis, theta), rate * axis, Vec3(0.0, 2.0, 0.0), k == N);
  }
  const sim::Metrics r = m.result();
  DOUBLES_EQUAL(Theta * kDegPerRad, r.initial_angle_deg, 1e-9);
  DOUBLES_EQUAL(0.0, r.final_error_deg, 1e-9);
  CHECK_TRUE(r.path_ratio.has_value());
  DOUBLES_EQUAL(1.0, *r.path_ratio, 1e-4);  // trapezoid error ~ h²
  DOUBLES_EQUAL(0.0, r.max_deviation_deg, 1e-9);
  DOUBLES_EQUAL(2.0, r.peak_torque_Nm, 1e-15);
  DOUBLES_EQUAL(4.0 * N * h, r.effort, 1e-9);  // the last row's torque is not applied
  // Settles when θ > 0.98 Θ: 1 - cos(πt/T) > 1.96 → t > T acos(-0.96) / π.
  CHECK_TRUE(r.settle_s.has_value());
  const double t_settle = T * std::acos(-0.96) / kPi;
  CHECK_TRUE(*r.settle_s >= t_settle && *r.settle_s < t_settle + h);
}

TEST(Metrics, SettleIsTheLastEntryBelowAndEmptyWhenItLeaves) {
  const Quat q_d = axisAngle(Vec3::UnitY(), 1.0);
  const double errors[] = {1.0, 0.5, 0.01, 0.5, 0.015, 0.001};  // threshold 0.02
  MetricsAccumulator settles(Quat::Identity(), q_d, 1.0);
  MetricsAccumulator leaves(Quat::Identity(), q_d, 1.0);
  for (int k = 0; k < 6; ++k) {
    const Quat q = axisAngle(Vec3::UnitY(), 1.0 - errors[k]);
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
