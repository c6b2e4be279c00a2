#include "acs/jet_selection.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace acs {

namespace {
// A couple's net force and the mismatch of its two signs, relative to one jet: the nominal
// table cancels to rounding (1e-16); a table off by more is not a set of couples.
constexpr double kCancelTolerance = 1e-9;
// |det C| / (|c_0| |c_1| |c_2|): 1 for orthogonal couple axes, 0 when they span no basis.
constexpr double kMinBasisVolume = 0.5;
constexpr double kTicksPerPeriod = rcs::kTicksPerPeriod;
constexpr double kMinOnTicks = rcs::kMinOnTicks;

Vec3 coupleTorque(const JetTorques& t, const Couple& c) {
  return t[static_cast<std::size_t>(c.jet_a)] + t[static_cast<std::size_t>(c.jet_b)];
}

bool balanced(const rcs::JetTable& jets, const JetTorques& t, const AxisCouples& axis) {
  const auto force = [&](const Couple& c) -> Vec3 {
    return jets[static_cast<std::size_t>(c.jet_a)].force_B() +
           jets[static_cast<std::size_t>(c.jet_b)].force_B();
  };
  const double torque = coupleTorque(t, axis.plus).norm();
  return force(axis.plus).norm() <= kCancelTolerance * rcs::kThrust_N &&
         force(axis.minus).norm() <= kCancelTolerance * rcs::kThrust_N &&
         (coupleTorque(t, axis.plus) + coupleTorque(t, axis.minus)).norm() <=
             kCancelTolerance * torque;
}
}  // namespace

std::array<AxisCouples, kControlAxes> controlCouples(RollQuads roll) {
  return {roll == RollQuads::AC ? couples::kAcRoll : couples::kBdRoll, couples::kAcAxial,
          couples::kBdAxial};
}

JetTorques jetTorques(const rcs::JetTable& jets) {
  JetTorques t{};
  for (std::size_t j = 0; j < t.size(); ++j) {
    t[j] = jets[j].torque_B();
  }
  return t;
}

Mat3 coupleTorques(const JetTorques& torque_B, RollQuads roll) {
  const std::array<AxisCouples, kControlAxes> axes = controlCouples(roll);
  Mat3 C;
  for (int k = 0; k < kControlAxes; ++k) {
    C.col(k) = coupleTorque(torque_B, axes[static_cast<std::size_t>(k)].plus);
  }
  return C;
}

Vec3 pureAxisAuthority(const Mat3& C) {
  const Mat3 per_couple = C.inverse();
  Vec3 authority;
  for (int i = 0; i < 3; ++i) {
    authority[i] = 1.0 / per_couple.col(i).cwiseAbs().maxCoeff();
  }
  return authority;
}

JetImpulse jetImpulse(const OnTicks& on_ticks, const JetTorques& torque_B) {
  JetImpulse e;
  for (std::size_t j = 0; j < on_ticks.size(); ++j) {
    if (on_ticks[j] == 0) {
      continue;  // a jet off adds ±0 to sums that start at +0: skipping it changes no bit
    }
    const double tau = on_ticks[j] * rcs::kTick_s;
    e.impulse_B += tau * torque_B[j];
    e.moment_B += tau * (rcs::kPeriod_s - 0.5 * tau) * torque_B[j];
  }
  return e;
}

bool validJetSelectionConfig(const JetSelectionConfig& c) {
  const bool roll = c.roll_quads == RollQuads::AC || c.roll_quads == RollQuads::BD;
  return roll && std::isfinite(c.deadband_Nm) && c.deadband_Nm >= 0.0;
}

JetSelectionStatus JetSelector::configure(const JetSelectionConfig& config,
                                          const rcs::JetTable& jets) {
  if (!validJetSelectionConfig(config)) {
    return JetSelectionStatus::InvalidConfig;
  }
  const JetTorques per_jet = jetTorques(jets);
  const std::array<AxisCouples, kControlAxes> axes = controlCouples(config.roll_quads);
  const Mat3 C = coupleTorques(per_jet, config.roll_quads);
  const double volume = C.col(0).norm() * C.col(1).norm() * C.col(2).norm();
  bool valid = volume > 0.0 && std::fabs(C.determinant()) >= kMinBasisVolume * volume;
  for (const AxisCouples& axis : axes) {
    valid = valid && balanced(jets, per_jet, axis);
  }
  if (!valid) {
    return JetSelectionStatus::InvalidTable;
  }
  config_ = config;
  torque_B_ = per_jet;
  couples_ = axes;
  couple_torques_ = C;
  per_couple_ = C.inverse();
  axis_torque_ = C.colwise().norm().transpose();
  authority_B_ = pureAxisAuthority(C);
  configured_ = true;
  reset();
  return JetSelectionStatus::Ok;
}

void JetSelector::reset() {
  remainder_ = Vec3::Zero();
  last_ticks_ = OnTicks{};
}

JetSelectionStatus JetSelector::select(const Vec3& demand_B, JetSelection& out) {
  out = JetSelection{};
  if (!configured_) {
    return JetSelectionStatus::NotConfigured;
  }
  if (!demand_B.allFinite()) {
    reset();
    return JetSelectionStatus::InvalidDemand;
  }
  // Fraction of a period each plus couple must fire (negative: the minus couple).
  const Vec3 duty = per_couple_ * demand_B;
  for (int k = 0; k < kControlAxes; ++k) {
    const bool inside_deadband = std::fabs(duty[k]) * axis_torque_[k] < config_.deadband_Nm;
    const double demand_ticks = inside_deadband ? 0.0 : duty[k] * kTicksPerPeriod;
    if (inside_deadband) {
      remainder_[k] = 0.0;
    }
    fire(k, modulate(k, demand_ticks), out.on_ticks);
  }
  finish(out);
  return JetSelectionStatus::Ok;
}

JetSelectionStatus JetSelector::fireAxes(const std::array<std::int32_t, kControlAxes>& ticks,
                                         JetSelection& out) {
  out = JetSelection{};
  if (!configured_) {
    return JetSelectionStatus::NotConfigured;
  }
  remainder_ = Vec3::Zero();
  for (int k = 0; k < kControlAxes; ++k) {
    const std::int32_t whole = rcs::kTicksPerPeriod;  // a longer ask fires the whole period
    fire(k, std::clamp(ticks[static_cast<std::size_t>(k)], -whole, whole), out.on_ticks);
  }
  finish(out);
  return JetSelectionStatus::Ok;
}

void JetSelector::finish(JetSelection& out) {
  for (std::size_t j = 0; j < out.on_ticks.size(); ++j) {
    const bool on = out.on_ticks[j] > 0;
    out.jets_on = static_cast<std::uint16_t>(out.jets_on + (on ? 1 : 0));
    // A jet on to the end of the last period and on again now fires on: no start.
    const bool started = on && last_ticks_[j] < rcs::kTicksPerPeriod;
    out.jet_starts = static_cast<std::uint16_t>(out.jet_starts + (started ? 1 : 0));
  }
  last_ticks_ = out.on_ticks;
  out.effect = jetImpulse(out.on_ticks, torque_B_);
  out.torque_B = out.effect.impulse_B / rcs::kPeriod_s;
}

// A couple with a disabled jet: roll takes the other roll pair's couple of the same sign when
// both its jets are enabled; otherwise the couple's enabled jet fires alone for twice the
// ticks (at most a period), half the torque for as long as the same impulse about the axis
// needs, with the single jet's cross-axis torque and net force left to the law. With both
// jets disabled the axis does not fire that way.
void JetSelector::fire(int k, std::int32_t ticks, OnTicks& on_ticks) const {
  if (ticks == 0) {
    return;
  }
  const auto usable = [this](int jet) { return ((enabled_ >> jet) & 1U) != 0U; };
  const auto whole = [&](const Couple& c) { return usable(c.jet_a) && usable(c.jet_b); };
  const AxisCouples& axis = couples_[static_cast<std::size_t>(k)];
  Couple couple = ticks > 0 ? axis.plus : axis.minus;
  if (!whole(couple) && k == 0) {
    const AxisCouples other =
        config_.roll_quads == RollQuads::AC ? couples::kBdRoll : couples::kAcRoll;
    const Couple& spare = ticks > 0 ? other.plus : other.minus;
    couple = whole(spare) ? spare : couple;
  }
  const auto on = static_cast<std::uint16_t>(std::abs(ticks));
  if (whole(couple)) {
    on_ticks[static_cast<std::size_t>(couple.jet_a)] = on;
    on_ticks[static_cast<std::size_t>(couple.jet_b)] = on;
    return;
  }
  const auto alone = static_cast<std::uint16_t>(std::min<int>(2 * on, rcs::kTicksPerPeriod));
  for (const int jet : {couple.jet_a, couple.jet_b}) {
    if (usable(jet)) {
      on_ticks[static_cast<std::size_t>(jet)] = alone;
    }
  }
}

// Minimum-impulse modulation: the demand adds to the remainder; below the minimum on-time
// nothing fires and the whole accumulates; otherwise the nearest whole tick fires and the
// rounding (at most half a tick) carries on. A period that saturates drops its excess (no
// wind-up), so |remainder| < 23 ticks always.
std::int32_t JetSelector::modulate(int k, double demand_ticks) {
  const double accumulated = remainder_[k] + demand_ticks;
  const double size = std::fabs(accumulated);
  if (size < kMinOnTicks) {
    remainder_[k] = accumulated;
    return 0;
  }
  if (size >= kTicksPerPeriod) {
    remainder_[k] = 0.0;
    return accumulated > 0.0 ? rcs::kTicksPerPeriod : -rcs::kTicksPerPeriod;
  }
  const auto ticks = static_cast<std::int32_t>(std::floor(size + 0.5));  // in [23, 160]
  const std::int32_t signed_ticks = accumulated > 0.0 ? ticks : -ticks;
  remainder_[k] = accumulated - signed_ticks;
  return signed_ticks;
}

}  // namespace acs
