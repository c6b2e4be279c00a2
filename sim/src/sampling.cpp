#include "acs/sim/sampling.hpp"

#include <algorithm>
#include <cmath>

#include "acs/so3.hpp"

namespace acs::sim {

std::uint64_t mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

std::uint64_t SplitMix64::next() { return mix64(state_ += kGamma); }

double SplitMix64::uniform() {
  constexpr double kTwoToMinus53 = 1.0 / 9007199254740992.0;
  return static_cast<double>(next() >> 11) * kTwoToMinus53;
}

Quat uniformRotation(SplitMix64& rng) {
  // Shoemake: (x, y) and (z, w) are two circles with radii² 1 − u₁ and u₁, which makes the
  // quaternion uniform on S³ and so the rotation Haar-uniform on SO(3).
  const double u1 = rng.uniform();
  const double angle1 = 2.0 * kPi * rng.uniform();
  const double angle2 = 2.0 * kPi * rng.uniform();
  const double r1 = std::sqrt(1.0 - u1);
  const double r2 = std::sqrt(u1);
  Quat q(r2 * std::cos(angle2), r1 * std::sin(angle1), r1 * std::cos(angle1),
         r2 * std::sin(angle2));
  if (q.w() < 0.0) {
    q.coeffs() = -q.coeffs();
  }
  return q;
}

Vec3 uniformDirection(SplitMix64& rng) {
  // Archimedes: z is uniform on [−1, 1] for a uniform point on the sphere.
  const double z = 2.0 * rng.uniform() - 1.0;
  const double azimuth = 2.0 * kPi * rng.uniform();
  const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
  return Vec3(r * std::cos(azimuth), r * std::sin(azimuth), z);
}

void normalPair(SplitMix64& rng, double& z1, double& z2) {
  // 1 − u lies in (0, 1], so the logarithm is finite.
  const double radius = std::sqrt(-2.0 * std::log(1.0 - rng.uniform()));
  const double angle = 2.0 * kPi * rng.uniform();
  z1 = radius * std::cos(angle);
  z2 = radius * std::sin(angle);
}

Quat targetWithAngleAndPitch(double angle_rad, double pitch_rad) {
  // With roll = γ, yaw = −γ the 3-2-1 quaternion has w = c − (c + s) sin²(γ/2), c = cos(θ/2),
  // s = sin(θ/2) for the pitch θ; setting w = cos(angle/2) gives γ in closed form.
  const double c = std::cos(0.5 * pitch_rad);
  const double s = std::sin(0.5 * pitch_rad);
  const double sin2 = std::clamp((c - std::cos(0.5 * angle_rad)) / (c + s), 0.0, 1.0);
  const double gamma = 2.0 * std::asin(std::sqrt(sin2));
  return fromEuler321(Euler321{gamma, pitch_rad, -gamma});
}

TargetDraw randomTarget(std::uint64_t seed, std::uint64_t index) {
  constexpr std::uint64_t kDrawsPerSample = 5;
  SplitMix64 rng(seed);
  rng.skip(kDrawsPerSample * index);
  TargetDraw d;
  d.q_ND = uniformRotation(rng);
  d.rate_direction_B = uniformDirection(rng);
  return d;
}

std::uint64_t gridCount(int divisions_per_90deg) {
  const auto n = static_cast<std::uint64_t>(divisions_per_90deg);
  // Angles i <= n have pitches 0 … i (i + 1 of them); the n beyond have n + 1 each.
  return n * (n + 3) / 2 + n * (n + 1);
}

TargetDraw gridTarget(int divisions_per_90deg, std::uint64_t seed, std::uint64_t index) {
  const int n = divisions_per_90deg;
  const double step = 0.5 * kPi / n;
  std::uint64_t j = index;
  int i = 1;
  for (; i < 2 * n; ++i) {
    const std::uint64_t pitches = static_cast<std::uint64_t>(std::min(i, n)) + 1;
    if (j < pitches) {
      break;
    }
    j -= pitches;
  }
  SplitMix64 rng(seed);
  rng.skip(2 * index);
  TargetDraw d;
  d.q_ND = targetWithAngleAndPitch(i * step, static_cast<double>(j) * step);
  d.rate_direction_B = uniformDirection(rng);
  return d;
}

}  // namespace acs::sim
