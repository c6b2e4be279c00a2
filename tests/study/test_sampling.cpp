// The sweep's sampler: the generator's published stream and its skip, each sample's draws at
// its own place in the stream, uniformity on SO(3) (Kolmogorov-Smirnov against the Haar
// distribution of rotation angles), normals, and the grid's angles and pitches.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <vector>

#include "acs/sim/sampling.hpp"
#include "acs/so3.hpp"

// CppUTest last: its operator-new macro breaks Eigen and the standard headers.
// clang-format off
#include <CppUTest/TestHarness.h>
// clang-format on

using namespace acs;
using acs::sim::SplitMix64;

namespace {

constexpr std::size_t kDraws = 100000;
// KS critical value at a 0.1 % significance level: 1.95 / sqrt(n).
const double kKsTolerance = 1.95 / std::sqrt(static_cast<double>(kDraws));

// Largest distance between the empirical CDF of `values` and `cdf`.
double ksDistance(std::vector<double> values, const std::function<double(double)>& cdf) {
  std::sort(values.begin(), values.end());
  const double n = static_cast<double>(values.size());
  double d = 0.0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double f = cdf(values[i]);
    d = std::max({d, static_cast<double>(i + 1) / n - f, f - static_cast<double>(i) / n});
  }
  return d;
}

}  // namespace

TEST_GROUP(Sampling){};

TEST(Sampling, GeneratorGivesThePublishedSplitMix64Stream) {
  // Reference outputs of Vigna's splitmix64.c for seed 1234567.
  SplitMix64 rng(1234567);
  const std::uint64_t expected[] = {6457827717110365317ULL, 3203168211198807973ULL,
                                    9817491932198370423ULL, 4593380528125082431ULL,
                                    16408922859458223821ULL};
  for (std::uint64_t e : expected) {
    CHECK(rng.next() == e);
  }
  // The uniform is the top 53 bits times 2⁻⁵³, exactly.
  SplitMix64 again(1234567);
  DOUBLES_EQUAL(std::ldexp(static_cast<double>(expected[0] >> 11), -53), again.uniform(), 0.0);
}

TEST(Sampling, UniformIsInTheHalfOpenUnitInterval) {
  SplitMix64 rng(3);
  double sum = 0.0;
  for (std::size_t i = 0; i < kDraws; ++i) {
    const double u = rng.uniform();
    CHECK(u >= 0.0 && u < 1.0);
    sum += u;
  }
  DOUBLES_EQUAL(0.5, sum / kDraws, 0.005);
}

TEST(Sampling, RotationAnglesFollowTheHaarDistribution) {
  // Haar measure on SO(3): the rotation angle θ has CDF (θ − sin θ)/π.
  SplitMix64 rng(1);
  std::vector<double> angles;
  for (std::size_t i = 0; i < kDraws; ++i) {
    const Quat q = sim::uniformRotation(rng);
    DOUBLES_EQUAL(1.0, q.norm(), 1e-15);
    CHECK(q.w() >= 0.0);
    angles.push_back(angleBetween(q, Quat::Identity()));
  }
  const double d = ksDistance(angles, [](double t) { return (t - std::sin(t)) / kPi; });
  CHECK_TEXT(d < kKsTolerance, "rotation angles are not Haar-distributed");
}

TEST(Sampling, TargetPitchSineIsUniform) {
  // The body x axis of a uniform rotation is uniform on the sphere, so sin(pitch) is uniform.
  SplitMix64 rng(2);
  std::vector<double> sines;
  for (std::size_t i = 0; i < kDraws; ++i) {
    sines.push_back(std::sin(toEuler321(sim::uniformRotation(rng)).pitch));
  }
  CHECK(ksDistance(sines, [](double s) { return 0.5 * (s + 1.0); }) < kKsTolerance);
}

TEST(Sampling, DirectionsAreUnitAndUniform) {
  SplitMix64 rng(4);
  std::vector<double> heights;
  Vec3 mean = Vec3::Zero();
  for (std::size_t i = 0; i < kDraws; ++i) {
    const Vec3 v = sim::uniformDirection(rng);
    DOUBLES_EQUAL(1.0, v.norm(), 1e-15);
    heights.push_back(v.x());  // any fixed axis: its component is uniform on [−1, 1]
    mean += v / kDraws;
  }
  CHECK(ksDistance(heights, [](double s) { return 0.5 * (s + 1.0); }) < kKsTolerance);
  CHECK(mean.norm() < 0.01);
}

TEST(Sampling, SkipLandsWhereDrawingWould) {
  SplitMix64 drawn(77);
  for (int i = 0; i < 1000; ++i) {
    drawn.next();
  }
  SplitMix64 skipped(77);
  skipped.skip(1000);
  CHECK(drawn.next() == skipped.next());
}

TEST(Sampling, RandomTargetIsWhereOneStreamInIndexOrderPutsIt) {
  // One stream drawn sample after sample, target (3 uniforms) then rate direction (2): what a
  // sweep drew before samples could be addressed alone, and what keeps its sweep.csv.
  SplitMix64 stream(9);
  for (std::uint64_t i = 0; i < 500; ++i) {
    const Quat q = sim::uniformRotation(stream);
    const Vec3 v = sim::uniformDirection(stream);
    const sim::TargetDraw d = sim::randomTarget(9, i);
    CHECK(d.q_ND.coeffs() == q.coeffs());
    CHECK(d.rate_direction_B == v);
  }
  CHECK(sim::randomTarget(10, 0).q_ND.coeffs() != sim::randomTarget(9, 0).q_ND.coeffs());
}

TEST(Sampling, NormalsHaveTheStandardDistribution) {
  SplitMix64 rng(5);
  std::vector<double> z(kDraws);
  for (std::size_t i = 0; i < kDraws; i += 2) {
    sim::normalPair(rng, z[i], z[i + 1]);
  }
  const auto phi = [](double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); };
  CHECK(ksDistance(z, phi) < kKsTolerance);
  // The pair's second member is independent of the first: their correlation is within 4
  // standard errors (1/sqrt(n/2)) of zero.
  double product = 0.0;
  for (std::size_t i = 0; i < kDraws; i += 2) {
    product += z[i] * z[i + 1];
  }
  CHECK(std::fabs(product / (kDraws / 2)) < 4.0 / std::sqrt(kDraws / 2.0));
}

TEST(Sampling, GridCountIsTheNumberOfGridPoints) {
  for (int n : {1, 3, 18, 900}) {
    std::uint64_t count = 0;
    for (int i = 1; i <= 2 * n; ++i) {
      count += static_cast<std::uint64_t>(std::min(i, n) + 1);
    }
    CHECK(sim::gridCount(n) == count);
  }
}

TEST(Sampling, GridHasTheStatedAnglesPitchesAndRates) {
  const int n = 18;  // 5°
  LONGS_EQUAL(189 + 18 * 19, sim::gridCount(n));
  // The rate directions are draws 2i and 2i + 1 of the seed's stream.
  SplitMix64 stream(1);
  std::uint64_t k = 0;
  for (int i = 1; i <= 2 * n; ++i) {
    for (int j = 0; j <= std::min(i, n); ++j) {
      const sim::TargetDraw d = sim::gridTarget(n, 1, k++);
      DOUBLES_EQUAL(i * 5.0, angleBetween(d.q_ND, Quat::Identity()) * kDegPerRad, 1e-9);
      DOUBLES_EQUAL(j * 5.0, toEuler321(d.q_ND).pitch * kDegPerRad, 1e-6);  // asin near 90°
      CHECK(d.rate_direction_B == sim::uniformDirection(stream));
    }
  }
}
