// The component's vehicle-dependent part (fsw/README.md, "The component"), instantiated for
// both vehicles, and the ideal vehicle; the shared part is component_core.cpp.
#include "acs/component.hpp"

#include <cmath>

#include "acs/csm_vehicle.hpp"
#include "acs/so3.hpp"

namespace acs {

std::optional<StateRejectReason> IdealVehicle::accept(const StateIn& state, Estimate& estimate) {
  if (!(std::isfinite(state.t_s) && state.q_NB.coeffs().allFinite() &&
        state.omega_BN_B.allFinite())) {
    return StateRejectReason::NonFinite;
  }
  const double norm = state.q_NB.norm();
  if (std::fabs(norm - 1.0) > ComponentLimits::kQuatNormTolerance) {
    return StateRejectReason::NotUnit;
  }
  if (!(state.omega_BN_B.norm() <= ComponentLimits::kMaxRate)) {
    return StateRejectReason::TooFast;
  }
  estimate.t_s = state.t_s;
  estimate.q_NB = Quat(state.q_NB.coeffs() / norm);
  estimate.omega_BN_B = state.omega_BN_B;
  estimate.gimbal_rad = toEuler321(estimate.q_NB).pitch;
  return std::nullopt;
}

TorqueOut IdealVehicle::actuate(const Vec3& torque_B) {
  TorqueOut out;
  out.torque_B = torque_B;
  return out;
}

template <class Vehicle>
Status Component<Vehicle>::configure(const ComponentConfig& config) {
  const Status law_status = checkLaw(config);
  if (law_status != Status::Ok) {
    return law_status;
  }
  if (!Vehicle::validConfig(config)) {
    return Status::InvalidVehicle;
  }
  take(config);
  vehicle_.configure(config);
  reset();
  return Status::Ok;
}

template <class Vehicle>
void Component<Vehicle>::reset() {
  resetCore();
  vehicle_.reset();
  command_ = vehicle_.off();
}

template <class Vehicle>
typename Component<Vehicle>::Out Component<Vehicle>::step(const Sample* sample,
                                                          const TargetIn* newTarget,
                                                          const CommandIn* commands,
                                                          std::size_t command_count) {
  const bool has_sample = sample != nullptr;
  const std::uint32_t previous_faults =
      beginStep(has_sample, has_sample ? sample->run : 0U, has_sample ? sample->step : 0U);
  Out out;
  const VehicleRequest request =
      applyCommands(commands, command_count, Vehicle::kHasJets, out.responses, out.response_count);
  if (request.clear_counters) {
    vehicle_.clearCounters(telemetry());
  }
  if (request.set_jets) {
    vehicle_.enableJets(request.jets_enabled);
  }
  Input input = Input::Missing;
  if (configured()) {
    input = accept(sample);
    if (newTarget != nullptr) {
      acceptTarget(*newTarget);
    }
    if (input != Input::Ignored) {
      updateMode(input);
      actuate(input);
    }
  }
  finishStep(previous_faults);
  telemetry().torque_B = vehicle_.torqueOf(command_);

  report(has_sample && input != Input::Ignored, out);
  out.command = command_;
  out.command.run = telemetry().run;
  out.command.step = telemetry().step;
  return out;
}

template <class Vehicle>
Input Component<Vehicle>::accept(const Sample* sample) {
  if (sample == nullptr) {
    return missing();
  }
  if (ignored(sample->step)) {
    return Input::Ignored;
  }
  Estimate next = estimate();
  const std::optional<StateRejectReason> reason = vehicle_.accept(*sample, next);
  const Input input = judged(reason, next, sample->step);
  if (reason) {
    vehicle_.rejected(*reason, estimate(), events());  // the estimate is the last valid one
  } else {
    vehicle_.accepted(events());
  }
  return input;
}

template <class Vehicle>
void Component<Vehicle>::actuate(Input input) {
  if (mode() == Mode::Safe) {
    command_ = hasEstimate() && vehicle_.dampsInSafe(input)
                   ? vehicle_.actuate(controller().rateDamping(estimate().omega_BN_B))
                   : vehicle_.off();
  } else if (input != Input::Valid) {
    command_ = vehicle_.hold(command_);
  } else {
    command_ = vehicle_.actuateLaw(law());
  }
  vehicle_.countFirings(telemetry());
}

template class Component<IdealVehicle>;
template class Component<CsmVehicle>;

}  // namespace acs
