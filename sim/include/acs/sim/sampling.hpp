// Targets for a sweep over SO(3): uniform random rotations from a portable generator, or a
// deterministic grid of rotation angle × pitch; each with an optional initial body rate.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "acs/eigen.hpp"

namespace acs::sim {

//! SplitMix64 (Steele, Lea and Flood 2014). Defined entirely by 64-bit integer arithmetic, so a
//! seed gives the same stream with every compiler and standard library, which <random>'s
//! distributions do not promise.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}

  std::uint64_t next();

  //! Uniform in [0, 1): the top 53 bits times 2⁻⁵³, exactly representable.
  double uniform();

 private:
  std::uint64_t state_;
};

//! A rotation uniform on SO(3) (Shoemake 1992) from three uniforms, sign chosen with w >= 0.
Quat uniformRotation(SplitMix64& rng);

//! A unit vector uniform on the sphere, from two uniforms.
Vec3 uniformDirection(SplitMix64& rng);

//! The attitude at geodesic angle `angle` from the identity whose 3-2-1 pitch is `pitch`,
//! for 0 <= pitch <= angle <= π and pitch <= π/2: roll = −yaw = γ, the one-parameter family
//! that stays distinct at gimbal lock (there only roll − yaw matters).
Quat targetWithAngleAndPitch(double angle_rad, double pitch_rad);

struct SweepSample {
  Quat q_target = Quat::Identity();
  Vec3 omega_0_B = Vec3::Zero();  //!< [rad/s] initial rate of the plant
};

//! `count` uniform targets; each sample draws its target, then its rate direction, from one
//! stream, so the targets are the same whatever the rate and a shorter sweep is a prefix.
std::vector<SweepSample> randomSamples(std::size_t count, std::uint64_t seed, double rate_rad_s);

//! Rotation angles i·Δ (i = 1 … 2n) by pitches j·Δ (j = 0 … n, only pitch <= angle), with
//! Δ = 90°/n, angle-major; the rate directions are drawn from `seed`.
std::vector<SweepSample> gridSamples(int divisions_per_90deg, std::uint64_t seed,
                                     double rate_rad_s);

}  // namespace acs::sim
