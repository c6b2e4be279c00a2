// The FSW component against the rules of SPEC §7: configuration, modes, input validation,
// counters and fault bits, gimbal flags, reset and telemetry. Torques are compared with an
// AttitudeController (tested on its own in test_controller) fed the same inputs.
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "acs/component.hpp"
#include "acs/so3.hpp"

// clang-format off
#include <CppUTest/TestHarness.h>  // last: its operator new macro breaks Eigen
// clang-format on

using acs::AttitudeControlComponent;
using acs::AttitudeController;
using acs::ComponentConfig;
using acs::ErrorKind;
using acs::Mode;
using acs::Quat;
using acs::Reference;
using acs::ReferenceKind;
using acs::StateIn;
using acs::Status;
using StepOut = acs::AttitudeControlComponent::Out;
using acs::TargetIn;
using acs::Vec3;
namespace fault = acs::fault;

namespace {

constexpr double kH = 1.0 / 50.0;  // [s] control period (§2)
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDeg = 3.14159265358979323846 / 180.0;
// The component renormalizes q, which may move it by an ulp; the law then amplifies
// relative errors by a few: 1e-12 of the torque's size is a safe bound.
constexpr double kRelTol = 1e-12;

template <typename A, typename B>
double maxAbsDiff(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b) {
  return (a - b).cwiseAbs().maxCoeff();
}
#define CHECK_VEC_REL(expected, actual) \
  DOUBLES_EQUAL(0.0, maxAbsDiff(expected, actual), kRelTol*(expected).norm())

Quat axisAngle(double angle, const Vec3& axis) {
  return Quat(Eigen::AngleAxisd(angle, axis.normalized()));
}

Quat fromEuler321Deg(double roll, double pitch, double yaw) {
  return Quat(Eigen::AngleAxisd(yaw * kDeg, Vec3::UnitZ()) *
              Eigen::AngleAxisd(pitch * kDeg, Vec3::UnitY()) *
              Eigen::AngleAxisd(roll * kDeg, Vec3::UnitX()));
}

StateIn state(std::uint64_t k, const Quat& q, const Vec3& omega = Vec3::Zero()) {
  StateIn s;
  s.run = 7;
  s.step = k;
  s.t_s = static_cast<double>(k) * kH;  // a product, never accumulated (§2)
  s.q_NB = q;
  s.omega_BN_B = omega;
  return s;
}

TargetIn target(const Quat& q_d, const Vec3& omega_d = Vec3::Zero(),
                const Vec3& omega_dot_d = Vec3::Zero()) {
  TargetIn t;
  t.seq = 1;
  t.q_ND = q_d;
  t.omega_DN_D = omega_d;
  t.omega_dot_DN_D = omega_dot_d;
  return t;
}

Reference referenceOf(const TargetIn& t) {
  Reference r;
  r.q_ND = t.q_ND.normalized();
  r.omega_DN_D = t.omega_DN_D;
  r.omega_dot_DN_D = t.omega_dot_DN_D;
  return r;
}

ComponentConfig configFor(ErrorKind kind, ReferenceKind reference = ReferenceKind::Step) {
  ComponentConfig c{};
  c.controller.error = kind;
  c.reference.kind = reference;
  return c;
}

//! The law's output for the same inputs, by an AttitudeController of its own.
acs::ControlOutput lawOutput(const ComponentConfig& c, const StateIn& s, const Reference& ref) {
  AttitudeController law;
  law.configure(c.controller);
  return law.update(s.q_NB.normalized(), s.omega_BN_B, ref);
}

bool has(const StepOut& out, std::uint32_t bit) { return (out.telemetry.faults & bit) != 0; }

//! A configured component whose every output is checked for a finite torque (§5, §7).
struct Harness {
  explicit Harness(const ComponentConfig& c = ComponentConfig{}) : config(c) {
    CHECK(fsw.configure(c) == Status::Ok);
  }
  StepOut step(const StateIn* s, const TargetIn* t = nullptr) {
    const StepOut out = fsw.step(s, t);
    CHECK(out.command.torque_B.allFinite());
    CHECK(out.telemetry.torque_B == out.command.torque_B);
    return out;
  }
  StepOut step(const StateIn& s, const TargetIn* t = nullptr) { return step(&s, t); }
  StepOut missing() { return step(nullptr); }

  ComponentConfig config;
  AttitudeControlComponent fsw;
};

// A nominal state and target used by most tests: 0.6 rad apart, body turning.
const Quat kQ0 = axisAngle(0.5, Vec3(0.2, -0.5, 0.8));
const Vec3 kOmega0(0.01, -0.02, 0.005);  // [rad/s]
const TargetIn kTarget = target(axisAngle(0.6, Vec3(1.0, 0.3, -0.2)) * kQ0);
const TargetIn kOtherTarget = target(axisAngle(1.5, Vec3(0.0, 1.0, 0.0)), Vec3(0.01, 0.0, 0.0));

//! Every kind of invalid state of §7, made from a good one.
std::vector<StateIn> invalidVariants(const StateIn& good) {
  std::vector<StateIn> out;
  const auto add = [&](auto edit) {
    StateIn s = good;
    edit(s);
    out.push_back(s);
  };
  for (double bad : {kNaN, kInf, -kInf}) {
    add([&](StateIn& s) { s.t_s = bad; });
    for (int i = 0; i < 4; ++i) {
      add([&](StateIn& s) { s.q_NB.coeffs()[i] = bad; });
    }
    for (int i = 0; i < 3; ++i) {
      add([&](StateIn& s) { s.omega_BN_B[i] = bad; });
    }
  }
  for (double scale : {1.0011, 0.9989, 0.0}) {  // |‖q‖ - 1| = 1.1e-3 (> 1e-3) and 1
    add([&](StateIn& s) { s.q_NB.coeffs() *= scale; });
  }
  add([&](StateIn& s) { s.omega_BN_B = Vec3(6.0, 8.0, 0.0) * (1.0 + 1e-9); });  // |ω| > 10
  return out;
}

//! Every kind of invalid target of §7 (and the implementation's rate bounds).
std::vector<TargetIn> invalidTargets(const TargetIn& good) {
  std::vector<TargetIn> out;
  const auto add = [&](auto edit) {
    TargetIn t = good;
    edit(t);
    out.push_back(t);
  };
  for (double bad : {kNaN, kInf}) {
    for (int i = 0; i < 4; ++i) {
      add([&](TargetIn& t) { t.q_ND.coeffs()[i] = bad; });
    }
    for (int i = 0; i < 3; ++i) {
      add([&](TargetIn& t) { t.omega_DN_D[i] = bad; });
      add([&](TargetIn& t) { t.omega_dot_DN_D[i] = bad; });
    }
  }
  for (double scale : {0.0, 0.49}) {  // ‖q_d‖ < 0.5
    add([&](TargetIn& t) { t.q_ND.coeffs() *= scale; });
  }
  // ComponentLimits: |ω_d| <= kMaxRate, |ω̇_d| <= kMaxTargetAccel.
  add([&](TargetIn& t) { t.omega_DN_D = Vec3(0.0, 10.001, 0.0); });
  add([&](TargetIn& t) { t.omega_dot_DN_D = Vec3(0.0, 0.0, -10.001); });
  return out;
}

void checkSameOutput(const StepOut& a, const StepOut& b) {
  CHECK(a.answered == b.answered);
  CHECK(a.command.torque_B == b.command.torque_B);
  UNSIGNED_LONGS_EQUAL(a.command.step, b.command.step);
  const acs::Telemetry& ta = a.telemetry;
  const acs::Telemetry& tb = b.telemetry;
  ENUMS_EQUAL_INT(ta.mode, tb.mode);
  UNSIGNED_LONGS_EQUAL(ta.faults, tb.faults);
  CHECK(ta.attitude_error == tb.attitude_error && ta.rate_error == tb.rate_error);
  CHECK(ta.error_angle == tb.error_angle);
  UNSIGNED_LONGS_EQUAL(ta.rejected_states, tb.rejected_states);
  UNSIGNED_LONGS_EQUAL(ta.rejected_targets, tb.rejected_targets);
  UNSIGNED_LONGS_EQUAL(ta.stale_steps, tb.stale_steps);
}

}  // namespace

TEST_GROUP(ComponentConfig){};

TEST(ComponentConfig, ReportsWhichPartIsInvalidAndKeepsTheOldConfiguration) {
  AttitudeControlComponent fsw;
  // Not configured yet: flagged, zero torque.
  const StateIn s = state(0, kQ0, kOmega0);
  StepOut out = fsw.step(&s, &kTarget);
  CHECK((out.telemetry.faults & fault::kNotConfigured) != 0);
  CHECK(out.command.torque_B == Vec3::Zero());

  ComponentConfig bad_controller{};
  bad_controller.controller.k_w = kNaN;
  ComponentConfig bad_reference = configFor(ErrorKind::Manifold, ReferenceKind::Slew);
  bad_reference.reference.slew_accel_max = 0.0;
  CHECK(fsw.configure(bad_controller) == Status::InvalidController);
  CHECK(fsw.configure(bad_reference) == Status::InvalidReference);

  CHECK(fsw.configure(configFor(ErrorKind::Euler)) == Status::Ok);
  CHECK(fsw.configure(bad_controller) == Status::InvalidController);
  CHECK(fsw.configure(bad_reference) == Status::InvalidReference);
  CHECK(fsw.config().controller.error == ErrorKind::Euler);
  CHECK(fsw.config().reference.kind == ReferenceKind::Step);
  out = fsw.step(&s, nullptr);
  CHECK((out.telemetry.faults & fault::kNotConfigured) == 0);
}

TEST_GROUP(ComponentModes){};

TEST(ComponentModes, StandbyHoldsTheFirstValidAttitudeAtZeroRate) {
  Harness h;
  StepOut out = h.step(state(0, kQ0));
  ENUMS_EQUAL_INT(Mode::Standby, out.telemetry.mode);
  // At the hold attitude at rest the only torque is rounding of a zero error.
  DOUBLES_EQUAL(0.0, out.command.torque_B.norm(), 1e-9);
  Reference hold;
  hold.q_ND = kQ0;
  const Vec3 small_rate(0.001, 0.002, -0.001);
  const Quat moved[] = {kQ0 * axisAngle(0.05, Vec3(0.0, 1.0, 1.0)),
                        kQ0 * axisAngle(0.1, Vec3(-1.0, 0.2, 0.0))};
  for (std::uint64_t k = 1; k <= 2; ++k) {
    const StateIn s = state(k, moved[k - 1], small_rate);
    out = h.step(s);
    ENUMS_EQUAL_INT(Mode::Standby, out.telemetry.mode);
    CHECK_VEC_REL(lawOutput(h.config, s, hold).torque_B, out.command.torque_B);
    // Restoring: pushes back toward the first attitude, not toward the previous one.
    CHECK(out.command.torque_B.dot(acs::minus(s.q_NB, kQ0)) < 0.0);
  }
}

TEST(ComponentModes, ATargetSwitchesToTrack) {
  Harness h;
  h.step(state(0, kQ0, kOmega0));
  const StateIn s = state(1, kQ0, kOmega0);
  const StepOut out = h.step(s, &kTarget);
  ENUMS_EQUAL_INT(Mode::Track, out.telemetry.mode);
  CHECK_VEC_REL(lawOutput(h.config, s, referenceOf(kTarget)).torque_B, out.command.torque_B);
}

TEST(ComponentModes, FiveConsecutiveBadOrMissingStatesEnterSafeWithRateDamping) {
  // 'B' an invalid state, 'M' a missing one: they count together.
  const char* const patterns[] = {"MMMMM", "BBBBB", "MBMBM", "BMMBB"};
  for (const char* pattern : patterns) {
    Harness h;
    const StepOut first = h.step(state(0, kQ0, kOmega0), &kTarget);
    for (std::uint64_t i = 0; i < 5; ++i) {
      StateIn bad = state(i + 1, kQ0, kOmega0);
      bad.omega_BN_B.x() = kNaN;
      const StepOut out = pattern[i] == 'M' ? h.missing() : h.step(bad);
      if (i < 4) {
        ENUMS_EQUAL_INT(Mode::Track, out.telemetry.mode);
        CHECK(out.command.torque_B == first.command.torque_B);  // held
      } else {
        ENUMS_EQUAL_INT(Mode::Safe, out.telemetry.mode);
        CHECK_VEC_REL(Vec3(-100000.0 * kOmega0), out.command.torque_B);  // -K_w ω_last
      }
    }
    const StepOut later = h.missing();
    ENUMS_EQUAL_INT(Mode::Safe, later.telemetry.mode);
    CHECK_VEC_REL(Vec3(-100000.0 * kOmega0), later.command.torque_B);
  }
}

TEST(ComponentModes, SafeWithoutAnyValidStateCommandsZeroTorque) {
  Harness h;
  StateIn bad = state(0, kQ0, kOmega0);
  bad.t_s = kNaN;
  StepOut out = h.step(bad, &kTarget);
  for (int i = 0; i < 4; ++i) {
    out = h.missing();
  }
  ENUMS_EQUAL_INT(Mode::Safe, out.telemetry.mode);
  CHECK(out.command.torque_B == Vec3::Zero());
}

TEST(ComponentModes, SafeEndsAfterExactlyThreeConsecutiveValidStates) {
  for (bool with_target : {true, false}) {
    Harness h;
    std::uint64_t k = 0;
    h.step(state(k++, kQ0, kOmega0), with_target ? &kTarget : nullptr);
    for (int i = 0; i < 5; ++i) {
      h.missing();
    }
    // Two valid states, a missing one, then the count starts again.
    const Vec3 rates[] = {Vec3(0.02, 0.0, 0.0), Vec3(0.0, -0.03, 0.01), Vec3(0.0, 0.0, 0.04)};
    for (const Vec3& rate : {rates[0], rates[1]}) {
      const StepOut out = h.step(state(k++, kQ0, rate));
      ENUMS_EQUAL_INT(Mode::Safe, out.telemetry.mode);
      CHECK_VEC_REL(Vec3(-100000.0 * rate), out.command.torque_B);  // on the newest valid rate
    }
    ENUMS_EQUAL_INT(Mode::Safe, h.missing().telemetry.mode);
    for (int i = 0; i < 3; ++i) {
      const StateIn s = state(k++, kQ0, rates[i]);
      const StepOut out = h.step(s);
      const Mode expected = i < 2 ? Mode::Safe : (with_target ? Mode::Track : Mode::Standby);
      ENUMS_EQUAL_INT(expected, out.telemetry.mode);
      if (i == 2) {
        Reference ref = referenceOf(kTarget);
        if (!with_target) {
          ref = Reference{};
          ref.q_ND = kQ0;  // the first valid attitude since reset
        }
        CHECK_VEC_REL(lawOutput(h.config, s, ref).torque_B, out.command.torque_B);
      }
    }
  }
}

TEST_GROUP(ComponentInputs){};

TEST(ComponentInputs, InvalidStatesAreRejectedCountedAndHoldTheTorque) {
  const std::vector<StateIn> variants =
      invalidVariants(state(1, kQ0 * axisAngle(0.1, Vec3::UnitX()), Vec3(0.03, 0.0, -0.01)));
  for (const StateIn& bad : variants) {
    Harness h;
    const StepOut first = h.step(state(0, kQ0, kOmega0), &kTarget);
    // A new target with the bad state does not change the held torque either.
    const StepOut out = h.step(bad, &kOtherTarget);
    CHECK(out.answered);  // answered, with the held torque
    CHECK(has(out, fault::kStateRejected));
    UNSIGNED_LONGS_EQUAL(1, out.telemetry.rejected_states);
    CHECK(out.command.torque_B == first.command.torque_B);
    ENUMS_EQUAL_INT(Mode::Track, out.telemetry.mode);
    // The next valid state is used normally, with the new target; the counter keeps its value.
    const StateIn next = state(2, kQ0, kOmega0);
    const StepOut after = h.step(next);
    CHECK_FALSE(has(after, fault::kStateRejected));
    UNSIGNED_LONGS_EQUAL(1, after.telemetry.rejected_states);
    CHECK_VEC_REL(lawOutput(h.config, next, referenceOf(kOtherTarget)).torque_B,
                  after.command.torque_B);
  }
}

TEST(ComponentInputs, AnInvalidFirstStateIsNotHeld) {
  Harness h;
  StateIn bad = state(0, axisAngle(2.0, Vec3::UnitZ()));
  bad.q_NB.coeffs() *= 2.0;
  h.step(bad);
  const StepOut out = h.step(state(1, kQ0));
  // STANDBY holds the first *valid* attitude: no torque at it at rest.
  DOUBLES_EQUAL(0.0, out.command.torque_B.norm(), 1e-9);
}

TEST(ComponentInputs, NearUnitQuaternionsAreRenormalizedAndBoundaryRatesAccepted) {
  // Both error kinds and a moving target, so that R(q) and the Euler angles, which are not
  // scale-invariant like Log, see the norm.
  const Quat q = kQ0 * axisAngle(0.3, Vec3(0.0, 1.0, -1.0));
  const Vec3 rates[] = {kOmega0, Vec3(6.0, 8.0, 0.0)};  // |ω| = 10 exactly is allowed
  for (ErrorKind kind : {ErrorKind::Manifold, ErrorKind::Euler}) {
    for (double scale : {1.0 + 0.9e-3, 1.0 - 0.9e-3}) {
      for (const Vec3& rate : rates) {
        Harness scaled(configFor(kind));
        Harness unit(configFor(kind));
        StateIn s = state(0, q, rate);
        const StepOut reference = unit.step(s, &kOtherTarget);
        s.q_NB.coeffs() *= scale;
        const StepOut out = scaled.step(s, &kOtherTarget);
        CHECK(out.telemetry.faults == 0);
        CHECK_VEC_REL(reference.command.torque_B, out.command.torque_B);
        CHECK_VEC_REL(reference.telemetry.attitude_error, out.telemetry.attitude_error);
      }
    }
  }
}

TEST(ComponentInputs, StatesNotNewerThanTheLastAcceptedAreIgnored) {
  Harness h;
  h.step(state(4, kQ0, kOmega0), &kTarget);
  const StepOut accepted = h.step(state(5, kQ0, kOmega0));
  std::uint32_t ignored = 0;
  // A duplicate, an older step, and a bad state that is also old: all ignored. Ten of them
  // are neither invalid nor missing, so they do not lead to SAFE.
  for (int round = 0; round < 10; ++round) {
    StateIn stale = state(round % 2 == 0 ? 5 : 3, axisAngle(1.0, Vec3::UnitY()));
    if (round == 9) {
      stale.q_NB.coeffs() *= kNaN;
    }
    const StepOut out = h.step(stale);
    CHECK_FALSE(out.answered);
    CHECK(has(out, fault::kStateIgnored));
    CHECK_FALSE(has(out, fault::kStateRejected));
    UNSIGNED_LONGS_EQUAL(++ignored, out.telemetry.rejected_states);
    CHECK(out.telemetry.torque_B == accepted.telemetry.torque_B);
    ENUMS_EQUAL_INT(Mode::Track, out.telemetry.mode);
  }
  const StateIn next = state(6, kQ0 * axisAngle(0.2, Vec3::UnitZ()), kOmega0);
  const StepOut out = h.step(next);
  CHECK(out.answered && out.telemetry.faults == 0);
  CHECK_VEC_REL(lawOutput(h.config, next, referenceOf(kTarget)).torque_B, out.command.torque_B);
}

TEST(ComponentInputs, MissingStatesAreCountedAsStale) {
  Harness h;
  const StepOut first = h.step(state(0, kQ0, kOmega0), &kTarget);
  for (std::uint32_t n = 1; n <= 3; ++n) {
    const StepOut out = h.missing();
    CHECK_FALSE(out.answered);
    CHECK(has(out, fault::kStateMissing));
    UNSIGNED_LONGS_EQUAL(n, out.telemetry.stale_steps);
    UNSIGNED_LONGS_EQUAL(0, out.telemetry.rejected_states);
    CHECK(out.command.torque_B == first.command.torque_B);
  }
}

TEST(ComponentInputs, InvalidTargetsAreRejectedAndThePreviousKept) {
  const StateIn s0 = state(0, kQ0, kOmega0);
  const StateIn s1 = state(1, kQ0 * axisAngle(0.05, Vec3::UnitX()), kOmega0);
  Harness reference;
  reference.step(s0, &kTarget);
  const StepOut kept = reference.step(s1);
  for (const TargetIn& bad : invalidTargets(kOtherTarget)) {
    Harness h;
    h.step(s0, &kTarget);
    const StepOut out = h.step(s1, &bad);
    CHECK(has(out, fault::kTargetRejected));
    UNSIGNED_LONGS_EQUAL(1, out.telemetry.rejected_targets);
    CHECK(out.command.torque_B == kept.command.torque_B);
    ENUMS_EQUAL_INT(Mode::Track, out.telemetry.mode);
    // Before any target a rejected one leaves the component in STANDBY.
    Harness fresh;
    const StepOut standby = fresh.step(s0, &bad);
    ENUMS_EQUAL_INT(Mode::Standby, standby.telemetry.mode);
    UNSIGNED_LONGS_EQUAL(1, standby.telemetry.rejected_targets);
  }
}

TEST(ComponentInputs, ATargetOfNormAtLeastHalfIsNormalized) {
  TargetIn scaled = kTarget;
  scaled.q_ND.coeffs() *= 0.6;
  Harness h;
  Harness unit;
  const StepOut out = h.step(state(0, kQ0, kOmega0), &scaled);
  CHECK(out.telemetry.faults == 0);
  CHECK_VEC_REL(unit.step(state(0, kQ0, kOmega0), &kTarget).command.torque_B, out.command.torque_B);
}

TEST_GROUP(ComponentTelemetry){};

TEST(ComponentTelemetry, MatchesTheControlLawForTheSameInputs) {
  const TargetIn moving = target(kTarget.q_ND, Vec3(0.01, -0.02, 0.015), Vec3(0.001, 0.0, -0.002));
  for (ErrorKind kind : {ErrorKind::Manifold, ErrorKind::Euler}) {
    Harness h(configFor(kind));
    for (std::uint64_t k = 0; k < 50; ++k) {
      // An arbitrary tumble through large angles, including pitch near 90°.
      const double t = static_cast<double>(k) * kH;
      const Quat q = fromEuler321Deg(100.0 * t, 95.0 * std::sin(2.0 * t), -60.0 * t);
      const StateIn s = state(k, q, Vec3(0.1 * std::cos(t), -0.05, 0.2 * t));
      const StepOut out = h.step(s, k == 0 ? &moving : nullptr);
      const acs::ControlOutput law = lawOutput(h.config, s, referenceOf(moving));
      CHECK(out.answered);
      UNSIGNED_LONGS_EQUAL(7, out.command.run);
      UNSIGNED_LONGS_EQUAL(k, out.command.step);
      UNSIGNED_LONGS_EQUAL(k, out.telemetry.step);
      CHECK_VEC_REL(law.attitude_error, out.telemetry.attitude_error);
      CHECK_VEC_REL(law.rate_error, out.telemetry.rate_error);
      DOUBLES_EQUAL(law.error_angle, out.telemetry.error_angle, kRelTol * law.error_angle);
      CHECK_VEC_REL(law.torque_B, out.command.torque_B);
    }
  }
}

TEST(ComponentTelemetry, GimbalFlagsFollowTheMeasuredPitch) {
  const double pitches_deg[] = {0.0, 69.0, 70.5, 84.0, 85.5, 89.999, 90.0};
  for (ErrorKind kind : {ErrorKind::Manifold, ErrorKind::Euler}) {
    for (double sign : {1.0, -1.0}) {
      for (double pitch_deg : pitches_deg) {
        Harness h(configFor(kind));
        const StateIn s = state(0, fromEuler321Deg(-20.0, sign * pitch_deg, 35.0), kOmega0);
        // A target at gimbal lock too: the Euler law must stay finite (checked by Harness).
        const TargetIn locked = target(fromEuler321Deg(10.0, 90.0, 0.0));
        const StepOut out = h.step(s, &locked);
        CHECK(has(out, fault::kGimbalWarning) == (pitch_deg > 70.0));
        CHECK(has(out, fault::kGimbalAlarm) == (pitch_deg > 85.0));
      }
    }
  }
}

TEST(ComponentTelemetry, SlewReferenceStartsFromTheAttitudeAtCommandTime) {
  const ComponentConfig config = configFor(ErrorKind::Manifold, ReferenceKind::Slew);
  Harness h(config);
  const StateIn s0 = state(10, kQ0);
  StepOut out = h.step(s0, &kTarget);
  DOUBLES_EQUAL(0.0, out.telemetry.error_angle, 1e-12);  // q_d(t_0) = q_0
  acs::ReferenceGenerator slew;
  slew.configure(config.reference);
  slew.command(referenceOf(kTarget), kQ0, s0.t_s);
  const std::uint64_t end = 10 + static_cast<std::uint64_t>(slew.slewDuration() / kH) + 1;
  for (std::uint64_t k : {std::uint64_t{11}, 10 + (end - 10) / 3, end}) {
    const StateIn s = state(k, kQ0, kOmega0);
    out = h.step(s);
    CHECK_VEC_REL(lawOutput(config, s, slew.at(s.t_s)).torque_B, out.command.torque_B);
  }
  DOUBLES_EQUAL(acs::angleBetween(kQ0, kTarget.q_ND), out.telemetry.error_angle, 1e-12);
}

TEST(ComponentTelemetry, ResetReturnsToTheJustConfiguredState) {
  Harness used(configFor(ErrorKind::Euler));
  // Some history: a target, states, a bad target, SAFE, counters.
  used.step(state(0, kQ0, kOmega0), &kTarget);
  TargetIn bad = kTarget;
  bad.q_ND.coeffs() *= 0.0;
  used.step(state(1, kQ0, kOmega0), &bad);
  used.step(state(1, kQ0, kOmega0));
  for (int i = 0; i < 6; ++i) {
    used.missing();
  }
  ENUMS_EQUAL_INT(Mode::Safe, used.fsw.mode());
  used.fsw.reset();
  ENUMS_EQUAL_INT(Mode::Standby, used.fsw.mode());
  CHECK(used.fsw.config().controller.error == ErrorKind::Euler);

  // From here both must behave identically, starting again at step 0.
  Harness fresh(configFor(ErrorKind::Euler));
  const Quat q1 = axisAngle(1.0, Vec3(0.3, 0.3, 0.9));
  for (std::uint64_t k = 0; k < 8; ++k) {
    const StateIn s = state(k, k < 2 ? q1 : kQ0, k == 0 ? Vec3::Zero() : kOmega0);
    const TargetIn* t = k == 3 ? &kTarget : nullptr;
    const StepOut a = k == 5 ? used.missing() : used.step(s, t);
    const StepOut b = k == 5 ? fresh.missing() : fresh.step(s, t);
    checkSameOutput(b, a);
    if (k == 0) {
      CHECK(a.telemetry.faults == 0 && a.telemetry.rejected_targets == 0);
      ENUMS_EQUAL_INT(Mode::Standby, a.telemetry.mode);
      DOUBLES_EQUAL(0.0, a.command.torque_B.norm(), 1e-9);  // holds the new first attitude
    }
  }
}
