// The FSW component against its contract (fsw/README.md, "Validation and modes"):
// configuration, modes, input validation, counters and fault bits, gimbal flags, reset and
// telemetry. Torques are compared with an AttitudeController (tested on its own in
// test_controller) fed the same inputs.
#include <cmath>
#include <cstdint>
#include <vector>

#include "acs/component.hpp"
#include "acs/so3.hpp"
#include "support/inputs.hpp"
#include "support/rotations.hpp"

#include "support/component_tester.hpp"  // last: it includes CppUTest

using acs::AttitudeControlComponent;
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
using acs::test::axisAngle;
using acs::test::componentConfig;
using acs::test::euler321Deg;
using acs::test::kH;
using acs::test::kInf;
using acs::test::kNaN;
using acs::test::referenceOf;
using acs::test::restAt;
using acs::test::stateAt;
using acs::test::targetAt;
namespace fault = acs::fault;

namespace {

// The component renormalizes q, which may move it by an ulp; the law then amplifies
// relative errors by a few: 1e-12 of the torque's size is a safe bound.
constexpr double kRelTol = 1e-12;

//! The law's output for a state, as the component sees it (renormalized).
acs::ControlOutput lawOutput(const ComponentConfig& c, const StateIn& s, const Reference& ref) {
  return acs::test::lawOutput(c.controller, s.q_NB.normalized(), s.omega_BN_B, ref);
}

//! Every output is checked for a finite torque that the telemetry reports.
using Harness = acs::test::ComponentTester<AttitudeControlComponent>;

// A nominal state and target used by most tests: 0.6 rad apart, body turning.
const Quat kQ0 = axisAngle(0.5, Vec3(0.2, -0.5, 0.8));
const Vec3 kOmega0(0.01, -0.02, 0.005);  // [rad/s]
const TargetIn kTarget = targetAt(axisAngle(0.6, Vec3(1.0, 0.3, -0.2)) * kQ0);
const TargetIn kOtherTarget = targetAt(axisAngle(1.5, Vec3(0.0, 1.0, 0.0)), Vec3(0.01, 0.0, 0.0));

//! Every kind of invalid state of the contract, made from a good one.
std::vector<StateIn> invalidVariants(const StateIn& good) {
  acs::test::Variants<StateIn> out(good);
  const auto add = [&](auto edit) { out.add(edit); };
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
  return out.all();
}

//! Every kind of invalid target of the contract (and the implementation's rate bounds).
std::vector<TargetIn> invalidTargets(const TargetIn& good) {
  acs::test::Variants<TargetIn> out(good);
  const auto add = [&](auto edit) { out.add(edit); };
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
  return out.all();
}

}  // namespace

TEST_GROUP(ComponentConfig){};

TEST(ComponentConfig, ReportsWhichPartIsInvalidAndKeepsTheOldConfiguration) {
  AttitudeControlComponent fsw;
  // Not configured yet: flagged, zero torque.
  const StateIn s = stateAt(0, kQ0, kOmega0);
  StepOut out = fsw.step(&s, &kTarget);
  CHECK_FAULT(out, fault::kNotConfigured);
  CHECK(out.command.torque_B == Vec3::Zero());

  ComponentConfig bad_controller{};
  bad_controller.controller.k_w = kNaN;
  ComponentConfig bad_reference = componentConfig(ErrorKind::Manifold, ReferenceKind::Slew);
  bad_reference.reference.slew_accel_max = 0.0;
  CHECK(fsw.configure(bad_controller) == Status::InvalidController);
  CHECK(fsw.configure(bad_reference) == Status::InvalidReference);

  CHECK(fsw.configure(componentConfig(ErrorKind::Euler)) == Status::Ok);
  CHECK(fsw.configure(bad_controller) == Status::InvalidController);
  CHECK(fsw.configure(bad_reference) == Status::InvalidReference);
  CHECK(fsw.config().controller.error == ErrorKind::Euler);
  CHECK(fsw.config().reference.kind == ReferenceKind::Step);
  out = fsw.step(&s, nullptr);
  CHECK_NO_FAULT(out, fault::kNotConfigured);
}

TEST_GROUP(ComponentModes){};

TEST(ComponentModes, StandbyHoldsTheFirstValidAttitudeAtZeroRate) {
  Harness h;
  StepOut out = h.step(stateAt(0, kQ0));
  CHECK_MODE(out, Mode::Standby);
  // At the hold attitude at rest the only torque is rounding of a zero error.
  DOUBLES_EQUAL(0.0, out.command.torque_B.norm(), 1e-9);
  const Reference hold = restAt(kQ0);
  const Vec3 small_rate(0.001, 0.002, -0.001);
  const Quat moved[] = {kQ0 * axisAngle(0.05, Vec3(0.0, 1.0, 1.0)),
                        kQ0 * axisAngle(0.1, Vec3(-1.0, 0.2, 0.0))};
  for (std::uint64_t k = 1; k <= 2; ++k) {
    const StateIn s = stateAt(k, moved[k - 1], small_rate);
    out = h.step(s);
    CHECK_MODE(out, Mode::Standby);
    CHECK_TORQUE_REL(out, lawOutput(h.config(), s, hold).torque_B, kRelTol);
    // Restoring: pushes back toward the first attitude, not toward the previous one.
    CHECK(out.command.torque_B.dot(acs::minus(s.q_NB, kQ0)) < 0.0);
  }
}

TEST(ComponentModes, ATargetSwitchesToTrack) {
  Harness h;
  h.step(stateAt(0, kQ0, kOmega0));
  const StateIn s = stateAt(1, kQ0, kOmega0);
  const StepOut out = h.step(s, &kTarget);
  CHECK_MODE(out, Mode::Track);
  CHECK_TORQUE_REL(out, lawOutput(h.config(), s, referenceOf(kTarget)).torque_B, kRelTol);
}

TEST(ComponentModes, FiveConsecutiveBadOrMissingStatesEnterSafeWithRateDamping) {
  // 'B' an invalid state, 'M' a missing one: they count together.
  const char* const patterns[] = {"MMMMM", "BBBBB", "MBMBM", "BMMBB"};
  for (const char* pattern : patterns) {
    Harness h;
    const StepOut first = h.step(stateAt(0, kQ0, kOmega0), &kTarget);
    for (std::uint64_t i = 0; i < 5; ++i) {
      StateIn bad = stateAt(i + 1, kQ0, kOmega0);
      bad.omega_BN_B.x() = kNaN;
      const StepOut out = pattern[i] == 'M' ? h.missing() : h.step(bad);
      if (i < 4) {
        CHECK_MODE(out, Mode::Track);
        CHECK_TORQUE(out, first.command.torque_B);  // held
      } else {
        CHECK_MODE(out, Mode::Safe);
        CHECK_TORQUE_REL(out, Vec3(-100000.0 * kOmega0), kRelTol);  // -K_w ω_last
      }
    }
    const StepOut later = h.missing();
    CHECK_MODE(later, Mode::Safe);
    CHECK_TORQUE_REL(later, Vec3(-100000.0 * kOmega0), kRelTol);
  }
}

TEST(ComponentModes, SafeWithoutAnyValidStateCommandsZeroTorque) {
  Harness h;
  StateIn bad = stateAt(0, kQ0, kOmega0);
  bad.t_s = kNaN;
  StepOut out = h.step(bad, &kTarget);
  for (int i = 0; i < 4; ++i) {
    out = h.missing();
  }
  CHECK_MODE(out, Mode::Safe);
  CHECK(out.command.torque_B == Vec3::Zero());
}

TEST(ComponentModes, SafeEndsAfterExactlyThreeConsecutiveValidStates) {
  for (bool with_target : {true, false}) {
    Harness h;
    std::uint64_t k = 0;
    h.step(stateAt(k++, kQ0, kOmega0), with_target ? &kTarget : nullptr);
    for (int i = 0; i < 5; ++i) {
      h.missing();
    }
    // Two valid states, a missing one, then the count starts again.
    const Vec3 rates[] = {Vec3(0.02, 0.0, 0.0), Vec3(0.0, -0.03, 0.01), Vec3(0.0, 0.0, 0.04)};
    for (const Vec3& rate : {rates[0], rates[1]}) {
      const StepOut out = h.step(stateAt(k++, kQ0, rate));
      CHECK_MODE(out, Mode::Safe);
      CHECK_TORQUE_REL(out, Vec3(-100000.0 * rate), kRelTol);  // on the newest valid rate
    }
    CHECK_MODE(h.missing(), Mode::Safe);
    for (int i = 0; i < 3; ++i) {
      const StateIn s = stateAt(k++, kQ0, rates[i]);
      const StepOut out = h.step(s);
      const Mode expected = i < 2 ? Mode::Safe : (with_target ? Mode::Track : Mode::Standby);
      CHECK_MODE(out, expected);
      if (i == 2) {
        Reference ref = referenceOf(kTarget);
        if (!with_target) {
          ref = restAt(kQ0);  // the first valid attitude since reset
        }
        CHECK_TORQUE_REL(out, lawOutput(h.config(), s, ref).torque_B, kRelTol);
      }
    }
  }
}

TEST_GROUP(ComponentInputs){};

TEST(ComponentInputs, InvalidStatesAreRejectedCountedAndHoldTheTorque) {
  const std::vector<StateIn> variants =
      invalidVariants(stateAt(1, kQ0 * axisAngle(0.1, Vec3::UnitX()), Vec3(0.03, 0.0, -0.01)));
  for (const StateIn& bad : variants) {
    Harness h;
    const StepOut first = h.step(stateAt(0, kQ0, kOmega0), &kTarget);
    // A new target with the bad state does not change the held torque either.
    const StepOut out = h.step(bad, &kOtherTarget);
    CHECK_ANSWERED(out);  // answered, with the held torque
    CHECK_FAULT(out, fault::kStateRejected);
    CHECK_COUNTER(out, rejected_states, 1);
    CHECK_TORQUE(out, first.command.torque_B);
    CHECK_MODE(out, Mode::Track);
    // The next valid state is used normally, with the new target; the counter keeps its value.
    const StateIn next = stateAt(2, kQ0, kOmega0);
    const StepOut after = h.step(next);
    CHECK_NO_FAULT(after, fault::kStateRejected);
    CHECK_COUNTER(after, rejected_states, 1);
    CHECK_TORQUE_REL(after, lawOutput(h.config(), next, referenceOf(kOtherTarget)).torque_B,
                     kRelTol);
  }
}

TEST(ComponentInputs, AnInvalidFirstStateIsNotHeld) {
  Harness h;
  StateIn bad = stateAt(0, axisAngle(2.0, Vec3::UnitZ()));
  bad.q_NB.coeffs() *= 2.0;
  h.step(bad);
  const StepOut out = h.step(stateAt(1, kQ0));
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
        Harness scaled(componentConfig(kind));
        Harness unit(componentConfig(kind));
        StateIn s = stateAt(0, q, rate);
        const StepOut reference = unit.step(s, &kOtherTarget);
        s.q_NB.coeffs() *= scale;
        const StepOut out = scaled.step(s, &kOtherTarget);
        CHECK_FAULTS(out, 0U);
        CHECK_TORQUE_REL(out, reference.command.torque_B, kRelTol);
        CHECK_CLOSE_REL(reference.telemetry.attitude_error, out.telemetry.attitude_error, kRelTol);
      }
    }
  }
}

TEST(ComponentInputs, StatesNotNewerThanTheLastAcceptedAreIgnored) {
  Harness h;
  h.step(stateAt(4, kQ0, kOmega0), &kTarget);
  const StepOut accepted = h.step(stateAt(5, kQ0, kOmega0));
  std::uint32_t ignored = 0;
  // A duplicate, an older step, and a bad state that is also old: all ignored. Ten of them
  // are neither invalid nor missing, so they do not lead to SAFE.
  for (int round = 0; round < 10; ++round) {
    StateIn stale = stateAt(round % 2 == 0 ? 5 : 3, axisAngle(1.0, Vec3::UnitY()));
    if (round == 9) {
      stale.q_NB.coeffs() *= kNaN;
    }
    const StepOut out = h.step(stale);
    CHECK_NOT_ANSWERED(out);
    CHECK_FAULT(out, fault::kStateIgnored);
    CHECK_NO_FAULT(out, fault::kStateRejected);
    CHECK_COUNTER(out, rejected_states, ++ignored);
    CHECK_TORQUE(out, accepted.telemetry.torque_B);
    CHECK_MODE(out, Mode::Track);
  }
  const StateIn next = stateAt(6, kQ0 * axisAngle(0.2, Vec3::UnitZ()), kOmega0);
  const StepOut out = h.step(next);
  CHECK_ANSWERED(out);
  CHECK_FAULTS(out, 0U);
  CHECK_TORQUE_REL(out, lawOutput(h.config(), next, referenceOf(kTarget)).torque_B, kRelTol);
}

TEST(ComponentInputs, MissingStatesAreCountedAsStale) {
  Harness h;
  const StepOut first = h.step(stateAt(0, kQ0, kOmega0), &kTarget);
  for (std::uint32_t n = 1; n <= 3; ++n) {
    const StepOut out = h.missing();
    CHECK_NOT_ANSWERED(out);
    CHECK_FAULT(out, fault::kStateMissing);
    CHECK_COUNTER(out, stale_steps, n);
    CHECK_COUNTER(out, rejected_states, 0);
    CHECK_TORQUE(out, first.command.torque_B);
  }
}

TEST(ComponentInputs, InvalidTargetsAreRejectedAndThePreviousKept) {
  const StateIn s0 = stateAt(0, kQ0, kOmega0);
  const StateIn s1 = stateAt(1, kQ0 * axisAngle(0.05, Vec3::UnitX()), kOmega0);
  Harness reference;
  reference.step(s0, &kTarget);
  const StepOut kept = reference.step(s1);
  for (const TargetIn& bad : invalidTargets(kOtherTarget)) {
    Harness h;
    h.step(s0, &kTarget);
    const StepOut out = h.step(s1, &bad);
    CHECK_FAULT(out, fault::kTargetRejected);
    CHECK_COUNTER(out, rejected_targets, 1);
    CHECK_TORQUE(out, kept.command.torque_B);
    CHECK_MODE(out, Mode::Track);
    // Before any target a rejected one leaves the component in STANDBY.
    Harness fresh;
    const StepOut standby = fresh.step(s0, &bad);
    CHECK_MODE(standby, Mode::Standby);
    CHECK_COUNTER(standby, rejected_targets, 1);
  }
}

TEST(ComponentInputs, ATargetOfNormAtLeastHalfIsNormalized) {
  TargetIn scaled = kTarget;
  scaled.q_ND.coeffs() *= 0.6;
  Harness h;
  Harness unit;
  const StepOut out = h.step(stateAt(0, kQ0, kOmega0), &scaled);
  CHECK_FAULTS(out, 0U);
  CHECK_TORQUE_REL(out, unit.step(stateAt(0, kQ0, kOmega0), &kTarget).command.torque_B, kRelTol);
}

TEST_GROUP(ComponentTelemetry){};

TEST(ComponentTelemetry, MatchesTheControlLawForTheSameInputs) {
  const TargetIn moving =
      targetAt(kTarget.q_ND, Vec3(0.01, -0.02, 0.015), Vec3(0.001, 0.0, -0.002));
  for (ErrorKind kind : {ErrorKind::Manifold, ErrorKind::Euler}) {
    Harness h(componentConfig(kind));
    for (std::uint64_t k = 0; k < 50; ++k) {
      // An arbitrary tumble through large angles, including pitch near 90°.
      const double t = static_cast<double>(k) * kH;
      const Quat q = euler321Deg(100.0 * t, 95.0 * std::sin(2.0 * t), -60.0 * t);
      const StateIn s = stateAt(k, q, Vec3(0.1 * std::cos(t), -0.05, 0.2 * t));
      const StepOut out = h.step(s, k == 0 ? &moving : nullptr);
      const acs::ControlOutput law = lawOutput(h.config(), s, referenceOf(moving));
      CHECK_ANSWERED(out);
      UNSIGNED_LONGS_EQUAL(acs::test::kTestRun, out.command.run);
      UNSIGNED_LONGS_EQUAL(k, out.command.step);
      CHECK_COUNTER(out, step, k);
      CHECK_CLOSE_REL(law.attitude_error, out.telemetry.attitude_error, kRelTol);
      CHECK_CLOSE_REL(law.rate_error, out.telemetry.rate_error, kRelTol);
      DOUBLES_EQUAL(law.error_angle, out.telemetry.error_angle, kRelTol * law.error_angle);
      CHECK_TORQUE_REL(out, law.torque_B, kRelTol);
    }
  }
}

TEST(ComponentTelemetry, GimbalFlagsFollowTheMeasuredPitch) {
  const double pitches_deg[] = {0.0, 69.0, 70.5, 84.0, 85.5, 89.999, 90.0};
  for (ErrorKind kind : {ErrorKind::Manifold, ErrorKind::Euler}) {
    for (double sign : {1.0, -1.0}) {
      for (double pitch_deg : pitches_deg) {
        Harness h(componentConfig(kind));
        const StateIn s = stateAt(0, euler321Deg(-20.0, sign * pitch_deg, 35.0), kOmega0);
        // A target at gimbal lock too: the Euler law must stay finite (checked by Harness).
        const TargetIn locked = targetAt(euler321Deg(10.0, 90.0, 0.0));
        const StepOut out = h.step(s, &locked);
        CHECK_FAULT_IS(out, fault::kGimbalWarning, pitch_deg > 70.0);
        CHECK_FAULT_IS(out, fault::kGimbalAlarm, pitch_deg > 85.0);
      }
    }
  }
}

TEST(ComponentTelemetry, SlewReferenceStartsFromTheAttitudeAtCommandTime) {
  const ComponentConfig config = componentConfig(ErrorKind::Manifold, ReferenceKind::Slew);
  Harness h(config);
  const StateIn s0 = stateAt(10, kQ0);
  StepOut out = h.step(s0, &kTarget);
  DOUBLES_EQUAL(0.0, out.telemetry.error_angle, 1e-12);  // q_d(t_0) = q_0
  acs::ReferenceGenerator slew;
  slew.configure(config.reference);
  slew.command(referenceOf(kTarget), kQ0, s0.t_s);
  const std::uint64_t end = 10 + static_cast<std::uint64_t>(slew.slewDuration() / kH) + 1;
  for (std::uint64_t k : {std::uint64_t{11}, 10 + (end - 10) / 3, end}) {
    const StateIn s = stateAt(k, kQ0, kOmega0);
    out = h.step(s);
    CHECK_TORQUE_REL(out, lawOutput(config, s, slew.at(s.t_s)).torque_B, kRelTol);
  }
  DOUBLES_EQUAL(acs::angleBetween(kQ0, kTarget.q_ND), out.telemetry.error_angle, 1e-12);
}

TEST(ComponentTelemetry, ResetReturnsToTheJustConfiguredState) {
  Harness used(componentConfig(ErrorKind::Euler));
  // Some history: a target, states, a bad target, SAFE, counters.
  used.step(stateAt(0, kQ0, kOmega0), &kTarget);
  TargetIn bad = kTarget;
  bad.q_ND.coeffs() *= 0.0;
  used.step(stateAt(1, kQ0, kOmega0), &bad);
  used.step(stateAt(1, kQ0, kOmega0));
  for (int i = 0; i < 6; ++i) {
    used.missing();
  }
  ENUMS_EQUAL_INT(Mode::Safe, used.component().mode());
  used.component().reset();
  ENUMS_EQUAL_INT(Mode::Standby, used.component().mode());
  CHECK(used.component().config().controller.error == ErrorKind::Euler);

  // From here both must behave identically, starting again at step 0.
  Harness fresh(componentConfig(ErrorKind::Euler));
  const Quat q1 = axisAngle(1.0, Vec3(0.3, 0.3, 0.9));
  for (std::uint64_t k = 0; k < 8; ++k) {
    const StateIn s = stateAt(k, k < 2 ? q1 : kQ0, k == 0 ? Vec3::Zero() : kOmega0);
    const TargetIn* t = k == 3 ? &kTarget : nullptr;
    const StepOut a = k == 5 ? used.missing() : used.step(s, t);
    const StepOut b = k == 5 ? fresh.missing() : fresh.step(s, t);
    CHECK_SAME_OUTPUT(b, a);
    if (k == 0) {
      CHECK_FAULTS(a, 0U);
      CHECK_COUNTER(a, rejected_targets, 0);
      CHECK_MODE(a, Mode::Standby);
      DOUBLES_EQUAL(0.0, a.command.torque_B.norm(), 1e-9);  // holds the new first attitude
    }
  }
}

TEST_GROUP(ComponentLawValidity){};

namespace {
//! The law's four telemetry fields: attitude_error, rate_error, error_angle, omega_est_B.
void checkLawFieldsZero(const StepOut& out) {
  UNSIGNED_LONGS_EQUAL(0, out.telemetry.law_valid);
  CHECK(out.telemetry.attitude_error == Vec3::Zero());
  CHECK(out.telemetry.rate_error == Vec3::Zero());
  DOUBLES_EQUAL(0.0, out.telemetry.error_angle, 0.0);
  CHECK(out.telemetry.omega_est_B == Vec3::Zero());
}

//! SET_MODE SAFE, accepted whenever the component is configured.
acs::CommandIn setModeSafe() {
  acs::CommandIn c;
  c.seq = 1;
  c.opcode = static_cast<std::uint16_t>(acs::Opcode::SetMode);
  c.args[0] = static_cast<double>(Mode::Safe);
  return c;
}
}  // namespace

TEST(ComponentLawValidity, ATrackStepCarriesTheLawsOutputForItsState) {
  Harness h;
  const StateIn s = stateAt(0, kQ0, kOmega0);
  const StepOut out = h.step(s, &kTarget);
  CHECK_MODE(out, Mode::Track);
  const acs::ControlOutput law = lawOutput(h.config(), s, referenceOf(kTarget));
  UNSIGNED_LONGS_EQUAL(1, out.telemetry.law_valid);
  CHECK_CLOSE_REL(law.attitude_error, out.telemetry.attitude_error, kRelTol);
  CHECK_CLOSE_REL(law.rate_error, out.telemetry.rate_error, kRelTol);
  // The targets are 0.6 rad apart; a step target has no rate, so e_ω is the body's rate.
  DOUBLES_EQUAL(0.6, out.telemetry.error_angle, 1e-12);
  CHECK_CLOSE_REL(kOmega0, out.telemetry.rate_error, kRelTol);
  CHECK(out.telemetry.omega_est_B == kOmega0);  // the ideal vehicle flies the measured rate
}

// After a TRACK step with nonzero errors, each kind of step the law does not run on carries
// zeroes, not the TRACK step's values; the next valid state in TRACK runs the law again.
TEST(ComponentLawValidity, AStepTheLawDoesNotRunOnCarriesZeroes) {
  enum class Case { Missing, Rejected, Ignored, SafeCommanded };
  for (Case c : {Case::Missing, Case::Rejected, Case::Ignored, Case::SafeCommanded}) {
    Harness h;
    const StepOut tracked = h.step(stateAt(1, kQ0, kOmega0), &kTarget);
    UNSIGNED_LONGS_EQUAL(1, tracked.telemetry.law_valid);
    CHECK(tracked.telemetry.attitude_error.norm() > 0.1);
    CHECK(tracked.telemetry.omega_est_B.norm() > 0.01);
    StateIn bad = stateAt(2, kQ0, kOmega0);
    bad.q_NB.coeffs() *= kNaN;
    StepOut out;
    switch (c) {
      case Case::Missing:
        out = h.missing();
        break;
      case Case::Rejected:
        out = h.step(bad);
        break;
      case Case::Ignored:
        out = h.step(stateAt(1, kQ0, kOmega0));  // not newer than step 1
        break;
      case Case::SafeCommanded:
        out = h.step(stateAt(2, kQ0, kOmega0), {setModeSafe()});  // a valid state, SAFE damps
        CHECK_MODE(out, Mode::Safe);
        CHECK_TORQUE_REL(out, Vec3(-100000.0 * kOmega0), kRelTol);
        break;
    }
    checkLawFieldsZero(out);
    const StepOut next = h.step(stateAt(3, kQ0, kOmega0));
    UNSIGNED_LONGS_EQUAL(c == Case::SafeCommanded ? 0 : 1, next.telemetry.law_valid);
  }
}

TEST(ComponentLawValidity, NotConfiguredTheLawNeverRuns) {
  AttitudeControlComponent fsw;
  for (std::uint64_t k = 0; k < 3; ++k) {
    const StateIn s = stateAt(k, kQ0, kOmega0);
    const StepOut out = fsw.step(&s, &kTarget);
    CHECK_FAULT(out, fault::kNotConfigured);
    checkLawFieldsZero(out);
  }
}
