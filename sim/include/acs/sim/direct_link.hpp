// The in-process link: the component is stepped directly, through the same executive the
// SIL FSW node uses.
#pragma once

#include <string>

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

  bool exchange(const typename Component::Sample& sample, typename Component::Command& command) {
    const typename Component::Out out = executive_.onSample(sample);
    command = out.command;
    telemetry_ = out.telemetry;
    if (!out.answered) {
      error_ = "the component did not answer step " + std::to_string(sample.step);
    }
    return out.answered;
  }

  const Telemetry& telemetry() const { return telemetry_; }
  const std::string& error() const { return error_; }

 private:
  LockstepExecutive<Component> executive_;
  Telemetry telemetry_{};
  std::string error_;
};

}  // namespace acs::sim
