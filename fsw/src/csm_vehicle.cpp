#include "acs/csm_vehicle.hpp"

#include <cmath>
#include <limits>

#include "acs/cdu.hpp"
#include "acs/imu_attitude.hpp"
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
  return unit && validRateObserverConfig(observerConfig(c)) && validJetSelectionConfig(c.csm.jets);
}

void CsmVehicle::configure(const ComponentConfig& c) {
  config_ = c.csm;
  q_NP_ = c.csm.q_NP.normalized();
  observer_.configure(observerConfig(c));
  selector_.configure(c.csm.jets, rcs::nominalJets());
  reset();
}

void CsmVehicle::reset() {
  observer_.reset();
  observer_step_ = 0;
  seen_sample_ = false;
  answering_ = false;
  fired_ = JetImpulse{};
  imu_lost_raised_ = false;
  selector_.enable(kAllJets);
  off();  // no remainders, no jet firing
}

std::optional<StateRejectReason> CsmVehicle::accept(const ImuSample& sample, Estimate& estimate) {
  propagateTo(sample.step);
  Quat q_meas_NB;
  const ImuStatus status = imuAttitude(sample, q_NP_, q_meas_NB);
  if (status != ImuStatus::Ok) {
    return reasonOf(status);
  }
  observer_.correct(q_meas_NB);
  estimate.t_s = sample.t_s;
  estimate.q_NB = observer_.attitude();
  estimate.omega_BN_B = observer_.rate();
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
    observer_.propagate(fired_);
    for (std::uint64_t k = 1; k < periods; ++k) {
      observer_.propagate(JetImpulse{});  // a period without a sample: no command, no jet
    }
  }
  if (newer) {
    observer_step_ = step;
    fired_ = JetImpulse{};
  }
  seen_sample_ = true;
  answering_ = step == observer_step_;
}

void CsmVehicle::fired(const JetSelection& selection) {
  if (answering_) {
    fired_ = selection.effect;
    answering_ = false;
  }
}

JetCommand CsmVehicle::actuate(const Vec3& torque_B) {
  selector_.select(torque_B, selection_);  // a non-finite demand fires nothing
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

void CsmVehicle::countFirings(Telemetry& telemetry) const {
  telemetry.jets_on = selection_.jets_on;
  const std::uint32_t room = std::numeric_limits<std::uint32_t>::max() - telemetry.jet_firings;
  telemetry.jet_firings += selection_.jet_starts < room ? selection_.jet_starts : room;
}

}  // namespace acs
