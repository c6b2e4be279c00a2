#include "acs/commands.hpp"

#include "acs/dictionary.hpp"
#include "acs/so3.hpp"

namespace acs {

namespace {

struct Verdict {
  CommandStatus status = CommandStatus::Ok;
  std::uint8_t argument = kNoArgument;
  CommandAction action{};
};

Verdict badArgument(std::size_t index) {
  Verdict v;
  v.status = CommandStatus::BadArgument;
  v.argument = static_cast<std::uint8_t>(index);
  return v;
}

Verdict refusedUnless(bool allowed, const CommandAction& action) {
  Verdict v;
  v.status = allowed ? CommandStatus::Ok : CommandStatus::Refused;
  if (allowed) {
    v.action = action;
  }
  return v;
}

bool allZero(const CommandIn& command) {
  for (double x : command.args) {
    if (x != 0.0) {
      return false;
    }
  }
  return true;
}

//! The first argument outside the dictionary's range, or a nonzero unused one; -1 for none.
int firstBadArgument(const dictionary::CommandInfo& info, const CommandIn& command) {
  if (info.all_zero != nullptr && allZero(command)) {
    return -1;
  }
  for (std::size_t i = 0; i < command.args.size(); ++i) {
    const double x = command.args[i];
    const bool ok = i < info.arg_count ? dictionary::contains(info.args[i].range, x) : x == 0.0;
    if (!ok) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

Verdict setMode(const CommandIn& c, const CommandContext& ctx) {
  CommandAction a;
  a.kind = CommandAction::Kind::SetMode;
  a.mode = static_cast<Mode>(static_cast<std::uint8_t>(c.args[0]));
  // SAFE needs nothing; holding or tracking needs an attitude, tracking a target too.
  const bool allowed =
      a.mode == Mode::Safe || (ctx.attitude_valid && (a.mode == Mode::Standby || ctx.has_target));
  return refusedUnless(ctx.configured && allowed, a);
}

Verdict slewTo(const CommandIn& c, const CommandContext& ctx) {
  CommandAction a;
  a.kind = CommandAction::Kind::SlewTo;
  a.q_ND = fromEuler321(Euler321{c.args[0], c.args[1], c.args[2]});
  a.slew_rate = c.args[3];
  a.slew_accel = c.args[4];
  // A slew starts from the attitude now; in SAFE the operator leaves SAFE first.
  return refusedUnless(ctx.configured && ctx.attitude_valid && ctx.mode != Mode::Safe, a);
}

Verdict setController(const ControllerConfig& config, const CommandContext& ctx) {
  CommandAction a;
  a.kind = CommandAction::Kind::SetController;
  a.controller = config;
  return refusedUnless(ctx.configured, a);
}

Verdict setGains(const CommandIn& c, const CommandContext& ctx) {
  ControllerConfig config = ctx.controller;
  config.k_q = c.args[0];
  config.k_w = c.args[1];
  return setController(config, ctx);
}

Verdict setTorqueLimit(const CommandIn& c, const CommandContext& ctx) {
  ControllerConfig config = ctx.controller;
  config.torque_limit_B = Vec3(c.args[0], c.args[1], c.args[2]);
  config.torque_limited = !allZero(c);  // otherwise each is above zero (the range)
  return setController(config, ctx);
}

Verdict clearCounters(const CommandContext& ctx) {
  CommandAction a;
  a.kind = CommandAction::Kind::ClearCounters;
  return refusedUnless(ctx.configured, a);
}

Verdict decide(const CommandIn& c, const CommandContext& ctx) {
  const int bad = firstBadArgument(dictionary::kCommands[c.opcode], c);
  if (bad >= 0) {
    return badArgument(static_cast<std::size_t>(bad));
  }
  Verdict v;  // NOOP: nothing to do, nothing to refuse
  switch (static_cast<Opcode>(c.opcode)) {
    case Opcode::Noop:
      break;
    case Opcode::SetMode:
      v = setMode(c, ctx);
      break;
    case Opcode::SlewTo:
      v = slewTo(c, ctx);
      break;
    case Opcode::SetGains:
      v = setGains(c, ctx);
      break;
    case Opcode::SetTorqueLimit:
      v = setTorqueLimit(c, ctx);
      break;
    case Opcode::ClearCounters:
      v = clearCounters(ctx);
      break;
  }
  return v;
}

}  // namespace

CommandResult CommandDispatcher::dispatch(const CommandIn& command, const CommandContext& ctx) {
  CommandResult result;
  CommandResponse& r = result.response;
  r.run = ctx.run;
  r.step = ctx.step;
  r.seq = command.seq;
  r.opcode = command.opcode;
  if (answered(command.seq)) {
    r.status = CommandStatus::Duplicate;
    return result;
  }
  remember(command.seq);
  if (!dictionary::isOpcode(command.opcode)) {
    r.status = CommandStatus::UnknownOpcode;
    return result;
  }
  const Verdict v = decide(command, ctx);
  r.status = v.status;
  r.argument = v.argument;
  result.action = v.action;
  return result;
}

void CommandDispatcher::reset() {
  remembered_ = 0;
  next_ = 0;
}

bool CommandDispatcher::answered(std::uint32_t seq) const {
  for (std::size_t i = 0; i < remembered_; ++i) {
    if (seqs_[i] == seq) {
      return true;
    }
  }
  return false;
}

void CommandDispatcher::remember(std::uint32_t seq) {
  seqs_[next_] = seq;
  next_ = (next_ + 1) % seqs_.size();
  if (remembered_ < seqs_.size()) {
    ++remembered_;
  }
}

}  // namespace acs
