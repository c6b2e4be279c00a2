// One trial through any link: the plant from rest at the identity (or a given state, and a
// given inertia), the metrics, and optionally the trial CSV.
#pragma once

#include <optional>
#include <ostream>

#include "acs/sim/closed_loop.hpp"
#include "acs/sim/metrics.hpp"
#include "acs/sim/trial_csv.hpp"

namespace acs::sim {

struct TrialResult {
  LoopOutcome outcome;
  Metrics metrics;
};

template <class Link>
TrialResult runTrial(Link& link, std::uint32_t run, const RunSpec& spec, const Timing& timing,
                     std::ostream* csv, const RigidBodyState& initial = {},
                     const Mat3& J_plant_B = inertiaFull()) {
  RigidBodyPlant plant(J_plant_B, initial);
  MetricsAccumulator metrics(initial.q_NB, spec.q_target, timing.h());
  std::optional<TrialCsvWriter> writer;
  if (csv != nullptr) {
    writer.emplace(*csv, spec.q_target);
  }
  const std::uint64_t last = timing.lastStep();
  TrialResult result;
  result.outcome = runClosedLoop(link, plant, run, targetCommand(spec, run), timing,
                                 [&](const StateIn& s, const Vec3& u) {
                                   metrics.add(s.t_s, s.q_NB, s.omega_BN_B, u, s.step == last);
                                   if (writer) {
                                     writer->row(s, u);
                                   }
                                 });
  result.metrics = metrics.result();
  return result;
}

}  // namespace acs::sim
