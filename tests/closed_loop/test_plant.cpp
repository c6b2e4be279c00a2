// Plant (SPEC §4): order 4, torque-free conservation, exact principal-axis spin, and an
// independent adaptive truth.
#include <cmath>

#include "acs/sim/plant.hpp"
#include "acs/so3.hpp"
#include "truth.hpp"

#include <CppUTest/TestHarness.h>

using namespace acs;
using acs::sim::RigidBodyPlant;
using acs::sim::RigidBodyState;

namespace {

constexpr double kH = 0.02;   // [s]
constexpr int kSteps = 1000;  // 20 s

RigidBodyState tumble() {
  RigidBodyState s;
  s.omega_BN_B = Vec3(0.3, -0.25, 0.3).normalized() * 0.5;  // |ω| = 0.5 rad/s, off every axis
  return s;
}

RigidBodyState propagate(RigidBodyState s, double h, int steps, const Mat3& J = inertiaFull()) {
  RigidBodyPlant plant(J, s);
  for (int k = 0; k < steps; ++k) {
    plant.advance(Vec3::Zero(), h);
  }
  return plant.state();
}

// Attitude and rate error against a reference, in one figure [rad and rad/s].
double stateError(const RigidBodyState& a, const RigidBodyState& b) {
  return angleBetween(a.q_NB, b.q_NB) + (a.omega_BN_B - b.omega_BN_B).norm();
}

}  // namespace

TEST_GROUP(Plant){};

TEST(Plant, GlobalOrderIsFour) {
  const RigidBodyState reference = propagate(tumble(), kH / 64.0, kSteps * 64);
  const double e_h = stateError(propagate(tumble(), kH, kSteps), reference);
  const double e_h2 = stateError(propagate(tumble(), kH / 2.0, kSteps * 2), reference);
  const double ratio = e_h / e_h2;
  CHECK_TRUE(e_h > 0.0);
  CHECK_TRUE(ratio >= 12.0 && ratio <= 20.0);
}

TEST(Plant, ConservesMomentumAndEnergyTorqueFree) {
  const Mat3 J = inertiaFull();
  RigidBodyPlant plant(J, tumble());
  const auto momentum = [&](const RigidBodyState& s) {
    return (s.q_NB * (J * s.omega_BN_B)).norm();  // |H| in N
  };
  const auto energy = [&](const RigidBodyState& s) {
    return 0.5 * s.omega_BN_B.dot(J * s.omega_BN_B);
  };
  const double H0 = momentum(plant.state());
  const double T0 = energy(plant.state());
  for (int k = 0; k < kSteps; ++k) {
    plant.advance(Vec3::Zero(), kH);
    CHECK_TRUE(std::fabs(momentum(plant.state()) / H0 - 1.0) <= 1e-9);
    CHECK_TRUE(std::fabs(energy(plant.state()) / T0 - 1.0) <= 1e-9);
    DOUBLES_EQUAL(1.0, plant.state().q_NB.norm(), 1e-14);
  }
}

TEST(Plant, PrincipalAxisSpinMatchesClosedForm) {
  const Mat3 J = Vec3(1200.0, 2500.0, 3100.0).asDiagonal();
  for (int axis = 0; axis < 3; ++axis) {
    RigidBodyState s;
    s.omega_BN_B = 0.5 * Vec3::Unit(axis);
    RigidBodyPlant plant(J, s);
    for (int k = 1; k <= kSteps; ++k) {
      plant.advance(Vec3::Zero(), kH);
      // q(t) = [cos(ωt/2), sin(ωt/2) e], written without Exp.
      const double half = 0.5 * 0.5 * k * kH;
      Quat expected(std::cos(half), 0.0, 0.0, 0.0);
      expected.vec() = std::sin(half) * Vec3::Unit(axis);
      CHECK_TRUE(angleBetween(plant.state().q_NB, expected) <= 1e-12);
      CHECK_TRUE((plant.state().omega_BN_B - s.omega_BN_B).norm() <= 1e-15);
    }
  }
}

TEST(Plant, MatchesAdaptiveTruthUnderConstantTorque) {
  // A forced tumble: compare with Dormand–Prince at 1e-12 every step.
  const Vec3 u(1500.0, -2500.0, 1200.0);  // [N·m]
  RigidBodyPlant plant(inertiaFull(), tumble());
  test::State7 truth;
  truth << 1.0, 0.0, 0.0, 0.0, tumble().omega_BN_B;
  for (int k = 0; k < kSteps; ++k) {
    plant.advance(u, kH);
    truth = test::integrateDopri(truth, kH, inertiaFull(), u, 1e-12);
    const Quat q_truth(truth[0], truth[1], truth[2], truth[3]);
    CHECK_TRUE(angleBetween(plant.state().q_NB, q_truth.normalized()) <= 1e-6);
    CHECK_TRUE((plant.state().omega_BN_B - truth.tail<3>()).norm() <= 1e-8);
  }
}
