// The IMU's 2-3-1 gimbal angles in so3 (fsw/README.md, "The CSM vehicle: IMU"):
// R(q_PB) = Ry(inner) Rz(middle) Rx(outer). Expected values come from Eigen's AngleAxis
// products, an implementation independent of acs::fromGimbal231 and acs::toGimbal231.
#include <cfloat>
#include <cmath>
#include <random>
#include <vector>

#include "acs/so3.hpp"
#include "acs/units.hpp"

// clang-format off
#include <CppUTest/TestHarness.h>  // last: its operator new macro breaks Eigen
// clang-format on

using acs::Gimbal231;
using acs::kPi;
using acs::kRadPerDeg;
using acs::Quat;
using acs::Vec3;

namespace {

constexpr double kEps = DBL_EPSILON;

//! Ry(inner) Rz(middle) Rx(outer) built by Eigen.
Quat eigenGimbal(double inner, double middle, double outer) {
  return Quat(Eigen::AngleAxisd(inner, Vec3::UnitY()) * Eigen::AngleAxisd(middle, Vec3::UnitZ()) *
              Eigen::AngleAxisd(outer, Vec3::UnitX()));
}

//! Largest component difference between two quaternions taken as attitudes (q ~ -q).
double attitudeDiff(const Quat& a, const Quat& b) {
  const double plus = (a.coeffs() - b.coeffs()).cwiseAbs().maxCoeff();
  const double minus = (a.coeffs() + b.coeffs()).cwiseAbs().maxCoeff();
  return std::fmin(plus, minus);
}

// A grid over (-pi, pi] for inner and outer (both ends of the range and odd points between)
// and over [-89°, 89°] for the middle angle.
constexpr int kGrid = 13;
double gridAngle(int i) { return -kPi + 2.0 * kPi * (i + 1) / kGrid; }
double gridMiddle(int i) { return (-89.0 + 178.0 * i / (kGrid - 1)) * kRadPerDeg; }

std::vector<Quat> randomQuats(int n) {
  std::mt19937 rng(2024);
  std::normal_distribution<double> normal;
  std::vector<Quat> out;
  for (int i = 0; i < n; ++i) {
    Quat q(normal(rng), normal(rng), normal(rng), normal(rng));
    out.push_back(q.normalized());
  }
  return out;
}

}  // namespace

TEST_GROUP(Gimbal){};

TEST(Gimbal, FromGimbalIsTheInnerMiddleOuterProduct) {
  for (int i = 0; i < kGrid; ++i) {
    for (int j = 0; j < kGrid; ++j) {
      for (int k = 0; k < kGrid; ++k) {
        const Gimbal231 g{gridAngle(i), 2.0 * gridAngle(j), gridAngle(k) - 0.05};  // any reals
        const Quat q = acs::fromGimbal231(g);
        // Three half-angle sines and cosines and two products: a few ulps per component.
        DOUBLES_EQUAL(1.0, q.norm(), 4.0 * kEps);
        DOUBLES_EQUAL(0.0, attitudeDiff(eigenGimbal(g.inner, g.middle, g.outer), q), 8.0 * kEps);
      }
    }
  }
}

TEST(Gimbal, EachAngleTurnsAboutItsOwnAxis) {
  // One angle at a time: inner about the platform's y, middle about z, outer about x.
  for (double a : {-2.5, -0.3, 0.7, 3.0}) {
    const Quat y(std::cos(a / 2), 0.0, std::sin(a / 2), 0.0);
    const Quat z(std::cos(a / 2), 0.0, 0.0, std::sin(a / 2));
    const Quat x(std::cos(a / 2), std::sin(a / 2), 0.0, 0.0);
    DOUBLES_EQUAL(0.0, attitudeDiff(y, acs::fromGimbal231(Gimbal231{a, 0.0, 0.0})), 2.0 * kEps);
    DOUBLES_EQUAL(0.0, attitudeDiff(z, acs::fromGimbal231(Gimbal231{0.0, a, 0.0})), 2.0 * kEps);
    DOUBLES_EQUAL(0.0, attitudeDiff(x, acs::fromGimbal231(Gimbal231{0.0, 0.0, a})), 2.0 * kEps);
  }
}

TEST(Gimbal, RoundTripsAwayFromLock) {
  for (int i = 0; i < kGrid; ++i) {
    for (int j = 0; j < kGrid; ++j) {
      for (int k = 0; k < kGrid; ++k) {
        const Gimbal231 in{gridAngle(i), gridMiddle(j), gridAngle(k) - 0.05};
        const Gimbal231 out = acs::toGimbal231(eigenGimbal(in.inner, in.middle, in.outer));
        // asin and atan2 lose 1/cos(middle) of precision; 32 ulps covers the products.
        const double tol = 32.0 * kEps / std::cos(in.middle);
        DOUBLES_EQUAL(0.0, acs::wrap(out.inner - in.inner), tol);
        DOUBLES_EQUAL(in.middle, out.middle, tol);
        DOUBLES_EQUAL(0.0, acs::wrap(out.outer - in.outer), tol);
        CHECK(out.inner > -kPi && out.inner <= kPi);
        CHECK(out.outer > -kPi && out.outer <= kPi);
      }
    }
  }
}

TEST(Gimbal, AnyAttitudeComesBackAsTheSameAttitude) {
  // toGimbal231 then fromGimbal231 is the identity on SO(3), q and -q alike: a few ulps
  // per step, amplified by at most 1/cos(middle) (here |middle| stays below ~89.9°).
  for (const Quat& q : randomQuats(2000)) {
    for (const Quat& same : {q, Quat(-q.coeffs())}) {
      const Gimbal231 g = acs::toGimbal231(same);
      CHECK(g.middle >= -kPi / 2 && g.middle <= kPi / 2);
      const double tol = 64.0 * kEps / std::fmax(std::cos(g.middle), 1e-3);
      DOUBLES_EQUAL(0.0, attitudeDiff(q, acs::fromGimbal231(g)), tol);
    }
  }
}

TEST(Gimbal, NonCanonicalAnglesComeBackCanonical) {
  // (i, m, o) and (i + pi, pi - m, o + pi) are one attitude: Ry(pi) Rz(pi - m) Rx(pi)
  // = Rz(m) (a half turn about y then x is one about z). MGA 120° reads as 60°.
  const double i = 0.4;
  const double o = -1.1;
  const Gimbal231 out = acs::toGimbal231(eigenGimbal(i, 120.0 * kRadPerDeg, o));
  DOUBLES_EQUAL(i + kPi - 2.0 * kPi, out.inner, 1e-14);
  DOUBLES_EQUAL(60.0 * kRadPerDeg, out.middle, 1e-14);
  DOUBLES_EQUAL(o + kPi, out.outer, 1e-14);
}

TEST(Gimbal, LockIsFiniteExactAndConsistent) {
  // At middle = ±90° only inner ± outer is observable: Rz(±pi/2) Rx(o) = Ry(±o) Rz(±pi/2),
  // so R = Ry(i ± o) Rz(±pi/2); toGimbal231 sets outer = 0 and inner = i ± o.
  for (double sign : {1.0, -1.0}) {
    for (double offset : {0.0, 1e-13}) {  // within 1e-13 of lock sin(middle) rounds to ±1
      for (double i : {-3.0, -0.2, 0.0, 1.3, kPi}) {
        for (double o : {-kPi / 2, 0.0, 0.6, 2.9}) {
          const Quat q = eigenGimbal(i, sign * (kPi / 2 - offset), o);
          const Gimbal231 g = acs::toGimbal231(q);
          CHECK(g.middle == sign * kPi / 2);
          CHECK(g.outer == 0.0);
          CHECK(g.inner > -kPi && g.inner <= kPi);
          // The lock band leaves ~1e-13 of middle out: a few 1e-13 rad of the attitude.
          DOUBLES_EQUAL(0.0, acs::wrap(g.inner - (i + sign * o)), 1e-9);
          DOUBLES_EQUAL(0.0, attitudeDiff(q, acs::fromGimbal231(g)), 1e-9);
        }
      }
    }
  }
}

TEST(Gimbal, JustOutsideTheLockBandAllThreeAnglesAreResolved) {
  // |sin(middle)| = cos(d) ~ 1 - d²/2 < 1 - 1e-12 for d >= 1e-5: not locked; each angle then
  // holds to ~eps/d ~ 1e-11.
  for (double d : {1e-5, 1e-4}) {
    for (double sign : {1.0, -1.0}) {
      const Gimbal231 in{-0.9, sign * (kPi / 2 - d), 2.2};
      const Gimbal231 out = acs::toGimbal231(eigenGimbal(in.inner, in.middle, in.outer));
      DOUBLES_EQUAL(in.inner, out.inner, 1e-9);
      DOUBLES_EQUAL(in.middle, out.middle, 1e-9);
      DOUBLES_EQUAL(in.outer, out.outer, 1e-9);
    }
  }
}
