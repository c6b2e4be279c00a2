// The platform planner (fsw/README.md, "Platform planner") against the slew's path walked
// here, and against a brute-force search over platform y axes.
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "acs/platform_planner.hpp"
#include "acs/so3.hpp"
#include "acs/units.hpp"

// clang-format off
#include <CppUTest/TestHarness.h>  // last: its operator new macro breaks Eigen
// clang-format on

using namespace acs;

namespace {

constexpr int kPathSteps = 400;  // even: the ends and the midpoint, where the extremes are, on it

//! The body attitudes along the eigenaxis slew from q_0 to q_D.
std::vector<Quat> path(const Quat& q_0, const Quat& q_D) {
  const Vec3 phi = minus(q_D, q_0);
  std::vector<Quat> out;
  for (int i = 0; i <= kPathSteps; ++i) {
    out.push_back(q_0 * Exp(phi * (static_cast<double>(i) / kPathSteps)));
  }
  return out;
}

//! [rad] max |MGA| along the path with the platform at q_NP, from the gimbal angles.
double maxMga(const Quat& q_NP, const std::vector<Quat>& q_NB) {
  double worst = 0.0;
  for (const Quat& q : q_NB) {
    worst = std::max(worst, std::fabs(toGimbal231(q_NP.conjugate() * q).middle));
  }
  return worst;
}

//! [rad] The smallest max |asin(p · x_B)| over a Fibonacci grid of p on the sphere.
double bruteForce(const std::vector<Quat>& q_NB) {
  constexpr int kPoints = 4000;
  const double golden = kPi * (3.0 - std::sqrt(5.0));
  double best = kPi;
  for (int i = 0; i < kPoints; ++i) {
    const double z = 1.0 - (i + 0.5) * 2.0 / kPoints;
    const double r = std::sqrt(1.0 - z * z);
    const Vec3 p(r * std::cos(golden * i), r * std::sin(golden * i), z);
    double worst = 0.0;
    for (const Quat& q : q_NB) {
      worst =
          std::max(worst, std::fabs(std::asin(std::clamp(p.dot(q * Vec3::UnitX()), -1.0, 1.0))));
    }
    best = std::min(best, worst);
  }
  return best;
}

Quat randomAttitude(std::mt19937_64& rng) {
  std::normal_distribution<double> n;
  return Quat(n(rng), n(rng), n(rng), n(rng)).normalized();
}

}  // namespace

TEST_GROUP(PlatformPlanner){};

// The figure it reports is the path's max |MGA| at its alignment, never above asin(1/3), and no
// platform y axis of a fine grid does better than it.
TEST(PlatformPlanner, KeepsTheSmallestMaxMgaAlongTheSlew) {
  std::mt19937_64 rng(20);
  for (int trial = 0; trial < 40; ++trial) {
    const Quat q_0 = trial % 2 == 0 ? Quat::Identity() : randomAttitude(rng);
    const Quat q_D = randomAttitude(rng);
    const PlatformPlan plan = planPlatform(q_0, q_D);
    DOUBLES_EQUAL(1.0, plan.q_NP.norm(), 1e-12);
    const std::vector<Quat> q_NB = path(q_0, q_D);
    DOUBLES_EQUAL(maxMga(plan.q_NP, q_NB), plan.max_mga_rad, 1e-9);
    CHECK_TRUE(plan.max_mga_rad <= std::asin(1.0 / 3.0) + 1e-12);
    CHECK_TRUE(bruteForce(q_NB) >= plan.max_mga_rad - 1e-9);
  }
}

// Slews about the body's x, about an axis normal to it, and none: MGA stays 0.
TEST(PlatformPlanner, SlewsThatNeedNoMiddleGimbal) {
  const Quat q_0 = Exp(Vec3(0.3, -0.2, 0.5));
  for (const Vec3& phi : {Vec3(2.5, 0.0, 0.0), Vec3(0.0, 1.0, -2.0), Vec3(0.0, 0.0, 0.0)}) {
    const PlatformPlan plan = planPlatform(q_0, q_0 * Exp(phi));
    DOUBLES_EQUAL(0.0, plan.max_mga_rad, 1e-12);
    DOUBLES_EQUAL(0.0, maxMga(plan.q_NP, path(q_0, q_0 * Exp(phi))), 1e-9);
  }
}

// The worst slew: a half turn about an axis at atan(√2) from x_B reaches asin(1/3).
TEST(PlatformPlanner, TheWorstSlewReachesTheBound) {
  const double g = std::atan(std::sqrt(2.0));
  const Vec3 a(std::cos(g), std::sin(g), 0.0);
  const PlatformPlan plan = planPlatform(Quat::Identity(), Exp(kPi * (1.0 - 1e-12) * a));
  DOUBLES_EQUAL(std::asin(1.0 / 3.0), plan.max_mga_rad, 1e-9);
}
