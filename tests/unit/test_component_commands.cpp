// Ground commands through the component (fsw/README.md, "Commands", "Events"): each applied
// at the step boundary with exactly one response, its effect on the law and the modes
// against an independent computation, the counters in telemetry, the events it raises, and
// the executive's queue. The dispatcher's own rules are in test_commands.cpp.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "acs/executive.hpp"
#include "acs/reference.hpp"
#include "support/inputs.hpp"
#include "support/rotations.hpp"
#include "support/values.hpp"

#include "support/component_tester.hpp"  // last: it includes CppUTest

using namespace acs;
using namespace acs::test;
using Tester = ComponentTester<AttitudeControlComponent>;

namespace {

const Quat kQ0 = axisAngle(0.4, Vec3(0.3, -0.6, 0.7));
const Vec3 kOmega0(0.02, -0.01, 0.015);  // [rad/s]
const TargetIn kTarget = targetAt(axisAngle(0.8, Vec3(1.0, 0.2, -0.3)) * kQ0);

CommandIn command(std::uint32_t seq, Opcode opcode, std::vector<double> args = {}) {
  CommandIn c;
  c.seq = seq;
  c.opcode = static_cast<std::uint16_t>(opcode);
  for (std::size_t i = 0; i < args.size(); ++i) {
    c.args[i] = args[i];
  }
  return c;
}

//! The one response of a step that applied one command.
const CommandResponse& only(const AttitudeControlComponent::Out& out) {
  UNSIGNED_LONGS_EQUAL(1, out.response_count);
  return out.responses[0];
}

std::vector<EventId> drainIds(AttitudeControlComponent& fsw) {
  static EventBatch batch;
  const DrainResult r = fsw.drainEvents(batch);
  std::vector<EventId> ids;
  for (std::size_t i = 0; i < r.count; ++i) {
    ids.push_back(static_cast<EventId>(batch[i].id));
  }
  return ids;
}

bool contains(const std::vector<EventId>& ids, EventId id) {
  for (EventId i : ids) {
    if (i == id) {
      return true;
    }
  }
  return false;
}

//! A tester tracking kTarget after two valid states.
Tester tracking() {
  Tester h(componentConfig(ErrorKind::Manifold));
  h.step(stateAt(0, kQ0, kOmega0), &kTarget);
  h.step(stateAt(1, kQ0, kOmega0));
  return h;
}

}  // namespace

TEST_GROUP(ComponentCommands){};

TEST(ComponentCommands, EachCommandGetsExactlyOneResponseStampedWithItsStep) {
  Tester h = tracking();
  const auto out = h.step(stateAt(2, kQ0, kOmega0),
                          {command(10, Opcode::Noop), command(11, Opcode::Noop),
                           command(12, static_cast<Opcode>(77)), command(10, Opcode::Noop)});
  UNSIGNED_LONGS_EQUAL(4, out.response_count);
  const CommandStatus expected[] = {CommandStatus::Ok, CommandStatus::Ok,
                                    CommandStatus::UnknownOpcode, CommandStatus::Duplicate};
  for (std::size_t i = 0; i < 4; ++i) {
    ENUMS_EQUAL_INT(expected[i], out.responses[i].status);
    UNSIGNED_LONGS_EQUAL(2, out.responses[i].step);
    UNSIGNED_LONGS_EQUAL(kTestRun, out.responses[i].run);
  }
  CHECK_COUNTER(out, commands_accepted, 2);
  CHECK_COUNTER(out, commands_rejected, 2);
}

TEST(ComponentCommands, SafeByCommandDampsTheRateAndHoldsUntilGroundLeavesIt) {
  Tester h = tracking();
  auto out = h.step(stateAt(2, kQ0, kOmega0), {command(1, Opcode::SetMode, {2.0})});
  ENUMS_EQUAL_INT(CommandStatus::Ok, only(out).status);
  CHECK_MODE(out, Mode::Safe);
  const Vec3 damping = -AttitudeController{}.config().k_w * kOmega0;  // scalar K_w = k_w I
  CHECK_TORQUE_REL(out, damping, 1e-15);
  // Valid states do not end a commanded SAFE (only an automatic one ends after 3).
  for (std::uint64_t k = 3; k < 10; ++k) {
    CHECK_MODE(h.step(stateAt(k, kQ0, kOmega0)), Mode::Safe);
  }
  out = h.step(stateAt(10, kQ0, kOmega0), {command(2, Opcode::SetMode, {1.0})});
  CHECK_MODE(out, Mode::Track);
  const std::vector<EventId> ids = drainIds(h.component());
  CHECK(contains(ids, EventId::SafeEntered) && contains(ids, EventId::SafeExited));
}

TEST(ComponentCommands, StandbyHoldsTheAttitudeOfTheCommandAndTrackNeedsATarget) {
  Tester h(componentConfig(ErrorKind::Manifold));
  h.step(stateAt(0, kQ0, kOmega0));
  auto out = h.step(stateAt(1, kQ0, kOmega0), {command(1, Opcode::SetMode, {1.0})});
  ENUMS_EQUAL_INT(CommandStatus::Refused, only(out).status);  // no target in force
  h.step(stateAt(2, kQ0, kOmega0), &kTarget);
  const Quat q_mid = axisAngle(0.2, Vec3::UnitX()) * kQ0;  // the attitude at the command
  h.step(stateAt(3, q_mid, kOmega0));
  const Quat q_now = axisAngle(0.05, Vec3::UnitZ()) * q_mid;
  out = h.step(stateAt(4, q_now, kOmega0), {command(2, Opcode::SetMode, {0.0})});
  // STANDBY holds the attitude of the last valid state when the command is applied: q_mid,
  // not the first one (kQ0) and not the target.
  ENUMS_EQUAL_INT(CommandStatus::Ok, only(out).status);
  CHECK_MODE(out, Mode::Standby);
  out = h.step(stateAt(5, q_now, kOmega0));
  const ControlOutput law = lawOutput(h.config().controller, q_now, kOmega0, restAt(q_mid));
  CHECK_TORQUE_REL(out, law.torque_B, 1e-12);
}

TEST(ComponentCommands, SlewToFliesAnEigenaxisSlewFromTheAttitudeNowAtTheCommandedLimits) {
  Tester h = tracking();
  const double roll = 0.3, pitch = -0.2, yaw = 0.5, rate = 0.02, accel = 0.004;
  const auto out = h.step(stateAt(2, kQ0, kOmega0),
                          {command(1, Opcode::SlewTo, {roll, pitch, yaw, rate, accel})});
  ENUMS_EQUAL_INT(CommandStatus::Ok, only(out).status);
  CHECK_MODE(out, Mode::Track);
  // An independent generator, commanded at the same time from the same attitude.
  ReferenceConfig slew = h.config().reference;
  slew.kind = ReferenceKind::Slew;
  slew.slew_rate_max = rate;
  slew.slew_accel_max = accel;
  ReferenceGenerator reference;
  reference.configure(slew);
  Reference target;
  target.q_ND = euler321(roll, pitch, yaw);
  reference.command(target, kQ0, stateAt(1, kQ0).t_s);
  for (std::uint64_t k = 3; k < 60; k += 7) {
    const StateIn s = stateAt(k, kQ0, kOmega0);
    const ControlOutput law = lawOutput(h.config().controller, kQ0, kOmega0, reference.at(s.t_s));
    CHECK_TORQUE_REL(h.step(s), law.torque_B, 1e-12);
  }
}

TEST(ComponentCommands, SetGainsChangesTheLawUntilTheNextRun) {
  Tester h = tracking();
  const auto out = h.step(stateAt(2, kQ0, kOmega0), {command(1, Opcode::SetGains, {2.5e4, 7e4})});
  ENUMS_EQUAL_INT(CommandStatus::Ok, only(out).status);
  ControllerConfig changed = h.config().controller;
  changed.k_q = 2.5e4;
  changed.k_w = 7e4;
  const StateIn s = stateAt(3, kQ0, kOmega0);
  CHECK_TORQUE_REL(h.step(s), lawOutput(changed, kQ0, kOmega0, referenceOf(kTarget)).torque_B,
                   1e-12);
  // A new run starts as configured.
  LockstepExecutive executive(h.component());
  executive.onTarget(kTarget);
  StateIn next = s;
  next.run = kTestRun + 1;
  const auto fresh = executive.onSample(next);
  CHECK_TORQUE_REL(
      fresh, lawOutput(h.config().controller, kQ0, kOmega0, referenceOf(kTarget)).torque_B, 1e-12);
}

TEST(ComponentCommands, SetTorqueLimitScalesTheTorqueIntoTheLimitsAndZerosLiftIt) {
  Tester h = tracking();
  h.step(stateAt(2, kQ0, kOmega0), {command(1, Opcode::SetTorqueLimit, {100.0, 200.0, 300.0})});
  ControllerConfig limited = h.config().controller;
  limited.torque_limited = true;
  limited.torque_limit_B = Vec3(100.0, 200.0, 300.0);
  CHECK_TORQUE_REL(h.step(stateAt(3, kQ0, kOmega0)),
                   lawOutput(limited, kQ0, kOmega0, referenceOf(kTarget)).torque_B, 1e-12);
  h.step(stateAt(4, kQ0, kOmega0), {command(2, Opcode::SetTorqueLimit, {0.0, 0.0, 0.0})});
  CHECK_TORQUE_REL(h.step(stateAt(5, kQ0, kOmega0)),
                   lawOutput(h.config().controller, kQ0, kOmega0, referenceOf(kTarget)).torque_B,
                   1e-12);
}

TEST(ComponentCommands, ClearCountersZeroesThemAndCountsItself) {
  Tester h = tracking();
  StateIn bad = stateAt(2, kQ0, kOmega0);
  bad.omega_BN_B.x() = kNaN;
  h.step(bad);
  h.missing();
  const auto before = h.step(stateAt(3, kQ0, kOmega0), {command(1, static_cast<Opcode>(99))});
  CHECK_COUNTER(before, rejected_states, 1);
  CHECK_COUNTER(before, stale_steps, 1);
  CHECK_COUNTER(before, commands_rejected, 1);
  const auto out = h.step(stateAt(4, kQ0, kOmega0), {command(2, Opcode::ClearCounters)});
  CHECK_COUNTER(out, rejected_states, 0);
  CHECK_COUNTER(out, stale_steps, 0);
  CHECK_COUNTER(out, commands_rejected, 0);
  CHECK_COUNTER(out, commands_accepted, 1);
}

TEST(ComponentCommands, ABadArgumentIsAnsweredWithItsIndexAndChangesNothing) {
  Tester h = tracking();
  const auto out = h.step(stateAt(2, kQ0, kOmega0), {command(1, Opcode::SetGains, {5e4, kNaN})});
  const CommandResponse& r = only(out);
  ENUMS_EQUAL_INT(CommandStatus::BadArgument, r.status);
  UNSIGNED_LONGS_EQUAL(1, r.argument);
  CHECK_TORQUE_REL(
      out, lawOutput(h.config().controller, kQ0, kOmega0, referenceOf(kTarget)).torque_B, 1e-12);
  CHECK(contains(drainIds(h.component()), EventId::CommandRejected));
}

TEST(ComponentCommands, TheExecutiveAppliesAtMostEightAStepInArrivalOrder) {
  AttitudeControlComponent fsw;
  CHECK(fsw.configure(componentConfig(ErrorKind::Manifold)) == Status::Ok);
  LockstepExecutive executive(fsw);
  const std::size_t per_step = ComponentLimits::kCommandsPerStep;
  std::uint32_t queued = 0;
  while (executive.onCommand(command(queued + 1, Opcode::Noop))) {
    ++queued;
  }
  CHECK(queued > per_step);  // a full queue refuses the next, so the driver can report it
  std::uint32_t next_seq = 1;
  for (std::uint64_t k = 0; next_seq <= queued; ++k) {
    const auto out = executive.onSample(stateAt(k, kQ0));
    UNSIGNED_LONGS_EQUAL(std::min<std::size_t>(per_step, queued - next_seq + 1),
                         out.response_count);
    for (std::size_t i = 0; i < out.response_count; ++i) {
      UNSIGNED_LONGS_EQUAL(next_seq++, out.responses[i].seq);
    }
  }
}

TEST(ComponentCommands, ModeChangesRaiseEventsWithTheirCause) {
  Tester h = tracking();
  drainIds(h.component());
  h.step(stateAt(2, kQ0, kOmega0), {command(1, Opcode::SetMode, {2.0})});
  static EventBatch batch;
  const DrainResult r = h.component().drainEvents(batch);
  bool commanded_change = false;
  for (std::size_t i = 0; i < r.count; ++i) {
    const EventRecord& e = batch[i];
    if (static_cast<EventId>(e.id) == EventId::ModeChanged) {
      commanded_change = e.values[0] == static_cast<double>(Mode::Safe) &&
                         e.values[1] == static_cast<double>(Mode::Track) &&
                         e.values[2] == static_cast<double>(ModeCause::Command);
    }
  }
  CHECK(commanded_change);
}
