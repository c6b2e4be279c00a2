#include "acs/commands.hpp"

#include <algorithm>

#include "acs/dictionary_flight.hpp"
#include "acs/so3.hpp"

namespace acs {

namespace {

bool allZero(const CommandIn& command) {
  return std::all_of(command.args.begin(), command.args.end(), [](double x) { return x == 0.0; });
}

//! The first argument outside the dictionary's range, or a nonzero unused one; -1 for none.
int firstBadArgument(const dictionary::CommandSpec& spec, const CommandIn& command) {
  if (spec.all_zero_valid && allZero(command)) {
    return -1;
  }
  for (std::size_t i = 0; i < command.args.size(); ++i) {
    const double x = command.args[i];
    const bool ok = i < spec.arg_count ? dictionary::contains(*spec.ranges[i], x) : x == 0.0;
    if (!ok) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

// Each fills the action of its opcode and says whether the component's state allows it.

//! The mode table's guard of a mode command in the state in force: what it needs, had.
bool permitted(ModeEvent event, const CommandContext& ctx) {
  const unsigned has =
      (ctx.attitude_valid ? kNeedsAttitude : 0U) | (ctx.has_target ? kNeedsTarget : 0U);
  return (static_cast<unsigned>(modeRule(ctx.state, event).refused) & ~has) == 0;
}

bool setMode(const CommandIn& c, const CommandContext& ctx, CommandAction& a) {
  a.kind = CommandAction::Kind::SetMode;
  a.event = static_cast<ModeEvent>(static_cast<std::uint8_t>(c.args[0]));
  return ctx.configured && permitted(a.event, ctx);
}

bool slewTo(const CommandIn& c, const CommandContext& ctx, CommandAction& a) {
  a.kind = CommandAction::Kind::SlewTo;
  a.event = ModeEvent::SlewTo;
  a.q_ND = fromEuler321(Euler321{c.args[0], c.args[1], c.args[2]});
  a.slew_rate = c.args[3];
  a.slew_accel = c.args[4];
  return ctx.configured && permitted(a.event, ctx);
}

bool setGains(const CommandIn& c, const CommandContext& ctx, CommandAction& a) {
  a.kind = CommandAction::Kind::SetController;
  a.controller = ctx.controller;
  a.controller.k_q = c.args[0];
  a.controller.k_w = c.args[1];
  return ctx.configured;
}

bool setTorqueLimit(const CommandIn& c, const CommandContext& ctx, CommandAction& a) {
  a.kind = CommandAction::Kind::SetController;
  a.controller = ctx.controller;
  a.controller.torque_limit_B = Vec3(c.args[0], c.args[1], c.args[2]);
  a.controller.torque_limited = !allZero(c);  // otherwise each is above zero (the range)
  return ctx.configured;
}

bool clearCounters(const CommandContext& ctx, CommandAction& a) {
  a.kind = CommandAction::Kind::ClearCounters;
  return ctx.configured;
}

bool setJetEnable(const CommandIn& c, const CommandContext& ctx, CommandAction& a) {
  a.kind = CommandAction::Kind::SetJetEnable;
  a.jets_enabled = static_cast<std::uint16_t>(c.args[0]);  // a whole number in [0, 65535]
  return ctx.configured && ctx.has_jets;
}

//! BAD_ARGUMENT, REFUSED or OK, with the action, for a known opcode.
void decide(const CommandIn& c, const CommandContext& ctx, CommandResult& result) {
  const int bad = firstBadArgument(dictionary::kCommandSpecs[c.opcode], c);
  if (bad >= 0) {
    result.response.status = CommandStatus::BadArgument;
    result.response.argument = static_cast<std::uint8_t>(bad);
    return;
  }
  CommandAction& a = result.action;
  bool allowed = true;  // NOOP: nothing to do, nothing to refuse
  switch (static_cast<Opcode>(c.opcode)) {
    case Opcode::Noop:
      break;
    case Opcode::SetMode:
      allowed = setMode(c, ctx, a);
      break;
    case Opcode::SlewTo:
      allowed = slewTo(c, ctx, a);
      break;
    case Opcode::SetGains:
      allowed = setGains(c, ctx, a);
      break;
    case Opcode::SetTorqueLimit:
      allowed = setTorqueLimit(c, ctx, a);
      break;
    case Opcode::ClearCounters:
      allowed = clearCounters(ctx, a);
      break;
    case Opcode::SetJetEnable:
      allowed = setJetEnable(c, ctx, a);
      break;
  }
  if (!allowed) {
    result.response.status = CommandStatus::Refused;
    a = CommandAction{};
  }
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
  decide(command, ctx, result);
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
