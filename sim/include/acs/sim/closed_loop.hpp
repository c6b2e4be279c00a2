// The one closed loop (sim/README.md, "One loop"). It knows neither how the FSW is reached
// nor which vehicle flies: a Link has `bool command(const TargetIn&)`,
// `bool send(const CommandIn&)` (a ground command for the next step) and
// `bool exchange(const Sample&, Command&)` (all false on a link failure); a Vehicle is the
// plant side of one vehicle, `Sample sense(run, step, t_s)` (what its sensor reads of the
// truth), `actuate(const Command&, h)` (its actuator over one period) and `diverged()` (its
// state is non-finite or beyond what the FSW accepts: the run stops there).
#pragma once

#include <cstdint>

#include <vector>

#include "acs/messages.hpp"
#include "acs/sim/command_script.hpp"
#include "acs/sim/scenario.hpp"

namespace acs::sim {

struct LoopOutcome {
  bool completed = false;
  bool diverged = false;    //!< the plant's state at step `steps` ran away
  std::uint64_t steps = 0;  //!< rows delivered; on failure, the step it stalled or diverged at
};

//! Runs steps k = 0 … N: ground's scripted commands of step k out, sample k out, command
//! back, row to the sink, command applied over [t_k, t_k+1).
template <class Link, class Vehicle, class Sink>
LoopOutcome runClosedLoop(Link& link, Vehicle& vehicle, std::uint32_t run, const TargetIn& target,
                          const Timing& timing, Sink&& sink,
                          const std::vector<ScriptedCommand>& script = {}) {
  LoopOutcome outcome;
  if (!link.command(target)) {
    return outcome;
  }
  auto next = script.begin();
  const std::uint64_t last = timing.lastStep();
  for (std::uint64_t k = 0; k <= last; ++k) {
    for (; next != script.end() && next->step == k; ++next) {
      if (!link.send(next->command)) {
        outcome.steps = k;
        return outcome;
      }
    }
    const typename Vehicle::Sample sample = vehicle.sense(run, k, timing.time(k));
    typename Vehicle::Command command{};
    outcome.steps = k;
    if (!link.exchange(sample, command)) {
      return outcome;
    }
    sink(sample, command);
    if (k < last) {
      vehicle.actuate(command, timing.h());
      if (vehicle.diverged()) {
        outcome.diverged = true;
        outcome.steps = k + 1;
        return outcome;
      }
    }
  }
  outcome.steps = last + 1;
  outcome.completed = true;
  return outcome;
}

}  // namespace acs::sim
