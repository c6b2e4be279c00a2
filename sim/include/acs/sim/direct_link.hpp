// The in-process link: the component is stepped directly, through the same executive the
// SIL FSW node uses.
#pragma once

#include "acs/executive.hpp"

namespace acs::sim {

class DirectLink {
 public:
  explicit DirectLink(AttitudeControlComponent& component) : executive_(component) {}

  bool command(const TargetIn& target) {
    executive_.onTarget(target);
    return true;
  }

  bool exchange(const StateIn& state, Vec3& torque_B) {
    const StepOut out = executive_.onState(state);
    torque_B = out.torque.torque_B;
    telemetry_ = out.telemetry;
    return out.answered;
  }

  const Telemetry& telemetry() const { return telemetry_; }

 private:
  LockstepExecutive executive_;
  Telemetry telemetry_{};
};

}  // namespace acs::sim
