// Jet selection and modulation (fsw/README.md, "Jet selection"): a torque demand in B becomes
// on-times of jet couples for one DAP period, with a minimum-impulse remainder, a deadband
// and per-axis saturation at the couples' authority.
#pragma once

#include <array>
#include <cstdint>

#include "acs/eigen.hpp"
#include "acs/rcs.hpp"

namespace acs {

using OnTicks = std::array<std::uint16_t, rcs::kJets>;  //!< [0.625 ms] A1 … D4
using JetTorques = std::array<Vec3, rcs::kJets>;        //!< [N·m] r_j × F_j of each jet, in B
using JetMask = std::uint16_t;                          //!< bit j: jet j (rcs::jetIndex) may fire
constexpr JetMask kAllJets = 0xFFFFU;
static_assert(rcs::kJets == 16, "a JetMask holds one bit per jet");

//! Two jets of opposite quads whose forces cancel: fired together, for the same ticks.
struct Couple {
  int jet_a;  //!< rcs::jetIndex
  int jet_b;
};

//! The control axes: roll, and the axes of the A/C and B/D axial couples (the body's y and z
//! turned 7.25° about x). Each has a couple for either sign.
constexpr int kControlAxes = 3;
struct AxisCouples {
  Couple plus;
  Couple minus;
};

//! Which quads' roll jets give roll (a crew choice in Apollo; never all four pairs).
enum class RollQuads : std::uint8_t { AC, BD };

namespace couples {
constexpr int kA = 0;
constexpr int kB = 1;
constexpr int kC = 2;
constexpr int kD = 3;
// Axial jets (1: +x, 2: -x) of opposite quads: A1+C2 turns about +y (7.25° toward +z).
constexpr AxisCouples kAcAxial{{rcs::jetIndex(kA, 1), rcs::jetIndex(kC, 2)},
                               {rcs::jetIndex(kA, 2), rcs::jetIndex(kC, 1)}};
// B2+D1 turns about +z (7.25° toward -y).
constexpr AxisCouples kBdAxial{{rcs::jetIndex(kB, 2), rcs::jetIndex(kD, 1)},
                               {rcs::jetIndex(kB, 1), rcs::jetIndex(kD, 2)}};
// Roll jets (3: +e_t, 4: -e_t): the pair 3+3 turns about +x.
constexpr AxisCouples kAcRoll{{rcs::jetIndex(kA, 3), rcs::jetIndex(kC, 3)},
                              {rcs::jetIndex(kA, 4), rcs::jetIndex(kC, 4)}};
constexpr AxisCouples kBdRoll{{rcs::jetIndex(kB, 3), rcs::jetIndex(kD, 3)},
                              {rcs::jetIndex(kB, 4), rcs::jetIndex(kD, 4)}};
}  // namespace couples

//! The couples of each control axis (roll, A/C, B/D) for a roll choice.
std::array<AxisCouples, kControlAxes> controlCouples(RollQuads roll);

//! r_j × F_j of every jet of a table [N·m].
JetTorques jetTorques(const rcs::JetTable& jets);

//! Columns: the torque of each control axis' plus couple when on [N·m].
Mat3 coupleTorques(const JetTorques& torque_B, RollQuads roll);

//! Largest torque about each body axis alone that the couples can give [N·m]:
//! 1 / max_k |(C⁻¹)_ki| for the couple torques C.
Vec3 pureAxisAuthority(const Mat3& couple_torques);

//! What one period's firings give the vehicle, each jet on from the period's start.
struct JetImpulse {
  Vec3 impulse_B = Vec3::Zero();  //!< [N·m·s] H = Σ τ_j T_j: the rate change is J⁻¹ H
  //! [N·m·s²] M = Σ τ_j (h - τ_j/2) T_j: the attitude change at the period's end is J⁻¹ M
  //! (to first order, no gyroscopic term)
  Vec3 moment_B = Vec3::Zero();
};

//! H and M of the on-times for the jets' torques.
JetImpulse jetImpulse(const OnTicks& on_ticks, const JetTorques& torque_B);

struct JetSelectionConfig {
  RollQuads roll_quads = RollQuads::AC;
  //! [N·m] a control axis whose demand is smaller is left alone and its remainder dropped:
  //! what the csm gains ask for one CDU count of yaw attitude error (5.9 N·m)
  double deadband_Nm = 6.0;
};

//! True when the roll choice is known and the deadband finite and not negative.
bool validJetSelectionConfig(const JetSelectionConfig& config);

enum class JetSelectionStatus : std::uint8_t {
  Ok = 0,
  InvalidConfig = 1,  //!< configure: validJetSelectionConfig refused it
  InvalidTable = 2,   //!< configure: a couple with net force, or couples that span no basis
  NotConfigured = 3,  //!< select before a successful configure: nothing fires
  InvalidDemand = 4,  //!< select: a non-finite demand: nothing fires, remainders dropped
};

//! One period's selection.
struct JetSelection {
  OnTicks on_ticks{};            //!< [0.625 ms] each 0 or in [23, 160]
  Vec3 torque_B = Vec3::Zero();  //!< [N·m] period average Σ τ_j T_j / h
  JetImpulse effect{};           //!< for the rate observer
  std::uint16_t jets_on = 0;     //!< jets firing this period
  std::uint16_t jet_starts = 0;  //!< of those, the ones not already on at the period's start
};

class JetSelector {
 public:
  //! Takes the configuration and the jets' table; on error keeps the previous ones.
  JetSelectionStatus configure(const JetSelectionConfig& config, const rcs::JetTable& jets);

  //! The firings of one period for a torque demand in B [N·m]; carries the remainders.
  JetSelectionStatus select(const Vec3& demand_B, JetSelection& out);

  //! The firings of one period for on-times per control axis [ticks, signed: + the plus
  //! couple], each 0 or of magnitude in [23, 160] (beyond 160: 160); drops the remainders (the
  //! PD's).
  JetSelectionStatus fireAxes(const std::array<std::int32_t, kControlAxes>& ticks,
                              JetSelection& out);

  //! Drops the remainders and the memory of the last period's firings.
  void reset();

  //! The jets the selection may fire from the next select() on (fsw/README.md, "Jet
  //! selection"); kept through reset() and configure().
  void enable(JetMask enabled) { enabled_ = enabled; }
  JetMask enabled() const { return enabled_; }

  const Vec3& authority_B() const { return authority_B_; }         //!< [N·m] pureAxisAuthority
  const Mat3& coupleTorques_B() const { return couple_torques_; }  //!< [N·m] coupleTorques
  const JetTorques& jetTorques_B() const { return torque_B_; }     //!< [N·m] of the table taken

 private:
  //! On-ticks of control axis k for a demand of d ticks (signed), updating its remainder.
  std::int32_t modulate(int k, double demand_ticks);
  //! Fires control axis k's couple of the sign of `ticks` with the jets enabled.
  void fire(int k, std::int32_t ticks, OnTicks& on_ticks) const;
  //! The counts and the effect of out.on_ticks, and the memory of this period's firings.
  void finish(JetSelection& out);

  bool configured_ = false;
  JetSelectionConfig config_{};
  JetTorques torque_B_{};
  std::array<AxisCouples, kControlAxes> couples_{};
  Mat3 couple_torques_ = Mat3::Zero();  //!< C
  Mat3 per_couple_ = Mat3::Zero();      //!< C⁻¹: body torque → fraction of each plus couple
  Vec3 axis_torque_ = Vec3::Zero();     //!< [N·m] |c_k|
  Vec3 authority_B_ = Vec3::Zero();
  Vec3 remainder_ = Vec3::Zero();  //!< [ticks] per control axis, |r| < 23
  OnTicks last_ticks_{};
  JetMask enabled_ = kAllJets;
};

}  // namespace acs
