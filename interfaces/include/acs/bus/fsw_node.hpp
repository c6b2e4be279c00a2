// The FSW's side of the bus: the component behind an executive. Lockstep: each state sample
// is answered by one step() and one torque of the same (run, step). Real time: its own
// fixed-rate executive on absolute deadlines, stepping on the newest state.
#pragma once

#include <csignal>
#include <cstdint>
#include <optional>
#include <ostream>
#include <string>

#include "acs/bus/participant.hpp"
#include "acs/component.hpp"
#include "acs/executive.hpp"

namespace acs::bus {

struct FswNodeOptions {
  RunMode mode = RunMode::Lockstep;  //!< real time: own executive at rate_hz, newest state
  double rate_hz = 50.0;
  std::uint32_t runs = 0;  //!< exit after this many completed runs; 0 = serve until stopped
  //! The last step of every run, if known: answering it completes the run, and a plant lost
  //! before it aborts the run. Unknown: a run completes when the plant goes or a new run begins.
  std::optional<std::uint64_t> last_step;
  std::ostream* log = nullptr;  //!< run starts, mode changes, a lost plant
};

struct FswNodeReport {
  std::uint32_t runs_completed = 0;
  std::uint32_t runs_aborted = 0;  //!< the plant went away before the run's last step
  std::uint64_t steps = 0;
  std::uint64_t cycle_slips = 0;  //!< real time: overruns and periods without a state
};

class FswNode {
 public:
  FswNode(Participant& participant, AttitudeControlComponent& component);

  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }

  //! Serves until *stop is set or the runs are done.
  FswNodeReport serve(const FswNodeOptions& options, const volatile std::sig_atomic_t* stop);

 private:
  void drainTargets(Seconds wait_for_first);
  void publish(const AttitudeControlComponent::Out& out, std::uint32_t extra_faults);
  void onPlantLost();
  void endRun(bool completed);
  void log(const std::string& line) const;

  LockstepExecutive<AttitudeControlComponent> executive_;
  eprosima::fastdds::dds::DataReader* state_ = nullptr;
  eprosima::fastdds::dds::DataReader* target_ = nullptr;
  eprosima::fastdds::dds::DataWriter* torque_ = nullptr;
  eprosima::fastdds::dds::DataWriter* telemetry_ = nullptr;
  std::string error_;
  FswNodeOptions options_{};
  bool awaited_target_ = false;  //!< the first step's wait for the target in force is over
  bool in_run_ = false;
  std::uint32_t run_ = 0;
  std::uint64_t step_ = 0;  //!< the last state answered
  std::optional<Mode> mode_;
  FswNodeReport report_{};
};

}  // namespace acs::bus
