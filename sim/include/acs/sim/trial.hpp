// One trial through any link and any vehicle: the plant from rest at the identity (or a given
// state), the metrics on its true state, and optionally the trial CSV.
#pragma once

#include <optional>
#include <ostream>

#include "acs/sim/closed_loop.hpp"
#include "acs/sim/csm_plant.hpp"
#include "acs/sim/ideal_plant.hpp"
#include "acs/sim/metrics.hpp"
#include "acs/sim/trial_csv.hpp"

namespace acs::sim {

struct TrialResult {
  LoopOutcome outcome;
  Metrics metrics;
  std::optional<CsmMetrics> csm;  //!< the CSM's own figures; empty for the ideal vehicle
};

//! A plant vehicle's own figures of a trial, beyond §6.1's.
inline std::optional<CsmMetrics> csmMetricsOf(const IdealPlant&) { return std::nullopt; }
inline std::optional<CsmMetrics> csmMetricsOf(const CsmPlant& plant) { return plant.metrics(); }

//! The plant vehicle of a study trial: the full inertia, from `initial` (at rest at the
//! identity); the CSM's IMU aligned to platform_321 and its failed jets (the ideal vehicle has
//! neither).
template <class Plant>
Plant trialPlant(const Euler321& platform_321, const JetFailures& failures = {},
                 const RigidBodyState& initial = {});
template <>
inline IdealPlant trialPlant<IdealPlant>(const Euler321&, const JetFailures&,
                                         const RigidBodyState& initial) {
  return IdealPlant(inertiaFull(), initial);
}
template <>
inline CsmPlant trialPlant<CsmPlant>(const Euler321& platform_321, const JetFailures& failures,
                                     const RigidBodyState& initial) {
  return CsmPlant(inertiaFull(), initial, platform_321, rcs::nominalJets(), failures);
}

//! A probe that looks at nothing.
struct NoProbe {
  void operator()(const StateIn&) const {}
};

//! The plant vehicle's true state as the trial CSV's row of a sample's (run, step, t_s).
template <class Sample>
StateIn truthOf(const RigidBodyState& truth, const Sample& sample) {
  StateIn s;
  s.run = sample.run;
  s.step = sample.step;
  s.t_s = sample.t_s;
  s.q_NB = truth.q_NB;
  s.omega_BN_B = truth.omega_BN_B;
  return s;
}

//! A trial of a plant vehicle as it was built (the ideal one, or the CSM's). probe(truth) sees
//! each row's true state right after the link answered its sample (a direct run reads the
//! FSW's telemetry of that step beside it).
template <class Link, class Plant, class Probe = NoProbe>
TrialResult runTrial(Link& link, Plant& plant, std::uint32_t run, const RunSpec& spec,
                     const Timing& timing, std::ostream* csv, Probe&& probe = {}) {
  MetricsAccumulator metrics(plant.body().state().q_NB, spec.q_ND, timing.h());
  std::optional<TrialCsvWriter> writer;
  if (csv != nullptr) {
    writer.emplace(*csv, spec.q_ND, plant.csvHeader());
  }
  const std::uint64_t last = timing.lastStep();
  TrialResult result;
  result.outcome = runClosedLoop(
      link, plant, run, targetCommand(spec, run), timing,
      [&](const typename Plant::Sample& sample, const typename Plant::Command& command) {
        const StateIn s = truthOf(plant.body().state(), sample);
        const Vec3 u = plant.torqueOf(command);
        metrics.add(s.t_s, s.q_NB, s.omega_BN_B, u, s.step == last);
        if (writer) {
          writer->row(s, u, plant.csvColumns(sample, command));
        }
        probe(s);
      },
      spec.commands);
  result.metrics = metrics.result();
  result.csm = csmMetricsOf(plant);
  return result;
}

//! The study's trial: the ideal vehicle from `initial`, with the full inertia or a dispersed
//! one (the plant's truth; the controller's design inertia never changes).
template <class Link>
TrialResult runTrial(Link& link, std::uint32_t run, const RunSpec& spec, const Timing& timing,
                     std::ostream* csv, const RigidBodyState& initial = {},
                     const Mat3& J_plant_B = inertiaFull()) {
  IdealPlant plant(J_plant_B, initial);
  return runTrial(link, plant, run, spec, timing, csv);
}

}  // namespace acs::sim
