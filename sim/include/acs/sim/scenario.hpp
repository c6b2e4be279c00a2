// The study's scenario (sim/README.md, "Trials"): the six step trials, user targets, and the
// run timing.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "acs/component.hpp"
#include "acs/sim/command_script.hpp"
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

struct Timing {
  double rate_hz = 50.0;
  double duration_s = 20.0;
  double h() const { return 1.0 / rate_hz; }  //!< [s] control period
  //! Steps k = 0 … N with N = duration · rate rounded to the nearest integer.
  std::uint64_t lastStep() const;
  double time(std::uint64_t k) const { return static_cast<double>(k) * h(); }
};

}  // namespace acs::sim
