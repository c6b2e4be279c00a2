// The lockstep executive: how any driver (the in-process loop, the SIL FSW node) feeds the
// component, so that both behave the same. A new run number resets the component and
// re-applies the target in force; each state is answered by one step().
#pragma once

#include <cstdint>

#include "acs/component.hpp"

namespace acs {

class LockstepExecutive {
 public:
  explicit LockstepExecutive(AttitudeControlComponent& component) : component_(component) {}

  //! A target from ground: it becomes the target in force and is applied on the next step.
  void onTarget(const TargetIn& target);

  //! A state from the plant: one step(); a new run resets the component first.
  StepOut onState(const StateIn& state);

  //! A period with no new state (a wall-clock executive's tick).
  StepOut onMissingState();

 private:
  StepOut stepWith(const StateIn* state);

  AttitudeControlComponent& component_;
  TargetIn target_{};
  bool has_target_ = false;
  bool target_pending_ = false;
  bool has_run_ = false;
  std::uint32_t run_ = 0;
};

}  // namespace acs
