// The csm gain set (fsw/README.md, "The csm gain set"): the numbers from the closed form of
// the derivation, and the law itself, evaluated by AttitudeController, staying linear and
// inside the jets' authority over the errors a 0.5°/s slew brings.
#include <cmath>

#include "acs/controller.hpp"
#include "acs/csm_gains.hpp"
#include "acs/jet_selection.hpp"
#include "acs/mass_properties.hpp"
#include "acs/rcs.hpp"
#include "acs/reference.hpp"
#include "acs/units.hpp"

// clang-format off
#include <CppUTest/TestHarness.h>  // last: its operator new macro breaks Eigen
// clang-format on

using acs::ControllerConfig;
using acs::ErrorKind;
using acs::kPi;
using acs::kRadPerDeg;
using acs::Vec3;
namespace csm = acs::csm;
namespace rcs = acs::rcs;

namespace {

// Closed forms: a couple is 2·F·R·cos 10°; a pure pitch or yaw torque needs the A/C (or B/D)
// couple at cos 7.25° of its torque, so it saturates at the couple / cos 7.25°.
const double kCouple = 2.0 * rcs::kThrust_N * rcs::kRadius_m * std::cos(10.0 * kRadPerDeg);
const Vec3 kAuthority(kCouple, kCouple / std::cos(7.25 * kRadPerDeg),
                      kCouple / std::cos(7.25 * kRadPerDeg));
const Vec3 kJ = acs::inertiaSimplified().diagonal();
const double kSlewRate = 0.5 * kRadPerDeg;
const double kSlewAccel = 0.05 * kRadPerDeg;

//! Yaw has the least acceleration: 1810.4 / 98637 = 0.01835 rad/s², less the slew's 8.7e-4.
double expectedOmegaN() { return (kAuthority.z() / kJ.z() - kSlewAccel) / (4.0 * 0.9 * kSlewRate); }

}  // namespace

TEST_GROUP(CsmGains){};

TEST(CsmGains, NumbersFollowTheDerivation) {
  DOUBLES_EQUAL(0.5565, expectedOmegaN(), 1e-4);
  for (ErrorKind kind : {ErrorKind::Manifold, ErrorKind::Euler}) {
    const ControllerConfig c = csm::controllerConfig(kind);
    CHECK(acs::validControllerConfig(c));
    CHECK(c.error == kind);
    CHECK(c.gains == acs::GainShape::Inertia);
    CHECK(c.feedback_linearization);
    CHECK(c.design_inertia == acs::DesignInertia::Simplified);
    const double omega_n = expectedOmegaN();
    DOUBLES_EQUAL(omega_n * omega_n, c.k_q, 1e-12);
    DOUBLES_EQUAL(2.0 * 0.9 * omega_n, c.k_w, 1e-12);
    CHECK(c.torque_limited);
    DOUBLES_EQUAL(0.0, (c.torque_limit_B - kAuthority).norm(), 1e-9);
  }
  DOUBLES_EQUAL(0.0, (csm::authority_B() - kAuthority).norm(), 1e-9);
  // The binding axis is yaw: pitch and roll have more acceleration to spare.
  CHECK(kAuthority.z() / kJ.z() < kAuthority.y() / kJ.y());
  CHECK(kAuthority.y() / kJ.y() < kAuthority.x() / kJ.x());
}

TEST(CsmGains, AWholeSlewRateOfErrorUsesHalfTheAuthorityLeftOnYaw) {
  // The body at rest on the reference's attitude while the reference moves at 0.5°/s and
  // accelerates at 0.05°/s² about a body axis: e_q = 0, e_w = -ω_s. The law asks
  // J (k_w ω_s + α_s): on yaw exactly ½ (L - J α_s) + J α_s, within L on every axis, and the
  // limit does not bite.
  acs::AttitudeController law;
  law.configure(csm::controllerConfig(ErrorKind::Manifold));
  for (int i = 0; i < 3; ++i) {
    acs::Reference ref;
    ref.omega_DN_D = kSlewRate * Vec3::Unit(i);
    ref.omega_dot_DN_D = kSlewAccel * Vec3::Unit(i);
    const Vec3 u = law.update(acs::Quat::Identity(), Vec3::Zero(), ref).torque_B;
    const double expected = kJ[i] * (2.0 * 0.9 * expectedOmegaN() * kSlewRate + kSlewAccel);
    DOUBLES_EQUAL(expected, u[i], 1e-9 * expected);
    CHECK(std::fabs(u[i]) < kAuthority[i]);
    if (i == 2) {
      DOUBLES_EQUAL(0.5 * (kAuthority.z() - kJ.z() * kSlewAccel) + kJ.z() * kSlewAccel, u[i],
                    1e-9 * expected);
    }
  }
}

TEST(CsmGains, TheLinearResponseToThatErrorNeverLeavesTheAuthority) {
  // With feedback linearization the error obeys ë = -k_q e - k_w ė; from (0, ω_s):
  // e(t) = ω_s/ω_d e^{-ζω_n t} sin(ω_d t). The PD part k_q e + k_w ė is largest at t = 0 for
  // ζ = 0.9, so the whole recovery stays linear; the attitude error peaks at a fraction of
  // a degree, well inside its own linear range.
  const ControllerConfig c = csm::controllerConfig(ErrorKind::Manifold);
  const double omega_n = std::sqrt(c.k_q);
  const double zeta = c.k_w / (2.0 * omega_n);
  const double omega_d = omega_n * std::sqrt(1.0 - zeta * zeta);
  double peak_demand = 0.0;
  double peak_error = 0.0;
  for (int n = 0; n <= 60000; ++n) {  // 60 s at 1 ms
    const double t = 1e-3 * n;
    const double decay = std::exp(-zeta * omega_n * t);
    const double e = kSlewRate / omega_d * decay * std::sin(omega_d * t);
    const double e_dot = kSlewRate * decay *
                         (std::cos(omega_d * t) - zeta * omega_n / omega_d * std::sin(omega_d * t));
    peak_demand = std::fmax(peak_demand, std::fabs(c.k_q * e + c.k_w * e_dot));
    peak_error = std::fmax(peak_error, std::fabs(e));
  }
  DOUBLES_EQUAL(c.k_w * kSlewRate, peak_demand, 1e-12);
  for (int i = 0; i < 3; ++i) {
    CHECK(kJ[i] * (peak_demand + kSlewAccel) <= kAuthority[i]);
    // The attitude error alone would saturate at (L/J - α_s) / k_q: 3.3° on yaw.
    CHECK(peak_error < 0.25 * (kAuthority[i] / kJ[i] - kSlewAccel) / c.k_q);
  }
  // Peak at ω_d t = atan(√(1-ζ²)/ζ): ω_s/ω_n · exp(-ζ/√(1-ζ²) · atan(√(1-ζ²)/ζ)) = 0.354°
  // (sampled at 1 ms on a flat top: to ~1e-9 rad).
  const double root = std::sqrt(1.0 - zeta * zeta);
  const double closed = kSlewRate / omega_n * std::exp(-zeta / root * std::atan(root / zeta));
  DOUBLES_EQUAL(closed, peak_error, 1e-9);
  DOUBLES_EQUAL(0.354, peak_error / kRadPerDeg, 0.001);
}

TEST(CsmGains, TheDeadbandIsAboutOneCountOfYawAttitudeError) {
  // The jets' deadband is what the law asks for one CDU count of attitude error on the axis
  // of the largest inertia, to 10 %: demands at the sensor's resolution do not fire jets.
  const ControllerConfig c = csm::controllerConfig(ErrorKind::Manifold);
  const double one_count = c.k_q * kJ.z() * 2.0 * kPi / 32768.0;
  DOUBLES_EQUAL(1.0, acs::JetSelectionConfig{}.deadband_Nm / one_count, 0.1);
}

TEST(CsmGains, SlewsAreTrapezoidsAtHalfADegreePerSecond) {
  const acs::ReferenceConfig r = csm::referenceConfig();
  CHECK(acs::validReferenceConfig(r));
  CHECK(r.kind == acs::ReferenceKind::Slew);
  CHECK(r.profile == acs::SlewProfile::Trapezoid);
  DOUBLES_EQUAL(kSlewRate, r.slew_rate_max, 0.0);
  DOUBLES_EQUAL(kSlewAccel, r.slew_accel_max, 0.0);
  acs::ReferenceGenerator gen;
  gen.configure(r);
  acs::Reference target;
  target.q_ND = acs::Quat(Eigen::AngleAxisd(129.0 * kRadPerDeg, Vec3(1, 2, 3).normalized()));
  gen.command(target, acs::Quat::Identity(), 0.0);
  DOUBLES_EQUAL(268.0, gen.slewDuration(), 1e-9);  // 129/0.5 + 0.5/0.05
}
