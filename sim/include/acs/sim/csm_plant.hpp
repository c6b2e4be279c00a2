// The CSM vehicle seen from the plant (sim/README.md, "The CSM vehicle"): the sensor is the
// IMU (gimbal angles as CDU counts of the true attitude), the actuator the 16 RCS jets fired
// for one 0.1 s DAP period; it keeps the propellant, the jet starts and what the IMU saw.
#pragma once

#include <optional>
#include <string>

#include "acs/component.hpp"
#include "acs/sim/imu.hpp"
#include "acs/sim/plant.hpp"
#include "acs/sim/rcs_actuator.hpp"

namespace acs::sim {

//! The CSM's own figures of one trial (sim/README.md, "Metrics").
struct CsmMetrics {
  double propellant_kg = 0.0;
  std::uint64_t firings = 0;  //!< jet starts
  double max_mga_deg = 0.0;
  std::optional<double> imu_lost_s;  //!< when the platform was lost, empty if never
};

class CsmPlant {
 public:
  using Sample = ImuSample;
  using Command = JetCommand;

  CsmPlant(const Mat3& J_B, const RigidBodyState& initial, const Euler321& platform_321,
           const rcs::JetTable& jets = rcs::nominalJets(), const JetFailures& failures = {},
           const JetResponses& responses = {});

  //! The IMU now; the period that follows starts at t_s (for the failed jets).
  ImuSample sense(std::uint32_t run, std::uint64_t step, double t_s) {
    t_s_ = t_s;
    return imu_.read(body_.state().q_NB, run, step, t_s);
  }
  //! Fires one DAP period; h must be the DAP period (the scenario's timing checks it).
  void actuate(const JetCommand& command, double h);
  //! A command refused, or non-finite, or spinning faster than the FSW accepts
  //! (ComponentLimits::kMaxRate): the run stops.
  bool diverged() const;
  //! Why diverged() is true, in words.
  std::string divergence() const;

  const RigidBodyPlant& body() const { return body_; }
  //! The period-average torque Σ τ_j (r_j × F_j) / h the jets give for a command in the period
  //! being sensed [N·m]: the failed jets' override, nothing for a refused command.
  Vec3 torqueOf(const JetCommand& command) const {
    return rcs_.appliedTorque(command, forcedAt(failures_, t_s_));
  }
  //! The trial CSV's extra header, and row k's extra columns (counts, validity, on-times in
  //! seconds, propellant used by rows 0 … k−1).
  static const char* csvHeader();
  std::string csvColumns(const ImuSample& sample, const JetCommand& command) const;
  CsmMetrics metrics() const;

 private:
  RigidBodyPlant body_;
  Imu imu_;
  RcsActuator rcs_;
  JetFailures failures_;
  double t_s_ = 0.0;  //!< [s] the start of the period being sensed and actuated
  double propellant_kg_ = 0.0;
  std::uint64_t firings_ = 0;
  bool refused_ = false;             //!< a command was refused (a flight-software defect): diverged
  int refused_jet_ = kNoBadJet;      //!< the first bad jet of the refused command
  std::uint16_t refused_ticks_ = 0;  //!< its on-time
};

}  // namespace acs::sim
