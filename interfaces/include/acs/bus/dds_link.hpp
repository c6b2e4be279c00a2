// The plant's side of the bus: the Link of sim's closed loop over DDS. exchange() publishes
// acs/state and waits, with a timeout, for the acs/torque of the same (run, step). It fails,
// naming them, when two FSWs answer or when the FSW serves another plant (ICD.md, "One FSW,
// one plant").
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "acs/bus/participant.hpp"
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

  //! Waits until the FSW's readers and writer are matched; false (and error()) on timeout
  //! or when more than one FSW is on the domain.
  bool connect();
  double discoverySeconds() const { return discovery_s_; }

  //! Publishes the target and waits until the FSW has it.
  bool command(const TargetIn& target);
  //! Every run this plant started has completed: tells the FSW (which counts its last run as
  //! completed; a plant that leaves without it aborts the run in progress) and waits up to
  //! 1 s for it to have it. Nothing after a failed exchange.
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

  //! Real-time primitives: publish a state; take the torque of (run, step) if it arrives
  //! before the deadline (older torques are dropped). Nothing on a timeout, and also, with
  //! error() set, when a second FSW answers or the FSW refuses the run (it serves another
  //! plant).
  bool publish(const Sample& state);
  std::optional<Command> awaitTorque(std::uint32_t run, std::uint64_t step, Seconds timeout);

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
  bool acceptFsw(const PeerId& from);
  std::string otherPlants() const;

  std::string error_;
  double discovery_s_ = 0.0;
  bool answered_ = false;                              //!< a torque has arrived since connect()
  std::uint32_t run_ = 0;                              //!< of the last state published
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
