// Scripted ground commands (sim/README.md, "Command scripts"): the file of --commands, played
// by the scenario as ground, one command per line, each at a control step:
//
//   # time [s]  opcode   arguments (SI, or angles in deg, rates in deg/s, accels in deg/s2)
//   0           SET_GAINS 5e4 1e5
//   1.5         SLEW_TO  10deg -5deg 30deg 0.5deg/s 0.05deg/s2
//   60          SET_MODE STANDBY
//
// Opcode and mode names are the dictionary's (acs/dictionary.hpp). A command at time t is
// applied at the first control step k with k·h >= t; a time past the run's last step is
// refused. Arguments are parsed, not range-checked: the flight software's answer to a bad one
// is part of what a script may test (each answer is kept, sim/README.md, "Responses").
#pragma once

#include <cstdint>
#include <filesystem>
#include <istream>
#include <string>
#include <vector>

#include "acs/messages.hpp"
#include "acs/sim/timing.hpp"

namespace acs::sim {

struct ScriptedCommand {
  std::uint64_t step = 0;  //!< the first control step at or after t_s
  double t_s = 0.0;        //!< [s] as written
  int line = 0;            //!< 1-based line in the file
  CommandIn command{};     //!< seq 1, 2, … in file order; arguments in SI
};

//! A script's commands in file order, or why it was refused (then no commands).
struct CommandScript {
  std::vector<ScriptedCommand> commands;
  std::string error;  //!< "NAME:LINE: reason", or "" when it parsed
};

//! Parses a script from `in`, called `name` in errors, for a run of `timing`.
CommandScript parseCommandScript(std::istream& in, const std::string& name, const Timing& timing);

//! Reads and parses the file at `path`.
CommandScript readCommandScript(const std::filesystem::path& path, const Timing& timing);

}  // namespace acs::sim
