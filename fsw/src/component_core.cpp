// The part of the component every vehicle shares (fsw/README.md, "The component"), compiled
// once: a translation unit of its own, so that no vehicle's Component<Vehicle> inlines a copy.
#include <algorithm>
#include <cmath>

#include "acs/component.hpp"
#include "acs/imu_attitude.hpp"
#include "acs/saturating.hpp"
#include "acs/so3.hpp"

namespace acs {

namespace {
double number(std::uint8_t code) { return static_cast<double>(code); }

constexpr double kAmgbPeriod_s = 1.0;      //!< the AGC evaluated AMGB once a second
constexpr double kTimeTolerance_s = 1e-6;  //!< sample times are sums of periods: a few ulps off

//! Gimbal flags of an angle that must stay away from ±90° (3-2-1 pitch, or the IMU's MGA).
std::uint32_t gimbalFlagsOf(double angle_rad) {
  const double a = std::fabs(angle_rad);
  std::uint32_t flags = 0;
  if (a > ComponentLimits::kGimbalWarningAngle) {
    flags |= fault::kGimbalWarning;
  }
  if (a > ComponentLimits::kGimbalAlarmAngle) {
    flags |= fault::kGimbalAlarm;
  }
  return flags;
}

//! Why a target cannot be taken, or nothing.
std::optional<TargetRejectReason> targetProblem(const TargetIn& t, double norm) {
  if (!std::isfinite(norm) || !t.omega_DN_D.allFinite() || !t.omega_dot_DN_D.allFinite()) {
    return TargetRejectReason::NonFinite;
  }
  if (norm < ComponentLimits::kMinTargetNorm) {
    return TargetRejectReason::TooSmall;
  }
  if (t.omega_DN_D.norm() > ComponentLimits::kMaxRate) {
    return TargetRejectReason::TooFast;
  }
  if (t.omega_dot_DN_D.norm() > ComponentLimits::kMaxTargetAccel) {
    return TargetRejectReason::AccelTooHigh;
  }
  return std::nullopt;
}
}  // namespace

StepReport::StepReport() = default;

Status ComponentCore::checkLaw(const ComponentConfig& config) {
  if (!validControllerConfig(config.controller)) {
    return Status::InvalidController;
  }
  if (!validReferenceConfig(config.reference)) {
    return Status::InvalidReference;
  }
  return Status::Ok;
}

void ComponentCore::take(const ComponentConfig& config) {
  law_config_.controller = config.controller;
  law_config_.reference = config.reference;
  q_NP_ = config.csm.q_NP.normalized();
  configured_ = true;
}

void ComponentCore::resetCore() {
  controller_.configure(law_config_.controller);
  reference_ = ReferenceGenerator{};
  reference_.configure(law_config_.reference);
  dispatcher_.reset();
  events_.reset();
  state_ = ModeState::Standby;
  has_estimate_ = false;
  has_target_ = false;
  attitude_valid_ = false;
  estimate_ = Estimate{};
  q_hold_ = Quat::Identity();
  bad_in_row_ = 0;
  good_in_row_ = 0;
  safe_since_step_ = 0;
  amgb_valid_ = false;
  telemetry_ = Telemetry{};
}

std::uint32_t ComponentCore::beginStep(bool has_sample, std::uint32_t run, std::uint64_t step) {
  const std::uint32_t previous_faults = telemetry_.faults;
  telemetry_.faults = 0;
  // The law's fields carry nothing of an earlier step: law() fills them when it runs.
  const Vec3 zero = Vec3::Zero();  // one zero for all (setZero() on each costs twice the code)
  telemetry_.attitude_error = zero;
  telemetry_.rate_error = zero;
  telemetry_.error_angle = 0.0;
  telemetry_.omega_est_B = zero;
  telemetry_.law_valid = 0;
  if (has_sample) {
    telemetry_.run = run;
    telemetry_.step = step;
  }
  events_.beginStep(telemetry_.run, telemetry_.step);
  return previous_faults;
}

VehicleRequest ComponentCore::applyCommands(const CommandIn* commands, std::size_t count,
                                            bool has_jets, Responses& responses,
                                            std::size_t& response_count) {
  VehicleRequest request;
  for (std::size_t i = 0; i < std::min(count, ComponentLimits::kCommandsPerStep); ++i) {
    // NOLINTNEXTLINE(cppcoreguidelines-pro-bounds-pointer-arithmetic): the caller's count commands
    apply(commands[i], has_jets, responses, response_count, request);
  }
  return request;
}

Input ComponentCore::missing() {
  saturatingIncrement(telemetry_.stale_steps);
  telemetry_.faults |= fault::kStateMissing;
  attitude_valid_ = false;
  return Input::Missing;
}

bool ComponentCore::ignored(std::uint64_t step) {
  if (!(has_estimate_ && step <= estimate_.step)) {
    return false;
  }
  saturatingIncrement(telemetry_.rejected_states);
  telemetry_.faults |= fault::kStateIgnored;
  events_.rejected(Streak::State, number(static_cast<std::uint8_t>(StateRejectReason::NotNewer)),
                   static_cast<double>(step));
  return true;
}

Input ComponentCore::judged(const std::optional<StateRejectReason>& reason, Estimate& next,
                            std::uint64_t step) {
  if (reason) {
    saturatingIncrement(telemetry_.rejected_states);
    telemetry_.faults |= fault::kStateRejected;
    events_.rejected(Streak::State, number(static_cast<std::uint8_t>(*reason)),
                     static_cast<double>(step));
    attitude_valid_ = false;
    return Input::Invalid;
  }
  events_.accepted(Streak::State);
  next.step = step;
  estimate_ = next;
  if (!has_estimate_) {
    q_hold_ = estimate_.q_NB;
  }
  has_estimate_ = true;
  attitude_valid_ = true;
  return Input::Valid;
}

void ComponentCore::acceptTarget(const TargetIn& target) {
  const double norm = target.q_ND.norm();
  if (const auto reason = targetProblem(target, norm)) {
    saturatingIncrement(telemetry_.rejected_targets);
    telemetry_.faults |= fault::kTargetRejected;
    events_.rejected(Streak::Target, number(static_cast<std::uint8_t>(*reason)),
                     static_cast<double>(target.seq));
    return;
  }
  events_.accepted(Streak::Target);
  Reference r;
  r.q_ND = Quat(target.q_ND.coeffs() / norm);
  r.omega_DN_D = target.omega_DN_D;
  r.omega_dot_DN_D = target.omega_dot_DN_D;
  reference_.configure(law_config_.reference);
  // A slew starts from where the body is now; before any sample, from the target itself.
  reference_.command(r, has_estimate_ ? estimate_.q_NB : r.q_ND, estimate_.t_s);
  has_target_ = true;
}

void ComponentCore::apply(const CommandIn& command, bool has_jets, Responses& responses,
                          std::size_t& response_count, VehicleRequest& request) {
  CommandContext context;
  context.run = telemetry_.run;
  context.step = telemetry_.step;
  context.configured = configured_;
  context.state = state_;
  context.attitude_valid = attitude_valid_;
  context.has_target = has_target_;
  context.controller = controller_.config();
  context.has_jets = has_jets;
  const CommandResult result = dispatcher_.dispatch(command, context);
  applyAction(result.action);
  const bool ok = result.response.status == CommandStatus::Ok;
  saturatingIncrement(ok ? telemetry_.commands_accepted : telemetry_.commands_rejected);
  raiseCommandEvent(events_, result.response);
  responses[response_count++] = result.response;
  request.clear_counters =
      request.clear_counters || result.action.kind == CommandAction::Kind::ClearCounters;
  if (result.action.kind == CommandAction::Kind::SetJetEnable) {
    request.set_jets = true;
    request.jets_enabled = result.action.jets_enabled;
  }
}

void ComponentCore::applyAction(const CommandAction& a) {
  switch (a.kind) {
    case CommandAction::Kind::None:
      break;
    case CommandAction::Kind::SetMode:
      transition(a.event, ModeCause::Command);
      break;
    case CommandAction::Kind::SlewTo: {
      ReferenceConfig slew = law_config_.reference;
      slew.kind = ReferenceKind::Slew;
      slew.slew_rate_max = a.slew_rate;
      slew.slew_accel_max = a.slew_accel;
      reference_.configure(slew);
      Reference r;
      r.q_ND = a.q_ND;
      reference_.command(r, estimate_.q_NB, estimate_.t_s);
      has_target_ = true;
      transition(a.event, ModeCause::Command);
      break;
    }
    case CommandAction::Kind::SetController:
      controller_.configure(a.controller);
      break;
    case CommandAction::Kind::ClearCounters:
      telemetry_.rejected_states = 0;
      telemetry_.rejected_targets = 0;
      telemetry_.stale_steps = 0;
      telemetry_.commands_accepted = 0;
      telemetry_.commands_rejected = 0;
      break;
    case CommandAction::Kind::SetJetEnable:
      break;  // the vehicle's: applyCommands hands it on
  }
}

void ComponentCore::transition(ModeEvent event, ModeCause cause) {
  const ModeRule rule = modeRule(state_, event);
  if (rule.action == ModeAction::Hold) {
    q_hold_ = estimate_.q_NB;
    has_target_ = false;
  }
  const ModeState to =
      rule.action == ModeAction::Resume && has_target_ ? ModeState::Track : rule.to;
  const Mode next = modeOf(to);
  if (next != mode()) {
    ModeTransition t;
    t.from = mode();
    t.to = next;
    t.cause = cause;
    t.bad_in_row = bad_in_row_;
    t.has_attitude = has_estimate_;
    t.steps_in_safe = t.from == Mode::Safe ? telemetry_.step - safe_since_step_ : 0;
    raiseModeChange(events_, t);
    safe_since_step_ = next == Mode::Safe ? telemetry_.step : safe_since_step_;
  }
  state_ = to;
}

void ComponentCore::updateMode(Input input) {
  if (input == Input::Valid) {
    saturatingIncrement(good_in_row_);
    bad_in_row_ = 0;
  } else {
    saturatingIncrement(bad_in_row_);
    good_in_row_ = 0;
  }
  if (bad_in_row_ >= ComponentLimits::kBadToSafe) {
    transition(ModeEvent::BadInputs, ModeCause::Inputs);
  } else if (good_in_row_ >= ComponentLimits::kGoodToTrack) {
    transition(ModeEvent::GoodInputs, ModeCause::Inputs);
  }
  if (has_target_) {
    transition(ModeEvent::Target, ModeCause::Inputs);
  }
}

void ComponentCore::refreshAmgb() {
  const double t = estimate_.t_s;
  const bool every_period = controller_.config().amgb_refresh == AmgbRefresh::Period;
  if (!amgb_valid_ || every_period || t >= amgb_due_s_ - kTimeTolerance_s) {
    amgb_at_ = estimate_.gimbal_angles;
    amgb_due_s_ = t + kAmgbPeriod_s;
    amgb_valid_ = true;
  }
}

const ControlOutput& ComponentCore::law() {
  Reference ref = has_target_ ? reference_.at(estimate_.t_s) : Reference{q_hold_};
  GimbalInput gimbal;
  if (controller_.config().error == ErrorKind::Gimbal) {
    // KALCMANU's desired gimbal angles; a hold keeps those of its attitude.
    if (has_target_) {
      reference_.steer(estimate_.t_s, q_NP_, ref);
    } else {
      ref.gimbal_PD = gimbalAngles(q_NP_, q_hold_);
    }
    refreshAmgb();
    gimbal.measured = estimate_.gimbal_angles;
    gimbal.amgb_at = amgb_at_;
  }
  law_output_ = controller_.update(estimate_.q_NB, estimate_.omega_BN_B, ref, gimbal);
  const ControlOutput& u = law_output_;
  telemetry_.attitude_error = u.attitude_error;
  telemetry_.rate_error = u.rate_error;
  telemetry_.error_angle = u.error_angle;
  telemetry_.omega_est_B = estimate_.omega_BN_B;
  telemetry_.law_valid = 1;
  return u;
}

void ComponentCore::finishStep(std::uint32_t previous_faults) {
  if (configured_) {
    telemetry_.faults |= has_estimate_ ? gimbalFlagsOf(estimate_.gimbal_rad) : 0U;
    acs::raiseGimbalEdges(events_, previous_faults, telemetry_.faults, estimate_.gimbal_rad);
  } else {
    telemetry_.faults |= fault::kNotConfigured;
  }
  telemetry_.mode = mode();
}

void ComponentCore::report(bool answered, StepReport& out) const {
  out.answered = answered;
  out.telemetry = telemetry_;
}

}  // namespace acs
