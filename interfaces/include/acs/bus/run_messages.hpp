// The plant's run handshake as plain structs, free of Fast DDS: the run configuration it
// declares on acs/run_config and the FSW's word on it (acs/run_status). Their wire fields are
// the rows of acs/bus/run_config_table.hpp; acs/bus/run_config.hpp maps and digests them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "acs/component.hpp"

namespace acs::bus {

//! The vehicle of a run, as acs/run_config numbers it.
enum class VehicleKind : std::uint8_t { Ideal = 0, Csm = 1 };

struct RunConfig {
  std::uint32_t run = 0;
  VehicleKind vehicle = VehicleKind::Ideal;
  //! Free flight: the FSW flies its own controller, reference and platform settings (its
  //! flags); the run's timing and script are still the plant's.
  bool fsw_defaults = false;
  ComponentConfig component{};  //!< its controller, reference and csm.q_NP cross the bus
  double rate_hz = 50.0;        //!< [Hz] the control rate
  std::uint64_t last_step = 0;  //!< N: the run is steps 0 … N
  std::uint32_t script_commands = 0;
  std::uint64_t script_digest = 0;  //!< FNV-1a 64 of the command script (scriptDigest)
};

//! The FSW's word on a run (RunStatus.status).
enum class RunVerdict : std::uint8_t {
  Accepted = 0,   //!< flown; config_digest is the configuration's
  Refused = 1,    //!< the configuration is not one this FSW can fly (the reason says why)
  Busy = 2,       //!< the FSW serves another plant
  SecondFsw = 3,  //!< another FSW is on the domain
  Abandoned = 4,  //!< the FSW gave the run up (its plant went silent past its lease)
};

//! The most bytes of a RunStatus reason that cross the bus (IDL string<240>).
constexpr std::size_t kReasonBytes = 240;

struct RunStatus {
  std::uint32_t run = 0;
  std::uint64_t config_digest = 0;
  RunVerdict verdict = RunVerdict::Accepted;
  std::string reason;  //!< empty when accepted; at most kReasonBytes cross the bus
};

//! The plant's end of service after its last run (acs/run_end).
struct RunEnd {
  std::uint32_t run = 0;            //!< the run last declared
  std::uint64_t last_step = 0;      //!< the step of its last state written (0: none)
  std::uint64_t config_digest = 0;  //!< that run's configuration digest
};

}  // namespace acs::bus
