#include "acs/bus/dds_link.hpp"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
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
//! Once the FSW is matched, for the writers of every other participant discovered to show
//! (a second FSW among them); a participant with no writer at all makes the plant wait it out.
//! A second FSW not even discovered yet (here up to 0.5 s later) is caught at its first answer.
constexpr Seconds kDiscoverySettle{0.5};
//! For the plant the FSW serves instead to show, so that a refusal can name it.
constexpr Seconds kOtherPlantShow{1.0};
//! For the FSW to acknowledge the end of service [s].
constexpr double kEndOfServiceAckS = 1.0;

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
  }
  if (state_ == nullptr || target_ == nullptr || torque_ == nullptr || command_ == nullptr ||
      response_ == nullptr) {
    error_ = participant.error();
  }
}

template <class Vehicle>
void DdsLinkOf<Vehicle>::endService() {
  if (!answered_ || !error_.empty()) {
    return;  // a plant that gave up or failed leaves without it: its run is aborted
  }
  typename Topics::SampleWire sample = toWire(Topics::endOfService(run_));
  if (state_->write(&sample)) {
    state_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(kEndOfServiceAckS));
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
                     waitForMatch(response_, left());
  discovery_s_ = Seconds(Clock::now() - start).count();
  const std::string domain = std::to_string(participant_.domain());
  if (!found) {
    error_ = "no FSW found on DDS domain " + domain + " within " +
             secondsText(timeouts_.discovery.count()) + " s (is acs-fsw running with --domain " +
             domain + " and --vehicle " + Topics::kName + "?)";
    return false;
  }
  const Roster& roster = participant_.roster();
  roster.awaitEndpoints(kDiscoverySettle);
  const std::vector<PeerId> fsws = roster.writersOf(topicName(Topics::kCommand));
  if (fsws.size() > 1) {
    error_ = std::to_string(fsws.size()) + " FSWs on DDS domain " + domain + ": " +
             roster.describe(fsws) + " (a run has exactly one FSW and one plant: stop all but one)";
    return false;
  }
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
  takeArrivedResponses(Seconds::zero());  // before the reader's depth of them can overflow
  run_ = state.run;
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
    const Seconds left = deadline - Clock::now();
    PeerId from;
    const std::optional<typename Topics::CommandWire> sample =
        takeNext<typename Topics::CommandWire>(torque_, std::max(left, Seconds::zero()), &from);
    if (!sample || !acceptFsw(from)) {
      return std::nullopt;
    }
    if (sample->run() == run && sample->step() == kRunRefused) {
      error_ = "the FSW on DDS domain " + std::to_string(participant_.domain()) + " refused run " +
               std::to_string(run) + ": it serves another plant" + otherPlants() +
               " (a run has exactly one FSW and one plant)";
      return std::nullopt;
    }
    if (sample->run() == run && sample->step() == step) {
      answered_ = true;
      return fromWire(*sample);
    }
  }
}

// ", 'acs-plant (pid 7 on host)'": the plant served instead, once discovered.
template <class Vehicle>
std::string DdsLinkOf<Vehicle>::otherPlants() const {
  const std::vector<PeerId> plants =
      participant_.roster().awaitWritersOf(topicName(Topics::kSample), 1, kOtherPlantShow);
  return plants.empty() ? "" : ", " + participant_.roster().describe(plants);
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
