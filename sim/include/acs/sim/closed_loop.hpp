// The one closed loop (DESIGN "One loop, two links"). It does not know how the FSW is
// reached: a Link has `bool command(const TargetIn&)` and
// `bool exchange(const StateIn&, Vec3& torque_B)`; both return false on a link failure.
#pragma once

#include <cstdint>

#include "acs/messages.hpp"
#include "acs/sim/plant.hpp"
#include "acs/sim/scenario.hpp"

namespace acs::sim {

struct LoopOutcome {
  bool completed = false;
  std::uint64_t steps = 0;  //!< rows delivered; on failure, the step it stalled at
};

//! Runs steps k = 0 … N: state k out, torque back, row to the sink, torque held over [t_k, t_k+1).
template <class Link, class Sink>
LoopOutcome runClosedLoop(Link& link, RigidBodyPlant& plant, std::uint32_t run,
                          const TargetIn& target, const Timing& timing, Sink&& sink) {
  LoopOutcome outcome;
  if (!link.command(target)) {
    return outcome;
  }
  const std::uint64_t last = timing.lastStep();
  for (std::uint64_t k = 0; k <= last; ++k) {
    StateIn state;
    state.run = run;
    state.step = k;
    state.t_s = timing.time(k);
    state.q_NB = plant.state().q_NB;
    state.omega_BN_B = plant.state().omega_BN_B;
    Vec3 torque_B = Vec3::Zero();
    outcome.steps = k;
    if (!link.exchange(state, torque_B)) {
      return outcome;
    }
    sink(state, torque_B);
    if (k < last) {
      plant.advance(torque_B, timing.h());
    }
  }
  outcome.steps = last + 1;
  outcome.completed = true;
  return outcome;
}

}  // namespace acs::sim
