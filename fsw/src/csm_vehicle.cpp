#include "acs/csm_vehicle.hpp"

#include <cmath>
#include <limits>

#include "acs/cdu.hpp"
#include "acs/imu_attitude.hpp"
#include "acs/mass_properties.hpp"
#include "acs/phase_plane.hpp"
#include "acs/rcs.hpp"

namespace acs {

namespace {
//! The observer as the vehicle runs it: the controller's design inertia, the DAP's period.
RateObserverConfig observerConfig(const ComponentConfig& c) {
  RateObserverConfig o = c.csm.observer;
  o.design_inertia = c.controller.design_inertia;
  o.period_s = rcs::kPeriod_s;
  return o;
}

StateRejectReason reasonOf(ImuStatus status) {
  switch (status) {
    case ImuStatus::NoAttitude:
      return StateRejectReason::ImuInvalid;
    case ImuStatus::CountOutOfRange:
      return StateRejectReason::CountOutOfRange;
    case ImuStatus::Ok:
    case ImuStatus::NonFiniteTime:
      break;
  }
  return StateRejectReason::NonFinite;
}
}  // namespace

bool CsmVehicle::validConfig(const ComponentConfig& c) {
  const double norm = c.csm.q_NP.norm();
  // Written so that NaN fails the comparison.
  const bool unit = std::fabs(norm - 1.0) <= ComponentLimits::kQuatNormTolerance;
  const bool law = c.csm.jet_law == JetLaw::Pd || c.csm.jet_law == JetLaw::PhasePlane ||
                   c.csm.jet_law == JetLaw::PhasePlaneWide;
  return unit && law && validRateObserverConfig(observerConfig(c)) &&
         validJetSelectionConfig(c.csm.jets);
}

void CsmVehicle::configure(const ComponentConfig& c) {
  config_ = c.csm;
  q_NP_ = c.csm.q_NP.normalized();
  observer_.configure(observerConfig(c));
  selector_.configure(c.csm.jets, rcs::nominalJets());
  fdir_.configure(selector_.jetTorques_B(), observer_.designInertia(), observer_.gains(),
                  rcs::kPeriod_s);
  // The phase plane's axes and accelerations: each couple's torque over the design inertia
  // about its own axis (the AGC's, products of inertia left out).
  const Mat3 J =
      c.controller.design_inertia == DesignInertia::Full ? inertiaFull() : inertiaSimplified();
  const Mat3& C = selector_.coupleTorques_B();
  for (int k = 0; k < kControlAxes; ++k) {
    const Vec3 axis = C.col(k).normalized();
    control_axes_.row(k) = axis.transpose();
    axis_accel_[k] = C.col(k).norm() / axis.dot(J * axis);
  }
  reset();
}

void CsmVehicle::reset() {
  observer_.reset();
  observer_step_ = 0;
  seen_sample_ = false;
  answering_ = false;
  fired_ = JetImpulse{};
  fired_ticks_ = OnTicks{};
  last_moment_B_ = Vec3::Zero();
  imu_lost_raised_ = false;
  fdir_.reset();
  isolated_now_ = false;
  enableJets(kAllJets);
  off();  // no remainders, no jet firing
}

std::optional<StateRejectReason> CsmVehicle::accept(const ImuSample& sample, Estimate& estimate) {
  propagateTo(sample.step);
  Quat q_meas_NB;
  const ImuStatus status = imuAttitude(sample, q_NP_, q_meas_NB);
  if (status != ImuStatus::Ok) {
    fdir_.interrupt();
    return reasonOf(status);
  }
  const bool estimating = observer_.initialized();
  observer_.correct(q_meas_NB);
  isolated_now_ =
      estimating && fdir_.correct(observer_.innovation(), observer_.rate(), sample.step);
  if (!estimating) {
    fdir_.restart();
  }
  if (isolated_now_) {
    enableJets(ground_enabled_);
  }
  estimate.t_s = sample.t_s;
  estimate.q_NB = observer_.attitude();
  estimate.omega_BN_B = observer_.rate();
  if (fdir_.isolated()) {
    // A jet on all the time makes the rate a sawtooth within the period, its value at the
    // samples off its mean by J⁻¹M/h: the law damps the mean, or it holds an error against it.
    estimate.omega_BN_B += observer_.designInertiaInverse() * last_moment_B_ / rcs::kPeriod_s;
  }
  estimate.gimbal_rad = cdu::angle(sample.mga_cnt);
  estimate.gimbal_angles = gimbalAngles(sample);
  return std::nullopt;
}

// The component gives the vehicle only samples newer than the last accepted one, but a
// rejected sample may be newer than a later one: the observer never goes back.
void CsmVehicle::propagateTo(std::uint64_t step) {
  const bool newer = !seen_sample_ || step > observer_step_;
  const std::uint64_t periods = seen_sample_ && newer ? step - observer_step_ : 0;
  if (periods > kMaxCoastPeriods) {
    observer_.reset();  // too stale to dead-reckon: the next valid sample restarts it
  } else if (periods > 0) {
    // An isolated failed-on jet fires every period, whatever was commanded.
    const JetImpulse stuck = fdir_.stuckImpulse();
    observer_.propagate({fired_.impulse_B + stuck.impulse_B, fired_.moment_B + stuck.moment_B});
    last_moment_B_ = periods == 1 ? Vec3(fired_.moment_B + stuck.moment_B) : Vec3::Zero();
    fdir_.propagate(fired_ticks_);
    for (std::uint64_t k = 1; k < periods; ++k) {
      observer_.propagate(stuck);  // a period without a sample: no command, no jet
      fdir_.propagate(OnTicks{});
    }
  }
  if (newer) {
    observer_step_ = step;
    fired_ = JetImpulse{};
    fired_ticks_ = OnTicks{};
  }
  seen_sample_ = true;
  answering_ = step == observer_step_;
}

void CsmVehicle::fired(const JetSelection& selection) {
  if (answering_) {
    fired_ = selection.effect;
    fired_ticks_ = selection.on_ticks;
    answering_ = false;
  }
}

JetCommand CsmVehicle::actuate(const Vec3& torque_B) {
  // The isolated jet's torque is there whatever fires: the other jets make the rest.
  selector_.select(torque_B - fdir_.stuckTorque_B(), selection_);  // non-finite: none
  return commandOfSelection();
}

JetCommand CsmVehicle::actuateLaw(const ControlOutput& law) {
  if (config_.jet_law == JetLaw::Pd) {
    return actuate(law.torque_B);
  }
  const double db = phase_plane::deadband(config_.jet_law);
  const Vec3 e = control_axes_ * law.attitude_error;
  const Vec3 w = control_axes_ * law.rate_error;
  std::array<std::int32_t, kControlAxes> ticks{};
  for (int k = 0; k < kControlAxes; ++k) {
    ticks[static_cast<std::size_t>(k)] =
        phase_plane::onTicks(phase_plane::rateChange(e[k], w[k], db), axis_accel_[k]);
  }
  selector_.fireAxes(ticks, selection_);
  return commandOfSelection();
}

JetCommand CsmVehicle::commandOfSelection() {
  fired(selection_);
  JetCommand command;
  command.on_ticks = selection_.on_ticks;
  return command;
}

JetCommand CsmVehicle::off() {
  selector_.reset();
  selection_ = JetSelection{};
  fired(selection_);
  return JetCommand{};
}

Vec3 CsmVehicle::torqueOf(const JetCommand& command) const {
  return jetImpulse(command.on_ticks, selector_.jetTorques_B()).impulse_B / rcs::kPeriod_s;
}

void CsmVehicle::rejected(StateRejectReason reason, const Estimate& last_valid, EventLog& events) {
  if (reason == StateRejectReason::ImuInvalid && !imu_lost_raised_) {
    events.raise(EventId::ImuLost,
                 {last_valid.gimbal_rad, static_cast<double>(last_valid.step), 0.0, 0.0});
    imu_lost_raised_ = true;
  }
}

void CsmVehicle::enableJets(JetMask enabled) {
  ground_enabled_ = enabled;
  selector_.enable(static_cast<JetMask>(enabled & ~fdir_.isolation().disabled));
}

void CsmVehicle::accepted(EventLog& events) {
  if (isolated_now_) {
    const JetIsolation& i = fdir_.isolation();
    events.raise(EventId::JetFailedOn, {static_cast<double>(i.jet), static_cast<double>(i.disabled),
                                        static_cast<double>(i.candidates), i.residual_Nm});
    isolated_now_ = false;
  }
}

void CsmVehicle::countFirings(Telemetry& telemetry) const {
  telemetry.jets_on = selection_.jets_on;
  const std::uint32_t room = std::numeric_limits<std::uint32_t>::max() - telemetry.jet_firings;
  telemetry.jet_firings += selection_.jet_starts < room ? selection_.jet_starts : room;
}

}  // namespace acs
