// The failed-on jet detector (fsw/README.md, "Failed-on jets") fed innovations computed here
// from a chosen unexplained torque: δ = J_m⁻¹ τ h² / β, the observer's steady answer to it.
#include <cmath>
#include <cstdint>

#include "acs/jet_fdir.hpp"
#include "acs/jet_selection.hpp"
#include "acs/mass_properties.hpp"
#include "acs/rate_observer.hpp"
#include "acs/rcs.hpp"
#include "acs/units.hpp"

// clang-format off
#include <CppUTest/TestHarness.h>  // last: its operator new macro breaks Eigen
// clang-format on

using namespace acs;
using L = JetFdirLimits;

namespace {

constexpr double kH = rcs::kPeriod_s;
const int kA1 = rcs::jetIndex(0, 1);
const int kC2 = rcs::jetIndex(2, 2);
const int kA2 = rcs::jetIndex(0, 2);
const int kC1 = rcs::jetIndex(2, 1);

struct Bench {
  Bench() { fdir.configure(torques, inertiaSimplified(), gains, kH); }
  JetTorques torques = jetTorques(rcs::nominalJets());
  ObserverGains gains = observerGains(1.0, 0.8, kH);
  JetFdir fdir;
  std::uint64_t step = 0;
  Vec3 omega_B = Vec3::Zero();  //!< [rad/s] the observer's rate the detector is given

  Vec3 torque(int jet) const { return torques[static_cast<std::size_t>(jet)]; }
  //! One period: `fired` propagated, then the innovation that an unexplained `residual_B` gives.
  bool period(const Vec3& residual_B, const OnTicks& fired = {}) {
    fdir.propagate(fired);
    const Vec3 innovation = inertiaSimplified().inverse() * residual_B * (kH * kH / gains.rate);
    return fdir.correct(innovation, omega_B, ++step);
  }
  //! Periods until it isolates (0 if it never does within `periods`).
  std::uint32_t until(const Vec3& residual_B, std::uint32_t periods, const OnTicks& fired = {}) {
    for (std::uint32_t k = 1; k <= periods; ++k) {
      if (period(residual_B, fired)) {
        return k;
      }
    }
    return 0;
  }
};

JetMask bit(int jet) { return static_cast<JetMask>(1U << jet); }

}  // namespace

TEST_GROUP(JetFdir){};

// The residual the detector reads is the torque whose steady innovation it was built from.
TEST(JetFdir, ReadsTheInnovationAsTheUnexplainedTorque) {
  Bench b;
  const Vec3 tau(120.0, -340.0, 56.0);
  b.period(tau);
  CHECK_TRUE((b.fdir.residual_B() - tau).norm() < 1e-9 * tau.norm());
}

// Axial jets across the vehicle share a torque (A1 with C2); the roll jets of one sense are four.
TEST(JetFdir, SetsAreTheJetsOfOneTorqueDirection) {
  Bench b;
  UNSIGNED_LONGS_EQUAL(bit(kA1) | bit(kC2), b.fdir.sameDirection(kA1));
  UNSIGNED_LONGS_EQUAL(bit(kA1) | bit(kC2), b.fdir.sameDirection(kC2));
  JetMask roll_plus = 0;
  for (int quad = 0; quad < rcs::kQuads; ++quad) {
    roll_plus = static_cast<JetMask>(roll_plus | bit(rcs::jetIndex(quad, 3)));
  }
  UNSIGNED_LONGS_EQUAL(roll_plus, b.fdir.sameDirection(rcs::jetIndex(1, 3)));
}

// Half a jet's torque along A1's, held: it isolates A1's set on the kPersistPeriods-th period
// after arming, with the set's torque to counter from then on, and nothing more after.
TEST(JetFdir, IsolatesAPersistentResidualAfterArmingAndPersistence) {
  Bench b;
  CHECK_FALSE(b.fdir.isolated());
  CHECK_TRUE(b.fdir.stuckImpulse().impulse_B.isZero(0.0));
  const Vec3 tau = 0.5 * b.torque(kA1);
  UNSIGNED_LONGS_EQUAL(L::kArmPeriods + L::kPersistPeriods, b.until(tau, 1000));
  CHECK_TRUE(b.fdir.isolated());
  const JetIsolation& i = b.fdir.isolation();
  UNSIGNED_LONGS_EQUAL(bit(kA1) | bit(kC2), i.disabled);
  UNSIGNED_LONGS_EQUAL(2, i.candidates);
  CHECK_TRUE(i.jet == kA1 || i.jet == kC2);
  UNSIGNED_LONGS_EQUAL(L::kArmPeriods + L::kPersistPeriods, i.step);
  CHECK_TRUE((i.torque_B - b.torque(kA1)).norm() < 1e-9 * b.torque(kA1).norm());
  CHECK_TRUE((b.fdir.stuckTorque_B() - i.torque_B).norm() == 0.0);  // no trim yet
  DOUBLES_EQUAL(tau.norm(), i.residual_Nm, 1e-9 * tau.norm());
  const JetImpulse stuck = b.fdir.stuckImpulse();
  CHECK_TRUE((stuck.impulse_B - kH * b.torque(kA1)).norm() < 1e-9 * kH * tau.norm());
  CHECK_TRUE((stuck.moment_B - 0.5 * kH * kH * b.torque(kA1)).norm() < 1e-9 * kH * tau.norm());
  UNSIGNED_LONGS_EQUAL(0, b.until(tau, 100));  // latched: no second isolation
}

// The threshold is kDetectFraction of the jet's torque along its direction.
TEST(JetFdir, CountsFromTheDetectionFraction) {
  Bench below;
  UNSIGNED_LONGS_EQUAL(0, below.until((L::kDetectFraction - 0.01) * below.torque(kA2), 2000));
  Bench above;
  CHECK_TRUE(above.until((L::kDetectFraction + 0.01) * above.torque(kA2), 2000) > 0);
  UNSIGNED_LONGS_EQUAL(bit(kA2) | bit(kC1), above.fdir.isolation().disabled);
}

// A residual 30° off every jet's direction (cos 30° < kMatchCos) is no jet's.
TEST(JetFdir, AResidualOffEveryJetsDirectionIsNoJets) {
  Bench b;
  const Vec3 t = b.torque(kA1);
  const Vec3 across = t.cross(Vec3::UnitX()).normalized() * t.norm();
  const double off = 30.0 * kRadPerDeg;
  UNSIGNED_LONGS_EQUAL(0, b.until(std::cos(off) * t + std::sin(off) * across, 2000));
}

// Persistence counts consecutive corrected periods: a rejected sample starts it again.
TEST(JetFdir, ARejectedSampleRestartsPersistence) {
  Bench b;
  b.until(Vec3::Zero(), L::kArmPeriods);
  const Vec3 tau = b.torque(kA1);
  for (int round = 0; round < 3; ++round) {
    UNSIGNED_LONGS_EQUAL(0, b.until(tau, L::kPersistPeriods - 1));
    b.fdir.interrupt();
  }
  UNSIGNED_LONGS_EQUAL(L::kPersistPeriods, b.until(tau, L::kPersistPeriods));
}

// The same residual is a failed-off A2 or C1 when those are commanded the whole period (the
// jets that oppose A1's torque): it is not isolated; with them idle it is A1's set.
TEST(JetFdir, AResidualTheCommandedFiringsExplainIsNotIsolated) {
  OnTicks opposite{};
  opposite[static_cast<std::size_t>(kA2)] = rcs::kTicksPerPeriod;
  opposite[static_cast<std::size_t>(kC1)] = rcs::kTicksPerPeriod;
  Bench fired;
  const Vec3 tau = fired.torque(kA1);
  fired.until(tau, L::kArmPeriods, opposite);  // the failed-off shadow settles while arming
  UNSIGNED_LONGS_EQUAL(0, fired.until(tau, 500, opposite));
  Bench idle;
  UNSIGNED_LONGS_EQUAL(L::kArmPeriods + L::kPersistPeriods, idle.until(tau, 1000));
}

// Above kMaxRate_rad_s (a tumble, where the design inertia's gyroscopic mismatch alone reaches
// the threshold) nothing counts; at it, the same residual isolates.
TEST(JetFdir, ListensOnlyBelowTheRateLimit) {
  Bench fast;
  fast.omega_B = Vec3(0.0, 0.0, L::kMaxRate_rad_s * (1.0 + 1e-9));
  UNSIGNED_LONGS_EQUAL(0, fast.until(fast.torque(kA1), 1000));
  Bench limit;
  limit.omega_B = Vec3(0.0, 0.0, L::kMaxRate_rad_s);
  UNSIGNED_LONGS_EQUAL(L::kArmPeriods + L::kPersistPeriods, limit.until(limit.torque(kA1), 1000));
}

// From kArmPeriods after isolation the residual trims the countered torque towards the real
// jet's, within kTrimLimit of the design torque: each sample adds kTrimGain of it.
TEST(JetFdir, TrimsTheStuckTorqueWithinItsLimit) {
  Bench b;
  CHECK_TRUE(b.until(b.torque(kA1), 1000) > 0);
  const Vec3 design = b.fdir.isolation().torque_B;
  const Vec3 left(0.0, 0.0, 40.0);  // [N·m] what the design torque misses
  for (std::uint32_t k = 0; k < L::kArmPeriods; ++k) {
    b.period(left);
  }
  CHECK_TRUE(b.fdir.stuckTorque_B() == design);
  b.period(left);
  CHECK_TRUE((b.fdir.stuckTorque_B() - design - L::kTrimGain * left).norm() < 1e-9);
  for (int k = 0; k < 2000; ++k) {
    b.period(left);
  }
  DOUBLES_EQUAL(L::kTrimLimit * design.norm(), (b.fdir.stuckTorque_B() - design).norm(),
                1e-9 * design.norm());
  const JetImpulse stuck = b.fdir.stuckImpulse();
  CHECK_TRUE((stuck.impulse_B - kH * b.fdir.stuckTorque_B()).norm() < 1e-9);
}

// A new run forgets the isolation; an observer restart re-arms and keeps it.
TEST(JetFdir, ResetForgetsRestartKeeps) {
  Bench b;
  CHECK_TRUE(b.until(b.torque(kA1), 1000) > 0);
  b.fdir.restart();
  CHECK_TRUE(b.fdir.isolated());
  b.fdir.reset();
  CHECK_FALSE(b.fdir.isolated());
  UNSIGNED_LONGS_EQUAL(L::kArmPeriods + L::kPersistPeriods, b.until(b.torque(kA1), 1000));
}
