// The study's scenario (sim/README.md, "Trials"): the six step trials, user targets, and the
// run timing.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "acs/component.hpp"
#include "acs/sim/command_script.hpp"
#include "acs/sim/timing.hpp"
#include "acs/so3.hpp"

namespace acs::sim {

//! One run: a named target from the identity, and what ground commands during it.
struct RunSpec {
  std::string name;         //!< trial1 … trial6, target1 …
  Euler321 target_euler{};  //!< [rad] as commanded (may be non-canonical)
  Quat q_ND = Quat::Identity();
  std::vector<ScriptedCommand> commands;  //!< played by ground at their steps (--commands)
};

//! The six trials of the study, ordered by rotation size.
std::vector<RunSpec> studyTrials();

//! A user target named target<index> (1-based) from 3-2-1 angles [rad].
RunSpec userTarget(int index, const Euler321& target);

//! The ground command for a run: a step to its target, zero desired rates.
TargetIn targetCommand(const RunSpec& run, std::uint32_t seq);

}  // namespace acs::sim
