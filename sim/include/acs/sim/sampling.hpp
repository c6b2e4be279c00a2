// Random draws for a sweep over SO(3), each addressable by sample index (sim/README.md,
// "Random streams"): a portable counter-based generator, the distributions a sweep draws from,
// and the targets (uniform on SO(3), or a grid of rotation angle × pitch) with their rate
// directions.
#pragma once

#include <cstdint>

#include "acs/eigen.hpp"

namespace acs::sim {

//! SplitMix64's output function (Steele, Lea and Flood 2014): a bijection of 64-bit words that
//! mixes every input bit into every output bit; also how per-sample streams are keyed.
std::uint64_t mix64(std::uint64_t x);

//! SplitMix64: draw n (from 0) is mix64(seed + (n + 1)·γ), γ = 0x9E3779B97F4A7C15. Defined by
//! 64-bit integer arithmetic alone, so a seed gives the same stream with every compiler and
//! standard library (which <random>'s distributions do not promise), and counter-based, so
//! skipping to any draw costs one multiplication.
class SplitMix64 {
 public:
  static constexpr std::uint64_t kGamma = 0x9E3779B97F4A7C15ULL;

  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}

  std::uint64_t next();

  //! Uniform in [0, 1): the top 53 bits times 2⁻⁵³, exactly representable.
  double uniform();

  //! Moves past n draws at once (the state after n draws is seed + n·γ, mod 2⁶⁴).
  void skip(std::uint64_t n) { state_ += n * kGamma; }

 private:
  std::uint64_t state_;
};

//! A rotation uniform on SO(3) (Shoemake 1992) from three uniforms, sign chosen with w >= 0.
Quat uniformRotation(SplitMix64& rng);

//! A unit vector uniform on the sphere, from two uniforms.
Vec3 uniformDirection(SplitMix64& rng);

//! Two independent standard normals from two uniforms (Box–Muller).
void normalPair(SplitMix64& rng, double& z1, double& z2);

//! The attitude at geodesic angle `angle` from the identity whose 3-2-1 pitch is `pitch`,
//! for 0 <= pitch <= angle <= π and pitch <= π/2: roll = −yaw = γ, the one-parameter family
//! that stays distinct at gimbal lock (there only roll − yaw matters).
Quat targetWithAngleAndPitch(double angle_rad, double pitch_rad);

//! A sample's target and the unit direction of its initial rate.
struct TargetDraw {
  Quat q_ND = Quat::Identity();
  Vec3 rate_direction_B = Vec3::UnitX();
};

//! Random sample `index` (from 0): draws 5·index … 5·index + 4 of SplitMix64(seed), the
//! target (three) then the rate direction (two), as one stream drawn in index order gives.
TargetDraw randomTarget(std::uint64_t seed, std::uint64_t index);

//! How many grid samples `divisions_per_90deg` = n gives: Δ = 90°/n, rotation angles i·Δ
//! (i = 1 … 2n) by pitches j·Δ (j = 0 … min(i, n)), angle-major.
std::uint64_t gridCount(int divisions_per_90deg);

//! Grid sample `index` (from 0, below gridCount): its target, and the rate direction from
//! draws 2·index and 2·index + 1 of SplitMix64(seed).
TargetDraw gridTarget(int divisions_per_90deg, std::uint64_t seed, std::uint64_t index);

}  // namespace acs::sim
