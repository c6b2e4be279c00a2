// The phase-plane jet law (fsw/README.md, "The phase-plane jet law") against its documented
// lines, point by point: the expected rate changes come from the lines' equations written out
// here (deadband 0.5°, switch slope 0.6 s⁻¹, rate line 0.4 °/s, rate lines ±0.5 °/s), the
// on-times from |Δω| / α rounded to 0.625 ms ticks, and the csm vehicle's firings from the
// jet table's couples over the design inertia.
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "acs/csm_gains.hpp"
#include "acs/csm_vehicle.hpp"
#include "acs/jet_selection.hpp"
#include "acs/mass_properties.hpp"
#include "acs/phase_plane.hpp"
#include "acs/rcs.hpp"

// clang-format off
#include <CppUTest/TestHarness.h>  // last: its operator new macro breaks Eigen
// clang-format on

using acs::ControlOutput;
using acs::JetLaw;
using acs::Vec3;
namespace pp = acs::phase_plane;
namespace rcs = acs::rcs;

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr double kNarrow = 0.5 * kDeg;
constexpr double kTol = 1e-15;  //!< [rad/s] rounding of the lines' arithmetic

//! The on-ticks a rate change of dw needs at accel, unrounded.
double ticksFor(double dw, double accel) { return std::fabs(dw) / accel / 0.000625; }

}  // namespace

TEST_GROUP(PhasePlane){};

TEST(PhasePlane, DeadbandsOfTheLaws) {
  DOUBLES_EQUAL(0.5 * kDeg, pp::deadband(JetLaw::PhasePlane), 0.0);
  DOUBLES_EQUAL(5.0 * kDeg, pp::deadband(JetLaw::PhasePlaneWide), 0.0);
  DOUBLES_EQUAL(0.0, pp::deadband(JetLaw::Pd), 0.0);
}

TEST(PhasePlane, InsideTheSwitchLinesAndRateLinesNothingFires) {
  // |e + w/0.6| <= 0.5° and |w| <= 0.5 °/s: the coasting region.
  const double points[][2] = {{0.0, 0.0},   {0.4, 0.0},  {-0.4, 0.0}, {0.49, 0.0}, {0.0, 0.29},
                              {0.0, -0.29}, {0.8, -0.2}, {-0.8, 0.2}, {0.3, 0.11}, {-0.3, -0.11}};
  for (const auto& p : points) {
    const double e = p[0] * kDeg;
    const double w = p[1] * kDeg;
    CHECK(std::fabs(e + w / 0.6) <= kNarrow + 1e-12);
    DOUBLES_EQUAL(0.0, pp::rateChange(e, w, kNarrow), 0.0);
  }
}

TEST(PhasePlane, BeyondTheSwitchLineTheRateOfTheSwitchLine) {
  // e > 0.5°, at rest: the rate that brings the error back is -0.6 (e - 0.5°), at most the
  // rate line's 0.4 °/s.
  DOUBLES_EQUAL(-0.6 * 0.5 * kDeg, pp::rateChange(1.0 * kDeg, 0.0, kNarrow), kTol);
  DOUBLES_EQUAL(-0.6 * 0.05 * kDeg, pp::rateChange(0.55 * kDeg, 0.0, kNarrow), kTol);
  DOUBLES_EQUAL(-0.4 * kDeg, pp::rateChange(10.0 * kDeg, 0.0, kNarrow), kTol);
  // Moving away at 0.1 °/s from 1°: to the same rate, from +0.1.
  DOUBLES_EQUAL(-0.3 * kDeg - 0.1 * kDeg, pp::rateChange(1.0 * kDeg, 0.1 * kDeg, kNarrow), kTol);
  // Inside the deadband but heading out (e + w/0.6 = 0.2 + 0.5 > 0.5): the rate stopped.
  DOUBLES_EQUAL(-0.3 * kDeg, pp::rateChange(0.2 * kDeg, 0.3 * kDeg, kNarrow), kTol);
  // Past the line but already closing faster than the line's rate: no firing on that account.
  DOUBLES_EQUAL(0.0, pp::rateChange(3.0 * kDeg, -0.45 * kDeg, kNarrow), 0.0);
  // The wide deadband moves the lines out to 5°.
  DOUBLES_EQUAL(0.0, pp::rateChange(4.9 * kDeg, 0.0, 5.0 * kDeg), 0.0);
  DOUBLES_EQUAL(-0.6 * 0.5 * kDeg, pp::rateChange(5.5 * kDeg, 0.0, 5.0 * kDeg), kTol);
}

TEST(PhasePlane, OutsideTheRateLinesBackToTheRateLine) {
  // Closing at 0.6 °/s from -3° (past the lower switch line, faster than the line's rate):
  // the rate lines at ±0.5 °/s take it back to 0.4 °/s.
  DOUBLES_EQUAL(-0.2 * kDeg, pp::rateChange(-3.0 * kDeg, 0.6 * kDeg, kNarrow), kTol);
  DOUBLES_EQUAL(0.2 * kDeg, pp::rateChange(3.0 * kDeg, -0.6 * kDeg, kNarrow), kTol);
  // Between 0.4 and 0.5 °/s it coasts.
  DOUBLES_EQUAL(0.0, pp::rateChange(-3.0 * kDeg, 0.45 * kDeg, kNarrow), 0.0);
}

TEST(PhasePlane, OnTimeFromTheRateChangeAndItsClamps) {
  const double accel = 1.2 * kDeg;  // [rad/s²] about the csm's pitch couple
  // 0.03 °/s at 1.2 °/s²: 25 ms, 40 ticks; the plus couple for a positive change.
  const double dw = 0.03 * kDeg;
  const auto expected = static_cast<std::int32_t>(std::lround(ticksFor(dw, accel)));
  LONGS_EQUAL(40, expected);
  LONGS_EQUAL(expected, pp::onTicks(dw, accel));
  LONGS_EQUAL(-expected, pp::onTicks(-dw, accel));
  // 8.3 ms (13.3 ticks) is raised to the 14 ms minimum (23 ticks); 5 ms (8 ticks, below half
  // the minimum) is not fired.
  const double short_dw = 0.01 * kDeg;
  CHECK(ticksFor(short_dw, accel) > 11.5 && ticksFor(short_dw, accel) < 23.0);
  LONGS_EQUAL(23, pp::onTicks(short_dw, accel));
  LONGS_EQUAL(-23, pp::onTicks(-short_dw, accel));
  CHECK(ticksFor(0.006 * kDeg, accel) < 11.5);
  LONGS_EQUAL(0, pp::onTicks(0.006 * kDeg, accel));
  // 0.3 °/s needs 0.25 s: one period, 0.1 s (160 ticks), at most.
  LONGS_EQUAL(160, pp::onTicks(0.3 * kDeg, accel));
  LONGS_EQUAL(-160, pp::onTicks(-0.3 * kDeg, accel));
  // Nothing from what is not a number, or from a couple with no acceleration.
  LONGS_EQUAL(0, pp::onTicks(std::numeric_limits<double>::quiet_NaN(), accel));
  LONGS_EQUAL(0, pp::onTicks(dw, 0.0));
  LONGS_EQUAL(0, pp::onTicks(dw, std::numeric_limits<double>::infinity()));
}

TEST(PhasePlane, SignSymmetric) {
  for (int i = -20; i <= 20; ++i) {
    for (int j = -20; j <= 20; ++j) {
      const double e = 0.37 * i * kDeg;
      const double w = 0.041 * j * kDeg;
      for (const double db : {kNarrow, 5.0 * kDeg}) {
        const double dw = pp::rateChange(e, w, db);
        DOUBLES_EQUAL(-dw, pp::rateChange(-e, -w, db), 0.0);
        LONGS_EQUAL(-pp::onTicks(dw, 1.2 * kDeg), pp::onTicks(-dw, 1.2 * kDeg));
        // It never pushes the rate error away from zero past the rate line.
        CHECK(std::fabs(w + dw) <= std::fabs(w) || std::fabs(w + dw) <= 0.4 * kDeg + kTol);
      }
    }
  }
}

TEST(PhasePlane, CsmVehicleFiresTheAxisCoupleForItsOnTime) {
  acs::ComponentConfig config;
  config.controller = acs::csm::controllerConfig(acs::ErrorKind::Manifold);
  config.csm.jet_law = JetLaw::PhasePlane;
  CHECK(acs::CsmVehicle::validConfig(config));
  acs::CsmVehicle vehicle;
  vehicle.configure(config);
  // The A/C couple's axis and acceleration, from the jet table and the simplified inertia.
  const acs::Mat3 C = acs::coupleTorques(acs::jetTorques(rcs::nominalJets()), acs::RollQuads::AC);
  const Vec3 axis = C.col(1).normalized();
  const double accel = C.col(1).norm() / axis.dot(acs::inertiaSimplified() * axis);
  // 0.55° about that axis at rest: 0.03 °/s back, on the minus couple (A2 + C1).
  ControlOutput law;
  law.attitude_error = 0.55 * kDeg * axis;
  const acs::JetCommand command = vehicle.actuateLaw(law);
  const auto on = static_cast<std::uint16_t>(std::lround(ticksFor(0.03 * kDeg, accel)));
  CHECK(on >= 23 && on < 160);
  for (int j = 0; j < rcs::kJets; ++j) {
    const bool minus_couple = j == rcs::jetIndex(0, 2) || j == rcs::jetIndex(2, 1);
    LONGS_EQUAL(minus_couple ? on : 0, command.on_ticks[static_cast<std::size_t>(j)]);
  }
  // Inside the deadband: nothing; the PD law of the same output fires (its deadband is 6 N·m).
  law.attitude_error = 0.4 * kDeg * axis;
  for (const std::uint16_t t : vehicle.actuateLaw(law).on_ticks) {
    LONGS_EQUAL(0, t);
  }
  law.torque_B = 900.0 * axis;
  config.csm.jet_law = JetLaw::Pd;
  vehicle.configure(config);
  std::uint32_t fired = 0;
  for (const std::uint16_t t : vehicle.actuateLaw(law).on_ticks) {
    fired += t;
  }
  CHECK(fired > 0);
  // A law outside the enumeration is refused.
  config.csm.jet_law = static_cast<JetLaw>(3);
  CHECK_FALSE(acs::CsmVehicle::validConfig(config));
}
