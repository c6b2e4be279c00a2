#include "acs/bus/dds_link.hpp"

#include <chrono>
#include <thread>

#include "acs/bus/wire.hpp"

namespace acs::bus {

using Clock = std::chrono::steady_clock;

DdsLink::DdsLink(Participant& participant, const LinkTimeouts& timeouts)
    : participant_(participant), timeouts_(timeouts) {
  if (participant.ok()) {
    state_ = participant.writer(TopicId::State);
    target_ = participant.writer(TopicId::Target);
    torque_ = participant.reader(TopicId::Torque);
  }
  if (state_ == nullptr || target_ == nullptr || torque_ == nullptr) {
    error_ = participant.error();
  }
}

bool DdsLink::connect() {
  if (!error_.empty()) {
    return false;
  }
  const auto start = Clock::now();
  const auto left = [&] { return timeouts_.discovery - (Clock::now() - start); };
  const bool found = waitForMatch(state_, left()) && waitForMatch(target_, left()) &&
                     waitForMatch(torque_, left());
  discovery_s_ = Seconds(Clock::now() - start).count();
  if (!found) {
    error_ = "no FSW found on DDS domain " + std::to_string(participant_.domain()) + " within " +
             std::to_string(timeouts_.discovery.count()) + " s (is acs-fsw running with --domain " +
             std::to_string(participant_.domain()) + "?)";
  }
  return found;
}

bool DdsLink::command(const TargetIn& target) {
  wire::AttitudeTarget sample = toWire(target);
  // The FSW may still be finishing endpoint discovery (slow on a lossy link): allow as long
  // as discovery itself.
  const double s = timeouts_.discovery.count();
  const eprosima::fastrtps::Duration_t ack_timeout(s);
  if (!target_->write(&sample) ||
      target_->wait_for_acknowledgments(ack_timeout) != ReturnCode_t::RETCODE_OK) {
    error_ = "the FSW did not acknowledge target " + std::to_string(target.seq) + " within " +
             std::to_string(s) + " s";
    return false;
  }
  return true;
}

bool DdsLink::send(const CommandIn& command) {
  error_ = "command " + std::to_string(command.seq) +
           ": ground commands do not cross the bus in this build";
  return false;
}

bool DdsLink::publish(const StateIn& state) {
  wire::AttitudeState sample = toWire(state);
  if (!state_->write(&sample)) {
    error_ = "cannot publish state " + std::to_string(state.step);
    return false;
  }
  return true;
}

std::optional<TorqueOut> DdsLink::awaitTorque(std::uint32_t run, std::uint64_t step,
                                              Seconds timeout) {
  const auto deadline = Clock::now() + timeout;
  for (;;) {
    const Seconds left = deadline - Clock::now();
    const std::optional<wire::TorqueCommand> sample =
        takeNext<wire::TorqueCommand>(torque_, left > Seconds::zero() ? left : Seconds::zero());
    if (!sample) {
      return std::nullopt;
    }
    if (sample->run() == run && sample->step() == step) {
      return fromWire(*sample);
    }
  }
}

bool DdsLink::exchange(const StateIn& state, TorqueOut& torque) {
  const auto start = Clock::now();
  if (!publish(state)) {
    return false;
  }
  // The first torque may wait as long as discovery: the FSW's writer may not know us yet.
  const Seconds timeout = answered_ ? timeouts_.torque : timeouts_.discovery;
  const std::optional<TorqueOut> answer = awaitTorque(state.run, state.step, timeout);
  if (!answer) {
    error_ = "no torque for run " + std::to_string(state.run) + " step " +
             std::to_string(state.step) + " within " + std::to_string(timeout.count()) +
             " s: the FSW on domain " + std::to_string(participant_.domain()) +
             " stopped answering";
    return false;
  }
  answered_ = true;
  round_trips_us_.push_back(
      std::chrono::duration<double, std::micro>(Clock::now() - start).count());
  torque = *answer;
  return true;
}

bool RealTimeLink::command(const TargetIn& target) {
  if (!link_.command(target)) {
    return false;
  }
  start();
  return true;
}

void RealTimeLink::clearFigures() {
  late_ = 0;
  latencies_us_.clear();
  jitters_us_.clear();
}

void RealTimeLink::start() {
  held_ = TorqueOut{};
  start_ = Clock::now();
}

bool RealTimeLink::exchange(const StateIn& state, TorqueOut& torque) {
  const auto deadline = start_ + std::chrono::duration_cast<Clock::duration>(
                                     period_ * static_cast<double>(state.step));
  std::this_thread::sleep_until(deadline);
  const auto sent = Clock::now();
  jitters_us_.push_back(std::chrono::duration<double, std::micro>(sent - deadline).count());
  if (!link_.publish(state)) {
    return false;
  }
  const Seconds budget = period_ / 2.0 - (sent - deadline);
  if (const auto answer = link_.awaitTorque(state.run, state.step,
                                            budget > Seconds::zero() ? budget : Seconds::zero())) {
    latencies_us_.push_back(std::chrono::duration<double, std::micro>(Clock::now() - sent).count());
    held_ = *answer;
  } else {
    ++late_;
  }
  torque = held_;
  return true;
}

}  // namespace acs::bus
