#include "acs/platform_planner.hpp"

#include <cmath>

#include "acs/so3.hpp"

namespace acs {

namespace {
// Below this the slew is no turn, or its axis is the body's x: x_B stays put and any p normal
// to it keeps MGA at 0.
constexpr double kDegenerate = 1e-12;
}  // namespace

// In the start body frame the slew turns x_B about the unit axis a by 0 … Θ: x(θ) = cos γ a +
// sin γ (cos θ u + sin θ v), γ the angle from a to x_B. With p = c_a a + c_m m (m the arc's
// midpoint direction), p · x = c_a cos γ + c_m sin γ cos θ', θ' ∈ [-Θ/2, Θ/2]; its largest
// size is smallest when the ends and the middle are equal and opposite (c = cos Θ/2):
//   c_a cos γ = -c_m sin γ (1 + c)/2,   max |p · x| = |c_m sin γ| (1 - c)/2.
PlatformPlan planPlatform(const Quat& q_NB0, const Quat& q_ND) {
  const Vec3 phi = minus(q_ND, q_NB0);  // the slew's rotation vector, in the start body frame
  const double turn = phi.norm();
  const Vec3 x = Vec3::UnitX();
  Vec3 p_B = Vec3::UnitY();
  double max_sin = 0.0;
  const Vec3 a = turn > kDegenerate ? Vec3(phi / turn) : x;
  const Vec3 radial = x - a.dot(x) * a;
  const double sin_g = radial.norm();
  if (sin_g > kDegenerate) {
    const double cos_g = a.dot(x);
    const Vec3 u = radial / sin_g;
    const Vec3 m = std::cos(0.5 * turn) * u + std::sin(0.5 * turn) * a.cross(u);
    const double c = std::cos(0.5 * turn);
    const double c_a = -sin_g * 0.5 * (1.0 + c);
    const double c_m = cos_g;
    const double k = 1.0 / std::sqrt(c_a * c_a + c_m * c_m);
    p_B = k * (c_a * a + c_m * m);
    max_sin = std::fabs(k * c_m * sin_g) * 0.5 * (1.0 - c);
  }
  // The platform: y = p, x = the start x_B made normal to p (|p · x_B| ≤ 1/3), z = x × y.
  const Vec3 y_N = q_NB0 * p_B;
  const Vec3 x0_N = q_NB0 * x;
  const Vec3 x_N = (x0_N - x0_N.dot(y_N) * y_N).normalized();
  Mat3 R_NP;
  R_NP.col(0) = x_N;
  R_NP.col(1) = y_N;
  R_NP.col(2) = x_N.cross(y_N);
  PlatformPlan plan;
  plan.q_NP = Quat(R_NP).normalized();
  plan.max_mga_rad = std::asin(std::fmin(max_sin, 1.0));
  return plan;
}

}  // namespace acs
