// Plant (sim/README.md, "Plant"): order 4, torque-free conservation, exact principal-axis
// spin, and an independent adaptive truth.
#include <cmath>
#include <cstdio>

#include "acs/sim/plant.hpp"
#include "acs/so3.hpp"
#include "truth.hpp"

#include "support/check.hpp"  // last: it includes CppUTest

using namespace acs;
using acs::sim::RigidBodyPlant;
using acs::sim::RigidBodyState;

namespace {

constexpr double kH = 0.02;   // [s]
constexpr int kSteps = 1000;  // 20 s

RigidBodyState tumble() {
  RigidBodyState s;
  s.omega_BN_B = test::fastTumbleRate();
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
  CHECK_AT_LEAST(ratio, 12.0);
  CHECK_AT_MOST(ratio, 20.0);
}

TEST(Plant, ConservesMomentumAndEnergyTorqueFree) {
  const Mat3 J = inertiaFull();
  RigidBodyPlant plant(J, tumble());
  const auto momentum = [&](const RigidBodyState& s) {
    return test::momentum_N(J, s.q_NB, s.omega_BN_B);  // the vector H in N: attitude too
  };
  const auto energy = [&](const RigidBodyState& s) { return test::kineticEnergy(J, s.omega_BN_B); };
  const Vec3 H0 = momentum(plant.state());
  const double T0 = energy(plant.state());
  double drift_H = 0.0;
  double drift_T = 0.0;
  for (int k = 0; k < kSteps; ++k) {
    plant.advance(Vec3::Zero(), kH);
    drift_H = std::fmax(drift_H, (momentum(plant.state()) - H0).norm() / H0.norm());
    drift_T = std::fmax(drift_T, std::fabs(energy(plant.state()) / T0 - 1.0));
    CHECK_AT_MOST(drift_H, 1e-9);  // the budget
    CHECK_AT_MOST(drift_T, 1e-9);
    DOUBLES_EQUAL(1.0, plant.state().q_NB.norm(), 1e-14);
  }
  // Measured: 2.8e-11 (RK4's attitude truncation at 0.5 rad/s) and 3.6e-13; 10× that.
  CHECK_AT_MOST(drift_H, 3e-10);
  CHECK_AT_MOST(drift_T, 4e-12);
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
      // Measured worst 3.4e-15 rad (rounding: RK4 is exact for a constant rate); 10× that.
      CHECK_AT_MOST(angleBetween(plant.state().q_NB, expected), 3.5e-14);
      CHECK_AT_MOST((plant.state().omega_BN_B - s.omega_BN_B).norm(), 1e-15);
    }
  }
}

TEST(Plant, MatchesAdaptiveTruthUnderConstantTorque) {
  // A forced tumble: compare with Dormand–Prince at 1e-12 every step. The budget is the
  // plant's accuracy requirement; the regression bounds hold what it achieves.
  constexpr double kBudget_rad = 1e-6;
  constexpr double kBudget_rad_s = 1e-8;
  // Measured worst over the 20 s: 6.8e-10 rad, 1.0e-10 rad/s; the bounds are 10× that. A
  // third-order plant (dexp⁻¹ without its Θ × (Θ × ω) / 12 term) is 3.6e-8 rad off.
  constexpr double kRegression_rad = 7e-9;
  constexpr double kRegression_rad_s = 1e-9;
  const Vec3 u(1500.0, -2500.0, 1200.0);  // [N·m]
  RigidBodyPlant plant(inertiaFull(), tumble());
  test::State7 truth = test::toState7(Quat::Identity(), tumble().omega_BN_B);
  test::BudgetedWorst e_q("attitude error [rad] within its budget", kBudget_rad);
  test::BudgetedWorst e_w("rate error [rad/s] within its budget", kBudget_rad_s);
  for (int k = 0; k < kSteps; ++k) {
    plant.advance(u, kH);
    truth = test::integrateDopri(truth, kH, inertiaFull(), u, 1e-12);
    e_q.add(angleBetween(plant.state().q_NB, test::attitudeOf(truth)));
    e_w.add((plant.state().omega_BN_B - test::rateOf(truth)).norm());
  }
  std::printf("\n  plant vs truth, 20 s forced tumble: worst %.2e rad, %.2e rad/s\n", e_q.worst(),
              e_w.worst());
  CHECK_AT_MOST(e_q.worst(), kRegression_rad);
  CHECK_AT_MOST(e_w.worst(), kRegression_rad_s);
}
