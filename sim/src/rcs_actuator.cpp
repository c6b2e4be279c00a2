#include "acs/sim/rcs_actuator.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace acs::sim {

namespace {
bool validOnTicks(std::uint16_t ticks) {
  return ticks == 0 || (ticks >= rcs::kMinOnTicks && ticks <= rcs::kTicksPerPeriod);
}

std::uint16_t bit(std::size_t jet) { return static_cast<std::uint16_t>(1U << jet); }

//! Equal RK4 sub-steps for `ticks` of constant torque: the fewest of at most 0.02 s, or for a
//! coast the fewest that each turn the body by at most kMaxCoastStepAngle_rad, if fewer.
int substepsOf(const Vec3& torque_B, const Vec3& omega_BN_B, std::uint16_t ticks) {
  const int fine = (ticks + kMaxSubstepTicks - 1) / kMaxSubstepTicks;
  if (!torque_B.isZero(0.0)) {
    return fine;
  }
  const double coarse =
      std::ceil(omega_BN_B.norm() * ticks * rcs::kTick_s / kMaxCoastStepAngle_rad);
  return coarse < fine ? std::max(1, static_cast<int>(coarse)) : fine;  // NaN: fine
}

//! RK4 over `ticks` of constant torque in substepsOf equal sub-steps.
void advancePiece(RigidBodyPlant& body, const Vec3& torque_B, std::uint16_t ticks) {
  const int substeps = substepsOf(torque_B, body.state().omega_BN_B, ticks);
  const double h_s = ticks * rcs::kTick_s / substeps;
  for (int i = 0; i < substeps; ++i) {
    body.advance(torque_B, h_s);
  }
}
}  // namespace

int firstBadJet(const JetCommand& command) {
  for (std::size_t j = 0; j < command.on_ticks.size(); ++j) {
    if (!validOnTicks(command.on_ticks[j])) {
      return static_cast<int>(j);
    }
  }
  return kNoBadJet;
}

RcsActuator::RcsActuator(const rcs::JetTable& jets) : jets_(jets) {
  for (std::size_t j = 0; j < jets_.size(); ++j) {
    torque_B_[j] = jets_[j].torque_B();
  }
}

Vec3 RcsActuator::pieceTorque(const JetCommand& command, std::uint16_t from,
                              std::uint16_t& to) const {
  Vec3 torque_B = Vec3::Zero();
  to = rcs::kTicksPerPeriod;
  for (std::size_t j = 0; j < torque_B_.size(); ++j) {
    if (command.on_ticks[j] > from) {
      torque_B += torque_B_[j];
      to = std::min(to, command.on_ticks[j]);
    }
  }
  return torque_B;
}

Vec3 RcsActuator::averageTorque(const JetCommand& command) const {
  Vec3 torque_B = Vec3::Zero();
  for (std::size_t j = 0; j < torque_B_.size(); ++j) {
    if (command.on_ticks[j] != 0) {  // adding a zero term changes no bit: skip its cost
      torque_B += (static_cast<double>(command.on_ticks[j]) / rcs::kTicksPerPeriod) * torque_B_[j];
    }
  }
  return torque_B;
}

JetPeriod RcsActuator::account(const JetCommand& command) {
  JetPeriod period;
  std::uint16_t firing_at_end = 0;
  std::uint32_t on_ticks_sum = 0;
  for (std::size_t j = 0; j < torque_B_.size(); ++j) {
    const std::uint16_t ticks = command.on_ticks[j];
    if (ticks == 0) {
      continue;
    }
    period.on_mask |= bit(j);
    period.starts += (firing_at_end_ & bit(j)) == 0 ? 1 : 0;
    firing_at_end |= ticks == rcs::kTicksPerPeriod ? bit(j) : 0;
    on_ticks_sum += ticks;
  }
  period.torque_avg_B = averageTorque(command);
  period.propellant_kg = on_ticks_sum * rcs::kTick_s * rcs::kMassFlow_kg_s;
  firing_at_end_ = firing_at_end;
  return period;
}

void RcsActuator::fire(const JetCommand& command, RigidBodyPlant& body) const {
  // Each piece ends where the next jet goes off, so there are at most kJets + 1 pieces and
  // `from` grows strictly on each one.
  std::uint16_t from = 0;
  for (int piece = 0; piece <= rcs::kJets && from < rcs::kTicksPerPeriod; ++piece) {
    std::uint16_t to = rcs::kTicksPerPeriod;
    const Vec3 torque_B = pieceTorque(command, from, to);
    advancePiece(body, torque_B, static_cast<std::uint16_t>(to - from));
    from = to;
  }
}

ForcedJets forcedAt(const JetFailures& failures, double t_s) {
  const auto active = [t_s](const std::optional<JetFailure>& f) {
    return f.has_value() && t_s >= f->from_s - kFailureTimeTolerance_s;
  };
  ForcedJets forced;
  forced.off = active(failures.off) ? bit(static_cast<std::size_t>(failures.off->jet)) : 0;
  forced.on = active(failures.on) ? bit(static_cast<std::size_t>(failures.on->jet)) : 0;
  return forced;
}

JetCommand firedOf(const JetCommand& command, const ForcedJets& forced) {
  JetCommand fired = command;
  for (std::size_t j = 0; j < fired.on_ticks.size(); ++j) {
    fired.on_ticks[j] = (forced.on & bit(j)) != 0    ? rcs::kTicksPerPeriod
                        : (forced.off & bit(j)) != 0 ? 0
                                                     : fired.on_ticks[j];
  }
  return fired;
}

Vec3 RcsActuator::appliedTorque(const JetCommand& command, const ForcedJets& forced) const {
  return firstBadJet(command) != kNoBadJet ? Vec3::Zero() : averageTorque(firedOf(command, forced));
}

JetPeriod RcsActuator::apply(const JetCommand& command, RigidBodyPlant& body,
                             const ForcedJets& forced) {
  const int bad_jet = firstBadJet(command);
  if (bad_jet != kNoBadJet) {
    // A partial firing would not be the couples the DAP meant: fire nothing, let time run.
    advancePiece(body, Vec3::Zero(), rcs::kTicksPerPeriod);
    firing_at_end_ = 0;
    JetPeriod refused;
    refused.bad_jet = bad_jet;
    return refused;
  }
  const JetCommand fired = firedOf(command, forced);
  JetPeriod period = account(fired);
  fire(fired, body);
  return period;
}

}  // namespace acs::sim
