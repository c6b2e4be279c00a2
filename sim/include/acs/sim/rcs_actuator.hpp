// The Service Module's jets on the rigid body (sim/README.md, "The CSM vehicle: RCS jets"):
// one DAP period's JetCommand fires each jet for its on-time, with rectangular thrust, late by
// the jet's valve delay and its pulse's end moved by its on-time error, and the body is
// integrated exactly over the piecewise-constant torque. Attitude only: the net force of the
// firings is not applied.
// Uses only Eigen and fsw's headers, so it builds for the target too.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>

#include "acs/eigen.hpp"
#include "acs/messages.hpp"
#include "acs/rcs.hpp"
#include "acs/sim/plant.hpp"

namespace acs::sim {

//! Longest RK4 sub-step inside a piece of constant torque: 32 ticks = 0.02 s, the plant's step.
constexpr std::uint16_t kMaxSubstepTicks = 32;

//! [rad] Longest turn of a coasting RK4 sub-step longer than kMaxSubstepTicks: RK4's
//! torque-free error per step, about 1.3e-3 (|ω| h)⁵ rad for J_full, stays below 4e-17 rad.
constexpr double kMaxCoastStepAngle_rad = 2e-3;

//! firstBadJet's answer when every on-time is 0 or 23 … 160 ticks.
constexpr int kNoBadJet = -1;

//! Index (A1 = 0 … D4 = 15) of the first jet whose on-time is neither 0 nor 23 … 160 ticks.
int firstBadJet(const JetCommand& command);

//! A jet failed from a time on (sim/README.md, "Failed jets"): from the first DAP period that
//! starts at or after from_s.
struct JetFailure {
  int jet = 0;          //!< rcs::jetIndex, A1 = 0 … D4 = 15
  double from_s = 0.0;  //!< [s] trial time
};

//! [s] A period starts "at" from_s within this (its start is k·h in floating point).
constexpr double kFailureTimeTolerance_s = 1e-9;

//! The plant's failed jets: one failed off (never fires) and one failed on (fires the whole
//! of every period, whatever the command), each optional.
struct JetFailures {
  std::optional<JetFailure> off;
  std::optional<JetFailure> on;
  bool any() const { return off.has_value() || on.has_value(); }
};

//! Jets forced in one period, one bit each.
struct ForcedJets {
  std::uint16_t off = 0;
  std::uint16_t on = 0;
};

//! The jets the failures force in the period that starts at t_s.
ForcedJets forcedAt(const JetFailures& failures, double t_s);

//! The on-times that fire for a valid command: the forced jets override it.
JetCommand firedOf(const JetCommand& command, const ForcedJets& forced);

//! What one period's firing did.
struct JetPeriod {
  int bad_jet = kNoBadJet;           //!< not kNoBadJet: the command was refused and nothing fired
  Vec3 torque_avg_B = Vec3::Zero();  //!< [N·m] Σ τ_j (r_j × F_j) / h: the trial CSV's ux,uy,uz
  double propellant_kg = 0.0;        //!< [kg] Σ τ_j × mass flow
  std::uint16_t starts = 0;          //!< jets firing now that were not firing at the previous end
  std::uint16_t on_mask = 0;         //!< bit j set: jet j was commanded on in this period
};

//! One jet's truth beyond its geometry (sim/README.md, "The CSM vehicle: RCS jets"); the
//! defaults are the nominal jet.
struct JetResponse {
  double thrust_scale = 1.0;  //!< F = 444.8 N × this; the mass flow scales with it (same Isp)
  double delay_s = 0.0;       //!< [s] >= 0: the thrust follows the command this late
  double on_error_s = 0.0;    //!< [s] added to every pulse's length (clamped at 0)
};

using JetResponses = std::array<JetResponse, rcs::kJets>;

//! Where one jet thrusts in one period, in ticks from its start (real-valued: a delay need not
//! be whole ticks): [0, carried) for a pulse of an earlier period, then [start, end), each
//! within the period; and the thrust its pulses still owe the next period.
struct JetSpan {
  std::size_t jet = 0;  //!< rcs::jetIndex
  double carried = 0.0;
  double start = 0.0;
  double end = 0.0;
  double owed = 0.0;
  bool onAt(double tick) const { return tick < carried || (start <= tick && tick < end); }
  double onTicks() const;  //!< the length of the union of the two
};

//! The spans of the jets that may thrust in a period, in jet order; the others are silent.
struct JetSchedule {
  std::array<JetSpan, rcs::kJets> spans{};
  std::size_t count = 0;  //!< spans[0 … count) are this period's
};

class RcsActuator {
 public:
  //! jets: the truth geometry (nominal by default; a Monte Carlo passes a dispersed one);
  //! responses: each jet's thrust scale, valve delay and on-time error (nominal by default).
  explicit RcsActuator(const rcs::JetTable& jets = rcs::nominalJets(),
                       const JetResponses& responses = {});

  //! Fires one period's command and advances the body by one DAP period (160 ticks). A
  //! command with a bad on-time is refused whole: no jet fires and the body coasts (the
  //! forced jets too). Otherwise the forced jets override the command.
  JetPeriod apply(const JetCommand& command, RigidBodyPlant& body, const ForcedJets& forced = {});

  //! A new run: no jet is firing or owes thrust.
  void reset() {
    firing_at_end_ = 0;
    owed_ticks_ = {};
    owing_ = 0;
  }

  const rcs::JetTable& jets() const { return jets_; }

  //! The period-average torque Σ τ_j (r_j × F_j) / h a valid command gives in this period,
  //! τ_j the time jet j thrusts in it [N·m].
  Vec3 averageTorque(const JetCommand& command) const;

  //! The period-average torque apply() gives the body [N·m]: zero for a refused command,
  //! the forced jets' otherwise.
  Vec3 appliedTorque(const JetCommand& command, const ForcedJets& forced) const;

 private:
  //! Jet j's span in this period for on-time `ticks` of a valid command: the pulses still
  //! owed from the last period, then the command's, late by the jet's delay.
  JetSpan spanOf(std::size_t j, std::uint16_t ticks) const;

  //! The jets commanded on, held on at the last period's end, or owing thrust.
  std::uint16_t candidates(const JetCommand& command) const;

  //! Adds a span's share τ (r × F) / h of the period-average torque.
  void addAverage(const JetSpan& span, Vec3& torque_B) const;

  //! Fills schedule_ for a valid command.
  void plan(const JetCommand& command);

  //! The report of a valid command; moves the jets firing at the end to this period's.
  JetPeriod account(const JetCommand& command);

  //! Advances the body over the period split at every on and off edge of schedule_.
  void fire(RigidBodyPlant& body) const;

  //! Σ r_j × F_j of the jets on at tick `from`; `to` becomes the next edge after it.
  Vec3 pieceTorque(double from, double& to) const;

  rcs::JetTable jets_;
  JetResponses responses_;
  std::array<Vec3, rcs::kJets> torque_B_;  //!< [N·m] r_j × F_j of each jet, when on
  std::array<double, rcs::kJets> delay_ticks_{};
  std::array<double, rcs::kJets> on_error_ticks_{};
  std::uint16_t firing_at_end_ = 0;  //!< mask of the jets commanded on at the last period's end
  std::array<double, rcs::kJets> owed_ticks_{};  //!< thrust the last period's pulses still owe
  std::uint16_t owing_ = 0;                      //!< bit j set: owed_ticks_[j] > 0
  JetSchedule schedule_;  //!< the period being fired (a member: rebuilt, not re-zeroed, each time)
};

}  // namespace acs::sim
