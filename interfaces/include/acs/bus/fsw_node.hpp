// The FSW's side of the bus: the component behind an executive. Lockstep: each state sample
// is answered by one step() and one torque of the same (run, step). Wall clock: its own
// fixed-rate executive on absolute deadlines, stepping on the newest state.
#pragma once

#include <csignal>
#include <cstdint>
#include <string>

#include "acs/bus/participant.hpp"
#include "acs/component.hpp"
#include "acs/executive.hpp"

namespace acs::bus {

struct FswNodeOptions {
  bool wall_clock = false;
  double rate_hz = 50.0;
  std::uint32_t runs = 0;  //!< exit after this many completed runs; 0 = serve until stopped
};

struct FswNodeReport {
  std::uint32_t runs_completed = 0;
  std::uint64_t steps = 0;
  std::uint64_t cycle_slips = 0;  //!< wall clock: overruns and periods without a state
};

class FswNode {
 public:
  FswNode(Participant& participant, AttitudeControlComponent& component);

  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }

  //! Serves until *stop is set or the runs are done.
  FswNodeReport serve(const FswNodeOptions& options, const volatile std::sig_atomic_t* stop);

 private:
  void drainTargets();
  void publish(const StepOut& out, std::uint32_t extra_faults);
  void onPlantLost();

  Participant& participant_;
  AttitudeControlComponent& component_;
  LockstepExecutive executive_;
  eprosima::fastdds::dds::DataReader* state_ = nullptr;
  eprosima::fastdds::dds::DataReader* target_ = nullptr;
  eprosima::fastdds::dds::DataWriter* torque_ = nullptr;
  eprosima::fastdds::dds::DataWriter* telemetry_ = nullptr;
  std::string error_;
  bool torque_matched_ = false;
  bool in_run_ = false;
  std::uint32_t run_ = 0;
  FswNodeReport report_{};
};

}  // namespace acs::bus
