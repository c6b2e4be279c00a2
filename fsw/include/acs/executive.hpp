// The lockstep executive: how any driver (the in-process loop, the SIL FSW node) feeds a
// component, so that both behave the same. A new run number resets the component and
// re-applies the target in force; each sample is answered by one step().
#pragma once

#include <cstdint>

#include "acs/component.hpp"

namespace acs {

template <class Component>
class LockstepExecutive {
 public:
  using Sample = typename Component::Sample;
  using Out = typename Component::Out;

  explicit LockstepExecutive(Component& component) : component_(component) {}

  //! A target from ground: it becomes the target in force and is applied on the next step.
  void onTarget(const TargetIn& target) {
    target_ = target;
    has_target_ = true;
    target_pending_ = true;
  }

  //! A sample from the plant: one step(); a new run resets the component first.
  Out onSample(const Sample& sample) {
    if (!has_run_ || sample.run != run_) {
      component_.reset();
      run_ = sample.run;
      has_run_ = true;
      target_pending_ = has_target_;
    }
    return stepWith(&sample);
  }

  //! A period with no new sample (a real-time executive's tick).
  Out onMissingSample() { return stepWith(nullptr); }

 private:
  Out stepWith(const Sample* sample) {
    const TargetIn* target = target_pending_ ? &target_ : nullptr;
    target_pending_ = false;
    return component_.step(sample, target);
  }

  Component& component_;
  TargetIn target_{};
  bool has_target_ = false;
  bool target_pending_ = false;
  bool has_run_ = false;
  std::uint32_t run_ = 0;
};

}  // namespace acs
