// The plant's side of the bus: the Link of sim's closed loop over DDS. declare() gives the FSW
// a run's configuration and waits for its word (ICD.md, "Run configuration"); exchange()
// publishes acs/state and waits, with a timeout, for the acs/torque of the same (run, step)
// and the declared configuration's digest. It fails, naming them, when two FSWs answer, when
// the FSW refuses the run (it serves another plant, or cannot fly it) or gave it up (ICD.md,
// "One FSW, one plant").
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "acs/bus/participant.hpp"
#include "acs/bus/run_config.hpp"
#include "acs/bus/vehicle_topics.hpp"
#include "acs/messages.hpp"

namespace acs::bus {

struct LinkTimeouts {
  Seconds discovery{10.0};  //!< to find the FSW
  Seconds torque{2.0};      //!< per torque
};

//! The link of one vehicle: its sample and command topics (VehicleTopics); "state" and
//! "torque" below are the vehicle's sample and command.
template <class Vehicle>
class DdsLinkOf {
 public:
  using Sample = typename Vehicle::Sample;
  using Command = typename Vehicle::Command;

  DdsLinkOf(Participant& participant, const LinkTimeouts& timeouts);

  //! Waits until the FSW's readers and writers are matched; false (and error()) on timeout.
  bool connect();
  double discoverySeconds() const { return discovery_s_; }

  //! Declares a run's configuration and waits (as long as discovery) for the FSW's word:
  //! true when it flies it (with fsw_defaults: its own, whose digest the link then checks);
  //! false with error(), and refused() when the FSW refused the run.
  bool declare(const RunConfig& config);
  //! The FSW refused the run declared (its configuration, another plant served, a second FSW).
  bool refused() const { return refused_; }
  //! The digest of the configuration the FSW flies for the declared run (0 before).
  std::uint64_t digest() const { return declared_ ? declared_->digest : 0; }

  //! Publishes the target and waits until the FSW has it.
  bool command(const TargetIn& target);
  //! Every run this plant started has completed: tells the FSW on acs/run_end (the run last
  //! declared, the step of its last state and the digest flown; the FSW counts that run as
  //! completed, while a plant that leaves without it aborts the run in progress) and waits up
  //! to 1 s for it to have it. Nothing after a failed exchange.
  void endService();
  //! A ground command for the next step: publishes it on acs/command and waits (up to the
  //! torque timeout) until the FSW has acknowledged it, so that the FSW takes it before it
  //! serves the next state (ICD.md, "Commands, responses and events"). False (and error())
  //! when it does not acknowledge in time.
  bool send(const CommandIn& command);
  //! The FSW's answers to the commands sent since the last call, in arrival order: one comes
  //! for each, so it waits (up to the torque timeout) until all have come.
  std::vector<CommandResponse> takeResponses();
  //! Lockstep: publishes the state and waits for its torque.
  bool exchange(const Sample& state, Command& torque);

  //! Real-time primitives: publish a state of the declared run; take the torque of (run, step)
  //! if it arrives before the deadline (older torques are dropped). Nothing on a timeout, and
  //! also, with error() set, when a second FSW answers, the torque carries another
  //! configuration's digest, or the FSW refuses or gave up the run.
  bool publish(const Sample& state);
  std::optional<Command> awaitTorque(std::uint32_t run, std::uint64_t step, Seconds timeout);
  //! declare() in two halves, for a test peer that plays two plants in one thread.
  bool publishConfig(const RunConfig& config);
  bool awaitAnswer(Seconds timeout);

  const std::string& error() const { return error_; }
  //! Round trips [µs] of the exchanges since the last clear.
  const std::vector<double>& roundTripsUs() const { return round_trips_us_; }
  void clearRoundTrips() { round_trips_us_.clear(); }

 private:
  using Topics = VehicleTopics<Vehicle>;

  Participant& participant_;
  LinkTimeouts timeouts_;
  eprosima::fastdds::dds::DataWriter* state_ = nullptr;
  eprosima::fastdds::dds::DataWriter* target_ = nullptr;
  eprosima::fastdds::dds::DataReader* torque_ = nullptr;
  eprosima::fastdds::dds::DataWriter* command_ = nullptr;
  eprosima::fastdds::dds::DataReader* response_ = nullptr;
  std::size_t sent_ = 0;                    //!< commands sent since the last takeResponses()
  std::vector<CommandResponse> responses_;  //!< their answers taken so far
  //! Takes the answers that have arrived, waiting up to `timeout` for one per command sent.
  void takeArrivedResponses(Seconds timeout);
  eprosima::fastdds::dds::DataWriter* config_ = nullptr;
  eprosima::fastdds::dds::DataReader* status_ = nullptr;
  eprosima::fastdds::dds::DataWriter* run_end_ = nullptr;
  bool acceptFsw(const PeerId& from);
  bool takeStatus(Seconds wait);
  bool onStatus(const PeerId& from, const RunStatus& status);

  struct Declared {
    std::uint32_t run = 0;
    std::uint64_t digest = 0;
    bool fsw_defaults = false;
    bool answered = false;  //!< the FSW's word on it has come
  };
  std::optional<Declared> declared_;
  bool refused_ = false;
  std::string error_;
  double discovery_s_ = 0.0;
  bool answered_ = false;                              //!< a torque has arrived since connect()
  std::uint32_t run_ = 0;                              //!< of the last state published
  std::uint64_t step_ = 0;                             //!< likewise
  std::optional<PeerId> fsw_;                          //!< the FSW answering
  std::chrono::steady_clock::time_point fsw_heard_{};  //!< its last torque
  std::vector<double> round_trips_us_;
};

//! Real time: state k goes out at its wall-clock deadline t0 + k·h; the torque of step k is
//! used if it arrives within half a period, else the newest torque held (a late torque).
template <class Vehicle>
class RealTimeLinkOf {
 public:
  using Sample = typename Vehicle::Sample;
  using Command = typename Vehicle::Command;

  RealTimeLinkOf(DdsLinkOf<Vehicle>& link, double rate_hz) : link_(link), period_(1.0 / rate_hz) {}

  bool declare(const RunConfig& config) { return link_.declare(config); }
  bool command(const TargetIn& target);
  bool send(const CommandIn& command) { return link_.send(command); }
  //! Starts the clock without a target (free flight: ground commands the FSW itself).
  void start();
  bool exchange(const Sample& state, Command& torque);

  const std::string& error() const { return link_.error(); }
  //! Forgets the late count, latencies and jitters (a new run's figures).
  void clearFigures();

  std::uint64_t lateTorques() const { return late_; }
  const std::vector<double>& latenciesUs() const { return latencies_us_; }
  const std::vector<double>& jittersUs() const { return jitters_us_; }  //!< publish − deadline

 private:
  DdsLinkOf<Vehicle>& link_;
  Seconds period_;
  std::chrono::steady_clock::time_point start_{};
  Command held_{};
  std::uint64_t late_ = 0;
  std::vector<double> latencies_us_;
  std::vector<double> jitters_us_;
};

extern template class DdsLinkOf<IdealVehicle>;
extern template class DdsLinkOf<CsmVehicle>;
extern template class RealTimeLinkOf<IdealVehicle>;
extern template class RealTimeLinkOf<CsmVehicle>;
using DdsLink = DdsLinkOf<IdealVehicle>;
using RealTimeLink = RealTimeLinkOf<IdealVehicle>;

}  // namespace acs::bus
