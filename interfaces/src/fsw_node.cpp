#include "acs/bus/fsw_node.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <thread>

#include "acs/bus/wire.hpp"
#include "acs/dictionary.hpp"
#include "acs/saturating.hpp"

namespace acs::bus {

using Clock = std::chrono::steady_clock;

namespace {
//! How often a waiting node looks at its stop flag and at the run configurations: a plant's
//! handshake waits at most this long for its answer.
constexpr Seconds kPoll{0.01};
//! For the target (or the run configuration) in force, before a first step.
constexpr Seconds kFirstTargetWait{0.2};
constexpr std::size_t kAbandonedKept = 64;  //!< runs given up, remembered (the newest)
constexpr double kIdleRateHz = 50.0;  //!< real time, no run declared: how often the loop wakes
//! The plant in service silent this long while another's state is held: it is taken for gone
//! (killed, its lease not yet out) and the other is served.
constexpr Seconds kSilentPlant{1.0};
//! At the end of service, for the last answers to reach their readers: a reliable sample is
//! delivered only while its writer lives, and the last torque goes out just before the end.
constexpr double kLastAnswersAckS = 1.0;

// "command 4 SET_GAINS: BAD_ARGUMENT (argument 0) at run 7 step 25": the FSW's log of an
// answer, names from the dictionary (the raw number when it has none).
std::string answerLine(const CommandResponse& r) {
  const char* opcode =
      r.opcode < dictionary::kCommands.size() ? dictionary::kCommands[r.opcode].name : nullptr;
  const char* status = dictionary::nameOf("command_statuses", static_cast<std::uint32_t>(r.status));
  std::string line = "command " + std::to_string(r.seq) + " " +
                     (opcode != nullptr ? opcode : "opcode " + std::to_string(r.opcode)) + ": " +
                     (status != nullptr ? status : "status " + std::to_string(int(r.status)));
  if (r.argument != kNoArgument) {
    line += " (argument " + std::to_string(r.argument) + ")";
  }
  return line + " at run " + std::to_string(r.run) + " step " + std::to_string(r.step);
}

std::string plural(std::uint64_t n, const char* noun) {
  return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}
}  // namespace

std::string summaryOf(const FswNodeReport& r) {
  std::string line = std::to_string(r.runs_completed) + " runs completed, " +
                     std::to_string(r.runs_aborted) + " aborted";
  if (r.last_aborted) {
    line += " (the last: run " + std::to_string(r.last_aborted->run) + " after step " +
            std::to_string(r.last_aborted->step) + ")";
  }
  line +=
      ", " + std::to_string(r.steps) + " steps, " + std::to_string(r.cycle_slips) + " cycle slips";
  if (r.states_refused > 0 || r.targets_refused > 0) {
    line += ", " + plural(r.states_refused, "state") + " and " +
            plural(r.targets_refused, "target") + " of another plant refused";
  }
  if (r.commands_lost > 0) {
    line += ", " + plural(r.commands_lost, "command") + " refused with the queue full";
  }
  if (r.runs_refused > 0) {
    line += ", " + plural(r.runs_refused, "run") + " refused";
  }
  return line;
}

template <class Vehicle, class DapType>
FswNodeOf<Vehicle, DapType>::FswNodeOf(Participant& participant, Dap& component)
    : component_(component),
      executive_(component),
      roster_(participant.roster()),
      domain_(participant.domain()) {
  if (participant.ok()) {
    state_ = participant.reader(Topics::kSample);
    target_ = participant.reader(TopicId::Target);
    torque_ = participant.writer(Topics::kCommand);
    telemetry_ = participant.writer(TopicId::Telemetry);
    command_ = participant.reader(TopicId::Command);
    response_ = participant.writer(TopicId::CommandResponse);
    event_ = participant.writer(TopicId::Event);
    config_ = participant.reader(TopicId::RunConfig);
    status_ = participant.writer(TopicId::RunStatus);
    run_end_ = participant.reader(TopicId::RunEnd);
  }
  if (state_ == nullptr || target_ == nullptr || torque_ == nullptr || telemetry_ == nullptr ||
      command_ == nullptr || response_ == nullptr || event_ == nullptr || config_ == nullptr ||
      status_ == nullptr || run_end_ == nullptr) {
    error_ = participant.error();
  }
}

template <class Vehicle, class DapType>
void FswNodeOf<Vehicle, DapType>::drainTargets(Seconds wait_for_first) {
  // Before its first step a freshly started FSW gives ground's target in force (a
  // transient-local sample, discovered separately from the states) time to arrive; once.
  Seconds wait = awaited_target_ ? Seconds::zero() : wait_for_first;
  awaited_target_ = awaited_target_ || wait_for_first > Seconds::zero();
  PeerId from;
  while (const std::optional<wire::AttitudeTarget> t =
             takeNext<wire::AttitudeTarget>(target_, wait, &from)) {
    onTarget(from, fromWire(*t));
    wait = Seconds::zero();
  }
}

// The plant in service plays ground: a target from anyone else (a second ground) is refused
// while it is served, and kept for when its sender is served.
template <class Vehicle, class DapType>
void FswNodeOf<Vehicle, DapType>::onTarget(const PeerId& from, const TargetIn& target) {
  targets_[from] = target;
  if (plant_ && from != *plant_) {
    nameRefused(from);
    ++report_.targets_refused;
    ++refusals_.targets;
    refusals_.faults |= fault::kTargetRejected;
    return;
  }
  executive_.onTarget(target);
}

// The state to step, if this sample is one. The first plant heard while none is served is
// served until it ends its service, goes away or falls silent. Another plant's state is held:
// refused when the plant in service is heard again, served if that one turns out gone.
template <class Vehicle, class DapType>
std::optional<typename Vehicle::Sample> FswNodeOf<Vehicle, DapType>::admit(const PeerId& from,
                                                                           const Sample& state) {
  if (!plant_) {
    startService(from);
  }
  if (from != *plant_) {
    if (waiting_ && waiting_->first != from) {
      refuse(waiting_->first, waiting_->second.run);
    }
    waiting_ = std::make_pair(from, state);
    return std::nullopt;
  }
  heard_ = Clock::now();
  if (waiting_) {
    refuse(waiting_->first, waiting_->second.run);  // the plant in service is alive
    waiting_.reset();
  }
  refuseHeldConfigs();
  if (!in_run_ || state.run != run_) {
    refusals_ = Refusals{};  // a new run: from here on counted in its telemetry
  }
  if (abandoned(from, state.run)) {
    answer(state.run, 0, RunVerdict::Abandoned,
           "run " + std::to_string(state.run) + " was abandoned: its plant was silent past its " +
               "lease (2 s); a run given up is never served again");
    plant_.reset();
    return std::nullopt;
  }
  return declared(from, state.run) ? std::optional<Sample>(state) : std::nullopt;
}

// Whether the run has a configuration in force, waiting once for one in the reader (a
// restarted FSW gets the transient-local declaration apart from the states).
template <class Vehicle, class DapType>
bool FswNodeOf<Vehicle, DapType>::declared(const PeerId& from, std::uint32_t run) {
  const auto in_force = [&] { return adopted_ && adopted_->plant == from && adopted_->run == run; };
  if (!in_force()) {
    drainConfigs(kFirstTargetWait);
  }
  if (!in_force() && undeclared_logged_ != run) {
    undeclared_logged_ = run;
    log("run " + std::to_string(run) + ": states without a declared run configuration, not " +
        "answered");
  }
  return in_force();
}

template <class Vehicle, class DapType>
bool FswNodeOf<Vehicle, DapType>::abandoned(const PeerId& from, std::uint32_t run) const {
  return std::find(abandoned_.begin(), abandoned_.end(), std::make_pair(from, run)) !=
         abandoned_.end();
}

template <class Vehicle, class DapType>
void FswNodeOf<Vehicle, DapType>::drainConfigs(Seconds wait) {
  PeerId from;
  while (const std::optional<wire::RunConfig> c = takeNext<wire::RunConfig>(config_, wait, &from)) {
    onConfig(from, *c);
    wait = Seconds::zero();
  }
}

// A plant's declaration of a run: adopted when its plant is served (or none is, and no other
// FSW is on the domain), held while another plant is served, refused when its run was given up.
template <class Vehicle, class DapType>
void FswNodeOf<Vehicle, DapType>::onConfig(const PeerId& from, const wire::RunConfig& config) {
  const std::uint32_t run = config.run();
  if (abandoned(from, run)) {
    ++report_.runs_refused;
    answer(run, 0, RunVerdict::Abandoned,
           "run " + std::to_string(run) + " was abandoned: its plant was silent past its lease " +
               "(2 s); a run given up is never served again");
    return;
  }
  const std::vector<PeerId> fsws = roster_.writersOf(topicName(Topics::kCommand));
  if (!fsws.empty()) {
    ++report_.runs_refused;
    answer(run, 0, RunVerdict::SecondFsw,
           "another FSW is on DDS domain " + std::to_string(domain_) + ", " +
               roster_.describe(fsws) +
               " (a run has exactly one FSW and one plant: stop all but one)");
    return;
  }
  if (!plant_) {
    startService(from);
  }
  if (from != *plant_) {
    held_configs_[from] = config;  // refused when the plant in service is heard again
    return;
  }
  heard_ = Clock::now();
  refuseHeldConfigs();
  adopt(from, config);
}

// The configuration becomes the component's for the run, or is refused with the reason.
template <class Vehicle, class DapType>
void FswNodeOf<Vehicle, DapType>::adopt(const PeerId& from, const wire::RunConfig& config) {
  const std::uint32_t run = config.run();
  std::string reason = refusalOf(config, Topics::kKind);
  RunConfig flown = reason.empty() ? fromWire(config) : RunConfig{};
  if (reason.empty() && flown.fsw_defaults) {
    flown.component = options_.defaults;
    flown.fsw_defaults = false;  // the digest says what is flown
  }
  const std::uint64_t digest = digestOf(flown);
  if (reason.empty() && adopted_ && adopted_->plant == from && adopted_->run == run) {
    if (digest == adopted_->digest) {
      answer(run, digest, RunVerdict::Accepted, "");  // declared again (a transient-local copy)
      return;
    }
    reason = "run " + std::to_string(run) + " is already declared with another configuration";
  }
  static const char* const kInvalid[] = {
      "", "the controller settings are invalid (gains in (0, 1e12], torque limits finite and > 0)",
      "the reference settings are invalid (slew rate and acceleration finite and > 0)",
      "the vehicle settings are invalid (q_NP a unit quaternion)"};
  if (reason.empty()) {
    reason = kInvalid[static_cast<int>(component_.configure(flown.component))];
  }
  if (!reason.empty()) {
    ++report_.runs_refused;
    log("refused run " + std::to_string(run) + ": " + reason);
    answer(run, 0, RunVerdict::Refused, reason);
    if (!in_run_) {
      plant_.reset();  // a plant whose run is refused holds no other plant off
      adopted_.reset();
    }
    return;
  }
  if (in_run_) {
    endRun(false);  // its plant began another run before this one's last step
  }
  adopted_ = Adopted{from, run, digest, flown.last_step, flown.rate_hz};
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(digest));
  log("run " + std::to_string(run) + ": configuration " + hex + " adopted" +
      (config.fsw_defaults() ? " (the FSW's own settings)" : ""));
  answer(run, digest, RunVerdict::Accepted, "");
}

// The plant in service is alive: the runs other plants declared meanwhile are refused.
template <class Vehicle, class DapType>
void FswNodeOf<Vehicle, DapType>::refuseHeldConfigs() {
  for (const auto& [from, config] : held_configs_) {
    nameRefused(from);
    ++report_.runs_refused;
    answer(config.run(), 0, RunVerdict::Busy,
           "it serves another plant, " + roster_.describe(*plant_) +
               " (a run has exactly one FSW and one plant)");
  }
  held_configs_.clear();
}

// Once the plant in service is over: the first held declaration whose plant is still there
// is served. True when one was.
template <class Vehicle, class DapType>
bool FswNodeOf<Vehicle, DapType>::serveHeldConfig() {
  while (!held_configs_.empty()) {
    const auto [from, config] = *held_configs_.begin();
    held_configs_.erase(held_configs_.begin());
    if (roster_.writes(from, topicName(TopicId::RunConfig))) {
      onConfig(from, config);
      return true;
    }
  }
  return false;
}

template <class Vehicle, class DapType>
void FswNodeOf<Vehicle, DapType>::answer(std::uint32_t run, std::uint64_t digest,
                                         RunVerdict verdict, const std::string& reason) {
  wire::RunStatus sample = toWire(RunStatus{run, digest, verdict, reason});
  status_->write(&sample);
}

// The state held, once the plant in service is over, if its plant is still there.
template <class Vehicle, class DapType>
std::optional<typename Vehicle::Sample> FswNodeOf<Vehicle, DapType>::takeWaiting() {
  if (!waiting_) {
    return std::nullopt;
  }
  const auto [plant, state] = *waiting_;
  waiting_.reset();
  return roster_.writes(plant, topicName(Topics::kSample)) ? admit(plant, state) : std::nullopt;
}

template <class Vehicle, class DapType>
void FswNodeOf<Vehicle, DapType>::startService(const PeerId& plant) {
  plant_ = plant;
  refused_.clear();
  for (auto it = targets_.begin(); it != targets_.end();) {  // forget senders gone
    const bool gone = !roster_.writes(it->first, topicName(TopicId::Target));
    it = gone && it->first != plant ? targets_.erase(it) : std::next(it);
  }
  if (const auto it = targets_.find(plant); it != targets_.end()) {
    executive_.onTarget(it->second);  // its own target, whoever sent one last
  }
  log("serving " + roster_.describe(plant) + " on domain " + std::to_string(domain_));
}

// Counted, flagged, not stepped, and answered with a refusal that the plant reports.
template <class Vehicle, class DapType>
void FswNodeOf<Vehicle, DapType>::refuse(const PeerId& from, std::uint32_t run) {
  nameRefused(from);
  ++report_.states_refused;
  ++refusals_.states;
  refusals_.faults |= fault::kStateIgnored;
  answer(run, 0, RunVerdict::Busy,
         "it serves another plant, " + roster_.describe(*plant_) +
             " (a run has exactly one FSW and one plant)");
}

template <class Vehicle, class DapType>
void FswNodeOf<Vehicle, DapType>::nameRefused(const PeerId& from) {
  if (refused_.insert(from).second) {
    log("refusing the runs, states and targets of " + roster_.describe(from) + ": serving " +
        roster_.describe(*plant_) + " (a run has one FSW and one plant)");
  }
}

template <class Vehicle, class DapType>
void FswNodeOf<Vehicle, DapType>::log(const std::string& line) const {
  if (options_.log != nullptr) {
    *options_.log << "acs-fsw: " << line << std::endl;
  }
}

template <class Vehicle, class DapType>
void FswNodeOf<Vehicle, DapType>::publish(const typename Dap::Out& out,
                                          std::uint32_t extra_faults) {
  if (out.answered) {
    typename Topics::CommandWire torque = toWire(out.command, adopted_ ? adopted_->digest : 0);
    torque_->write(&torque);
  }
  Telemetry t = out.telemetry;
  t.faults |= extra_faults | refusals_.faults;
  t.rejected_states = saturatingSum(t.rejected_states, refusals_.states);
  t.rejected_targets = saturatingSum(t.rejected_targets, refusals_.targets);
  refusals_.faults = 0;
  wire::AcsTelemetry sample = toWire(t);
  telemetry_->write(&sample);
  publishOperations(out);
  if (mode_ != t.mode) {
    log("run " + std::to_string(t.run) + " step " + std::to_string(t.step) + ": mode " +
        dictionary::nameOf("modes", static_cast<std::uint32_t>(t.mode)));
    mode_ = t.mode;
  }
}

// Every command that has arrived goes to the executive's queue, in arrival order, to be applied
// at the next step boundary. The plant's link waits for the command's acknowledgment before it
// publishes the next state, so in lockstep a command is here before the state it precedes.
template <class Vehicle, class DapType>
void FswNodeOf<Vehicle, DapType>::takeCommands() {
  while (const std::optional<wire::Command> c =
             takeNext<wire::Command>(command_, Seconds::zero())) {
    const CommandIn command = fromWire(*c);
    if (!executive_.onCommand(command)) {
      answerLost(command);
    }
  }
}

// The queue is full (four steps' worth waiting): the command is answered REFUSED now, at the
// last step answered, rather than dropped; before the first state of a run declared, at that
// run's step 0, as the direct link answers it.
template <class Vehicle, class DapType>
void FswNodeOf<Vehicle, DapType>::answerLost(const CommandIn& command) {
  ++report_.commands_lost;
  const bool before_run = adopted_ && (!in_run_ || adopted_->run != run_);
  const CommandResponse r = before_run ? queueFullAnswer(command, adopted_->run, 0)
                                       : queueFullAnswer(command, run_, step_);
  wire::AcsCommandResponse sample = toWire(r);
  response_->write(&sample);
  log(answerLine(r) + ": the command queue is full");
}

// Each response of the step once, then the events the step raised (with a loss notice if the
// component's ring overflowed since the last drain).
template <class Vehicle, class DapType>
void FswNodeOf<Vehicle, DapType>::publishOperations(const StepReport& out) {
  for (std::size_t i = 0; i < out.response_count; ++i) {
    wire::AcsCommandResponse sample = toWire(out.responses[i]);
    response_->write(&sample);
    log(answerLine(out.responses[i]));
  }
  EventBatch events;
  const DrainResult drained = component_.drainEvents(events);
  for (std::size_t i = 0; i < drained.count; ++i) {
    wire::Event sample = toWire(events[i]);
    event_->write(&sample);
  }
}

// A run aborted is given up for good: its plant is told, now and whenever it is heard again.
template <class Vehicle, class DapType>
void FswNodeOf<Vehicle, DapType>::endRun(bool completed) {
  ++(completed ? report_.runs_completed : report_.runs_aborted);
  if (!completed) {
    report_.last_aborted = AbortedRun{run_, step_};
    if (plant_) {
      abandoned_.emplace_back(*plant_, run_);
      if (abandoned_.size() > kAbandonedKept) {
        abandoned_.pop_front();
      }
      answer(run_, 0, RunVerdict::Abandoned,
             "the FSW gave run " + std::to_string(run_) + " up after step " +
                 std::to_string(step_) + ": its plant was silent past its lease (2 s)");
    }
  }
  in_run_ = false;
}

// The plant in service is gone (or silent) without ending its service: a run in progress
// is aborted.
template <class Vehicle, class DapType>
void FswNodeOf<Vehicle, DapType>::onPlantLost(const char* how) {
  if (in_run_) {
    log("the plant " + std::string(how) + " after run " + std::to_string(run_) + " step " +
        std::to_string(step_));
    // No more states: the executive reports missing ones until the component is in SAFE.
    for (std::uint32_t i = 0; i < ComponentLimits::kBadToSafe; ++i) {
      publish(executive_.onMissingSample(), 0);
    }
    endRun(false);
  }
  plant_.reset();
  adopted_.reset();
}

template <class Vehicle, class DapType>
bool FswNodeOf<Vehicle, DapType>::done() const {
  return *stop_ != 0 || (options_.runs > 0 &&
                         (report_.runs_completed >= options_.runs || report_.runs_aborted > 0));
}

template <class Vehicle, class DapType>
void FswNodeOf<Vehicle, DapType>::serveState(const Sample& state, bool slipped) {
  if (!in_run_ || state.run != run_) {
    if (done()) {
      return;
    }
    in_run_ = true;
    run_ = state.run;
    log("run " + std::to_string(run_) + ": first state at step " + std::to_string(state.step));
  }
  publish(executive_.onSample(state), slipped ? fault::kCycleSlip : 0);
  step_ = state.step;
  ++report_.steps;
  if (state.step >= adopted_->last_step) {
    endRun(true);
  }
}

// No state this period: if the plant in service is gone (its writer left) or silent, its run
// ends, and a state held from another plant, if any, is served next.
template <class Vehicle, class DapType>
std::optional<typename FswNodeOf<Vehicle, DapType>::Sample>
FswNodeOf<Vehicle, DapType>::afterLoss() {
  if (plant_ && !roster_.writes(*plant_, topicName(Topics::kSample))) {
    onPlantLost("went away");
    return serveHeldConfig() ? std::nullopt : takeWaiting();
  }
  if ((waiting_ || !held_configs_.empty()) && Clock::now() - heard_ >= kSilentPlant) {
    onPlantLost("went silent");  // killed, its lease not yet out
    return serveHeldConfig() ? std::nullopt : takeWaiting();
  }
  return std::nullopt;
}

// The plant in service's end of service (acs/run_end) is taken for the run in force (its run
// and digest); any other (an earlier run's, another plant's) is logged and ignored.
template <class Vehicle, class DapType>
void FswNodeOf<Vehicle, DapType>::takeRunEnds() {
  PeerId from;
  while (const std::optional<wire::RunEnd> e =
             takeNext<wire::RunEnd>(run_end_, Seconds::zero(), &from)) {
    if (plant_ && from == *plant_ && adopted_ && e->run() == adopted_->run &&
        e->config_digest() == adopted_->digest) {
      ending_ = Ending{e->run(), e->last_step(), Clock::now()};
    } else {
      log("an end of service of run " + std::to_string(e->run()) + " from " +
          roster_.describe(from) + " ignored: not the run in force");
    }
  }
}

// The end of service is acted on once the last state it names is served (the states come on
// another topic, which it may overtake), or its plant is gone or silent 1 s: a run in
// progress counts as completed, and what waits is served, not refused.
template <class Vehicle, class DapType>
std::optional<typename FswNodeOf<Vehicle, DapType>::Sample>
FswNodeOf<Vehicle, DapType>::afterEnd() {
  takeRunEnds();
  if (ending_ && !(plant_ && adopted_ && adopted_->run == ending_->run)) {
    ending_.reset();  // the service it ended is over already
  }
  if (!ending_) {
    return std::nullopt;
  }
  const bool in_progress = in_run_ && run_ == ending_->run;
  const bool gone = !roster_.writes(*plant_, topicName(Topics::kSample)) ||
                    Clock::now() - ending_->heard >= kSilentPlant;
  if (in_progress && step_ < ending_->last_step && !gone) {
    return std::nullopt;
  }
  if (in_progress) {
    endRun(true);
  }
  log("the plant ended its service after run " + std::to_string(run_) + " step " +
      std::to_string(step_));
  ending_.reset();
  plant_.reset();
  adopted_.reset();
  return serveHeldConfig() ? std::nullopt : takeWaiting();
}

// One loop for both executives (lockstep and real time), kept whole so that its timing reads
// in one place.
template <class Vehicle, class DapType>
FswNodeReport FswNodeOf<Vehicle, DapType>::serve(const FswNodeOptions& options,
                                                 const volatile std::sig_atomic_t* stop) {
  options_ = options;
  stop_ = stop;
  auto next = Clock::now();
  PeerId from;
  while (!done()) {
    drainConfigs(Seconds::zero());
    std::optional<Sample> state;
    bool slipped = false;
    if (options.mode == RunMode::RealTime) {
      state = takePeriod(next, slipped);
    } else if (const auto s = takeNext<typename Topics::SampleWire>(state_, kPoll, &from)) {
      state = admit(from, fromWire(*s));
    }
    if (!state) {
      state = afterEnd();
    }
    if (!state) {
      state = afterLoss();
    }
    drainTargets(state ? kFirstTargetWait : Seconds::zero());
    takeCommands();  // a step boundary: before the state is served, or the period stepped
    if (state) {
      serveState(*state, slipped);
    } else if (in_run_ && options.mode == RunMode::RealTime) {
      publish(executive_.onMissingSample(), fault::kCycleSlip);
    }
    report_.cycle_slips += slipped ? 1 : 0;
  }
  for (eprosima::fastdds::dds::DataWriter* w : {torque_, response_, event_, status_}) {
    w->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(kLastAnswersAckS));
  }
  return report_;
}

// Real time: sleeps to the end of the period and takes the newest admitted state of it;
// `slipped` when the period overran or brought no state in a run.
template <class Vehicle, class DapType>
std::optional<typename FswNodeOf<Vehicle, DapType>::Sample> FswNodeOf<Vehicle, DapType>::takePeriod(
    std::chrono::steady_clock::time_point& next, bool& slipped) {
  const Seconds period(1.0 / (adopted_ ? adopted_->rate_hz : kIdleRateHz));
  next += std::chrono::duration_cast<Clock::duration>(period);
  std::this_thread::sleep_until(next);
  std::optional<Sample> state;
  PeerId from;
  while (const auto s = takeNext<typename Topics::SampleWire>(state_, Seconds::zero(), &from)) {
    if (const auto admitted = admit(from, fromWire(*s))) {
      state = admitted;  // the newest state wins
    }
  }
  slipped = Clock::now() > next + period || (in_run_ && !state);
  return state;
}

template class FswNodeOf<IdealVehicle>;
template class FswNodeOf<CsmVehicle>;
template class FswNodeOf<IdealVehicle, RemoteComponent<IdealVehicle>>;
template class FswNodeOf<CsmVehicle, RemoteComponent<CsmVehicle>>;

}  // namespace acs::bus
