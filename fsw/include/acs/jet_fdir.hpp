// Failed-on jet detection, isolation and recovery (fsw/README.md, "Failed-on jets"): the rate
// observer's innovation read as an unexplained torque, matched against the jets' torque
// directions of the design table, and the jet (or the set it cannot be told apart from)
// taken out of the selection, its torque from then on known to the law and the observer.
#pragma once

#include <array>
#include <cstdint>

#include "acs/eigen.hpp"
#include "acs/jet_selection.hpp"
#include "acs/rate_observer.hpp"
#include "acs/rcs.hpp"
#include "acs/units.hpp"

namespace acs {

//! The detector's constants (fsw/README.md, "Failed-on jets", says why each).
struct JetFdirLimits {
  //! A residual counts from this fraction of its jet's torque along that jet's direction.
  static constexpr double kDetectFraction = 0.4;
  //! ... when its direction is within acos(0.9) = 25.8° of that jet's.
  static constexpr double kMatchCos = 0.9;
  //! ... and it exceeds by this fraction what the opposite jets' commanded firings would
  //! leave unexplained were one of them failed off.
  static constexpr double kFailedOffMargin = 0.3;
  //! Consecutive periods it must hold for, on the same jet set.
  static constexpr std::uint32_t kPersistPeriods = 5;
  //! Corrected periods after the observer starts before the detector listens: its start-up
  //! transient (ω̂ = 0 against an unknown rate) decays by e^{-ζω_n t} = e^{-4} in 5 s.
  static constexpr std::uint32_t kArmPeriods = 50;
  //! [rad/s] The detector listens only below this estimated rate (5 °/s): the design
  //! inertia's dropped products (3179 kg·m²) alone leave ~3179 |ω|² N·m unexplained, 24 N·m
  //! there but the detection threshold at 19 °/s, the rates of the Euler law's tumbles.
  static constexpr double kMaxRate_rad_s = 5.0 * kRadPerDeg;
  //! Jets whose torque directions are closer than acos(0.97) = 14° cannot be told apart.
  static constexpr double kSameDirectionCos = 0.97;
  //! From kArmPeriods after isolation (the observer's error at isolation dies out first), the
  //! part of each sample's residual added to the stuck torque (a 5 s time constant, slower
  //! than the observer's 1.2 s response): the real jet's torque, not the design table's, is
  //! then countered.
  static constexpr double kTrimGain = 0.02;
  //! ... within this fraction of the jet's design torque.
  static constexpr double kTrimLimit = 0.25;
  //! [s] The detection bound: from the failure (or the end of arming) to isolation.
  static constexpr double kBound_s = 3.0;
};

//! What the detector decided: the jet set taken out and the torque it keeps giving.
struct JetIsolation {
  std::int32_t jet = -1;         //!< the jet whose torque matched best (rcs::jetIndex); -1 for none
  JetMask disabled = 0;          //!< the jets the selection no longer fires (the jet's whole set)
  std::uint8_t candidates = 0;   //!< jets in that set: more than 1, they cannot be told apart
  Vec3 torque_B = Vec3::Zero();  //!< [N·m] one stuck jet's design torque (the set's mean)
  double residual_Nm = 0.0;      //!< [N·m] |residual| at isolation
  std::uint64_t step = 0;        //!< the sample's step it isolated at
};

class JetFdir {
 public:
  //! The design table's torques, the observer's design inertia, gains and period.
  void configure(const JetTorques& torque_B, const Mat3& J_m, const ObserverGains& gains,
                 double period_s);
  //! A new run: arming again, nothing isolated.
  void reset();
  //! The observer restarted (no estimate): arming again, an isolation kept.
  void restart();
  //! One period the observer propagated over, with the on-times that fired in it.
  void propagate(const OnTicks& fired);
  //! The observer's innovation of a corrected sample and its rate estimate after it; true on
  //! the period it isolates.
  bool correct(const Vec3& innovation, const Vec3& omega_BN_B, std::uint64_t step);
  //! A sample not corrected (rejected): persistence starts again.
  void interrupt() { streak_ = 0; }

  bool isolated() const { return isolation_.jet >= 0; }
  const JetIsolation& isolation() const { return isolation_; }
  //! [N·m] The last residual: J_m β δ / h², the unexplained torque the innovation implies.
  const Vec3& residual_B() const { return residual_B_; }
  //! [N·m] The isolated jet's torque as countered: the design torque and the trim the residual
  //! has added since (zero before isolation).
  Vec3 stuckTorque_B() const { return isolation_.torque_B + trim_B_; }
  //! One whole period of stuckTorque_B().
  JetImpulse stuckImpulse() const;

  //! Jet j's set of jets with its torque direction (bit per jet), from the table configured.
  JetMask sameDirection(int jet) const;

 private:
  //! The observer's per-axis error driven by an unexplained acceleration of one unit a
  //! period's fraction: what its innovation would read (fsw/README.md, "Failed-on jets").
  struct Shadow {
    double angle = 0.0;
    double rate = 0.0;
    double innovation = 0.0;
  };
  void advance(Shadow& s, double fraction) const;
  //! The set (first jet, -1 for none) whose direction the residual matches, and how much of a
  //! jet's torque it amounts to.
  std::int32_t match(double& fraction) const;

  double period_s_ = rcs::kPeriod_s;
  ObserverGains gains_{0.0, 0.0};
  Mat3 J_m_ = Mat3::Identity();
  JetTorques torque_B_{};
  std::array<Vec3, rcs::kJets> direction_B_{};      //!< unit torque direction of each jet
  std::array<std::int8_t, rcs::kJets> set_{};       //!< first jet of each jet's set
  std::array<std::int8_t, rcs::kJets> opposite_{};  //!< first jet of the opposite set; -1
  std::array<Shadow, rcs::kJets> failed_off_{};     //!< per set (at its first jet): its firings
  Vec3 residual_B_ = Vec3::Zero();
  Vec3 trim_B_ = Vec3::Zero();  //!< [N·m] the stuck torque less the design's
  std::uint32_t armed_periods_ = 0;
  std::uint32_t streak_ = 0;
  std::int32_t streak_set_ = -1;
  JetIsolation isolation_{};
};

}  // namespace acs
