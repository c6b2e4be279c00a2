// The CSM's jets on the plant: one pulse against its closed form, the split-at-edges
// integration against an independent adaptive truth (and the averaged torque it replaces),
// coasting, propellant, jet starts, the refusal of a bad command, and the torque the trial CSV
// shows with failed jets.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <initializer_list>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "acs/csm_vehicle.hpp"
#include "acs/sim/csm_plant.hpp"
#include "acs/sim/direct_link.hpp"
#include "acs/sim/rcs_actuator.hpp"
#include "acs/sim/trial.hpp"
#include "acs/so3.hpp"
#include "csm_config.hpp"
#include "truth.hpp"

#include "support/check.hpp"  // last: it includes CppUTest

using namespace acs;
using acs::sim::JetPeriod;
using acs::sim::RcsActuator;
using acs::sim::RigidBodyPlant;
using acs::sim::RigidBodyState;

namespace {

constexpr double kH = 0.1;          // [s] one DAP period
constexpr double kTick = 0.000625;  // [s] the jet timer
constexpr int kA = 0, kB = 1, kC = 2, kD = 3;

using Firing = std::pair<int, std::uint16_t>;  // (jet index, on-time in ticks)

JetCommand command(std::initializer_list<Firing> firings) {
  JetCommand c;
  for (const Firing& f : firings) {
    c.on_ticks[static_cast<std::size_t>(f.first)] = f.second;
  }
  return c;
}

Vec3 jetTorque(int jet) { return rcs::nominalJets()[static_cast<std::size_t>(jet)].torque_B(); }

// A slow tumble off every axis, at the rates a CSM slew reaches (about 1 °/s).
RigidBodyState slowTumble() {
  RigidBodyState s;
  s.q_NB = fromEuler321(Euler321{0.3, -0.2, 0.5});
  s.omega_BN_B = test::slowTumbleRate();
  return s;
}

test::State7 toState7(const RigidBodyState& s) { return test::toState7(s.q_NB, s.omega_BN_B); }

// Dormand–Prince at 1e-12 over pieces of constant torque given by hand: (ticks, torque).
test::State7 truthPeriod(test::State7 x, std::initializer_list<std::pair<int, Vec3>> pieces) {
  for (const auto& p : pieces) {
    x = test::integrateDopri(x, p.first * kTick, inertiaFull(), p.second, 1e-12);
  }
  return x;
}

}  // namespace

TEST_GROUP(RcsActuator){};

TEST(RcsActuator, RollPulseFromRestMatchesClosedForm) {
  // Jet A3 at r = R e_r pushes along cos10° e_t − sin10° e_r: r × F = F R cos10° e_x.
  const double T = 444.8 * 2.05 * std::cos(10.0 * kRadPerDeg);  // [N·m] 898.0
  const Mat3 J = inertiaSimplified();
  const double Jxx = J(0, 0);
  for (const std::uint16_t ticks : {23, 64, 100, 159, 160}) {
    RigidBodyPlant body(J);
    RcsActuator rcs;
    const JetPeriod p = rcs.apply(command({{rcs::jetIndex(kA, 3), ticks}}), body);
    const double tau = ticks * kTick;
    const double omega = T * tau / Jxx;
    const double angle = T * tau * tau / (2.0 * Jxx) + omega * (kH - tau);
    const Vec3 w = body.state().omega_BN_B;
    const Quat& q = body.state().q_NB;
    // Constant torque about a principal axis: ω linear and the angle quadratic in t, which
    // RK4 integrates exactly, so only rounding remains (1e-12 relative, 1e-15 absolute).
    DOUBLES_EQUAL(T * tau, Jxx * w.x(), 1e-12 * T * tau);  // angular impulse [N·m·s]
    CHECK_AT_MOST(w.tail<2>().norm(), 1e-15);
    DOUBLES_EQUAL(angle, 2.0 * std::atan2(q.x(), q.w()), 1e-12 * angle);
    CHECK_AT_MOST(q.vec().tail<2>().norm(), 1e-15);
    DOUBLES_EQUAL(T * tau / kH, p.torque_avg_B.x(), 1e-12 * T);
    CHECK_AT_MOST(p.torque_avg_B.tail<2>().norm(), 1e-9);  // the table's rounding (0 here)
    LONGS_EQUAL(1U << rcs::jetIndex(kA, 3), p.on_mask);
    LONGS_EQUAL(1, p.starts);
    LONGS_EQUAL(sim::kNoBadJet, p.bad_jet);
  }
}

TEST(RcsActuator, SplitAtEdgesBeatsAveragedTorqueOnAPulse) {
  // One minimum pulse (23 ticks) of the pitch couple A1 + C2 on a slow tumble with J_full.
  const std::uint16_t ticks = rcs::kMinOnTicks;
  const Vec3 T = jetTorque(rcs::jetIndex(kA, 1)) + jetTorque(rcs::jetIndex(kC, 2));
  const double tau = ticks * kTick;
  const test::State7 truth =
      truthPeriod(toState7(slowTumble()), {{ticks, T}, {160 - ticks, Vec3::Zero()}});

  RigidBodyPlant split(inertiaFull(), slowTumble());
  RcsActuator rcs;
  const JetPeriod p =
      rcs.apply(command({{rcs::jetIndex(kA, 1), ticks}, {rcs::jetIndex(kC, 2), ticks}}), split);

  RigidBodyPlant averaged(inertiaFull(), slowTumble());
  for (int i = 0; i < 5; ++i) {
    averaged.advance(p.torque_avg_B, 0.02);
  }
  const double e_split = angleBetween(split.state().q_NB, test::attitudeOf(truth));
  const double e_avg = angleBetween(averaged.state().q_NB, test::attitudeOf(truth));
  // Same impulse, but the averaged torque acts later on average: the attitude lags by
  // |J⁻¹ T| τ (h − τ) / 2 (about 1.2e-5 rad here), to the slow tumble's coupling.
  const double e_expected = (inertiaFull().inverse() * T).norm() * tau * (kH - tau) / 2.0;
  DOUBLES_EQUAL(e_expected, e_avg, 4e-4 * e_expected);  // measured 3.3e-5 of it: 10× that
  CHECK_TRUE(e_avg > 5e-6 && e_avg < 2e-5);
  CHECK_AT_MOST(e_split * 100.0, e_avg);
  // What the split achieves: 1.4e-17 rad and 1.7e-18 rad/s, rounding; the bounds allow about
  // ten ulps of the unit quaternion and thirty of the 0.02 rad/s rate.
  CHECK_AT_MOST(e_split, 1e-15);
  const double r_split = (split.state().omega_BN_B - test::rateOf(truth)).norm();
  const double r_avg = (averaged.state().omega_BN_B - test::rateOf(truth)).norm();
  CHECK_AT_MOST(r_split, 1e-16);
  std::printf(
      "\n  23-tick pitch couple vs truth: averaged %.3e rad (closed form %.3e), %.2e rad/s;"
      " split %.2e rad, %.2e rad/s\n",
      e_avg, e_expected, r_avg, e_split, r_split);
}

TEST(RcsActuator, StaggeredEdgesMatchAdaptiveTruthOverManyPeriods) {
  // Four jets going off at four different ticks, listed out of order; the truth's pieces
  // are written by hand: [0,23) all four, [23,61) A1 C3 D4, [61,137) A1 C3, [137,160) C3.
  const int a1 = rcs::jetIndex(kA, 1), b1 = rcs::jetIndex(kB, 1);
  const int c3 = rcs::jetIndex(kC, 3), d4 = rcs::jetIndex(kD, 4);
  const JetCommand c = command({{a1, 137}, {b1, 23}, {c3, 160}, {d4, 61}});
  const Vec3 t3 = jetTorque(c3), t13 = t3 + jetTorque(a1), t134 = t13 + jetTorque(d4);
  const Vec3 t_all = t134 + jetTorque(b1);

  RigidBodyPlant body(inertiaFull(), slowTumble());
  RcsActuator rcs;
  test::State7 truth = toState7(slowTumble());
  double e_q = 0.0, e_w = 0.0;
  for (int k = 0; k < 20; ++k) {
    const JetPeriod p = rcs.apply(c, body);
    truth = truthPeriod(truth, {{23, t_all}, {38, t134}, {76, t13}, {23, t3}});
    // Measured worst 4.5e-15 rad and 4.1e-16 rad/s over the 20 periods; the bounds are 10×
    // that. An edge one tick off is 8.5e-7 rad and 1.4e-5 rad/s off in one period.
    e_q = std::max(e_q, angleBetween(body.state().q_NB, test::attitudeOf(truth)));
    e_w = std::max(e_w, (body.state().omega_BN_B - test::rateOf(truth)).norm());
    CHECK_AT_MOST(e_q, 5e-14);
    CHECK_AT_MOST(e_w, 5e-15);
    const Vec3 expected_avg =
        (137 * jetTorque(a1) + 23 * jetTorque(b1) + 160 * t3 + 61 * jetTorque(d4)) / 160.0;
    CHECK_AT_MOST((p.torque_avg_B - expected_avg).norm(), 1e-12 * expected_avg.norm());
  }
  std::printf("\n  staggered edges, 20 periods vs truth: max %.2e rad, %.2e rad/s\n", e_q, e_w);
}

TEST(RcsActuator, ConservesMomentumAndEnergyWithNoFiring) {
  const Mat3 J = inertiaFull();
  RigidBodyState s;
  s.omega_BN_B = Vec3(0.02, -0.015, 0.025);  // [rad/s] about 2 °/s, off every axis
  RigidBodyPlant body(J, s);
  const auto momentum_N = [&](const RigidBodyState& x) {
    return test::momentum_N(J, x.q_NB, x.omega_BN_B);
  };
  const auto energy = [&](const RigidBodyState& x) { return test::kineticEnergy(J, x.omega_BN_B); };
  const Vec3 H0 = momentum_N(body.state());
  const double E0 = energy(body.state());
  RcsActuator rcs;
  double drift_H = 0.0, drift_E = 0.0;
  for (int k = 0; k < 3000; ++k) {  // 300 s
    const JetPeriod p = rcs.apply(JetCommand{}, body);
    CHECK_TRUE(p.torque_avg_B.isZero(0.0) && p.propellant_kg == 0.0 && p.on_mask == 0);
    // The inertial H vector (attitude and rate together). RK4's own drift at 0.02 s and
    // 2 °/s is below rounding; 15 000 steps of rounding stay far below 1e-12 relative.
    drift_H = std::max(drift_H, (momentum_N(body.state()) - H0).norm() / H0.norm());
    drift_E = std::max(drift_E, std::fabs(energy(body.state()) / E0 - 1.0));
    CHECK_AT_MOST(drift_H, 1e-12);
    CHECK_AT_MOST(drift_E, 1e-13);  // measured 9.8e-15: 10× that
  }
  std::printf("\n  300 s coast: max relative drift of H_N %.2e, of energy %.2e\n", drift_H,
              drift_E);
}

TEST(RcsActuator, NoFiringIsThePlantsOwnCoast) {
  // At the plant's fastest tumble (0.5 rad/s), where one 0.1 s RK4 step is 3e-10 rad off.
  RigidBodyState fast;
  fast.omega_BN_B = test::fastTumbleRate();
  RigidBodyPlant body(inertiaFull(), fast);
  RigidBodyPlant coast(inertiaFull(), fast);
  RcsActuator rcs;
  for (int k = 0; k < 10; ++k) {
    (void)rcs.apply(JetCommand{}, body);
    for (int i = 0; i < 5; ++i) {
      coast.advance(Vec3::Zero(), 0.02);
    }
    // Five sub-steps of 32 ticks: 32 × 0.625 ms is 0.02 s to an ulp.
    CHECK_AT_MOST(angleBetween(body.state().q_NB, coast.state().q_NB), 1e-15);
    CHECK_AT_MOST((body.state().omega_BN_B - coast.state().omega_BN_B).norm(), 1e-17);
  }
}

// A coast takes fewer sub-steps than 0.02 s ones only where each turns the body by so little
// that RK4's error stays below rounding: at every rate up to the plant's fastest, one coasting
// period is as close to the truth as five 0.02 s steps (within four ulps), where one 0.1 s
// step is not (3e-10 rad off at 0.5 rad/s, 4e-15 rad at 0.05 rad/s).
TEST(RcsActuator, ACoastIsAsExactAsFiveStepsAtEveryRate) {
  for (const double rate : {0.0, 0.001, 0.005, 0.01, 0.02, 0.03, 0.05, 0.1, 0.2, 0.5}) {
    RigidBodyState start = slowTumble();
    start.omega_BN_B = rate * test::fastTumbleRate().normalized();
    const test::State7 truth =
        test::integrateDopri(toState7(start), kH, inertiaFull(), Vec3::Zero(), 1e-15);
    RigidBodyPlant coast(inertiaFull(), start);
    (void)RcsActuator().apply(JetCommand{}, coast);
    RigidBodyPlant five(inertiaFull(), start);
    for (int i = 0; i < 5; ++i) {
      five.advance(Vec3::Zero(), 0.02);
    }
    const auto errors = [&truth](const RigidBodyPlant& p) {
      return std::make_pair(angleBetween(p.state().q_NB, test::attitudeOf(truth)),
                            (p.state().omega_BN_B - test::rateOf(truth)).norm());
    };
    const auto [q_coast, w_coast] = errors(coast);
    const auto [q_five, w_five] = errors(five);
    CHECK_AT_MOST(q_coast, 2.0 * q_five + 4.0 * 1.1e-16);
    CHECK_AT_MOST(w_coast, 2.0 * w_five + 4.0 * 1.1e-16 * rate);
  }
}

TEST(RcsActuator, PropellantOfAKnownFiring) {
  RigidBodyPlant body;
  RcsActuator rcs;
  const JetPeriod p = rcs.apply(command({{rcs::jetIndex(kA, 1), 23},
                                         {rcs::jetIndex(kB, 2), 80},
                                         {rcs::jetIndex(kC, 3), 160},
                                         {rcs::jetIndex(kD, 4), 101}}),
                                body);
  // 364 ticks = 0.2275 s of one jet at F / (Isp g0) = 444.8 / (290 × 9.80665) kg/s.
  const double expected_kg = 0.2275 * 444.8 / (290.0 * 9.80665);  // 0.035582 kg
  DOUBLES_EQUAL(expected_kg, p.propellant_kg, 1e-15);
  LONGS_EQUAL(4, p.starts);
}

TEST(RcsActuator, JetStartsCountOnlyJetsThatWereOff) {
  const int a1 = rcs::jetIndex(kA, 1), b1 = rcs::jetIndex(kB, 1), c2 = rcs::jetIndex(kC, 2);
  RigidBodyPlant body;
  RcsActuator rcs;
  // Period 1: A1 and B1 start; A1 is still on at the end, B1 is not.
  LONGS_EQUAL(2, rcs.apply(command({{a1, 160}, {b1, 50}}), body).starts);
  // Period 2: A1 carries on (not a start), B1 starts again, C2 starts.
  const JetPeriod p2 = rcs.apply(command({{a1, 30}, {b1, 50}, {c2, 160}}), body);
  LONGS_EQUAL(2, p2.starts);
  LONGS_EQUAL((1U << a1) | (1U << b1) | (1U << c2), p2.on_mask);
  // Period 3: A1 went off at tick 30, so it starts; C2 carries on.
  LONGS_EQUAL(1, rcs.apply(command({{a1, 23}, {c2, 40}}), body).starts);
  // Period 4: nothing fires; period 5: C2 went off in period 3, so it starts.
  LONGS_EQUAL(0, rcs.apply(JetCommand{}, body).starts);
  LONGS_EQUAL(1, rcs.apply(command({{c2, 160}}), body).starts);
  // A new run: no jet is firing, so C2 starts again.
  rcs.reset();
  LONGS_EQUAL(1, rcs.apply(command({{c2, 160}}), body).starts);
}

TEST(RcsActuator, OnTimesOtherThanZeroOr23To160TicksAreRefused) {
  for (const std::uint16_t good : {0, 23, 100, 160}) {
    LONGS_EQUAL(sim::kNoBadJet, sim::firstBadJet(command({{7, good}, {15, 23}})));
  }
  for (int jet = 0; jet < rcs::kJets; ++jet) {
    for (const std::uint16_t bad : {1, 22, 161, 65535}) {
      LONGS_EQUAL(jet, sim::firstBadJet(command({{jet, bad}})));
    }
  }
  LONGS_EQUAL(3, sim::firstBadJet(command({{2, 160}, {3, 5}, {9, 200}})));  // the first
}

TEST(RcsActuator, ABadCommandFiresNothingAndTheBodyCoasts) {
  const int a1 = rcs::jetIndex(kA, 1);
  RigidBodyPlant body(inertiaFull(), slowTumble());
  RigidBodyPlant coast(inertiaFull(), slowTumble());
  RcsActuator rcs;
  (void)rcs.apply(command({{a1, 160}}), body);
  coast.setState(body.state());
  const JetPeriod p = rcs.apply(command({{a1, 160}, {rcs::jetIndex(kD, 3), 22}}), body);
  for (int i = 0; i < 5; ++i) {
    coast.advance(Vec3::Zero(), 0.02);
  }
  LONGS_EQUAL(rcs::jetIndex(kD, 3), p.bad_jet);
  CHECK_TRUE(p.torque_avg_B.isZero(0.0) && p.propellant_kg == 0.0);
  LONGS_EQUAL(0, p.on_mask);
  LONGS_EQUAL(0, p.starts);
  CHECK_AT_MOST(angleBetween(body.state().q_NB, coast.state().q_NB), 1e-15);
  CHECK_AT_MOST((body.state().omega_BN_B - coast.state().omega_BN_B).norm(), 1e-17);
  // A1 was cut by the refusal: firing it again is a start.
  LONGS_EQUAL(1, rcs.apply(command({{a1, 160}}), body).starts);
}

TEST(RcsActuator, UsesTheJetTableItIsGiven) {
  // A dispersed table: A3 moved to twice the radius doubles its torque.
  rcs::JetTable jets = rcs::nominalJets();
  const int a3 = rcs::jetIndex(kA, 3);
  jets[static_cast<std::size_t>(a3)].r_B *= 2.0;
  RigidBodyPlant body;
  RcsActuator rcs(jets);
  const JetPeriod p = rcs.apply(command({{a3, 160}}), body);
  CHECK_AT_MOST((p.torque_avg_B - 2.0 * jetTorque(a3)).norm(), 1e-12 * jetTorque(a3).norm());
  RigidBodyPlant reference;
  for (int i = 0; i < 5; ++i) {
    reference.advance(2.0 * jetTorque(a3), 0.02);
  }
  CHECK_AT_MOST((body.state().omega_BN_B - reference.state().omega_BN_B).norm(), 1e-17);
}

// The plant's 16 jets against fsw/README.md's geometry, written out here from its numbers
// alone: quads A 97.25°, B 7.25°, C 277.25°, D 187.25° about +x from +y, radius 2.05 m, jet 1
// +x, 2 −x, 3 +e_t, 4 −e_t, each tilted 10° toward −e_r. A jet moved, flipped or mirrored in
// the plant fails here, not only through its closed-loop effects.
TEST(RcsActuator, PlantJetsAreTheDocumentedGeometry) {
  const double quad_deg[4] = {97.25, 7.25, 277.25, 187.25};
  const double radius_m = 2.05;
  const double tilt = 10.0 * kPi / 180.0;
  const sim::CsmPlant plant = sim::trialPlant<sim::CsmPlant>(Euler321{0.0, 0.0, 0.0});
  const RcsActuator actuator;
  for (int q = 0; q < 4; ++q) {
    const double phi = quad_deg[q] * kPi / 180.0;
    const Vec3 e_r(0.0, std::cos(phi), std::sin(phi));
    const Vec3 e_t(0.0, -std::sin(phi), std::cos(phi));
    const Vec3 along[4] = {Vec3::UnitX(), -Vec3::UnitX(), e_t, -e_t};
    for (int n = 0; n < 4; ++n) {
      const int j = 4 * q + n;
      const Vec3 r_B = radius_m * e_r;
      const Vec3 d_B = std::cos(tilt) * along[n] - std::sin(tilt) * e_r;
      const rcs::Jet& jet = actuator.jets()[static_cast<std::size_t>(j)];
      CHECK_CLOSE(r_B, jet.r_B, 1e-12);
      CHECK_CLOSE(d_B, jet.d_B, 1e-12);
      // The plant's torque of the jet on for a whole period is r × F, F = 444.8 N along d.
      const Vec3 torque_B = r_B.cross(444.8 * d_B);
      CHECK_CLOSE(torque_B, plant.torqueOf(command({{j, 160}})), 1e-9);
    }
  }
  // The README's figures: a roll jet 898.0 N·m about ±x; an axial jet of A 890.8 N·m about y
  // with 113.3 N·m about z.
  CHECK_CLOSE(Vec3(898.0, 0.0, 0.0), plant.torqueOf(command({{rcs::jetIndex(kA, 3), 160}})), 0.05);
  CHECK_CLOSE(Vec3(-898.0, 0.0, 0.0), plant.torqueOf(command({{rcs::jetIndex(kC, 4), 160}})), 0.05);
  CHECK_CLOSE(Vec3(0.0, 890.8, 113.3), plant.torqueOf(command({{rcs::jetIndex(kA, 1), 160}})),
              0.05);
}

// A refused command stops the run with its own cause (the jet and its on-time), not as a
// runaway state; a runaway is told as such.
TEST(RcsActuator, ThePlantNamesARefusedCommand) {
  sim::CsmPlant plant = sim::trialPlant<sim::CsmPlant>(Euler321{0.0, 0.0, 0.0});
  CHECK_FALSE(plant.diverged());
  plant.actuate(command({{rcs::jetIndex(kB, 2), 5}}), kH);
  CHECK(plant.diverged());
  STRCMP_EQUAL(
      "the plant refused the FSW's jet command: jet B2 on for 5 ticks, not 0 or 23 to 160 (a "
      "flight-software defect)",
      plant.divergence().c_str());
  RigidBodyState spinning;
  spinning.omega_BN_B = Vec3(11.0, 0.0, 0.0);  // beyond the 10 rad/s the FSW accepts
  const sim::CsmPlant runaway(inertiaFull(), spinning, Euler321{0.0, 0.0, 0.0});
  CHECK(runaway.diverged());
  STRCMP_CONTAINS("the plant diverged", runaway.divergence().c_str());
}

// A failure takes effect from the first period starting at or after its time, and lasts.
TEST(RcsActuator, AFailureActsFromThePeriodThatStartsAtItsTime) {
  sim::JetFailures f;
  f.off = sim::JetFailure{rcs::jetIndex(kA, 1), 30.0};
  f.on = sim::JetFailure{rcs::jetIndex(kB, 3), 0.2};
  UNSIGNED_LONGS_EQUAL(0, sim::forcedAt(f, 29.9).off);
  UNSIGNED_LONGS_EQUAL(1U << 0, sim::forcedAt(f, 300 * kH).off);  // 30.000000000000004
  UNSIGNED_LONGS_EQUAL(1U << 0, sim::forcedAt(f, 299.99999999999 * kH).off);
  UNSIGNED_LONGS_EQUAL(0, sim::forcedAt(f, 0.1).on);
  UNSIGNED_LONGS_EQUAL(1U << rcs::jetIndex(kB, 3), sim::forcedAt(f, 2 * kH).on);
  UNSIGNED_LONGS_EQUAL(1U << rcs::jetIndex(kB, 3), sim::forcedAt(f, 1000.0).on);
  UNSIGNED_LONGS_EQUAL(0, sim::forcedAt(sim::JetFailures{}, 1000.0).on);
}

// Forced jets override the command: a failed-off jet of a couple leaves its partner's torque,
// a failed-on jet fires the whole period: the body follows the adaptive truth of those two
// jets' torque, and the propellant and starts are those of the jets that fired.
TEST(RcsActuator, ForcedJetsOverrideTheCommand) {
  const Mat3 J = inertiaFull();
  const int a1 = rcs::jetIndex(kA, 1);
  const int c2 = rcs::jetIndex(kC, 2);
  const int b3 = rcs::jetIndex(kB, 3);
  RigidBodyPlant body(J);
  RcsActuator rcs;
  sim::ForcedJets forced;
  forced.off = static_cast<std::uint16_t>(1U << a1);
  forced.on = static_cast<std::uint16_t>(1U << b3);
  const JetPeriod p = rcs.apply(command({{a1, 160}, {c2, 160}}), body, forced);
  const Vec3 torque = jetTorque(c2) + jetTorque(b3);
  const test::State7 truth = truthPeriod(toState7(RigidBodyState{}), {{160, torque}});
  CHECK_AT_MOST((body.state().omega_BN_B - test::rateOf(truth)).norm(), 1e-15);
  CHECK_AT_MOST(angleBetween(body.state().q_NB, test::attitudeOf(truth)), 1e-14);
  CHECK_CLOSE(torque, p.torque_avg_B, 1e-9);
  DOUBLES_EQUAL(2 * kH * 444.8 / (290.0 * 9.80665), p.propellant_kg, 1e-15);
  LONGS_EQUAL(2, p.starts);
  UNSIGNED_LONGS_EQUAL((1U << c2) | (1U << b3), p.on_mask);
  // A bad command is still refused whole, failed-on jet included: nothing fires.
  RigidBodyPlant coasting(J);
  const JetPeriod refused = rcs.apply(command({{a1, 5}}), coasting, forced);
  LONGS_EQUAL(a1, refused.bad_jet);
  CHECK(coasting.state().omega_BN_B == Vec3::Zero());
}

// The plant with a failed-on jet from 0.5 s: its propellant is the jet's flow from then on,
// with no command at all, and its torque turns the body.
TEST(RcsActuator, ThePlantFiresAFailedOnJetFromItsTime) {
  sim::JetFailures f;
  f.on = sim::JetFailure{rcs::jetIndex(kD, 4), 0.5};
  sim::CsmPlant plant = sim::trialPlant<sim::CsmPlant>(Euler321{0.0, 0.0, 0.0}, f);
  for (std::uint64_t k = 0; k < 10; ++k) {
    plant.sense(1, k, static_cast<double>(k) * kH);
    plant.actuate(JetCommand{}, kH);
  }
  DOUBLES_EQUAL(5 * kH * 444.8 / (290.0 * 9.80665), plant.metrics().propellant_kg, 1e-14);
  UNSIGNED_LONGS_EQUAL(1, plant.metrics().firings);
  const Vec3 torque = jetTorque(rcs::jetIndex(kD, 4));
  const test::State7 truth =
      truthPeriod(toState7(RigidBodyState{}),
                  {{160, torque}, {160, torque}, {160, torque}, {160, torque}, {160, torque}});
  CHECK_AT_MOST((plant.body().state().omega_BN_B - test::rateOf(truth)).norm(), 1e-14);
}

// The trial CSV's ux,uy,uz are the torque the jets gave, not the one commanded: over study
// trial 6 with B3 failed on from 40 s, each row's torque is Σ on-time / h · r_j × F_j of its
// commanded on-times (the CSV's on_A1 … on_D4) with B3 on the whole period from 40 s, so a row
// with no jet commanded shows B3's torque; the peak torque counts it too.
TEST(RcsActuator, TheTrialCsvShowsTheTorqueTheFailedJetsGave) {
  const int b3 = rcs::jetIndex(kB, 3);
  constexpr double kFailS = 40.0;
  constexpr std::size_t kUx = 9, kOnA1 = 27;  // columns of ux and on_A1
  sim::JetFailures f;
  f.on = sim::JetFailure{b3, kFailS};
  for (ErrorKind kind : {ErrorKind::Euler, ErrorKind::Manifold}) {
    CsmDapComponent dap;
    CHECK_TRUE(dap.configure(test::csmConfig(kind, Euler321{0.0, 0.0, 0.0})) == Status::Ok);
    sim::DirectLink link(dap);
    sim::CsmPlant plant = sim::trialPlant<sim::CsmPlant>(Euler321{0.0, 0.0, 0.0}, f);
    std::ostringstream csv;
    const sim::TrialResult result =
        sim::runTrial(link, plant, 1, sim::studyTrials()[5], sim::Timing{10.0, 300.0}, &csv);
    CHECK_TRUE(result.outcome.completed);
    std::istringstream in(csv.str());
    std::string line;
    std::getline(in, line);  // the header
    int idle_failed_rows = 0;
    double peak = 0.0;
    while (std::getline(in, line)) {
      std::vector<double> row;
      std::istringstream cells(line);
      for (std::string cell; std::getline(cells, cell, ',');) {
        row.push_back(cell.empty() ? 0.0 : std::stod(cell));
      }
      const bool failed = row[0] >= kFailS - 1e-9;
      Vec3 given = Vec3::Zero();
      bool commanded = false;
      for (int j = 0; j < rcs::kJets; ++j) {
        const double on_s = row[kOnA1 + static_cast<std::size_t>(j)];
        commanded = commanded || on_s > 0.0;
        given += (failed && j == b3 ? 1.0 : on_s / kH) * jetTorque(j);
      }
      CHECK_CLOSE(given, Vec3(row[kUx], row[kUx + 1], row[kUx + 2]), 1e-9);
      idle_failed_rows += failed && !commanded ? 1 : 0;
      peak = std::max(peak, given.norm());
    }
    CHECK_TRUE(idle_failed_rows > 0);
    DOUBLES_EQUAL(peak, result.metrics.peak_torque_Nm, 1e-9);
  }
}

// The plant's torque of a command is what its next period fires: a failed-off jet gives
// nothing, a failed-on one all of its torque, a refused command nothing at all.
TEST(RcsActuator, ThePlantsTorqueIsWhatTheJetsFire) {
  const int a1 = rcs::jetIndex(kA, 1);
  const int b3 = rcs::jetIndex(kB, 3);
  const int c2 = rcs::jetIndex(kC, 2);
  sim::JetFailures f;
  f.off = sim::JetFailure{a1, 0.5};
  f.on = sim::JetFailure{b3, 0.5};
  sim::CsmPlant plant = sim::trialPlant<sim::CsmPlant>(Euler321{0.0, 0.0, 0.0}, f);
  const JetCommand couple = command({{a1, 80}, {c2, 80}});
  plant.sense(1, 4, 4 * kH);
  CHECK_CLOSE(0.5 * (jetTorque(a1) + jetTorque(c2)), plant.torqueOf(couple), 1e-12);
  plant.sense(1, 5, 5 * kH);
  CHECK_CLOSE(0.5 * jetTorque(c2) + jetTorque(b3), plant.torqueOf(couple), 1e-12);
  CHECK_CLOSE(jetTorque(b3), plant.torqueOf(JetCommand{}), 1e-12);
  CHECK(plant.torqueOf(command({{c2, 5}})) == Vec3::Zero());
}

// A study trial to fly on the plant and replay on the truth, and its bounds.
struct TruthCase {
  ErrorKind kind;
  int trial;       // index into studyTrials()
  double bound_q;  // [rad] 10× the measured worst
  double bound_w;  // [rad/s] likewise
};

// The plant along a whole trial of the CSM study against the truth: every period's jets
// replayed on Dormand–Prince at 1e-14 (1e-13 and 1e-15 give the same figures), the pieces
// between off edges found here from the on-times, the truth never reset from the plant. Trial
// 6 on the manifold law slews at 0.5 °/s; trial 3 on the Euler law fires the most and spins up
// to 0.29 rad/s. Measured 4.7e-14 rad, 2.0e-16 rad/s and 1.4e-12 rad, 2.0e-14 rad/s, as with
// 0.02 s coasting steps (6.1e-14 and 1.4e-12 rad).
TEST(RcsActuator, ThePlantFollowsTheTruthOverAStudyTrial) {
  for (const TruthCase& t : {TruthCase{ErrorKind::Manifold, 5, 5e-13, 2e-15},
                             TruthCase{ErrorKind::Euler, 2, 1.4e-11, 2e-13}}) {
    const ErrorKind kind = t.kind;
    const int trial = t.trial;
    CsmDapComponent dap;
    CHECK_TRUE(dap.configure(test::csmConfig(kind, Euler321{0.0, 0.0, 0.0})) == Status::Ok);
    sim::DirectLink link(dap);
    sim::CsmPlant plant = sim::trialPlant<sim::CsmPlant>(Euler321{0.0, 0.0, 0.0});
    std::vector<std::pair<RigidBodyState, JetCommand>> rows;
    const sim::Timing timing{10.0, 300.0};
    const sim::LoopOutcome outcome = sim::runClosedLoop(
        link, plant, 1, sim::targetCommand(sim::studyTrials()[static_cast<std::size_t>(trial)], 1),
        timing,
        [&](const ImuSample&, const JetCommand& c) { rows.emplace_back(plant.body().state(), c); });
    CHECK_TRUE(outcome.completed);
    test::State7 truth = toState7(rows.front().first);
    double e_q = 0.0, e_w = 0.0;
    for (std::size_t k = 0; k + 1 < rows.size(); ++k) {
      const JetCommand& c = rows[k].second;
      for (int from = 0; from < 160;) {
        int to = 160;
        Vec3 torque = Vec3::Zero();
        for (int j = 0; j < rcs::kJets; ++j) {
          const int on = c.on_ticks[static_cast<std::size_t>(j)];
          if (on > from) {
            torque += jetTorque(j);
            to = std::min(to, on);
          }
        }
        truth = test::integrateDopri(truth, (to - from) * kTick, inertiaFull(), torque, 1e-14);
        from = to;
      }
      const RigidBodyState& s = rows[k + 1].first;
      e_q = std::max(e_q, angleBetween(s.q_NB, test::attitudeOf(truth)));
      e_w = std::max(e_w, (s.omega_BN_B - test::rateOf(truth)).norm());
    }
    CHECK_AT_MOST(e_q, t.bound_q);
    CHECK_AT_MOST(e_w, t.bound_w);
    std::printf("\n  study trial %d (%s), 3000 periods vs truth: max %.2e rad, %.2e rad/s\n",
                trial + 1, kind == ErrorKind::Euler ? "euler" : "manifold", e_q, e_w);
  }
}

// The vehicle's dispersions on the jets (sim/README.md, "The CSM vehicle: RCS jets"): valve
// delay, on-time error, thrust scale and centre of mass offset, against closed forms of a roll
// jet from rest and an adaptive truth built from the firings' absolute times.
namespace {

constexpr double kRollTorque = 444.8 * 2.05 * 0.98480775301220802;  // F R cos10° [N·m]
const int kRollJet = rcs::jetIndex(kA, 3);

// A roll jet from rest on a diagonal inertia: the x rotation angle and rate at time t of one
// firing over [on, off] (t ≥ off), from ω = T (off − on) / J and the angle's quadratic.
struct Roll {
  double angle = 0.0;
  double rate = 0.0;
};
Roll rollAfter(double on_s, double off_s, double t_s, double Jxx) {
  const double tau = off_s - on_s;
  const double rate = kRollTorque * tau / Jxx;
  return Roll{kRollTorque * tau * tau / (2.0 * Jxx) + rate * (t_s - off_s), rate};
}

void checkRoll(const RigidBodyPlant& body, const Roll& want) {
  const Vec3 w = body.state().omega_BN_B;
  const Quat& q = body.state().q_NB;
  DOUBLES_EQUAL(want.rate, w.x(), 1e-12 * want.rate);
  CHECK_AT_MOST(w.tail<2>().norm(), 1e-15);
  DOUBLES_EQUAL(want.angle, 2.0 * std::atan2(q.x(), q.w()), 1e-12 * want.angle);
}

sim::JetResponses responseOf(int jet, const sim::JetResponse& r) {
  sim::JetResponses responses{};
  responses[static_cast<std::size_t>(jet)] = r;
  return responses;
}

}  // namespace

TEST_GROUP(RcsDispersions){};

TEST(RcsDispersions, ADelayedRollJetActsLateWithTheSameImpulse) {
  // Delays of non-whole ticks; 159 ticks with 4 ms spill 6.4 ticks into the next period.
  const double Jxx = inertiaSimplified()(0, 0);
  for (const double delay_s : {0.0009, 0.004}) {
    for (const std::uint16_t ticks : {23, 100, 150, 159}) {
      RigidBodyPlant body(inertiaSimplified());
      RcsActuator rcs(rcs::nominalJets(), responseOf(kRollJet, {1.0, delay_s, 0.0}));
      const double tau = ticks * kTick;
      const JetPeriod p1 = rcs.apply(command({{kRollJet, ticks}}), body);
      if (delay_s + tau <= kH) {
        checkRoll(body, rollAfter(delay_s, delay_s + tau, kH, Jxx));
      } else {
        DOUBLES_EQUAL(kRollTorque * (kH - delay_s) / Jxx, body.state().omega_BN_B.x(), 1e-12);
      }
      const JetPeriod p2 = rcs.apply(JetCommand{}, body);
      checkRoll(body, rollAfter(delay_s, delay_s + tau, 2.0 * kH, Jxx));
      // The impulse and the propellant are the pulse's, split between the two periods.
      DOUBLES_EQUAL(kRollTorque * tau, (p1.torque_avg_B.x() + p2.torque_avg_B.x()) * kH,
                    1e-12 * kRollTorque * tau);
      DOUBLES_EQUAL(tau * rcs::kMassFlow_kg_s, p1.propellant_kg + p2.propellant_kg, 1e-15);
      LONGS_EQUAL(1, p1.starts);
      LONGS_EQUAL(0, p2.starts);
    }
  }
}

TEST(RcsDispersions, AJetHeldOnAcrossPeriodsIsOneContinuousFiring) {
  // 160, 160, then 50 ticks late by δ, the pulse's end moved by e once: thrust on over
  // [δ, 2h + 50 ticks + δ + e], one start; then 160, 160, 0: [δ, 2h + δ + e].
  const double Jxx = inertiaSimplified()(0, 0);
  const double delay_s = 0.0025, error_s = 0.001;
  for (const std::uint16_t last : {50, 0}) {
    RigidBodyPlant body(inertiaSimplified());
    RcsActuator rcs(rcs::nominalJets(), responseOf(kRollJet, {1.0, delay_s, error_s}));
    int starts = 0;
    for (const std::uint16_t ticks : {160, 160, static_cast<int>(last)}) {
      starts += rcs.apply(command({{kRollJet, ticks}}), body).starts;
    }
    (void)rcs.apply(JetCommand{}, body);
    LONGS_EQUAL(1, starts);
    const double off_s = 2.0 * kH + last * kTick + delay_s + error_s;
    checkRoll(body, rollAfter(delay_s, off_s, 4.0 * kH, Jxx));
  }
}

TEST(RcsDispersions, AnOnTimeErrorChangesTheImpulseByFTimesE) {
  // τ + e, clamped at 0: a minimum pulse 1.4 ms longer, 1.4 ms shorter, and one cut to nothing.
  const double Jxx = inertiaSimplified()(0, 0);
  const double tau = 23 * kTick;
  for (const double error_s : {0.0014, -0.0014, -0.02}) {
    RigidBodyPlant body(inertiaSimplified());
    RcsActuator rcs(rcs::nominalJets(), responseOf(kRollJet, {1.0, 0.0, error_s}));
    const JetPeriod p = rcs.apply(command({{kRollJet, 23}}), body);
    const double on_s = std::max(0.0, tau + error_s);
    DOUBLES_EQUAL(kRollTorque * on_s, Jxx * body.state().omega_BN_B.x(), 1e-12 * kRollTorque * tau);
    DOUBLES_EQUAL(on_s * rcs::kMassFlow_kg_s, p.propellant_kg, 1e-15);
    if (on_s > 0.0) {
      checkRoll(body, rollAfter(0.0, on_s, kH, Jxx));
    }
  }
}

TEST(RcsDispersions, AThrustScaleScalesTorqueAndPropellant) {
  const int a1 = rcs::jetIndex(kA, 1);
  sim::JetResponses responses{};
  responses[static_cast<std::size_t>(a1)].thrust_scale = 0.93;
  responses[static_cast<std::size_t>(kRollJet)].thrust_scale = 1.05;
  RigidBodyPlant body;
  RcsActuator rcs(rcs::nominalJets(), responses);
  const JetPeriod p = rcs.apply(command({{a1, 80}, {kRollJet, 160}}), body);
  const Vec3 expected = 0.93 * 0.5 * jetTorque(a1) + 1.05 * jetTorque(kRollJet);
  CHECK_AT_MOST((p.torque_avg_B - expected).norm(), 1e-12 * expected.norm());
  DOUBLES_EQUAL((0.93 * 80 + 1.05 * 160) * kTick * rcs::kMassFlow_kg_s, p.propellant_kg, 1e-15);
}

TEST(RcsDispersions, ACentreOfMassOffsetMovesEveryMomentArm) {
  // c ⊥ F for a roll jet offset along x: the torque changes by −c × F, of size |c| F.
  const Vec3 c(0.1, 0.0, 0.0);
  rcs::JetTable jets = rcs::nominalJets();
  for (rcs::Jet& jet : jets) {
    jet.r_B -= c;
  }
  const RcsActuator rcs(jets);
  const rcs::JetTable nominal_jets = rcs::nominalJets();
  for (int j = 0; j < rcs::kJets; ++j) {
    const rcs::Jet& nominal = nominal_jets[static_cast<std::size_t>(j)];
    const Vec3 got = rcs.averageTorque(command({{j, 160}}));
    const Vec3 want = (nominal.r_B - c).cross(444.8 * nominal.d_B);
    CHECK_AT_MOST((got - want).norm(), 1e-12 * want.norm());
  }
  const Vec3 change = rcs.averageTorque(command({{kRollJet, 160}})) - jetTorque(kRollJet);
  DOUBLES_EQUAL(0.1 * 444.8, change.norm(), 1e-9);
  DOUBLES_EQUAL(0.0, change.x(), 1e-12);
}

TEST(RcsDispersions, DelaysAndErrorsMatchAdaptiveTruthOverManyPeriods) {
  // Four jets, each a delay and an error, the same command every period: B1 spills 4.4 ticks
  // into the next period, C3 is held on throughout. The truth lists each firing's absolute
  // [on, off] and integrates between every edge with Dormand–Prince at 1e-12.
  const int a1 = rcs::jetIndex(kA, 1), b1 = rcs::jetIndex(kB, 1);
  const int c3 = rcs::jetIndex(kC, 3), d4 = rcs::jetIndex(kD, 4);
  struct Firing {
    int jet;
    std::uint16_t ticks;
    sim::JetResponse response;
  };
  const Firing firings[] = {{a1, 137, {1.0, 0.0015, 0.0006}},
                            {b1, 150, {1.0, 0.008, 0.001}},
                            {c3, 160, {1.0, 0.003, 0.0}},
                            {d4, 61, {1.0, 0.0, -0.0005}}};
  sim::JetResponses responses{};
  JetCommand c;
  for (const Firing& f : firings) {
    responses[static_cast<std::size_t>(f.jet)] = f.response;
    c.on_ticks[static_cast<std::size_t>(f.jet)] = f.ticks;
  }
  constexpr int kPeriods = 10;
  std::vector<std::pair<double, double>> on[4];  // per firing, its absolute [on, off]
  for (int k = 0; k < kPeriods; ++k) {
    for (std::size_t i = 0; i < 4; ++i) {
      const double start = k * kH + firings[i].response.delay_s;
      const double end = start + firings[i].ticks * kTick + firings[i].response.on_error_s;
      if (firings[i].ticks == 160) {  // held: one firing from the first period's δ on
        on[i] = {{firings[i].response.delay_s, 1e9}};
      } else {
        on[i].emplace_back(start, end);
      }
    }
  }
  const auto torqueAt = [&](double t) {
    Vec3 u = Vec3::Zero();
    for (std::size_t i = 0; i < 4; ++i) {
      for (const auto& span : on[i]) {
        u += (span.first <= t && t < span.second) ? jetTorque(firings[i].jet) : Vec3::Zero();
      }
    }
    return u;
  };
  RigidBodyPlant body(inertiaFull(), slowTumble());
  RcsActuator rcs(rcs::nominalJets(), responses);
  test::State7 truth = toState7(slowTumble());
  double e_q = 0.0, e_w = 0.0;
  for (int k = 0; k < kPeriods; ++k) {
    std::vector<double> edges{k * kH, (k + 1) * kH};
    for (const auto& spans : on) {
      for (const auto& span : spans) {
        for (const double t : {span.first, span.second}) {
          if (t > k * kH && t < (k + 1) * kH) {
            edges.push_back(t);
          }
        }
      }
    }
    std::sort(edges.begin(), edges.end());
    Vec3 impulse = Vec3::Zero();
    for (std::size_t e = 0; e + 1 < edges.size(); ++e) {
      const double dt = edges[e + 1] - edges[e];
      const Vec3 u = torqueAt(0.5 * (edges[e] + edges[e + 1]));
      truth = test::integrateDopri(truth, dt, inertiaFull(), u, 1e-12);
      impulse += u * dt;
    }
    const JetPeriod p = rcs.apply(c, body);
    e_q = std::max(e_q, angleBetween(body.state().q_NB, test::attitudeOf(truth)));
    e_w = std::max(e_w, (body.state().omega_BN_B - test::rateOf(truth)).norm());
    CHECK_AT_MOST((p.torque_avg_B * kH - impulse).norm(), 1e-12 * impulse.norm());
  }
  // A tick (0.625 ms) of one jet's edge off moves the state by about 1e-6 rad in a period.
  CHECK_AT_MOST(e_q, 1e-13);
  CHECK_AT_MOST(e_w, 1e-14);
  std::printf("\n  delays and errors, %d periods vs truth: max %.2e rad, %.2e rad/s\n", kPeriods,
              e_q, e_w);
}
