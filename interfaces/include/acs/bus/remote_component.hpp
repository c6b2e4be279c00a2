// A component that runs elsewhere (the target image behind acs-agent's serial link): what the
// FSW node calls on a component, as virtual functions, so that FswNodeOf serves it with the
// same run rules, checks and answers as the flight component in process.
#pragma once

#include <cstddef>

#include "acs/component.hpp"
#include "acs/events.hpp"

namespace acs::bus {

template <class Vehicle>
class RemoteComponent {
 public:
  using Sample = typename Vehicle::Sample;
  using Command = typename Vehicle::Command;
  using Out = StepOut<Command>;

  RemoteComponent() = default;
  virtual ~RemoteComponent() = default;
  RemoteComponent(const RemoteComponent&) = delete;
  RemoteComponent& operator=(const RemoteComponent&) = delete;
  virtual Status configure(const ComponentConfig& config) = 0;
  virtual Out step(const Sample* sample, const TargetIn* target, const CommandIn* commands,
                   std::size_t command_count) = 0;
  virtual void reset() = 0;
  //! The events of the last step, oldest first.
  virtual DrainResult drainEvents(EventBatch& out) = 0;
};

}  // namespace acs::bus
