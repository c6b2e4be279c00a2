// The FSW's side of the bus: the component behind an executive. Each run flies the
// configuration its plant declared on acs/run_config (ICD.md, "Run configuration"). Lockstep:
// each state sample is answered by one step() and one torque of the same (run, step), stamped
// with the configuration's digest. Real time: its own fixed-rate executive on absolute
// deadlines, stepping on the newest state. One plant at a time is served; another plant's
// runs, states and targets are refused (ICD.md, "One FSW, one plant").
#pragma once

#include <csignal>
#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <ostream>
#include <set>
#include <string>
#include <utility>

#include "acs/bus/participant.hpp"
#include "acs/bus/remote_component.hpp"
#include "acs/bus/run_config.hpp"
#include "acs/bus/vehicle_topics.hpp"
#include "acs/component.hpp"
#include "acs/executive.hpp"

namespace acs::bus {

struct FswNodeOptions {
  RunMode mode = RunMode::Lockstep;  //!< real time: own executive at the run's rate, newest state
  std::uint32_t runs = 0;  //!< exit after this many completed runs; 0 = serve until stopped
  //! What a run declared with fsw_defaults (free flight) flies: the FSW's own flags.
  ComponentConfig defaults{};
  std::ostream* log = nullptr;  //!< run starts, mode changes, a lost plant
};

struct AbortedRun {
  std::uint32_t run = 0;
  std::uint64_t step = 0;  //!< the last state answered
};

struct FswNodeReport {
  std::uint32_t runs_completed = 0;
  //! The plant went away before the run's last step: it gave up, was killed or was lost.
  std::uint32_t runs_aborted = 0;
  std::optional<AbortedRun> last_aborted;
  std::uint64_t steps = 0;
  std::uint64_t cycle_slips = 0;      //!< real time: overruns and periods without a state
  std::uint64_t states_refused = 0;   //!< states of a plant not in service, not answered
  std::uint64_t targets_refused = 0;  //!< targets of another participant than the plant served
  std::uint64_t commands_lost = 0;    //!< ground commands refused: the executive's queue full
  //! Run configurations refused: invalid, another plant served, a second FSW, or abandoned.
  std::uint32_t runs_refused = 0;
};

//! "2 runs completed, 1 aborted (the last: run 7 after step 812), 2103 steps, 0 cycle
//! slips, 1 state and 1 target of another plant refused, 1 run refused": the FSW's summary
//! line.
std::string summaryOf(const FswNodeReport& report);

//! The FSW node of one vehicle: its component (the flight one, or a RemoteComponent), its
//! sample and command topics (VehicleTopics).
template <class Vehicle, class DapType = Component<Vehicle>>
class FswNodeOf {
 public:
  using Dap = DapType;
  using Sample = typename Vehicle::Sample;

  FswNodeOf(Participant& participant, Dap& component);

  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }

  //! Serves until *stop is set or the runs are done.
  FswNodeReport serve(const FswNodeOptions& options, const volatile std::sig_atomic_t* stop);

 private:
  using Topics = VehicleTopics<Vehicle>;

  void drainTargets(Seconds wait_for_first);
  void onTarget(const PeerId& from, const TargetIn& target);
  // The run handshake (ICD.md, "Run configuration").
  void drainConfigs(Seconds wait);
  void onConfig(const PeerId& from, const wire::RunConfig& config);
  void adopt(const PeerId& from, const wire::RunConfig& config);
  void refuseHeldConfigs();
  bool serveHeldConfig();
  bool declared(const PeerId& from, std::uint32_t run);
  bool abandoned(const PeerId& from, std::uint32_t run) const;
  void answer(std::uint32_t run, std::uint64_t digest, RunVerdict verdict,
              const std::string& reason);
  std::optional<Sample> admit(const PeerId& from, const Sample& state);
  std::optional<Sample> takeWaiting();
  std::optional<Sample> afterLoss();
  void takeRunEnds();
  std::optional<Sample> afterEnd();
  void startService(const PeerId& plant);
  void refuse(const PeerId& from, std::uint32_t run);
  void nameRefused(const PeerId& from);
  std::optional<Sample> takePeriod(std::chrono::steady_clock::time_point& next, bool& slipped);
  void serveState(const Sample& state, bool slipped);
  void publish(const typename Dap::Out& out, std::uint32_t extra_faults);
  void onPlantLost(const char* how);
  void endRun(bool completed);
  bool done() const;
  void log(const std::string& line) const;
  // Ground operations (ICD.md, "Commands, responses and events").
  void takeCommands();
  void answerLost(const CommandIn& command);
  void publishOperations(const StepReport& out);

  //! Refusals counted into the telemetry of the run in progress (reset with its counters).
  struct Refusals {
    std::uint32_t states = 0;
    std::uint32_t targets = 0;
    std::uint32_t faults = 0;  //!< fault bits not yet published
  };

  Dap& component_;  //!< for its events, drained after each step
  LockstepExecutive<Dap> executive_;
  const Roster& roster_;
  eprosima::fastdds::dds::DataReader* state_ = nullptr;
  eprosima::fastdds::dds::DataReader* target_ = nullptr;
  eprosima::fastdds::dds::DataWriter* torque_ = nullptr;
  eprosima::fastdds::dds::DataWriter* telemetry_ = nullptr;
  eprosima::fastdds::dds::DataReader* command_ = nullptr;
  eprosima::fastdds::dds::DataWriter* response_ = nullptr;
  eprosima::fastdds::dds::DataWriter* event_ = nullptr;
  eprosima::fastdds::dds::DataReader* config_ = nullptr;
  eprosima::fastdds::dds::DataWriter* status_ = nullptr;
  eprosima::fastdds::dds::DataReader* run_end_ = nullptr;
  std::string error_;
  FswNodeOptions options_{};
  std::uint64_t step_ = 0;                            //!< the last state answered
  std::optional<PeerId> plant_;                       //!< the plant in service
  std::chrono::steady_clock::time_point heard_;       //!< its last state
  std::optional<std::pair<PeerId, Sample>> waiting_;  //!< another plant's state, held
  std::map<PeerId, TargetIn> targets_;                //!< the newest target of each sender
  std::set<PeerId> refused_;                          //!< named in the log already
  //! The configuration in force: of the plant in service's declared run.
  struct Adopted {
    PeerId plant;
    std::uint32_t run = 0;
    std::uint64_t digest = 0;
    std::uint64_t last_step = 0;
    double rate_hz = 50.0;
  };
  std::optional<Adopted> adopted_;
  //! The plant in service's end of service for the run in force, until acted on.
  struct Ending {
    std::uint32_t run = 0;
    std::uint64_t last_step = 0;  //!< its last state: served before the service ends
    std::chrono::steady_clock::time_point heard;
  };
  std::optional<Ending> ending_;
  std::map<PeerId, wire::RunConfig> held_configs_;  //!< other plants' newest, held
  //! Runs given up (their plant went silent): never served again.
  std::deque<std::pair<PeerId, std::uint32_t>> abandoned_;
  const volatile std::sig_atomic_t* stop_ = nullptr;
  FswNodeReport report_{};
  // The small members last, largest alignment first (no padding between the large ones).
  std::uint32_t domain_;
  std::uint32_t run_ = 0;
  Refusals refusals_{};
  std::optional<std::uint32_t> undeclared_logged_;  //!< the run whose undeclared states were logged
  std::optional<Mode> mode_;
  bool awaited_target_ = false;  //!< the first step's wait for the target in force is over
  bool in_run_ = false;
};

extern template class FswNodeOf<IdealVehicle>;
extern template class FswNodeOf<CsmVehicle>;
extern template class FswNodeOf<IdealVehicle, RemoteComponent<IdealVehicle>>;
extern template class FswNodeOf<CsmVehicle, RemoteComponent<CsmVehicle>>;
using FswNode = FswNodeOf<IdealVehicle>;
using CsmFswNode = FswNodeOf<CsmVehicle>;

}  // namespace acs::bus
