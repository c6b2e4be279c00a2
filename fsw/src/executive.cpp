#include "acs/executive.hpp"

namespace acs {

void LockstepExecutive::onTarget(const TargetIn& target) {
  target_ = target;
  has_target_ = true;
  target_pending_ = true;
}

StepOut LockstepExecutive::onState(const StateIn& state) {
  if (!has_run_ || state.run != run_) {
    component_.reset();
    run_ = state.run;
    has_run_ = true;
    target_pending_ = has_target_;
  }
  return stepWith(&state);
}

StepOut LockstepExecutive::onMissingState() { return stepWith(nullptr); }

StepOut LockstepExecutive::stepWith(const StateIn* state) {
  const TargetIn* target = target_pending_ ? &target_ : nullptr;
  target_pending_ = false;
  return component_.step(state, target);
}

}  // namespace acs
