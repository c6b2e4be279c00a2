#include "acs/sim/rcs_actuator.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <initializer_list>

namespace acs::sim {

namespace {
bool validOnTicks(std::uint16_t ticks) {
  return ticks == 0 || (ticks >= rcs::kMinOnTicks && ticks <= rcs::kTicksPerPeriod);
}

std::uint16_t bit(std::size_t jet) { return static_cast<std::uint16_t>(1U << jet); }

//! Equal RK4 sub-steps for `ticks` of constant torque: the fewest of at most 0.02 s, or for a
//! coast the fewest that each turn the body by at most kMaxCoastStepAngle_rad, if fewer.
int substepsOf(const Vec3& torque_B, const Vec3& omega_BN_B, double ticks) {
  const double pieces = ticks / kMaxSubstepTicks;
  const int whole = static_cast<int>(pieces);
  const int fine = whole < pieces ? whole + 1 : whole;  // ⌈pieces⌉ without a libm call
  if (!torque_B.isZero(0.0)) {
    return fine;
  }
  const double coarse =
      std::ceil(omega_BN_B.norm() * ticks * rcs::kTick_s / kMaxCoastStepAngle_rad);
  return coarse < fine ? std::max(1, static_cast<int>(coarse)) : fine;  // NaN: fine
}

//! RK4 over `ticks` of constant torque in substepsOf equal sub-steps.
void advancePiece(RigidBodyPlant& body, const Vec3& torque_B, double ticks) {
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

double JetSpan::onTicks() const {
  if (end <= start) {
    return carried;
  }
  return start <= carried ? std::max(carried, end) : carried + (end - start);
}

RcsActuator::RcsActuator(const rcs::JetTable& jets, const JetResponses& responses)
    : jets_(jets), responses_(responses) {
  for (std::size_t j = 0; j < jets_.size(); ++j) {
    const JetResponse& r = responses_[j];
    // The nominal scale 1 gives rcs::Jet::torque_B() to the bit.
    torque_B_[j] = jets_[j].r_B.cross((rcs::kThrust_N * r.thrust_scale) * jets_[j].d_B);
    delay_ticks_[j] = r.delay_s / rcs::kTick_s;
    on_error_ticks_[j] = r.on_error_s / rcs::kTick_s;
  }
}

std::uint16_t RcsActuator::candidates(const JetCommand& command) const {
  std::uint16_t mask = firing_at_end_ | owing_;
  for (std::size_t j = 0; j < command.on_ticks.size(); ++j) {
    mask |= command.on_ticks[j] != 0 ? bit(j) : 0;
  }
  return mask;
}

JetSpan RcsActuator::spanOf(std::size_t j, std::uint16_t ticks) const {
  constexpr double kPeriodTicks = rcs::kTicksPerPeriod;
  const double delay = delay_ticks_[j];
  const double error = on_error_ticks_[j];
  JetSpan span;
  span.jet = j;
  double carried = owed_ticks_[j];
  if ((firing_at_end_ & bit(j)) != 0 && ticks == 0) {
    carried = std::max(0.0, carried + error);  // the open pulse ended at this period's start
  }
  double pulse_end = 0.0;
  if (ticks != 0) {
    // A pulse held to the period's end has no off edge yet: its error waits for that edge.
    pulse_end =
        ticks == rcs::kTicksPerPeriod ? delay + kPeriodTicks : delay + std::max(0.0, ticks + error);
    span.start = std::min(delay, kPeriodTicks);
    span.end = std::min(pulse_end, kPeriodTicks);
  }
  span.carried = std::min(carried, kPeriodTicks);
  span.owed = std::max(0.0, std::max(carried, pulse_end) - kPeriodTicks);
  return span;
}

void RcsActuator::plan(const JetCommand& command) {
  const std::uint16_t mask = candidates(command);
  schedule_.count = 0;
  for (std::size_t j = 0; j < torque_B_.size(); ++j) {
    if ((mask & bit(j)) != 0) {
      schedule_.spans[schedule_.count++] = spanOf(j, command.on_ticks[j]);
    }
  }
}

Vec3 RcsActuator::pieceTorque(double from, double& to) const {
  Vec3 torque_B = Vec3::Zero();
  to = rcs::kTicksPerPeriod;
  for (std::size_t k = 0; k < schedule_.count; ++k) {
    const JetSpan& span = schedule_.spans[k];
    if (span.onAt(from)) {
      torque_B += torque_B_[span.jet];
    }
    for (const double edge : {span.carried, span.start, span.end}) {
      if (edge > from) {
        to = std::min(to, edge);
      }
    }
  }
  return torque_B;
}

void RcsActuator::addAverage(const JetSpan& span, Vec3& torque_B) const {
  const double ticks = span.onTicks();
  if (ticks != 0.0) {  // adding a zero term changes no bit: skip its cost
    torque_B += (ticks / rcs::kTicksPerPeriod) * torque_B_[span.jet];
  }
}

Vec3 RcsActuator::averageTorque(const JetCommand& command) const {
  const std::uint16_t mask = candidates(command);
  Vec3 torque_B = Vec3::Zero();
  for (std::size_t j = 0; j < torque_B_.size(); ++j) {
    if ((mask & bit(j)) != 0) {
      addAverage(spanOf(j, command.on_ticks[j]), torque_B);
    }
  }
  return torque_B;
}

JetPeriod RcsActuator::account(const JetCommand& command) {
  JetPeriod period;
  std::uint16_t firing_at_end = 0;
  double thrust_ticks = 0.0;  // Σ on-time × thrust scale: whole ticks, exact, when nominal
  for (std::size_t j = 0; j < torque_B_.size(); ++j) {
    const std::uint16_t ticks = command.on_ticks[j];
    if (ticks == 0) {
      continue;
    }
    period.on_mask |= bit(j);
    period.starts += (firing_at_end_ & bit(j)) == 0 ? 1 : 0;
    firing_at_end |= ticks == rcs::kTicksPerPeriod ? bit(j) : 0;
  }
  owed_ticks_ = {};
  owing_ = 0;
  for (std::size_t k = 0; k < schedule_.count; ++k) {
    const JetSpan& span = schedule_.spans[k];
    thrust_ticks += span.onTicks() * responses_[span.jet].thrust_scale;
    addAverage(span, period.torque_avg_B);
    owed_ticks_[span.jet] = span.owed;
    owing_ |= span.owed > 0.0 ? bit(span.jet) : 0;
  }
  period.propellant_kg = thrust_ticks * rcs::kTick_s * rcs::kMassFlow_kg_s;
  firing_at_end_ = firing_at_end;
  return period;
}

void RcsActuator::fire(RigidBodyPlant& body) const {
  // Each piece ends at the next edge, and each jet has three (carried end, start, end), so
  // there are at most 3 kJets + 1 pieces and `from` grows strictly on each one.
  double from = 0.0;
  for (int piece = 0; piece <= 3 * rcs::kJets && from < rcs::kTicksPerPeriod; ++piece) {
    double to = rcs::kTicksPerPeriod;
    const Vec3 torque_B = pieceTorque(from, to);
    advancePiece(body, torque_B, to - from);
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
    reset();
    JetPeriod refused;
    refused.bad_jet = bad_jet;
    return refused;
  }
  const JetCommand fired = firedOf(command, forced);
  plan(fired);
  fire(body);
  return account(fired);
}

}  // namespace acs::sim
