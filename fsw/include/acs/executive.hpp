// The lockstep executive: how any driver (the in-process loop, the SIL FSW node) feeds a
// component, so that both behave the same. A new run number resets the component and
// re-applies the target in force; ground commands wait in a bounded queue and are applied at
// the next step boundary, at most ComponentLimits::kCommandsPerStep a step, in arrival order;
// each sample is answered by one step().
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>

#include "acs/component.hpp"

namespace acs {

//! The answer to a command the full queue did not take: REFUSED at the last step answered
//! (run, step), so that every driver answers it the same way instead of dropping it.
inline CommandResponse queueFullAnswer(const CommandIn& command, std::uint32_t run,
                                       std::uint64_t step) {
  CommandResponse r;
  r.run = run;
  r.step = step;
  r.seq = command.seq;
  r.opcode = command.opcode;
  r.status = CommandStatus::Refused;
  return r;
}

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

  //! A command from ground, applied at the next step; false (not queued) when the queue is
  //! full, so the driver can report it lost instead of applying it late or never.
  bool onCommand(const CommandIn& command) {
    if (queued_ == queue_.size()) {
      return false;
    }
    queue_[queued_++] = command;
    return true;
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
    const std::size_t count = std::min(queued_, ComponentLimits::kCommandsPerStep);
    Out out = component_.step(sample, target, queue_.data(), count);
    // The rest move to the front, in order, for the next step.
    std::copy(queue_.begin() + count, queue_.begin() + queued_, queue_.begin());
    queued_ -= count;
    return out;
  }

  //! Commands waiting for a step: four steps' worth.
  static constexpr std::size_t kQueue = 4 * ComponentLimits::kCommandsPerStep;

  Component& component_;
  TargetIn target_{};
  bool has_target_ = false;
  bool target_pending_ = false;
  bool has_run_ = false;
  std::uint32_t run_ = 0;
  std::array<CommandIn, kQueue> queue_{};  //!< waiting commands, oldest first
  std::size_t queued_ = 0;
};

}  // namespace acs
