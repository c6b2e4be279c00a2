#include "acs/bus/dds_link.hpp"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <thread>
#include <utility>

#include "acs/bus/wire.hpp"

namespace acs::bus {

using Clock = std::chrono::steady_clock;

namespace {
//! A torque from another FSW than the one answering is a second FSW, unless the first has
//! been quiet this long (then it is a restarted FSW).
constexpr Seconds kFswQuiet{1.0};
//! For the FSW to acknowledge the end of service [s].
constexpr double kEndOfServiceAckS = 1.0;
//! While waiting for a torque, how often the FSW's word on the run is looked at.
constexpr Seconds kStatusSlice{0.02};
//! A torque wait that ended this much past its deadline was a stopped process (SIGSTOP): the
//! FSW may have given the run up meanwhile, and says so once it has rediscovered the plant.
constexpr Seconds kPaused{0.5};
constexpr Seconds kAfterPause{3.0};  //!< how long the plant then listens for that word

std::string hex(std::uint64_t digest) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(digest));
  return text;
}

//! Seconds as a person writes them: "3", "0.25", not std::to_string's "3.000000".
std::string secondsText(double s) {
  char text[32];
  const std::to_chars_result r = std::to_chars(std::begin(text), std::end(text), s);
  return std::string(text, r.ptr);
}
}  // namespace

template <class Vehicle>
DdsLinkOf<Vehicle>::DdsLinkOf(Participant& participant, const LinkTimeouts& timeouts)
    : participant_(participant), timeouts_(timeouts) {
  if (participant.ok()) {
    state_ = participant.writer(Topics::kSample);
    target_ = participant.writer(TopicId::Target);
    torque_ = participant.reader(Topics::kCommand);
    command_ = participant.writer(TopicId::Command);
    response_ = participant.reader(TopicId::CommandResponse);
    config_ = participant.writer(TopicId::RunConfig);
    status_ = participant.reader(TopicId::RunStatus);
    run_end_ = participant.writer(TopicId::RunEnd);
  }
  if (state_ == nullptr || target_ == nullptr || torque_ == nullptr || command_ == nullptr ||
      response_ == nullptr || config_ == nullptr || status_ == nullptr || run_end_ == nullptr) {
    error_ = participant.error();
  }
}

template <class Vehicle>
void DdsLinkOf<Vehicle>::endService() {
  if (!answered_ || !error_.empty()) {
    return;  // a plant that gave up or failed leaves without it: its run is aborted
  }
  wire::RunEnd end;
  end.run(declared_->run);  // the run in force at the FSW: the last declared
  end.last_step(run_ == declared_->run ? step_ : 0);
  end.config_digest(declared_->digest);
  if (run_end_->write(&end)) {
    run_end_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(kEndOfServiceAckS));
  }
}

template <class Vehicle>
bool DdsLinkOf<Vehicle>::connect() {
  if (!error_.empty()) {
    return false;
  }
  const auto start = Clock::now();
  const auto left = [&] { return timeouts_.discovery - (Clock::now() - start); };
  const bool found = waitForMatch(state_, left()) && waitForMatch(target_, left()) &&
                     waitForMatch(torque_, left()) && waitForMatch(command_, left()) &&
                     waitForMatch(response_, left()) && waitForMatch(config_, left()) &&
                     waitForMatch(status_, left()) && waitForMatch(run_end_, left());
  discovery_s_ = Seconds(Clock::now() - start).count();
  const std::string domain = std::to_string(participant_.domain());
  if (!found) {
    error_ = "no FSW found on DDS domain " + domain + " within " +
             secondsText(timeouts_.discovery.count()) + " s (is acs-fsw running with --domain " +
             domain + " and --vehicle " + Topics::kName + "?)";
    return false;
  }
  return true;  // a second FSW refuses the run itself (FswNodeOf::onConfig), or answers too
}

template <class Vehicle>
bool DdsLinkOf<Vehicle>::declare(const RunConfig& config) {
  return publishConfig(config) && awaitAnswer(timeouts_.discovery);
}

template <class Vehicle>
bool DdsLinkOf<Vehicle>::publishConfig(const RunConfig& config) {
  declared_ =
      Declared{config.run, config.fsw_defaults ? 0 : digestOf(config), config.fsw_defaults, false};
  wire::RunConfig sample = toWire(config);
  const double s = timeouts_.discovery.count();
  if (!config_->write(&sample) || config_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(
                                      s)) != ReturnCode_t::RETCODE_OK) {
    error_ = "the FSW on DDS domain " + std::to_string(participant_.domain()) +
             " did not acknowledge the configuration of run " + std::to_string(config.run) +
             " within " + std::to_string(s) + " s";
    return false;
  }
  return true;
}

template <class Vehicle>
bool DdsLinkOf<Vehicle>::awaitAnswer(Seconds timeout) {
  const auto deadline = Clock::now() + timeout;
  while (error_.empty() && !declared_->answered) {
    const Seconds left = deadline - Clock::now();
    if (left <= Seconds::zero()) {
      error_ = "the FSW on DDS domain " + std::to_string(participant_.domain()) +
               " did not answer the configuration of run " + std::to_string(declared_->run) +
               " within " + std::to_string(timeout.count()) + " s";
      break;
    }
    takeStatus(left);
  }
  return error_.empty();
}

// Every word of an FSW on acs/run_status that has come (waiting up to `wait` for the first):
// false, with error() set, when one ends the declared run.
template <class Vehicle>
bool DdsLinkOf<Vehicle>::takeStatus(Seconds wait) {
  PeerId from;
  while (const std::optional<wire::RunStatus> s = takeNext<wire::RunStatus>(status_, wait, &from)) {
    wait = Seconds::zero();
    if (!onStatus(from, fromWire(*s))) {
      return false;
    }
  }
  return error_.empty();
}

template <class Vehicle>
bool DdsLinkOf<Vehicle>::onStatus(const PeerId& from, const RunStatus& status) {
  if (!declared_ || status.run != declared_->run) {
    return true;  // another plant's run
  }
  const std::string fsw = participant_.roster().describe(from);
  const std::string domain = std::to_string(participant_.domain());
  const std::string run = std::to_string(status.run);
  if (status.verdict == RunVerdict::SecondFsw) {
    refused_ = !declared_->answered;
    error_ = "2 FSWs on DDS domain " + domain + ": " + fsw + " refused run " + run + ": " +
             status.reason;
    return false;
  }
  if (!acceptFsw(from)) {
    return false;
  }
  if (status.verdict == RunVerdict::Abandoned) {
    error_ = "the FSW " + fsw + " on DDS domain " + domain + " abandoned run " + run + ": " +
             status.reason;
    return false;
  }
  if (status.verdict != RunVerdict::Accepted) {
    refused_ = !declared_->answered;
    error_ = "the FSW " + fsw + " on DDS domain " + domain + " refused run " + run + ": " +
             status.reason;
    return false;
  }
  if (!declared_->fsw_defaults && status.config_digest != declared_->digest) {
    error_ = "the FSW " + fsw + " on DDS domain " + domain + " accepted run " + run +
             " with configuration " + hex(status.config_digest) + ", not the one declared, " +
             hex(declared_->digest);
    return false;
  }
  declared_->digest = status.config_digest;
  declared_->answered = true;
  return true;
}

template <class Vehicle>
bool DdsLinkOf<Vehicle>::command(const TargetIn& target) {
  wire::AttitudeTarget sample = toWire(target);
  // The FSW may still be finishing endpoint discovery (slow on a lossy link): allow as long
  // as discovery itself.
  const double s = timeouts_.discovery.count();
  const eprosima::fastrtps::Duration_t ack_timeout(s);
  if (!target_->write(&sample) ||
      target_->wait_for_acknowledgments(ack_timeout) != ReturnCode_t::RETCODE_OK) {
    error_ = "the FSW did not acknowledge target " + std::to_string(target.seq) + " within " +
             secondsText(s) + " s";
    return false;
  }
  return true;
}

template <class Vehicle>
void DdsLinkOf<Vehicle>::takeArrivedResponses(Seconds timeout) {
  const auto deadline = Clock::now() + timeout;
  while (responses_.size() < sent_) {
    const Seconds left = deadline - Clock::now();
    const auto r = takeNext<wire::AcsCommandResponse>(response_, std::max(left, Seconds::zero()));
    if (!r) {
      return;
    }
    responses_.push_back(fromWire(*r));
  }
}

template <class Vehicle>
std::vector<CommandResponse> DdsLinkOf<Vehicle>::takeResponses() {
  takeArrivedResponses(timeouts_.torque);
  sent_ = 0;
  return std::exchange(responses_, {});
}

template <class Vehicle>
bool DdsLinkOf<Vehicle>::send(const CommandIn& command) {
  wire::Command sample = toWire(command);
  // Acknowledged means in the FSW's reader: it takes every command that has arrived before it
  // serves a state, so the command is applied at the same step as in the direct run.
  const double s = timeouts_.torque.count();
  if (!command_->write(&sample) ||
      command_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(s)) !=
          ReturnCode_t::RETCODE_OK) {
    error_ = "the FSW on DDS domain " + std::to_string(participant_.domain()) +
             " did not acknowledge command " + std::to_string(command.seq) + " (opcode " +
             std::to_string(command.opcode) + ") within " + secondsText(s) + " s";
    return false;
  }
  ++sent_;
  return true;
}

template <class Vehicle>
bool DdsLinkOf<Vehicle>::publish(const Sample& state) {
  if (!declared_ || !declared_->answered || state.run != declared_->run) {
    error_ = "state of run " + std::to_string(state.run) + ": no configuration of it accepted";
    return false;
  }
  takeArrivedResponses(Seconds::zero());  // before the reader's depth of them can overflow
  run_ = state.run;
  step_ = state.step;
  typename Topics::SampleWire sample = toWire(state);
  if (!state_->write(&sample)) {
    error_ = "cannot publish state " + std::to_string(state.step);
    return false;
  }
  return true;
}

// The FSW answering is the one whose torque came first; a torque from another while it
// still answers means two FSWs serve this plant.
template <class Vehicle>
bool DdsLinkOf<Vehicle>::acceptFsw(const PeerId& from) {
  const auto now = Clock::now();
  if (fsw_ && *fsw_ != from && now - fsw_heard_ < kFswQuiet) {
    error_ = "two FSWs answer on DDS domain " + std::to_string(participant_.domain()) + ": " +
             participant_.roster().describe({*fsw_, from}) +
             " (a run has exactly one FSW and one plant: stop all but one)";
    return false;
  }
  fsw_ = from;
  fsw_heard_ = now;
  return true;
}

template <class Vehicle>
std::optional<typename Vehicle::Command> DdsLinkOf<Vehicle>::awaitTorque(std::uint32_t run,
                                                                         std::uint64_t step,
                                                                         Seconds timeout) {
  const auto deadline = Clock::now() + timeout;
  for (;;) {
    const Seconds left = std::max(Seconds(deadline - Clock::now()), Seconds::zero());
    PeerId from;
    const std::optional<typename Topics::CommandWire> sample =
        takeNext<typename Topics::CommandWire>(torque_, std::min(left, kStatusSlice), &from);
    if (!takeStatus(Seconds::zero())) {
      return std::nullopt;
    }
    if (!sample && left <= kStatusSlice) {
      if (Clock::now() - deadline > kPaused) {
        takeStatus(kAfterPause);  // this process was stopped: the FSW may have given up the run
      }
      return std::nullopt;
    }
    if (!sample) {
      continue;
    }
    if (!acceptFsw(from)) {
      return std::nullopt;
    }
    if (sample->run() == run && sample->step() == step) {
      if (sample->config_digest() != declared_->digest) {
        error_ = "the FSW " + participant_.roster().describe(from) + " answered run " +
                 std::to_string(run) + " step " + std::to_string(step) + " flying configuration " +
                 hex(sample->config_digest()) + ", not the declared " + hex(declared_->digest);
        return std::nullopt;
      }
      answered_ = true;
      return fromWire(*sample);
    }
  }
}

template <class Vehicle>
bool DdsLinkOf<Vehicle>::exchange(const Sample& state, Command& torque) {
  const auto start = Clock::now();
  if (!publish(state)) {
    return false;
  }
  // The first torque may wait as long as discovery: the FSW's writer may not know us yet.
  const Seconds timeout = answered_ ? timeouts_.torque : timeouts_.discovery;
  const std::optional<Command> answer = awaitTorque(state.run, state.step, timeout);
  if (!answer && error_.empty()) {
    error_ = "no torque for run " + std::to_string(state.run) + " step " +
             std::to_string(state.step) + " within " + secondsText(timeout.count()) +
             " s: the FSW on domain " + std::to_string(participant_.domain()) +
             " stopped answering";
  }
  if (!answer) {
    return false;
  }
  round_trips_us_.push_back(
      std::chrono::duration<double, std::micro>(Clock::now() - start).count());
  torque = *answer;
  return true;
}

template <class Vehicle>
bool RealTimeLinkOf<Vehicle>::command(const TargetIn& target) {
  if (!link_.command(target)) {
    return false;
  }
  start();
  return true;
}

template <class Vehicle>
void RealTimeLinkOf<Vehicle>::clearFigures() {
  late_ = 0;
  latencies_us_.clear();
  jitters_us_.clear();
}

template <class Vehicle>
void RealTimeLinkOf<Vehicle>::start() {
  held_ = Command{};
  start_ = Clock::now();
}

template <class Vehicle>
bool RealTimeLinkOf<Vehicle>::exchange(const Sample& state, Command& torque) {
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
  } else if (!link_.error().empty()) {
    return false;  // a second FSW, or the FSW serves another plant
  } else {
    ++late_;
  }
  torque = held_;
  return true;
}

template class DdsLinkOf<IdealVehicle>;
template class DdsLinkOf<CsmVehicle>;
template class RealTimeLinkOf<IdealVehicle>;
template class RealTimeLinkOf<CsmVehicle>;

}  // namespace acs::bus
