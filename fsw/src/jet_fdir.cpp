#include "acs/jet_fdir.hpp"

#include <cmath>

namespace acs {

namespace {
constexpr double kTicksPerPeriod = rcs::kTicksPerPeriod;
using L = JetFdirLimits;
//! A set's index (its first jet, 0 … 15) as a subscript.
std::size_t at(std::int8_t set) { return static_cast<std::uint8_t>(set); }
}  // namespace

void JetFdir::configure(const JetTorques& torque_B, const Mat3& J_m, const ObserverGains& gains,
                        double period_s) {
  period_s_ = period_s;
  gains_ = gains;
  J_m_ = J_m;
  torque_B_ = torque_B;
  for (std::size_t j = 0; j < torque_B.size(); ++j) {
    const double size = torque_B[j].norm();
    direction_B_[j] = size > 0.0 ? Vec3(torque_B[j] / size) : Vec3::Zero();
  }
  // Each jet joins the set of the first earlier jet it cannot be told apart from.
  for (std::size_t j = 0; j < torque_B.size(); ++j) {
    set_[j] = static_cast<std::int8_t>(j);
    opposite_[j] = -1;
    for (std::size_t i = 0; i < j; ++i) {
      const double c = direction_B_[i].dot(direction_B_[j]);
      if (set_[j] == static_cast<std::int8_t>(j) && c >= L::kSameDirectionCos) {
        set_[j] = set_[i];
      }
    }
  }
  for (std::size_t j = 0; j < torque_B.size(); ++j) {
    for (std::size_t i = 0; i < torque_B.size() && opposite_[j] < 0; ++i) {
      if (direction_B_[i].dot(direction_B_[j]) <= -L::kSameDirectionCos) {
        opposite_[j] = set_[i];
      }
    }
  }
  reset();
}

void JetFdir::reset() {
  isolation_ = JetIsolation{};
  trim_B_ = Vec3::Zero();
  restart();
}

void JetFdir::restart() {
  failed_off_.fill(Shadow{});
  residual_B_ = Vec3::Zero();
  armed_periods_ = 0;
  streak_ = 0;
  streak_set_ = -1;
}

JetMask JetFdir::sameDirection(int jet) const {
  JetMask mask = 0;
  for (std::size_t j = 0; j < set_.size(); ++j) {
    if (set_[j] == set_[static_cast<std::size_t>(jet)]) {
      mask = static_cast<JetMask>(mask | (1U << j));
    }
  }
  return mask;
}

JetImpulse JetFdir::stuckImpulse() const {
  JetImpulse e;
  if (isolated()) {
    e.impulse_B = period_s_ * stuckTorque_B();
    e.moment_B = 0.5 * period_s_ * period_s_ * stuckTorque_B();
  }
  return e;
}

// The same prediction the observer makes, per unit of a jet's acceleration: an unexplained
// fraction f of a period adds ½h²f to the angle error and hf to the rate error.
void JetFdir::propagate(const OnTicks& fired) {
  std::array<double, rcs::kJets> fraction{};
  for (std::size_t j = 0; j < fired.size(); ++j) {
    const std::size_t s = at(set_[j]);
    fraction[s] = std::fmax(fraction[s], fired[j] / kTicksPerPeriod);
  }
  for (std::size_t s = 0; s < failed_off_.size(); ++s) {
    advance(failed_off_[s], fraction[s]);
  }
}

void JetFdir::advance(Shadow& s, double fraction) const {
  const double h = period_s_;
  s.angle += h * s.rate + 0.5 * h * h * fraction;
  s.rate += h * fraction;
}

std::int32_t JetFdir::match(double& fraction) const {
  std::int32_t best = -1;
  fraction = 0.0;
  const double size = residual_B_.norm();
  for (std::size_t j = 0; j < set_.size(); ++j) {
    const double along = residual_B_.dot(direction_B_[j]);
    const double of_jet = along / torque_B_[j].norm();
    if (set_[j] == static_cast<std::int8_t>(j) && along >= L::kMatchCos * size &&
        of_jet > fraction) {
      best = static_cast<std::int32_t>(j);
      fraction = of_jet;
    }
  }
  return best;
}

bool JetFdir::correct(const Vec3& innovation, const Vec3& omega_BN_B, std::uint64_t step) {
  const double h = period_s_;
  const double to_residual = gains_.rate / (h * h);
  residual_B_ = to_residual * (J_m_ * innovation);
  for (Shadow& s : failed_off_) {
    s.innovation = s.angle;
    s.angle *= 1.0 - gains_.attitude;
    s.rate -= gains_.rate / h * s.innovation;
  }
  if (isolated() && armed_periods_ < L::kArmPeriods) {
    ++armed_periods_;  // the observer's error at isolation dies out first
    return false;
  }
  if (isolated()) {
    // What is left unexplained is the real jet's difference from the design table.
    const Vec3 trim = trim_B_ + L::kTrimGain * residual_B_;
    const double limit = L::kTrimLimit * isolation_.torque_B.norm();
    trim_B_ = trim.norm() <= limit ? trim : Vec3(trim * (limit / trim.norm()));
    return false;
  }
  if (armed_periods_ < L::kArmPeriods) {
    armed_periods_ += armed_periods_ < L::kArmPeriods ? 1U : 0U;
    return false;
  }
  double fraction = 0.0;
  const std::int32_t set = match(fraction);
  const std::int8_t opposite =
      set >= 0 ? opposite_[static_cast<std::size_t>(set)] : std::int8_t{-1};
  const double failed_off =
      opposite >= 0 ? to_residual * failed_off_[at(opposite)].innovation : 0.0;
  const bool counts = set >= 0 && fraction >= L::kDetectFraction &&
                      fraction - failed_off >= L::kFailedOffMargin &&
                      omega_BN_B.norm() <= L::kMaxRate_rad_s;
  streak_ = counts ? (set == streak_set_ ? streak_ + 1 : 1U) : 0U;
  streak_set_ = counts ? set : -1;
  if (streak_ < L::kPersistPeriods) {
    return false;
  }
  const JetMask members = sameDirection(set);
  Vec3 sum = Vec3::Zero();
  std::uint8_t count = 0;
  double best = -1.0;
  for (std::size_t j = 0; j < torque_B_.size(); ++j) {
    if (((members >> j) & 1U) != 0U) {
      sum += torque_B_[j];
      ++count;
      const double along = residual_B_.dot(torque_B_[j]);
      if (along > best) {
        best = along;
        isolation_.jet = static_cast<std::int32_t>(j);
      }
    }
  }
  isolation_.disabled = members;
  isolation_.candidates = count;
  isolation_.torque_B = sum / count;
  isolation_.residual_Nm = residual_B_.norm();
  isolation_.step = step;
  armed_periods_ = 0;
  return true;
}

}  // namespace acs
