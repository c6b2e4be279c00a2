#include "acs/bus/fsw_node.hpp"

#include <thread>

#include "acs/bus/wire.hpp"

namespace acs::bus {

using Clock = std::chrono::steady_clock;

namespace {
constexpr Seconds kPoll{0.1};             //!< how often a waiting node looks at its stop flag
constexpr Seconds kFirstTargetWait{0.2};  //!< for the target in force, before a first step
}  // namespace

FswNode::FswNode(Participant& participant, AttitudeControlComponent& component)
    : executive_(component) {
  if (participant.ok()) {
    state_ = participant.reader(TopicId::State);
    target_ = participant.reader(TopicId::Target);
    torque_ = participant.writer(TopicId::Torque);
    telemetry_ = participant.writer(TopicId::Telemetry);
  }
  if (state_ == nullptr || target_ == nullptr || torque_ == nullptr || telemetry_ == nullptr) {
    error_ = participant.error();
  }
}

void FswNode::drainTargets(Seconds wait_for_first) {
  // Before its first step a freshly started FSW gives ground's target in force (a
  // transient-local sample, discovered separately from the states) time to arrive; once.
  Seconds wait = awaited_target_ ? Seconds::zero() : wait_for_first;
  awaited_target_ = awaited_target_ || wait_for_first > Seconds::zero();
  while (const std::optional<wire::AttitudeTarget> t =
             takeNext<wire::AttitudeTarget>(target_, wait)) {
    executive_.onTarget(fromWire(*t));
    wait = Seconds::zero();
  }
}

void FswNode::log(const std::string& line) const {
  if (options_.log != nullptr) {
    *options_.log << "acs-fsw: " << line << std::endl;
  }
}

void FswNode::publish(const AttitudeControlComponent::Out& out, std::uint32_t extra_faults) {
  if (out.answered) {
    wire::TorqueCommand torque = toWire(out.command);
    torque_->write(&torque);
  }
  Telemetry t = out.telemetry;
  t.faults |= extra_faults;
  wire::AcsTelemetry sample = toWire(t);
  telemetry_->write(&sample);
  if (mode_ != t.mode) {
    static const char* const kNames[] = {"STANDBY", "TRACK", "SAFE"};
    log("run " + std::to_string(t.run) + " step " + std::to_string(t.step) + ": mode " +
        kNames[static_cast<int>(t.mode)]);
    mode_ = t.mode;
  }
}

void FswNode::endRun(bool completed) {
  ++(completed ? report_.runs_completed : report_.runs_aborted);
  in_run_ = false;
}

void FswNode::onPlantLost() {
  log("the plant went away after run " + std::to_string(run_) + " step " + std::to_string(step_));
  // No more states: the executive reports missing ones until the component is in SAFE.
  for (std::uint32_t i = 0; i < ComponentLimits::kBadToSafe; ++i) {
    publish(executive_.onMissingSample(), 0);
  }
  endRun(!options_.last_step.has_value());
}

// One loop for both executives (lockstep and real time), kept whole so that its timing reads
// in one place: above clang-tidy's cognitive-complexity threshold on purpose.
// NOLINTNEXTLINE(readability-function-cognitive-complexity)
FswNodeReport FswNode::serve(const FswNodeOptions& options,
                             const volatile std::sig_atomic_t* stop) {
  options_ = options;
  const auto done = [&] {
    return *stop != 0 || (options.runs > 0 &&
                          (report_.runs_completed >= options.runs || report_.runs_aborted > 0));
  };
  const Seconds period(1.0 / options.rate_hz);
  auto next = Clock::now();
  while (!done()) {
    std::optional<StateIn> state;
    bool slipped = false;
    if (options.mode == RunMode::RealTime) {
      next += std::chrono::duration_cast<Clock::duration>(period);
      std::this_thread::sleep_until(next);
      while (const auto s = takeNext<wire::AttitudeState>(state_, Seconds::zero())) {
        state = fromWire(*s);  // the newest state wins
      }
      slipped = Clock::now() > next + period || (in_run_ && !state);
    } else if (const auto s = takeNext<wire::AttitudeState>(state_, kPoll)) {
      state = fromWire(*s);
    }
    drainTargets(state ? kFirstTargetWait : Seconds::zero());
    if (state) {
      if (!in_run_ || state->run != run_) {
        if (in_run_) {
          endRun(!options.last_step.has_value());  // replaced by a new run
        }
        if (done()) {
          break;
        }
        in_run_ = true;
        run_ = state->run;
        log("run " + std::to_string(run_) + ": first state at step " + std::to_string(state->step));
      }
      publish(executive_.onSample(*state), slipped ? fault::kCycleSlip : 0);
      step_ = state->step;
      ++report_.steps;
      if (options.last_step && state->step >= *options.last_step) {
        endRun(true);
      }
    } else if (in_run_ && matchedCount(state_) == 0) {
      onPlantLost();
    } else if (in_run_ && options.mode == RunMode::RealTime) {
      publish(executive_.onMissingSample(), fault::kCycleSlip);
    }
    report_.cycle_slips += slipped ? 1 : 0;
  }
  return report_;
}

}  // namespace acs::bus
