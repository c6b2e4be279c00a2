#include "acs/component.hpp"

#include <cmath>
#include <limits>

namespace acs {

namespace {
void saturatingIncrement(std::uint32_t& counter) {
  if (counter < std::numeric_limits<std::uint32_t>::max()) {
    ++counter;
  }
}
}  // namespace

Status AttitudeControlComponent::configure(const ComponentConfig& config) {
  if (!validControllerConfig(config.controller)) {
    return Status::InvalidController;
  }
  if (!validReferenceConfig(config.reference)) {
    return Status::InvalidReference;
  }
  config_ = config;
  controller_.configure(config.controller);
  configured_ = true;
  reset();
  return Status::Ok;
}

void AttitudeControlComponent::reset() {
  reference_ = ReferenceGenerator{};
  reference_.configure(config_.reference);
  mode_ = Mode::Standby;
  has_state_ = false;
  has_target_ = false;
  last_state_ = StateIn{};
  q_hold_ = Quat::Identity();
  bad_in_row_ = 0;
  good_in_row_ = 0;
  telemetry_ = Telemetry{};
}

StepOut AttitudeControlComponent::step(const StateIn* state, const TargetIn* newTarget) {
  telemetry_.faults = 0;
  if (state != nullptr) {
    telemetry_.run = state->run;
    telemetry_.step = state->step;
  }
  Input input = Input::Missing;
  if (configured_) {
    input = acceptState(state);
    if (newTarget != nullptr) {
      acceptTarget(*newTarget);
    }
    if (input != Input::Ignored) {
      updateMode(input);
      computeTorque(input);
    }
    telemetry_.faults |= gimbalFlags();
  } else {
    telemetry_.faults |= fault::kNotConfigured;
  }
  telemetry_.mode = mode_;

  StepOut out;
  out.answered = state != nullptr && input != Input::Ignored;
  out.torque.run = telemetry_.run;
  out.torque.step = telemetry_.step;
  out.torque.torque_B = telemetry_.torque_B;
  out.telemetry = telemetry_;
  return out;
}

AttitudeControlComponent::Input AttitudeControlComponent::acceptState(const StateIn* state) {
  if (state == nullptr) {
    saturatingIncrement(telemetry_.stale_steps);
    telemetry_.faults |= fault::kStateMissing;
    return Input::Missing;
  }
  if (has_state_ && state->step <= last_state_.step) {
    saturatingIncrement(telemetry_.rejected_states);
    telemetry_.faults |= fault::kStateIgnored;
    return Input::Ignored;
  }
  const bool finite = std::isfinite(state->t_s) && state->q_NB.coeffs().allFinite() &&
                      state->omega_BN_B.allFinite();
  const double norm = finite ? state->q_NB.norm() : 0.0;
  if (!finite || std::fabs(norm - 1.0) > ComponentLimits::kQuatNormTolerance ||
      !(state->omega_BN_B.norm() <= ComponentLimits::kMaxRate)) {
    saturatingIncrement(telemetry_.rejected_states);
    telemetry_.faults |= fault::kStateRejected;
    return Input::Invalid;
  }
  last_state_ = *state;
  last_state_.q_NB.coeffs() /= norm;
  if (!has_state_) {
    q_hold_ = last_state_.q_NB;
  }
  has_state_ = true;
  return Input::Valid;
}

void AttitudeControlComponent::acceptTarget(const TargetIn& target) {
  const double norm = target.q_ND.norm();
  const bool valid = std::isfinite(norm) && norm >= ComponentLimits::kMinTargetNorm &&
                     target.omega_DN_D.allFinite() && target.omega_dot_DN_D.allFinite() &&
                     target.omega_DN_D.norm() <= ComponentLimits::kMaxRate &&
                     target.omega_dot_DN_D.norm() <= ComponentLimits::kMaxTargetAccel;
  if (!valid) {
    saturatingIncrement(telemetry_.rejected_targets);
    telemetry_.faults |= fault::kTargetRejected;
    return;
  }
  Reference r;
  r.q_ND = Quat(target.q_ND.coeffs() / norm);
  r.omega_DN_D = target.omega_DN_D;
  r.omega_dot_DN_D = target.omega_dot_DN_D;
  // A slew starts from where the body is now; before any state, from the target itself.
  reference_.command(r, has_state_ ? last_state_.q_NB : r.q_ND, last_state_.t_s);
  has_target_ = true;
}

void AttitudeControlComponent::updateMode(Input input) {
  if (input == Input::Valid) {
    saturatingIncrement(good_in_row_);
    bad_in_row_ = 0;
  } else {
    saturatingIncrement(bad_in_row_);
    good_in_row_ = 0;
  }
  const Mode nominal = has_target_ ? Mode::Track : Mode::Standby;
  if (bad_in_row_ >= ComponentLimits::kBadToSafe) {
    mode_ = Mode::Safe;
  } else if (mode_ != Mode::Safe || good_in_row_ >= ComponentLimits::kGoodToTrack) {
    mode_ = nominal;
  }
}

void AttitudeControlComponent::computeTorque(Input input) {
  if (mode_ == Mode::Safe) {
    telemetry_.torque_B =
        has_state_ ? controller_.rateDamping(last_state_.omega_BN_B) : Vec3::Zero();
    return;
  }
  if (input != Input::Valid) {
    return;  // a bad or missing state holds the last torque until SAFE takes over
  }
  Reference ref;
  if (has_target_) {
    ref = reference_.at(last_state_.t_s);
  } else {
    ref.q_ND = q_hold_;
  }
  const ControlOutput u = controller_.update(last_state_.q_NB, last_state_.omega_BN_B, ref);
  telemetry_.attitude_error = u.attitude_error;
  telemetry_.rate_error = u.rate_error;
  telemetry_.omega_est_B = last_state_.omega_BN_B;
  telemetry_.error_angle = u.error_angle;
  telemetry_.torque_B = u.torque_B;
}

std::uint32_t AttitudeControlComponent::gimbalFlags() const {
  if (!has_state_) {
    return 0;
  }
  // |pitch| > limit  <=>  |sin pitch| > sin(limit), with sin pitch = 2(wy − xz) (SPEC §2).
  const Quat& q = last_state_.q_NB;
  const double sin_pitch = std::fabs(2.0 * (q.w() * q.y() - q.x() * q.z()));
  std::uint32_t flags = 0;
  if (sin_pitch > std::sin(ComponentLimits::kGimbalWarningPitch)) {
    flags |= fault::kGimbalWarning;
  }
  if (sin_pitch > std::sin(ComponentLimits::kGimbalAlarmPitch)) {
    flags |= fault::kGimbalAlarm;
  }
  return flags;
}

}  // namespace acs
