// Jet selection and modulation (fsw/README.md, "Jet selection"). Expected torques come from
// the closed forms of the jet geometry (F R cos 10° about the axes the quad angles give),
// torques of a selection from the on-times and the table, summed here.
#include <array>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <random>

#include "acs/jet_selection.hpp"
#include "acs/rcs.hpp"
#include "acs/units.hpp"

// clang-format off
#include <CppUTest/TestHarness.h>  // last: its operator new macro breaks Eigen
// clang-format on

using acs::JetSelection;
using acs::JetSelectionConfig;
using acs::JetSelectionStatus;
using acs::JetSelector;
using acs::kRadPerDeg;
using acs::Mat3;
using acs::OnTicks;
using acs::RollQuads;
using acs::Vec3;
namespace rcs = acs::rcs;

namespace {

// Closed forms: only the e_x or e_t part of a jet's force (cos 10° of it) has a moment arm
// R about the centre of mass; the -e_r lean points through the x axis.
const double kJetTorque = rcs::kThrust_N * rcs::kRadius_m * std::cos(10.0 * kRadPerDeg);
const double kCoupleTorque = 2.0 * kJetTorque;    //!< [N·m] 1795.97
const double kCos = std::cos(7.25 * kRadPerDeg);  //!< quads' offset from an axis
const double kSin = std::sin(7.25 * kRadPerDeg);
const Vec3 kAcAxis(0.0, kCos, kSin);                       //!< A1+C2 turns about this
const Vec3 kBdAxis(0.0, -kSin, kCos);                      //!< B2+D1 turns about this
const double kTickImpulse = kCoupleTorque * rcs::kTick_s;  //!< [N·m·s] one tick, a couple
const double kHalfTickTorque = 0.5 * kTickImpulse / rcs::kPeriod_s;  //!< [N·m] 5.61

int jet(char quad, int n) { return rcs::jetIndex(quad - 'A', n); }

JetSelector configured(RollQuads roll = RollQuads::AC, double deadband_Nm = 6.0) {
  JetSelectionConfig c;
  c.roll_quads = roll;
  c.deadband_Nm = deadband_Nm;
  JetSelector s;
  CHECK(s.configure(c, rcs::nominalJets()) == JetSelectionStatus::Ok);
  return s;
}

JetSelection selectOnce(JetSelector& s, const Vec3& demand_B) {
  JetSelection out;
  CHECK(s.select(demand_B, out) == JetSelectionStatus::Ok);
  return out;
}

//! Σ τ_j (r_j × F_j) / h and Σ τ_j F_j from the on-times, straight from the table.
Vec3 averageTorque(const OnTicks& ticks) {
  const rcs::JetTable jets = rcs::nominalJets();
  Vec3 sum = Vec3::Zero();
  for (std::size_t j = 0; j < jets.size(); ++j) {
    sum += ticks[j] * rcs::kTick_s * jets[j].r_B.cross(jets[j].force_B());
  }
  return sum / rcs::kPeriod_s;
}
Vec3 netImpulse(const OnTicks& ticks) {
  const rcs::JetTable jets = rcs::nominalJets();
  Vec3 sum = Vec3::Zero();
  for (std::size_t j = 0; j < jets.size(); ++j) {
    sum += ticks[j] * rcs::kTick_s * jets[j].force_B();
  }
  return sum;
}

//! A demand given by its roll, A/C and B/D couple components [N·m].
Vec3 controlDemand(double roll, double ac, double bd) {
  return roll * Vec3::UnitX() + ac * kAcAxis + bd * kBdAxis;
}
//! The couple components of a body torque (the control axes are orthonormal).
Vec3 controlComponents(const Vec3& t) { return Vec3(t.x(), t.dot(kAcAxis), t.dot(kBdAxis)); }

//! Every on-time is 0 or a firing of [23, 160] ticks.
bool onTimesValid(const OnTicks& ticks) {
  for (std::uint16_t t : ticks) {
    if (t != 0 && (t < rcs::kMinOnTicks || t > rcs::kTicksPerPeriod)) {
      return false;
    }
  }
  return true;
}

//! On-time of the roll couple that fired (+: A3 for AC roll), 0 if none.
int rollTicks(const JetSelection& s) {
  return s.on_ticks[static_cast<std::size_t>(jet('A', 3))] -
         s.on_ticks[static_cast<std::size_t>(jet('A', 4))];
}

}  // namespace

TEST_GROUP(Jets){};

TEST(Jets, EachJetsTorqueIsTheClosedForm) {
  // The figures quoted for the table: 898.0 N·m roll; 890.8 N·m with 113.3 N·m cross terms,
  // at R = 2.05 m.
  DOUBLES_EQUAL(898.0, kJetTorque, 0.05);
  DOUBLES_EQUAL(890.8, kJetTorque * kCos, 0.05);
  DOUBLES_EQUAL(113.3, kJetTorque * kSin, 0.05);
  const acs::JetTorques t = acs::jetTorques(rcs::nominalJets());
  for (int q = 0; q < rcs::kQuads; ++q) {
    const double phi = rcs::kQuadAngleDeg[q] * kRadPerDeg;
    // +x jet: R e_r × e_x = R (0, sin φ, -cos φ); +e_t jet: R e_r × e_t = R e_x.
    const Vec3 axial = kJetTorque * Vec3(0.0, std::sin(phi), -std::cos(phi));
    const Vec3 roll = kJetTorque * Vec3::UnitX();
    const Vec3 expected[] = {axial, -axial, roll, -roll};
    for (int n = 1; n <= rcs::kJetsPerQuad; ++n) {
      const Vec3& got = t[static_cast<std::size_t>(rcs::jetIndex(q, n))];
      DOUBLES_EQUAL(0.0, (got - expected[n - 1]).norm(), 1e-10);  // rounding of ~900 N·m
    }
  }
  // A's axial jet: 890.8 about y with 113.3 about z; B's: y and z swapped.
  const Vec3& a1 = t[static_cast<std::size_t>(jet('A', 1))];
  const Vec3& b1 = t[static_cast<std::size_t>(jet('B', 1))];
  DOUBLES_EQUAL(890.8, a1.y(), 0.05);
  DOUBLES_EQUAL(113.3, a1.z(), 0.05);
  DOUBLES_EQUAL(113.3, b1.y(), 0.05);
  DOUBLES_EQUAL(-890.8, b1.z(), 0.05);
}

TEST(Jets, TheCouplesAreThoseOfOppositeQuads) {
  using acs::Couple;
  const auto same = [](const Couple& c, int a, int b) { return c.jet_a == a && c.jet_b == b; };
  namespace cp = acs::couples;
  CHECK(same(cp::kAcAxial.plus, jet('A', 1), jet('C', 2)));
  CHECK(same(cp::kAcAxial.minus, jet('A', 2), jet('C', 1)));
  CHECK(same(cp::kBdAxial.plus, jet('B', 2), jet('D', 1)));
  CHECK(same(cp::kBdAxial.minus, jet('B', 1), jet('D', 2)));
  CHECK(same(cp::kAcRoll.plus, jet('A', 3), jet('C', 3)));
  CHECK(same(cp::kAcRoll.minus, jet('A', 4), jet('C', 4)));
  CHECK(same(cp::kBdRoll.plus, jet('B', 3), jet('D', 3)));
  CHECK(same(cp::kBdRoll.minus, jet('B', 4), jet('D', 4)));
}

TEST(Jets, EveryCoupleCancelsItsForceAndTurnsAboutItsControlAxis) {
  for (double station : {0.0, 0.8, -1.5}) {  // the couples do not depend on the station
    const rcs::JetTable jets = rcs::nominalJets(station);
    const acs::JetTorques t = acs::jetTorques(jets);
    for (RollQuads roll : {RollQuads::AC, RollQuads::BD}) {
      const auto axes = acs::controlCouples(roll);
      const Vec3 control[] = {Vec3::UnitX(), kAcAxis, kBdAxis};
      for (int k = 0; k < acs::kControlAxes; ++k) {
        for (int sign : {1, -1}) {
          const auto& c = sign > 0 ? axes[static_cast<std::size_t>(k)].plus
                                   : axes[static_cast<std::size_t>(k)].minus;
          const auto a = static_cast<std::size_t>(c.jet_a);
          const auto b = static_cast<std::size_t>(c.jet_b);
          CHECK(a / 4 != b / 4 && (a / 4 + 2) % 4 == b / 4);  // opposite quads
          // Forces of ~445 N cancel to rounding; the torque is a couple's, on its axis.
          DOUBLES_EQUAL(0.0, (jets[a].force_B() + jets[b].force_B()).norm(), 1e-12);
          DOUBLES_EQUAL(0.0, (t[a] + t[b] - sign * kCoupleTorque * control[k]).norm(), 1e-9);
        }
      }
    }
  }
}

TEST(Jets, AuthorityIsTheCoupleOverTheCosineOfTheQuadOffset) {
  // Pure y needs the A/C couple at cos 7.25° of its torque and B/D at sin 7.25°: the A/C
  // couple saturates first, at 1795.97 / cos 7.25° = 1810.45 N·m.
  const JetSelector s = configured();
  DOUBLES_EQUAL(kCoupleTorque, s.authority_B().x(), 1e-9);
  DOUBLES_EQUAL(kCoupleTorque / kCos, s.authority_B().y(), 1e-9);
  DOUBLES_EQUAL(kCoupleTorque / kCos, s.authority_B().z(), 1e-9);
  DOUBLES_EQUAL(1810.4, s.authority_B().y(), 0.05);
}

TEST(Jets, ImpulseAndItsMomentAreTheIntegralsOfTheFirings) {
  // One jet on for τ: H = τ T; the rate change integrates to the attitude change
  // ∫0^h ∫0^t T·[s < τ] ds dt = T τ (h - τ/2). Checked against a midpoint sum.
  const acs::JetTorques t = acs::jetTorques(rcs::nominalJets());
  for (std::uint16_t ticks : {23, 77, 160}) {
    OnTicks on{};
    on[5] = ticks;
    const acs::JetImpulse e = acs::jetImpulse(on, t);
    const double tau = ticks * rcs::kTick_s;
    DOUBLES_EQUAL(0.0, (e.impulse_B - tau * t[5]).norm(), 1e-12);
    constexpr int kSlices = 16000;  // 1/100 tick: the integrand is exact at the edge
    double moment = 0.0;
    for (int i = 0; i < kSlices; ++i) {
      const double time = (i + 0.5) * rcs::kPeriod_s / kSlices;
      moment += std::fmin(time, tau) * rcs::kPeriod_s / kSlices;  // ∫0^t [s < τ] ds
    }
    DOUBLES_EQUAL(0.0, (e.moment_B - moment * t[5]).norm(), 1e-9);
  }
}

TEST_GROUP(Selection){};

TEST(Selection, TorqueEqualsTheDemandInsideTheAuthority) {
  // Each couple fires the nearest whole tick of its demand: each control axis is within half
  // a tick of a couple (5.61 N·m of average torque); the three axes are orthonormal.
  std::mt19937 rng(11);
  const double low = rcs::kMinOnTicks * kTickImpulse / rcs::kPeriod_s;  // 258 N·m: fires now
  std::uniform_real_distribution<double> size(low, kCoupleTorque);
  std::bernoulli_distribution negative(0.5);
  for (int n = 0; n < 5000; ++n) {
    JetSelector s = configured(n % 2 == 0 ? RollQuads::AC : RollQuads::BD);
    const auto component = [&] { return negative(rng) ? -size(rng) : size(rng); };
    const Vec3 demand = controlDemand(component(), component(), component());
    const JetSelection out = selectOnce(s, demand);
    const Vec3 torque = averageTorque(out.on_ticks);
    DOUBLES_EQUAL(0.0, (out.torque_B - torque).norm(), 1e-9);  // reported = the table's sum
    const Vec3 error = controlComponents(torque - demand);
    CHECK(error.cwiseAbs().maxCoeff() <= kHalfTickTorque * (1.0 + 1e-9));
    DOUBLES_EQUAL(0.0, netImpulse(out.on_ticks).norm(), 1e-12);
    LONGS_EQUAL(6, out.jets_on);
    CHECK(onTimesValid(out.on_ticks));
  }
}

TEST(Selection, SaturatesEachAxisAtItsCouple) {
  // An axis beyond its couple fires the whole period and gives exactly the couple's torque;
  // the others still get their demand (to half a tick).
  JetSelector s = configured();
  struct Case {
    Vec3 control;  // demanded roll, A/C, B/D components [N·m]
    Vec3 saturated;
  };
  const Case cases[] = {
      {Vec3(5000.0, 600.0, -400.0), Vec3(1, 0, 0)},
      {Vec3(300.0, -2500.0, 900.0), Vec3(0, 1, 0)},
      {Vec3(-700.0, 1000.0, 1e6), Vec3(0, 0, 1)},
      {Vec3(-1e5, 1e5, -1e5), Vec3(1, 1, 1)},
  };
  for (const Case& c : cases) {
    s.reset();
    const JetSelection out =
        selectOnce(s, controlDemand(c.control.x(), c.control.y(), c.control.z()));
    const Vec3 got = controlComponents(averageTorque(out.on_ticks));
    for (int k = 0; k < 3; ++k) {
      if (c.saturated[k] != 0.0) {
        DOUBLES_EQUAL(std::copysign(kCoupleTorque, c.control[k]), got[k], 1e-9);
      } else {
        DOUBLES_EQUAL(c.control[k], got[k], kHalfTickTorque * (1.0 + 1e-9));
      }
    }
    CHECK(onTimesValid(out.on_ticks));
  }
  // No wind-up: after saturated periods a demand inside the authority gets just its own
  // on-time (300 N·m: 26.7 ticks, so 27).
  s.reset();
  for (int k = 0; k < 10; ++k) {
    selectOnce(s, controlDemand(1e5, 0.0, 0.0));
  }
  LONGS_EQUAL(27, rollTicks(selectOnce(s, controlDemand(300.0, 0.0, 0.0))));
  // Pure body-axis demands saturate at the authority: y needs its A/C couple at full on.
  s.reset();
  const JetSelection y = selectOnce(s, Vec3(0.0, 5000.0, 0.0));
  LONGS_EQUAL(rcs::kTicksPerPeriod, y.on_ticks[static_cast<std::size_t>(jet('A', 1))]);
}

TEST(Selection, OnTimesAreZeroOrWholeTicksInRangeAndForcesCancel) {
  // Any demand, from far below the minimum impulse to far beyond the authority, carried
  // over periods.
  std::mt19937 rng(3);
  std::normal_distribution<double> normal;
  JetSelector s = configured();
  for (int n = 0; n < 20000; ++n) {
    const double scale = std::pow(10.0, 4.0 * (n % 7) / 6.0);  // 1 to 1e4 N·m
    const Vec3 demand = scale * Vec3(normal(rng), normal(rng), normal(rng));
    const JetSelection out = selectOnce(s, demand);
    CHECK(onTimesValid(out.on_ticks));
    DOUBLES_EQUAL(0.0, netImpulse(out.on_ticks).norm(), 1e-12);
    // At most one couple per control axis: never four roll jets, never both signs.
    CHECK(out.jets_on <= 6 && out.jets_on % 2 == 0);
  }
}

TEST(Selection, ASmallDemandFiresOnceItsRemainderReachesTheMinimum) {
  // d ticks per period of the roll couple, d < 23: nothing fires while k·d < 23; at the first
  // k with k·d >= 23, i.e. k = ceil(23 / d), the nearest tick of k·d fires.
  for (double d : {0.7, 4.3, 11.0, 22.0}) {
    JetSelector s = configured();
    const double torque = d / rcs::kTicksPerPeriod * kCoupleTorque;  // > the 6 N·m deadband
    const int first = static_cast<int>(std::ceil(rcs::kMinOnTicks / d));
    for (int k = 1; k <= first; ++k) {
      const JetSelection out = selectOnce(s, Vec3(torque, 0.0, 0.0));
      const int expected = k < first ? 0 : static_cast<int>(std::lround(first * d));
      LONGS_EQUAL(expected, rollTicks(out));
    }
    // Over many periods the fired ticks are the demanded ones to less than one minimum
    // (the remainder lies in (-23, 23)).
    auto fired = static_cast<double>(std::lround(first * d));
    constexpr int kPeriods = 2000;
    for (int k = first + 1; k <= kPeriods; ++k) {
      fired += rollTicks(selectOnce(s, Vec3(torque, 0.0, 0.0)));
    }
    DOUBLES_EQUAL(kPeriods * d, fired, rcs::kMinOnTicks);
  }
}

TEST(Selection, AConstantSmallDemandDoesNotChatter) {
  // Chatter: a couple firing in two consecutive periods when the demand does not need it.
  // After a firing the remainder is within half a tick, so a demand d < 22.5 ticks/period
  // needs at least one quiet period before the next firing; d >= 23 needs every period.
  // (0.6 tick a period is 6.7 N·m: just outside the deadband.)
  for (double d : {0.6, 2.0, 9.5, 17.0, 22.4}) {
    for (int sign : {1, -1}) {
      JetSelector s = configured();
      const double torque = sign * d / rcs::kTicksPerPeriod * kCoupleTorque;
      bool last_fired = false;
      int firings = 0;
      for (int k = 0; k < 3000; ++k) {
        const JetSelection out = selectOnce(s, controlDemand(0.0, torque, 0.0));
        const bool fired = out.jets_on > 0;
        CHECK_FALSE(fired && last_fired);
        CHECK(out.jets_on == 0 || out.jets_on == 2);
        firings += fired ? 1 : 0;
        last_fired = fired;
      }
      // And it does fire: at least once per ceil(23.5 / d) periods on average.
      CHECK(firings >= static_cast<int>(3000 / std::ceil(23.5 / d)) - 1);
    }
  }
  for (double d : {23.0, 80.0}) {
    JetSelector s = configured();
    for (int k = 0; k < 100; ++k) {
      const JetSelection out =
          selectOnce(s, controlDemand(0.0, 0.0, d / rcs::kTicksPerPeriod * kCoupleTorque));
      LONGS_EQUAL(2, out.jets_on);
    }
  }
}

TEST(Selection, DeadbandDropsSmallDemandsAndTheirRemainder) {
  JetSelector s = configured(RollQuads::AC, 6.0);
  // 5.9 N·m on every axis for 10^4 periods: 0.53 tick a period, never fired.
  for (int k = 0; k < 10000; ++k) {
    LONGS_EQUAL(0, selectOnce(s, controlDemand(5.9, -5.9, 5.9)).jets_on);
  }
  // 100 N·m = 8.9 ticks a period fires in the third period (26.7 ticks)...
  const double torque = 100.0;
  LONGS_EQUAL(0, rollTicks(selectOnce(s, Vec3(torque, 0, 0))));
  LONGS_EQUAL(0, rollTicks(selectOnce(s, Vec3(torque, 0, 0))));
  LONGS_EQUAL(27, rollTicks(selectOnce(s, Vec3(torque, 0, 0))));
  // ... but a period inside the deadband drops what had accumulated: three periods again.
  LONGS_EQUAL(0, rollTicks(selectOnce(s, Vec3(torque, 0, 0))));
  LONGS_EQUAL(0, rollTicks(selectOnce(s, Vec3(torque, 0, 0))));
  LONGS_EQUAL(0, rollTicks(selectOnce(s, Vec3(1.0, 0, 0))));
  LONGS_EQUAL(0, rollTicks(selectOnce(s, Vec3(torque, 0, 0))));
  LONGS_EQUAL(0, rollTicks(selectOnce(s, Vec3(torque, 0, 0))));
  LONGS_EQUAL(27, rollTicks(selectOnce(s, Vec3(torque, 0, 0))));
}

TEST(Selection, CountsJetsOnAndStarts) {
  JetSelector s = configured();
  // Saturated pitch: two jets on the whole period; the second period continues the firing.
  JetSelection out = selectOnce(s, controlDemand(0.0, 3000.0, 0.0));
  LONGS_EQUAL(2, out.jets_on);
  LONGS_EQUAL(2, out.jet_starts);
  out = selectOnce(s, controlDemand(0.0, 3000.0, 0.0));
  LONGS_EQUAL(2, out.jets_on);
  LONGS_EQUAL(0, out.jet_starts);
  // Pitch partly on now: still no start (on since the last period); roll starts two.
  out = selectOnce(s, controlDemand(900.0, 1000.0, 0.0));
  LONGS_EQUAL(4, out.jets_on);
  LONGS_EQUAL(2, out.jet_starts);
  // The pitch jets went off inside the last period: on again is a start.
  out = selectOnce(s, controlDemand(0.0, 1000.0, -1000.0));
  LONGS_EQUAL(4, out.jets_on);
  LONGS_EQUAL(4, out.jet_starts);
  s.reset();  // forgets the last period: the same demand starts every jet
  out = selectOnce(s, controlDemand(0.0, 3000.0, 0.0));
  LONGS_EQUAL(2, out.jet_starts);
}

TEST(Selection, RollUsesOnlyTheChosenQuads) {
  for (RollQuads roll : {RollQuads::AC, RollQuads::BD}) {
    JetSelector s = configured(roll);
    for (double torque : {1000.0, -1000.0}) {
      const JetSelection out = selectOnce(s, Vec3(torque, 0.0, 0.0));
      const char q0 = roll == RollQuads::AC ? 'A' : 'B';
      const char q1 = roll == RollQuads::AC ? 'C' : 'D';
      const int n = torque > 0.0 ? 3 : 4;
      LONGS_EQUAL(2, out.jets_on);
      CHECK(out.on_ticks[static_cast<std::size_t>(jet(q0, n))] > 0);
      CHECK(out.on_ticks[static_cast<std::size_t>(jet(q1, n))] > 0);
    }
  }
}

//! Every jet enabled but the ones listed.
acs::JetMask without(std::initializer_list<int> jets) {
  acs::JetMask mask = acs::kAllJets;
  for (const int j : jets) {
    mask = static_cast<acs::JetMask>(mask & ~(1U << j));
  }
  return mask;
}

// A disabled roll jet: the other roll pair's couple of that sign, the same torque about +x.
TEST(Selection, ADisabledRollJetRollsOnTheOtherPair) {
  JetSelector s = configured(RollQuads::AC);
  s.enable(without({jet('A', 3)}));
  const JetSelection plus = selectOnce(s, Vec3(900.0, 0.0, 0.0));
  LONGS_EQUAL(2, plus.jets_on);
  const std::uint16_t ticks = plus.on_ticks[static_cast<std::size_t>(jet('B', 3))];
  LONGS_EQUAL(80, ticks);  // round(900 / 1795.97 · 160)
  LONGS_EQUAL(ticks, plus.on_ticks[static_cast<std::size_t>(jet('D', 3))]);
  const Vec3 expected = ticks * kTickImpulse / rcs::kPeriod_s * Vec3::UnitX();
  CHECK((averageTorque(plus.on_ticks) - expected).norm() < 1e-9);
  CHECK((plus.torque_B - expected).norm() < 1e-9);
  // The other sign keeps its own pair.
  const JetSelection minus = selectOnce(s, Vec3(-900.0, 0.0, 0.0));
  CHECK(minus.on_ticks[static_cast<std::size_t>(jet('A', 4))] > 0);
  CHECK(minus.on_ticks[static_cast<std::size_t>(jet('C', 4))] > 0);
}

// A disabled pitch jet: its partner alone for twice the ticks gives the couple's impulse about
// the A/C axis (one jet: R F cos 10° about it, no cross-axis torque at station 0), up to a
// whole period; the net force is the jet's own.
TEST(Selection, ADisabledPitchJetFiresItsPartnerAloneForTwiceTheTicks) {
  JetSelector s = configured();
  s.enable(without({jet('A', 1)}));
  const JetSelection out = selectOnce(s, controlDemand(0.0, 900.0, 0.0));
  LONGS_EQUAL(1, out.jets_on);
  const std::uint16_t ticks = out.on_ticks[static_cast<std::size_t>(jet('C', 2))];
  LONGS_EQUAL(160, ticks);  // 2 × 80
  const Vec3 expected = ticks * rcs::kTick_s * kJetTorque / rcs::kPeriod_s * kAcAxis;
  CHECK((averageTorque(out.on_ticks) - expected).norm() < 1e-9);
  CHECK((out.torque_B - expected).norm() < 1e-9);
  CHECK((out.torque_B - controlDemand(0.0, 900.0, 0.0)).norm() < kHalfTickTorque);
  const Vec3 force = ticks * rcs::kTick_s * rcs::nominalJets()[jet('C', 2)].force_B();
  CHECK((netImpulse(out.on_ticks) - force).norm() < 1e-9);
  // Saturated: one jet's authority, R F cos 10°.
  const JetSelection full = selectOnce(s, controlDemand(0.0, 1500.0, 0.0));
  CHECK((full.torque_B - kJetTorque * kAcAxis).norm() < 1e-9);
}

// Both jets of a couple disabled: that sign does not fire; the other does; a new mask applies
// at the next select, and reset() keeps it.
TEST(Selection, ACoupleWithBothJetsDisabledDoesNotFire) {
  JetSelector s = configured();
  s.enable(without({jet('B', 2), jet('D', 1)}));
  s.reset();
  CHECK(s.enabled() == without({jet('B', 2), jet('D', 1)}));
  LONGS_EQUAL(0, selectOnce(s, controlDemand(0.0, 0.0, 900.0)).jets_on);
  LONGS_EQUAL(2, selectOnce(s, controlDemand(0.0, 0.0, -900.0)).jets_on);
  s.enable(acs::kAllJets);
  const JetSelection out = selectOnce(s, controlDemand(0.0, 0.0, 900.0));
  CHECK(out.on_ticks[static_cast<std::size_t>(jet('B', 2))] > 0);
  CHECK(out.on_ticks[static_cast<std::size_t>(jet('D', 1))] > 0);
}

// No disabled jet ever fires, whatever the mask and the demand.
TEST(Selection, NoDisabledJetFires) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> torque(-2500.0, 2500.0);
  std::uniform_int_distribution<int> mask(0, 0xFFFF);
  JetSelector s = configured();
  for (int i = 0; i < 2000; ++i) {
    const auto enabled = static_cast<acs::JetMask>(mask(rng));
    s.enable(enabled);
    const JetSelection out = selectOnce(s, Vec3(torque(rng), torque(rng), torque(rng)));
    for (std::size_t j = 0; j < out.on_ticks.size(); ++j) {
      const std::uint16_t t = out.on_ticks[j];
      CHECK(((enabled >> j) & 1U) != 0U || t == 0);
      CHECK(t == 0 || (t >= rcs::kMinOnTicks && t <= rcs::kTicksPerPeriod));
    }
  }
}

TEST(Selection, BadInputsFireNothing) {
  JetSelection out;
  JetSelector fresh;
  CHECK(fresh.select(Vec3(1000.0, 0.0, 0.0), out) == JetSelectionStatus::NotConfigured);
  LONGS_EQUAL(0, out.jets_on);

  JetSelector s = configured();
  selectOnce(s, Vec3(100.0, 0.0, 0.0));  // 8.9 ticks of remainder
  selectOnce(s, Vec3(100.0, 0.0, 0.0));  // 17.8
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK(s.select(Vec3(nan, 0.0, 0.0), out) == JetSelectionStatus::InvalidDemand);
  LONGS_EQUAL(0, out.jets_on);
  CHECK(out.torque_B == Vec3::Zero());
  // The remainder went with it: 100 N·m fires only in the third period again.
  LONGS_EQUAL(0, rollTicks(selectOnce(s, Vec3(100.0, 0.0, 0.0))));
  LONGS_EQUAL(0, rollTicks(selectOnce(s, Vec3(100.0, 0.0, 0.0))));
  LONGS_EQUAL(27, rollTicks(selectOnce(s, Vec3(100.0, 0.0, 0.0))));
}

TEST(Selection, BadConfigurationsAndTablesAreRefusedAndTheOldOneKept) {
  JetSelector s = configured(RollQuads::BD);
  for (double deadband :
       {-1.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    JetSelectionConfig c;
    c.deadband_Nm = deadband;
    CHECK(s.configure(c, rcs::nominalJets()) == JetSelectionStatus::InvalidConfig);
  }
  JetSelectionConfig bad_roll;
  bad_roll.roll_quads = static_cast<RollQuads>(2);
  CHECK(s.configure(bad_roll, rcs::nominalJets()) == JetSelectionStatus::InvalidConfig);
  // A jet pointing the wrong way: its couple no longer cancels its force.
  rcs::JetTable flipped = rcs::nominalJets();
  flipped[static_cast<std::size_t>(jet('C', 2))].d_B *= -1.0;
  CHECK(s.configure(JetSelectionConfig{}, flipped) == JetSelectionStatus::InvalidTable);
  // Still the B/D roll configuration.
  JetSelection out;
  CHECK(s.select(Vec3(1000.0, 0.0, 0.0), out) == JetSelectionStatus::Ok);
  CHECK(out.on_ticks[static_cast<std::size_t>(jet('B', 3))] > 0);
}
