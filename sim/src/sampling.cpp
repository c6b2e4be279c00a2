#include "acs/sim/sampling.hpp"

#include <algorithm>
#include <cmath>

#include "acs/so3.hpp"

namespace acs::sim {

std::uint64_t SplitMix64::next() {
  std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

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

Quat targetWithAngleAndPitch(double angle_rad, double pitch_rad) {
  // With roll = γ, yaw = −γ the 3-2-1 quaternion has w = c − (c + s) sin²(γ/2), c = cos(θ/2),
  // s = sin(θ/2) for the pitch θ; setting w = cos(angle/2) gives γ in closed form.
  const double c = std::cos(0.5 * pitch_rad);
  const double s = std::sin(0.5 * pitch_rad);
  const double sin2 = std::clamp((c - std::cos(0.5 * angle_rad)) / (c + s), 0.0, 1.0);
  const double gamma = 2.0 * std::asin(std::sqrt(sin2));
  return fromEuler321(Euler321{gamma, pitch_rad, -gamma});
}

std::vector<SweepSample> randomSamples(std::size_t count, std::uint64_t seed, double rate_rad_s) {
  SplitMix64 rng(seed);
  std::vector<SweepSample> samples(count);
  for (SweepSample& s : samples) {
    s.q_target = uniformRotation(rng);
    s.omega_0_B = rate_rad_s * uniformDirection(rng);
  }
  return samples;
}

std::vector<SweepSample> gridSamples(int divisions_per_90deg, std::uint64_t seed,
                                     double rate_rad_s) {
  SplitMix64 rng(seed);
  const int n = divisions_per_90deg;
  const double step = 0.5 * kPi / n;
  std::vector<SweepSample> samples;
  for (int i = 1; i <= 2 * n; ++i) {
    for (int j = 0; j <= std::min(i, n); ++j) {
      SweepSample s;
      s.q_target = targetWithAngleAndPitch(i * step, j * step);
      s.omega_0_B = rate_rad_s * uniformDirection(rng);
      samples.push_back(s);
    }
  }
  return samples;
}

}  // namespace acs::sim
