// Dispersions of the plant's truth for a Monte Carlo sweep (sim/README.md, "Dispersions"):
// what is scattered, by which distribution, and sample i's draw from (seed, i) alone, so any
// sample can be run by itself and any split of the indices gives the same samples.
#pragma once

#include <cstdint>

#include "acs/eigen.hpp"
#include "acs/sim/plant.hpp"
#include "acs/sim/rcs_actuator.hpp"
#include "acs/sim/sampling.hpp"

namespace acs::sim {

//! Gaussian scatter of the inertia tensor: J = R·J*·Rᵀ, where J* has each moment (diagonal
//! entry) J_ii·(1 + moment·z) and each product (off-diagonal pair) J_ij·(1 + product·z), and
//! R = Exp(axis·z⃗) misaligns the principal axes; every z is an independent standard normal.
struct InertiaScatter {
  double moment = 0.0;    //!< relative 1σ of each moment
  double product = 0.0;   //!< relative 1σ of each product of inertia
  double axis_rad = 0.0;  //!< [rad] 1σ of each component of the misalignment rotation vector

  bool any() const { return moment > 0.0 || product > 0.0 || axis_rad > 0.0; }
};

enum class AttitudeDraw {
  Fixed,    //!< every sample starts at the same attitude
  Uniform,  //!< Haar-uniform on SO(3)
};

enum class RateDraw {
  Shell,  //!< magnitude exactly the given one, direction uniform on the sphere
  Ball,   //!< uniform in the ball of the given radius: magnitude r·∛u, direction uniform
};

//! [s] The on-time of the CSM's minimum impulse, the scale of a jet's on-time error.
constexpr double kMinImpulseOnTime_s = 0.014;

//! Gaussian (uniform for the delay) scatter of the csm vehicle's centre of mass and jets, each
//! drawn per jet unless said otherwise; every z is an independent standard normal.
struct JetScatter {
  double com_offset_m = 0.0;       //!< [m] 1σ of each component of the centre of mass offset c_B
  double thrust = 0.0;             //!< relative 1σ: F_j = 444.8 N · max(0, 1 + thrust·z_j)
  double misalignment_rad = 0.0;   //!< [rad] d_j ← Exp(misalignment·z⃗_j) d_j, renormalised
  double valve_delay_max_s = 0.0;  //!< [s] δ_j uniform in [0, this]
  double min_impulse = 0.0;  //!< relative 1σ of the minimum impulse: e_j = this · 14 ms · z_j

  bool any() const {
    return com_offset_m > 0.0 || thrust > 0.0 || misalignment_rad > 0.0 ||
           valve_delay_max_s > 0.0 || min_impulse > 0.0;
  }
};

//! The plant's truth for a sweep's samples; the controller's design inertia never changes.
struct Dispersions {
  InertiaScatter inertia;
  JetScatter jets;  //!< csm only
  AttitudeDraw attitude = AttitudeDraw::Fixed;
  Quat q_NB_0 = Quat::Identity();  //!< the initial attitude when Fixed
  RateDraw rate = RateDraw::Shell;
  double rate_rad_s = 0.0;  //!< [rad/s] the shell's magnitude or the ball's radius

  //! True when a sample's plant differs from a plain target sweep's (a start at the identity,
  //! the nominal inertia, a rate of fixed magnitude); the sweep then lists the drawn values.
  bool beyondTargets() const;
};

//! One stream per dispersed quantity in each sample, so that drawing one (or redrawing it, or
//! adding a quantity) never moves another's draws. New quantities take the next numbers.
enum class DrawFamily : std::uint64_t {
  Inertia = 1,
  InitialAttitude = 2,
  RateMagnitude = 3,
  FailOff = 4,
  FailOn = 5,
  ComOffset = 6,
  JetThrust = 7,
  JetDirection = 8,
  ValveDelay = 9,
  OnTimeError = 10
};

//! Family f's stream for sample i: SplitMix64 seeded with mix64(mix64(mix64(seed) + i) + f).
SplitMix64 sampleStream(std::uint64_t seed, std::uint64_t index, DrawFamily family);

//! Symmetric, positive definite, and its principal moments λ₁ <= λ₂ <= λ₃ obey λ₁ + λ₂ >= λ₃
//! (so every triangle inequality holds): what a rigid body's inertia tensor must be.
bool physicalInertia(const Mat3& J_B);

//! Draws tried before a sample is given up as having no physical tensor: a bounded loop. At
//! the largest scatter acs-sweep allows (moments 0.3, products 1.0) a third of the draws are
//! rejected, so running out takes a chance of about 0.34¹⁰⁰⁰.
constexpr unsigned kMaxInertiaDraws = 1000;

struct InertiaDraw {
  Mat3 J_B = Mat3::Zero();  //!< [kg·m²]
  unsigned redraws = 0;     //!< unphysical draws rejected before J_B
  bool physical = false;    //!< false when kMaxInertiaDraws draws were all unphysical
};

//! The scattered tensor of InertiaScatter, drawn again while it is not physical. Each draw
//! takes five Box–Muller pairs from `rng` and uses the first nine normals: three moments, the
//! products xy, xz, yz, then the misalignment vector.
InertiaDraw drawInertia(const Mat3& J_nominal_B, const InertiaScatter& scatter, SplitMix64& rng);

//! A sample's jets as the plant flies them; the FSW keeps the nominal table.
struct JetDraw {
  Vec3 com_offset_B = Vec3::Zero();         //!< [m] c_B
  rcs::JetTable jets = rcs::nominalJets();  //!< r_j − c_B and the misaligned d_j
  JetResponses responses{};                 //!< thrust scale, valve delay, on-time error
};

//! Sample i's jets: each quantity of JetScatter from its own stream (ComOffset … OnTimeError),
//! drawn only when its scatter is not 0 (so a quantity left at 0 is the nominal's, to the bit),
//! the normals in pairs by Box–Muller and taken in jet order (A1 … D4), x, y, z within a jet.
JetDraw drawJets(const JetScatter& scatter, std::uint64_t seed, std::uint64_t index);

//! Everything sample i draws: its target and the plant's truth.
struct SampleDraw {
  Quat q_ND = Quat::Identity();
  RigidBodyState initial;
  InertiaDraw inertia;
  JetDraw jets;
};

//! The csm plant's failed jets over a sweep: the same in every sample, or drawn per sample.
struct FailureDesign {
  JetFailures fixed;             //!< in every sample (a drawn kind replaces its fixed one)
  double off_probability = 0.0;  //!< a sample has a failed-off jet with this probability
  double on_probability = 0.0;   //!< and a failed-on jet with this one, independently

  bool any() const { return fixed.any() || off_probability > 0.0 || on_probability > 0.0; }
};

//! Sample i's failed jets. A drawn kind takes three uniforms u₀, u₁, u₂ of its own stream
//! (FailOff, FailOn): it fails when u₀ < p, jet ⌊16 u₁⌋, from u₂ · slew_s [s] on.
JetFailures drawFailures(const FailureDesign& design, std::uint64_t seed, std::uint64_t index,
                         double slew_s);

//! A sweep's samples: random targets or a grid, a seed, and the dispersions.
struct SweepDesign {
  std::uint64_t seed = 1;
  int grid_divisions = 0;          //!< per 90°; 0: random targets
  std::uint64_t random_count = 0;  //!< samples when the targets are random
  Dispersions dispersions;

  std::uint64_t count() const;
  //! Sample `index` (from 0): the target and rate direction as randomTarget or gridTarget
  //! give them, the other quantities from their own sampleStream; the plant's nominal
  //! inertia is inertiaFull().
  SampleDraw draw(std::uint64_t index) const;
};

}  // namespace acs::sim
