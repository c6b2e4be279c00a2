// The in-process link: the component is stepped directly, through the same executive the
// SIL FSW node uses.
#pragma once

#include "acs/executive.hpp"

namespace acs::sim {

template <class Component>
class DirectLink {
 public:
  explicit DirectLink(Component& component) : executive_(component) {}

  bool command(const TargetIn& target) {
    executive_.onTarget(target);
    return true;
  }

  //! A ground command, applied at the next step.
  bool send(const CommandIn& command) { return executive_.onCommand(command); }

  bool exchange(const typename Component::Sample& sample, typename Component::Command& command) {
    const typename Component::Out out = executive_.onSample(sample);
    command = out.command;
    telemetry_ = out.telemetry;
    return out.answered;
  }

  const Telemetry& telemetry() const { return telemetry_; }
  //! Why exchange() failed: the only way it can (it builds for the target: no string).
  const char* error() const { return "the component did not answer the sample"; }

 private:
  LockstepExecutive<Component> executive_;
  Telemetry telemetry_{};
};

}  // namespace acs::sim
