// Ground command dispatch: every opcode accepted with the action it asks for, each way each
// one is rejected, the order of the statuses, duplicates and their window, and exactly one
// response per command.
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "acs/commands.hpp"
#include "acs/controller.hpp"

// clang-format off
#include <CppUTest/TestHarness.h>  // last: its operator new macro breaks Eigen
// clang-format on

using acs::CommandAction;
using acs::CommandContext;
using acs::CommandDispatcher;
using acs::CommandIn;
using acs::CommandResult;
using acs::CommandStatus;
using acs::ControllerConfig;
using acs::Mode;
using acs::Opcode;
using acs::Quat;
using acs::Vec3;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMaxRate = 10.0 * kDeg;  // [rad/s] the documented SLEW_TO limits
constexpr double kMaxAccel = 1.0 * kDeg;  // [rad/s²]
constexpr double kMaxGain = 1e12;         // configure()'s documented bound
constexpr std::uint8_t kNone = acs::kNoArgument;

double above(double x) { return std::nextafter(x, kInf); }
double below(double x) { return std::nextafter(x, -kInf); }

CommandIn command(std::uint32_t seq, std::uint16_t opcode, std::vector<double> args = {}) {
  CommandIn c;
  c.seq = seq;
  c.opcode = opcode;
  for (std::size_t i = 0; i < args.size(); ++i) {
    c.args[i] = args[i];
  }
  return c;
}

CommandIn command(std::uint32_t seq, Opcode op, std::vector<double> args = {}) {
  return command(seq, static_cast<std::uint16_t>(op), std::move(args));
}

//! A configured component in TRACK with a valid attitude and a target: nothing is refused.
CommandContext ready() {
  CommandContext ctx;
  ctx.run = 3;
  ctx.step = 1234;
  ctx.configured = true;
  ctx.state = acs::ModeState::Track;
  ctx.attitude_valid = true;
  ctx.has_target = true;
  ctx.controller = acs::defaultControllerConfig(acs::GainShape::Scalar);
  return ctx;
}

//! Each command to a fresh dispatcher, so no sequence number is a duplicate.
CommandResult once(const CommandIn& c, const CommandContext& ctx = ready()) {
  CommandDispatcher d;
  return d.dispatch(c, ctx);
}

void checkStatus(CommandStatus status, std::uint8_t argument, const CommandResult& r) {
  ENUMS_EQUAL_INT(status, r.response.status);
  UNSIGNED_LONGS_EQUAL(argument, r.response.argument);
  if (status != CommandStatus::Ok) {
    ENUMS_EQUAL_INT(CommandAction::Kind::None, r.action.kind);
  }
}

void checkBad(std::uint8_t argument, const CommandIn& c) {
  checkStatus(CommandStatus::BadArgument, argument, once(c));
}

const std::vector<double> kGoodSlew{0.3, -0.2, 1.0, 2.0 * kDeg, 0.5 * kDeg};

}  // namespace

TEST_GROUP(Commands){};

TEST(Commands, ResponseEchoesTheCommandAndIsStampedWithTheStep) {
  const CommandResult r = once(command(77, Opcode::Noop));
  UNSIGNED_LONGS_EQUAL(3, r.response.run);
  UNSIGNED_LONGS_EQUAL(1234, r.response.step);
  UNSIGNED_LONGS_EQUAL(77, r.response.seq);
  UNSIGNED_LONGS_EQUAL(0, r.response.opcode);
  checkStatus(CommandStatus::Ok, kNone, r);
  ENUMS_EQUAL_INT(CommandAction::Kind::None, r.action.kind);
}

TEST(Commands, NoopIsAnsweredEvenUnconfiguredButTakesNoArguments) {
  CommandContext ctx;  // not configured, no attitude, no target
  checkStatus(CommandStatus::Ok, kNone, once(command(1, Opcode::Noop), ctx));
  checkBad(5, command(1, Opcode::Noop, {0, 0, 0, 0, 0, 1e-300}));
}

TEST(Commands, SetModeAcceptsEachModeWhenItsPreconditionsHold) {
  for (Mode m : {Mode::Standby, Mode::Track, Mode::Safe}) {
    const CommandResult r = once(command(1, Opcode::SetMode, {static_cast<double>(m)}));
    checkStatus(CommandStatus::Ok, kNone, r);
    ENUMS_EQUAL_INT(CommandAction::Kind::SetMode, r.action.kind);
    ENUMS_EQUAL_INT(static_cast<acs::ModeEvent>(m), r.action.event);  // SET_MODE's row
  }
}

TEST(Commands, SetModeRejectsAnythingButZeroOneOrTwo) {
  for (double bad : {-1.0, 3.0, 0.5, 1.0 + 1e-15, -1e-300, kNaN, kInf, -kInf}) {
    checkBad(0, command(1, Opcode::SetMode, {bad}));
  }
  checkBad(1, command(1, Opcode::SetMode, {1.0, 2.0}));  // an unused argument not zero
  checkBad(4, command(1, Opcode::SetMode, {1.0, 0, 0, 0, kNaN}));
}

TEST(Commands, SetModeIsRefusedWhenItCannotBeFlown) {
  const auto refused = [](CommandContext ctx, Mode m) {
    checkStatus(CommandStatus::Refused, kNone,
                once(command(1, Opcode::SetMode, {static_cast<double>(m)}), ctx));
  };
  CommandContext noTarget = ready();
  noTarget.has_target = false;
  refused(noTarget, Mode::Track);
  checkStatus(CommandStatus::Ok, kNone, once(command(1, Opcode::SetMode, {0.0}), noTarget));

  CommandContext noAttitude = ready();
  noAttitude.attitude_valid = false;
  refused(noAttitude, Mode::Track);
  refused(noAttitude, Mode::Standby);
  // SAFE needs nothing: it damps the last valid rate or gives zero torque.
  checkStatus(CommandStatus::Ok, kNone, once(command(1, Opcode::SetMode, {2.0}), noAttitude));

  CommandContext unconfigured = ready();
  unconfigured.configured = false;
  for (Mode m : {Mode::Standby, Mode::Track, Mode::Safe}) {
    refused(unconfigured, m);
  }
}

TEST(Commands, SlewToGivesTheTargetOfItsEulerAnglesAndItsLimits) {
  const CommandResult r = once(command(1, Opcode::SlewTo, kGoodSlew));
  checkStatus(CommandStatus::Ok, kNone, r);
  ENUMS_EQUAL_INT(CommandAction::Kind::SlewTo, r.action.kind);
  // 3-2-1: R = Rz(yaw) Ry(pitch) Rx(roll), built here from Eigen's axis-angles.
  const Quat expected(Eigen::AngleAxisd(1.0, Vec3::UnitZ()) *
                      Eigen::AngleAxisd(-0.2, Vec3::UnitY()) *
                      Eigen::AngleAxisd(0.3, Vec3::UnitX()));
  // Two roundings of the same products: a few ulp apart, and q and -q are one attitude.
  DOUBLES_EQUAL(1.0, std::fabs(expected.dot(r.action.q_ND)), 1e-15);
  DOUBLES_EQUAL(1.0, r.action.q_ND.norm(), 1e-15);
  DOUBLES_EQUAL(2.0 * kDeg, r.action.slew_rate, 0.0);
  DOUBLES_EQUAL(0.5 * kDeg, r.action.slew_accel, 0.0);
}

TEST(Commands, SlewToAcceptsItsRangesToTheLastValue) {
  const auto ok = [](int index, double value) {
    std::vector<double> args = kGoodSlew;
    args[static_cast<std::size_t>(index)] = value;
    checkStatus(CommandStatus::Ok, kNone, once(command(1, Opcode::SlewTo, args)));
  };
  for (int i : {0, 2}) {
    ok(i, -kPi);
    ok(i, kPi);
  }
  ok(1, -kPi / 2.0);
  ok(1, kPi / 2.0);
  ok(3, kMaxRate);
  ok(3, 1e-300);
  ok(4, kMaxAccel);
  ok(4, 1e-300);
}

TEST(Commands, SlewToRejectsEachArgumentOutOfRange) {
  const auto bad = [](int index, double value) {
    std::vector<double> args = kGoodSlew;
    args[static_cast<std::size_t>(index)] = value;
    checkBad(static_cast<std::uint8_t>(index), command(1, Opcode::SlewTo, args));
  };
  for (int i = 0; i < 5; ++i) {
    for (double x : {kNaN, kInf, -kInf}) {
      bad(i, x);
    }
  }
  for (int i : {0, 2}) {
    bad(i, above(kPi));
    bad(i, below(-kPi));
  }
  bad(1, above(kPi / 2.0));
  bad(1, below(-kPi / 2.0));
  bad(3, 0.0);
  bad(3, -1.0 * kDeg);
  bad(3, above(kMaxRate));
  bad(4, 0.0);
  bad(4, above(kMaxAccel));
  std::vector<double> args = kGoodSlew;
  args.push_back(1.0);  // the sixth argument is unused
  checkBad(5, command(1, Opcode::SlewTo, args));
}

TEST(Commands, SlewToIsRefusedWithoutAnAttitudeOrInSafe) {
  CommandContext noAttitude = ready();
  noAttitude.attitude_valid = false;
  CommandContext safe = ready();
  safe.state = acs::ModeState::Safe;
  CommandContext safeCommanded = ready();
  safeCommanded.state = acs::ModeState::SafeCommanded;
  CommandContext unconfigured = ready();
  unconfigured.configured = false;
  for (const CommandContext& ctx : {noAttitude, safe, safeCommanded, unconfigured}) {
    checkStatus(CommandStatus::Refused, kNone, once(command(1, Opcode::SlewTo, kGoodSlew), ctx));
  }
  // STANDBY with no target yet: a slew is how one gets a target.
  CommandContext standby = ready();
  standby.state = acs::ModeState::Standby;
  standby.has_target = false;
  checkStatus(CommandStatus::Ok, kNone, once(command(1, Opcode::SlewTo, kGoodSlew), standby));
}

TEST(Commands, SetGainsReplacesOnlyTheGainsOfTheConfigurationInForce) {
  CommandContext ctx = ready();
  ctx.controller = acs::defaultControllerConfig(acs::GainShape::Inertia);
  ctx.controller.error = acs::ErrorKind::Euler;
  ctx.controller.torque_limited = true;
  ctx.controller.torque_limit_B = Vec3(1.0, 2.0, 3.0);
  const CommandResult r = once(command(1, Opcode::SetGains, {0.36, 1.2}), ctx);
  checkStatus(CommandStatus::Ok, kNone, r);
  ENUMS_EQUAL_INT(CommandAction::Kind::SetController, r.action.kind);
  const ControllerConfig& c = r.action.controller;
  DOUBLES_EQUAL(0.36, c.k_q, 0.0);
  DOUBLES_EQUAL(1.2, c.k_w, 0.0);
  ENUMS_EQUAL_INT(acs::GainShape::Inertia, c.gains);
  ENUMS_EQUAL_INT(acs::ErrorKind::Euler, c.error);
  CHECK(c.feedback_linearization == ctx.controller.feedback_linearization);
  ENUMS_EQUAL_INT(ctx.controller.design_inertia, c.design_inertia);
  CHECK(c.torque_limited && c.torque_limit_B == Vec3(1.0, 2.0, 3.0));
}

TEST(Commands, SetGainsAcceptsExactlyWhatConfigureAccepts) {
  // The bound, its neighbours and the non-finite values, each for k_q and for k_w.
  const double values[] = {0.0,  -0.0, -1.0, 4.9e-324, 1.0, kMaxGain, above(kMaxGain),
                           kNaN, kInf, -kInf};
  for (int index = 0; index < 2; ++index) {
    for (double k : values) {
      std::vector<double> args{5e4, 1e5};
      args[static_cast<std::size_t>(index)] = k;
      ControllerConfig candidate = ready().controller;
      candidate.k_q = args[0];
      candidate.k_w = args[1];
      const bool valid = acs::validControllerConfig(candidate);
      const CommandResult r = once(command(1, Opcode::SetGains, args));
      checkStatus(valid ? CommandStatus::Ok : CommandStatus::BadArgument,
                  valid ? kNone : static_cast<std::uint8_t>(index), r);
    }
  }
  // The bound as configure() states it today, so the comparison above cannot pass vacuously.
  checkStatus(CommandStatus::Ok, kNone, once(command(1, Opcode::SetGains, {kMaxGain, kMaxGain})));
  checkBad(0, command(1, Opcode::SetGains, {above(kMaxGain), 1.0}));
  checkBad(0, command(1, Opcode::SetGains, {0.0, 0.0}));  // the first bad one is named
  checkBad(1, command(1, Opcode::SetGains, {1.0, -1.0}));
  checkBad(2, command(1, Opcode::SetGains, {1.0, 1.0, 1.0}));
}

TEST(Commands, SetTorqueLimitSetsALimitOrRemovesIt) {
  const CommandResult on = once(command(1, Opcode::SetTorqueLimit, {100.0, 200.0, 300.0}));
  checkStatus(CommandStatus::Ok, kNone, on);
  ENUMS_EQUAL_INT(CommandAction::Kind::SetController, on.action.kind);
  CHECK(on.action.controller.torque_limited);
  CHECK(on.action.controller.torque_limit_B == Vec3(100.0, 200.0, 300.0));
  CHECK(acs::validControllerConfig(on.action.controller));
  DOUBLES_EQUAL(ready().controller.k_q, on.action.controller.k_q, 0.0);

  CommandContext limited = ready();
  limited.controller.torque_limited = true;
  limited.controller.torque_limit_B = Vec3(1.0, 1.0, 1.0);
  const CommandResult off = once(command(1, Opcode::SetTorqueLimit, {0.0, 0.0, 0.0}), limited);
  checkStatus(CommandStatus::Ok, kNone, off);
  CHECK(!off.action.controller.torque_limited);
  CHECK(acs::validControllerConfig(off.action.controller));
}

TEST(Commands, SetTorqueLimitRejectsNegativeNonFiniteAndPartlyZeroLimits) {
  for (int i = 0; i < 3; ++i) {
    for (double x : {-1.0, -4.9e-324, kNaN, kInf, -kInf}) {
      std::vector<double> args{1.0, 2.0, 3.0};
      args[static_cast<std::size_t>(i)] = x;
      checkBad(static_cast<std::uint8_t>(i), command(1, Opcode::SetTorqueLimit, args));
    }
    std::vector<double> partlyZero{1.0, 2.0, 3.0};
    partlyZero[static_cast<std::size_t>(i)] = 0.0;
    checkBad(static_cast<std::uint8_t>(i), command(1, Opcode::SetTorqueLimit, partlyZero));
  }
  checkBad(1, command(1, Opcode::SetTorqueLimit, {5.0, 0.0, 0.0}));  // the first zero
  checkBad(3, command(1, Opcode::SetTorqueLimit, {1.0, 1.0, 1.0, 1.0}));
}

// SET_JET_ENABLE: the mask whole, bit for bit, on a vehicle with jets; REFUSED without jets or
// unconfigured; BAD_ARGUMENT outside the 16 bits or not whole.
TEST(Commands, SetJetEnableTakesAWholeSixteenBitMask) {
  CommandContext jets = ready();
  jets.has_jets = true;
  for (double mask : {0.0, 1.0, 0xA5C3 * 1.0, 65535.0}) {
    const CommandResult r = once(command(1, Opcode::SetJetEnable, {mask}), jets);
    checkStatus(CommandStatus::Ok, kNone, r);
    ENUMS_EQUAL_INT(CommandAction::Kind::SetJetEnable, r.action.kind);
    UNSIGNED_LONGS_EQUAL(static_cast<unsigned>(mask), r.action.jets_enabled);
  }
  checkStatus(CommandStatus::Refused, kNone, once(command(1, Opcode::SetJetEnable, {1.0})));
  CommandContext unconfigured = jets;
  unconfigured.configured = false;
  checkStatus(CommandStatus::Refused, kNone,
              once(command(1, Opcode::SetJetEnable, {1.0}), unconfigured));
  for (double bad : {-1.0, 65536.0, 0.5, kNaN}) {
    checkStatus(CommandStatus::BadArgument, 0, once(command(1, Opcode::SetJetEnable, {bad}), jets));
  }
  checkStatus(CommandStatus::BadArgument, 1,
              once(command(1, Opcode::SetJetEnable, {1.0, 1.0}), jets));
}

TEST(Commands, ClearCountersTakesNoArguments) {
  const CommandResult r = once(command(1, Opcode::ClearCounters));
  checkStatus(CommandStatus::Ok, kNone, r);
  ENUMS_EQUAL_INT(CommandAction::Kind::ClearCounters, r.action.kind);
  checkBad(0, command(1, Opcode::ClearCounters, {1.0}));
}

TEST(Commands, AnUnconfiguredComponentRefusesAllButNoop) {
  CommandContext unconfigured = ready();
  unconfigured.configured = false;
  const CommandIn refused[] = {
      command(1, Opcode::SetGains, {1.0, 1.0}),
      command(1, Opcode::SetTorqueLimit, {1.0, 1.0, 1.0}),
      command(1, Opcode::ClearCounters),
  };
  for (const CommandIn& c : refused) {
    checkStatus(CommandStatus::Refused, kNone, once(c, unconfigured));
  }
}

TEST(Commands, UnknownOpcodesAreAnsweredAsSuch) {
  for (std::uint16_t op : {std::uint16_t{7}, std::uint16_t{1000}, std::uint16_t{0xFFFF}}) {
    const CommandResult r = once(command(9, op, {kNaN, 1.0}));
    checkStatus(CommandStatus::UnknownOpcode, kNone, r);
    UNSIGNED_LONGS_EQUAL(op, r.response.opcode);
  }
}

TEST(Commands, StatusPrecedenceIsDuplicateUnknownBadRefused) {
  CommandContext refusing = ready();
  refusing.configured = false;
  CommandDispatcher d;
  // Bad beats refused.
  checkStatus(CommandStatus::BadArgument, 0,
              d.dispatch(command(1, Opcode::SetMode, {7.0}), refusing));
  // Duplicate beats everything, including an opcode that is now unknown.
  checkStatus(CommandStatus::Duplicate, kNone, d.dispatch(command(1, 999), ready()));
  checkStatus(CommandStatus::UnknownOpcode, kNone, d.dispatch(command(2, 999, {kNaN}), ready()));
}

TEST(Commands, ASequenceNumberIsAnsweredOnceWhateverItsAnswerWas) {
  CommandDispatcher d;
  checkStatus(CommandStatus::Ok, kNone, d.dispatch(command(0, Opcode::Noop), ready()));
  checkStatus(CommandStatus::Duplicate, kNone, d.dispatch(command(0, Opcode::Noop), ready()));
  checkStatus(CommandStatus::BadArgument, 0,
              d.dispatch(command(5, Opcode::SetMode, {9.0}), ready()));
  // A corrected resend with the same number is still a duplicate: the number is spent.
  const CommandResult dup = d.dispatch(command(5, Opcode::SetMode, {1.0}), ready());
  checkStatus(CommandStatus::Duplicate, kNone, dup);
  UNSIGNED_LONGS_EQUAL(5, dup.response.seq);
  UNSIGNED_LONGS_EQUAL(1, dup.response.opcode);
  checkStatus(CommandStatus::Ok, kNone, d.dispatch(command(6, Opcode::SetMode, {1.0}), ready()));
  // An unknown opcode spends its number too.
  checkStatus(CommandStatus::UnknownOpcode, kNone, d.dispatch(command(7, 300), ready()));
  checkStatus(CommandStatus::Duplicate, kNone, d.dispatch(command(7, Opcode::Noop), ready()));
}

TEST(Commands, TheWindowHoldsTheLast32AnsweredNumbers) {
  CommandDispatcher d;
  const auto status = [&](std::uint32_t seq) {
    return d.dispatch(command(seq, Opcode::Noop), ready()).response.status;
  };
  for (std::uint32_t s = 1; s <= 32; ++s) {
    ENUMS_EQUAL_INT(CommandStatus::Ok, status(s));
  }
  // Duplicates do not enter the window: after many, 1 and 2 are still remembered.
  for (int i = 0; i < 40; ++i) {
    ENUMS_EQUAL_INT(CommandStatus::Duplicate, status(20));
  }
  ENUMS_EQUAL_INT(CommandStatus::Duplicate, status(1));
  ENUMS_EQUAL_INT(CommandStatus::Duplicate, status(2));
  ENUMS_EQUAL_INT(CommandStatus::Ok, status(33));        // evicts 1, the oldest
  ENUMS_EQUAL_INT(CommandStatus::Ok, status(1));         // forgotten, so new again (evicts 2)
  ENUMS_EQUAL_INT(CommandStatus::Ok, status(2));         // (evicts 3)
  ENUMS_EQUAL_INT(CommandStatus::Duplicate, status(4));  // the oldest still remembered
  ENUMS_EQUAL_INT(CommandStatus::Duplicate, status(33));
}

TEST(Commands, ResetForgetsEveryNumber) {
  CommandDispatcher d;
  for (std::uint32_t s = 1; s <= 5; ++s) {
    d.dispatch(command(s, Opcode::Noop), ready());
  }
  d.reset();
  for (std::uint32_t s = 1; s <= 5; ++s) {
    ENUMS_EQUAL_INT(CommandStatus::Ok,
                    d.dispatch(command(s, Opcode::Noop), ready()).response.status);
  }
}

TEST(Commands, EveryCommandGetsOneResponseAndAnActionOnlyWhenOk) {
  // A deterministic stream of commands of every kind: known and unknown opcodes, good and bad
  // arguments, repeated numbers, changing facts.
  CommandDispatcher d;
  std::uint64_t x = 12345;
  const auto next = [&]() {
    x = x * 6364136223846793005ULL + 1442695040888963407ULL;  // LCG (Knuth's MMIX constants)
    return x >> 33;
  };
  const double choices[] = {0.0, 1.0, 2.0, -1.0, 0.01, kNaN, 1e13, 3.5};
  for (int i = 0; i < 5000; ++i) {
    CommandIn c;
    c.seq = static_cast<std::uint32_t>(next() % 200);
    c.opcode = static_cast<std::uint16_t>(next() % 8);
    for (double& a : c.args) {
      a = next() % 3 == 0 ? choices[next() % 8] : 0.0;
    }
    CommandContext ctx = ready();
    ctx.step = static_cast<std::uint64_t>(i);
    ctx.attitude_valid = next() % 2 == 0;
    ctx.has_target = next() % 2 == 0;
    const CommandResult r = d.dispatch(c, ctx);
    UNSIGNED_LONGS_EQUAL(c.seq, r.response.seq);
    UNSIGNED_LONGS_EQUAL(c.opcode, r.response.opcode);
    UNSIGNED_LONGS_EQUAL(static_cast<std::uint64_t>(i), r.response.step);
    CHECK(static_cast<int>(r.response.status) <= static_cast<int>(CommandStatus::Duplicate));
    CHECK((r.response.status == CommandStatus::BadArgument) == (r.response.argument != kNone));
    // Every accepted command but NOOP asks for something.
    const bool acts = r.response.status == CommandStatus::Ok && c.opcode != 0;
    CHECK(acts == (r.action.kind != CommandAction::Kind::None));
  }
}
