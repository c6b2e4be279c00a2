// The in-process link: the component is stepped directly, through the same executive the
// SIL FSW node uses, and every answer to a ground command is handed to a callback as the SIL
// FSW node publishes it.
#pragma once

#include "acs/executive.hpp"

namespace acs::sim {

//! A response callback that keeps nothing: (response, queue_full) is what a callback takes.
struct IgnoreResponses {
  void operator()(const CommandResponse&, bool) const {}
};

template <class Component, class OnResponse = IgnoreResponses>
class DirectLink {
 public:
  explicit DirectLink(Component& component, OnResponse on_response = {})
      : executive_(component), on_response_(on_response) {}

  bool command(const TargetIn& target) {
    executive_.onTarget(target);
    return true;
  }

  //! A ground command, applied at the next step; with the queue full, answered REFUSED at
  //! once, as the SIL FSW node answers it. The link itself cannot fail.
  bool send(const CommandIn& command) {
    if (!executive_.onCommand(command)) {
      on_response_(queueFullAnswer(command, run_, step_), true);
    }
    return true;
  }

  bool exchange(const typename Component::Sample& sample, typename Component::Command& command) {
    const typename Component::Out out = executive_.onSample(sample);
    command = out.command;
    telemetry_ = out.telemetry;
    run_ = sample.run;
    step_ = sample.step;
    for (std::size_t i = 0; i < out.response_count; ++i) {
      on_response_(out.responses[i], false);
    }
    return out.answered;
  }

  const Telemetry& telemetry() const { return telemetry_; }
  //! Why exchange() failed: the only way it can (it builds for the target: no string).
  const char* error() const { return "the component did not answer the sample"; }

 private:
  LockstepExecutive<Component> executive_;
  OnResponse on_response_;
  Telemetry telemetry_{};
  std::uint32_t run_ = 0;  //!< of the last sample served
  std::uint64_t step_ = 0;
};

}  // namespace acs::sim
