// The SO(3) toolkit (fsw/README.md, "Conventions"): Exp, Log, minus, 3-2-1 Euler angles, wrap.
// Expected values come from closed forms written here (Rodrigues' formula, elementary
// rotation matrices) or from Eigen's own AngleAxis, never from the code under test.
#include <cmath>
#include <random>
#include <vector>

#include "acs/so3.hpp"
#include "support/rotations.hpp"

#include "support/check.hpp"  // last: it includes CppUTest

using acs::Euler321;
using acs::kPi;
using acs::Mat3;
using acs::Quat;
using acs::Vec3;
using acs::test::euler321;  // by Eigen, independent of acs::fromEuler321
using acs::test::euler321Matrix;
using acs::test::kEps;
using acs::test::maxAbsDiff;
using acs::test::negated;
using acs::test::rodrigues;

namespace {

const Vec3 kAxes[] = {Vec3::UnitX(),
                      Vec3::UnitY(),
                      Vec3::UnitZ(),
                      Vec3(1, 1, 1).normalized(),
                      Vec3(-0.3, 0.8, 0.52).normalized(),
                      Vec3(0.2, -0.9, -0.4).normalized()};
const double kAngles[] = {0.0, 1e-12, 1e-6, 1e-4, 0.1, kPi / 2, kPi - 1e-9, kPi};

//! Unit quaternions from a fixed seed; half of them with w < 0.
std::vector<Quat> randomQuats(int n) {
  std::mt19937 rng(12345);
  std::normal_distribution<double> normal;
  std::vector<Quat> out;
  for (int i = 0; i < n; ++i) {
    Quat q(normal(rng), normal(rng), normal(rng), normal(rng));
    q.normalize();
    if ((i % 2 == 0) != (q.w() < 0.0)) {
      q.coeffs() = -q.coeffs();
    }
    out.push_back(q);
  }
  return out;
}

}  // namespace

TEST_GROUP(ExpLog){};

TEST(ExpLog, LogInvertsExpFromZeroToPi) {
  for (const Vec3& axis : kAxes) {
    for (double angle : kAngles) {
      const Vec3 phi = angle * axis;
      const Vec3 log = acs::Log(acs::Exp(phi));
      // A few roundings in sin, cos, atan2 and the products: relative error of a few ulps. At
      // pi, +-phi are one rotation and |phi| may round above pi, so Log may return -phi.
      const double err = angle < kPi ? maxAbsDiff(phi, log)
                                     : std::fmin(maxAbsDiff(phi, log), maxAbsDiff(-phi, log));
      DOUBLES_EQUAL(0.0, err, 8.0 * kEps * angle);
    }
  }
}

TEST(ExpLog, ExpIsUnitAndMatchesRodrigues) {
  for (const Vec3& axis : kAxes) {
    for (double angle : kAngles) {
      const Quat q = acs::Exp(angle * axis);
      DOUBLES_EQUAL(1.0, q.norm(), 4.0 * kEps);
      // Entries of both matrices are sums of a few products of numbers <= 1.
      CHECK_CLOSE(rodrigues(angle * axis), q.toRotationMatrix(), 8.0 * kEps);
    }
  }
}

TEST(ExpLog, ExpMatchesClosedFormComponents) {
  // Exp(phi) = [cos(t/2), sin(t/2) phi/t], also in the small-angle range.
  for (const Vec3& axis : kAxes) {
    for (double angle : kAngles) {
      const Quat q = acs::Exp(angle * axis);
      DOUBLES_EQUAL(std::cos(angle / 2), q.w(), 2.0 * kEps);
      CHECK_CLOSE(std::sin(angle / 2) * axis, q.vec(), 2.0 * kEps);
    }
  }
}

TEST(ExpLog, ExpInvertsLogUpToSignAndLogIsAtMostPi) {
  for (const Quat& q : randomQuats(2000)) {
    const Vec3 phi = acs::Log(q);
    // |Log| <= pi, allowing for the rounding of the norm itself.
    CHECK(phi.norm() <= kPi * (1.0 + 4.0 * kEps));
    CHECK_ATTITUDE_CLOSE(q, acs::Exp(phi), 4.0 * kEps);
  }
}

TEST(ExpLog, LogNearMinusIdentityIsSmall) {
  // w < 0 close to -1 is the identity attitude: Log must not return a near-2pi vector.
  for (const Vec3& axis : kAxes) {
    const Vec3 phi = 1e-7 * axis;
    const Quat q = acs::Exp(phi);
    CHECK_CLOSE(phi, acs::Log(negated(q)), 8.0 * kEps * 1e-7);
  }
}

TEST(ExpLog, LogIsTheSameForQAndMinusQ) {
  for (const Quat& q : randomQuats(2000)) {
    CHECK(acs::Log(q) == acs::Log(negated(q)));
  }
}

TEST(ExpLog, LogIsTheSameForQAndMinusQAtAHalfTurn) {
  // w = 0 exactly: a half turn. q and -q are one attitude, so the conventions and the law (sign
  // invariance) need one rotation vector for both, whichever of +-pi*a is chosen.
  for (const Vec3& axis : kAxes) {
    const Quat q(0.0, axis.x(), axis.y(), axis.z());
    const Vec3 phi = acs::Log(q);
    DOUBLES_EQUAL(kPi, phi.norm(), 4.0 * kEps);
    CHECK_CLOSE(phi, acs::Log(negated(q)), 0.0);
  }
}

TEST_GROUP(Minus){};

TEST(Minus, IsAntisymmetric) {
  const std::vector<Quat> qs = randomQuats(400);
  for (std::size_t i = 0; i + 1 < qs.size(); i += 2) {
    // Two products and a Log: a few ulps of pi.
    CHECK_CLOSE(-acs::minus(qs[i + 1], qs[i]), acs::minus(qs[i], qs[i + 1]), 8.0 * kEps * kPi);
  }
}

TEST(Minus, IsTheRotationFromDToBWithTheSameCoordinatesInBAndD) {
  const std::vector<Quat> qs = randomQuats(400);
  for (std::size_t i = 0; i + 1 < qs.size(); i += 2) {
    const Quat& q_NB = qs[i];
    const Quat& q_ND = qs[i + 1];
    const Vec3 e = acs::minus(q_NB, q_ND);
    const Mat3 R_DB = q_ND.toRotationMatrix().transpose() * q_NB.toRotationMatrix();
    // e is the axis-angle of q_d^-1 q, i.e. of R_DB = R_d^T R ...
    CHECK_CLOSE(R_DB, rodrigues(e), 1e-14);  // matrix products of unit entries, ~30 roundings
    // ... and its axis is fixed by R_DB, so its coordinates in B and in D agree.
    CHECK_CLOSE(e, R_DB * e, 1e-14 * kPi);
  }
}

TEST(Minus, OfAKnownOffsetReturnsIt) {
  const Quat q_ND = euler321(0.4, -0.7, 2.2);
  for (const Vec3& axis : kAxes) {
    const Vec3 delta = 1.3 * axis;
    const Quat q_NB = q_ND * acs::test::axisAngle(1.3, axis);
    CHECK_CLOSE(delta, acs::minus(q_NB, q_ND), 8.0 * kEps * kPi);
  }
}

TEST(Minus, SkewIsTheCrossProductMatrix) {
  const Vec3 a(0.3, -1.7, 2.9);
  const Vec3 b(-4.0, 0.25, 1.5);
  CHECK_CLOSE(a.cross(b), acs::skew(a) * b, 0.0);  // same products, exact
}

TEST_GROUP(Euler){};

namespace {
constexpr int kGrid = 12;
double gridAngle(int i) { return -kPi + (i + 1) * (2.0 * kPi / kGrid); }  // ends at pi
double gridPitch(int j) { return -1.45 + j * (2.9 / (kGrid - 1)); }       // |pitch| <= 1.45
}  // namespace

TEST(Euler, FromEulerMatchesElementaryRotations) {
  // Any real angles, outside the canonical ranges too.
  for (int i = 0; i < kGrid; ++i) {
    for (int j = 0; j < kGrid; ++j) {
      const double roll = 2.0 * gridAngle(i);
      const double pitch = 2.0 * gridPitch(j);
      const double yaw = gridAngle((i + 5 * j) % kGrid) - 0.1;
      const Quat q = acs::fromEuler321(Euler321{roll, pitch, yaw});
      DOUBLES_EQUAL(1.0, q.norm(), 4.0 * kEps);
      CHECK_CLOSE(euler321Matrix(roll, pitch, yaw), q.toRotationMatrix(), 8.0 * kEps);
    }
  }
}

TEST(Euler, RoundTripsAwayFromGimbalLock) {
  for (int i = 0; i < kGrid; ++i) {
    for (int j = 0; j < kGrid; ++j) {
      for (int k = 0; k < kGrid; ++k) {
        const Euler321 in{gridAngle(i), gridPitch(j), gridAngle(k) - 0.05};
        const Euler321 out = acs::toEuler321(euler321(in.roll, in.pitch, in.yaw));
        // asin and atan2 lose 1/cos(pitch) of precision; 32 ulps covers the products.
        const double tol = 32.0 * kEps / std::cos(in.pitch);
        DOUBLES_EQUAL(0.0, acs::wrap(out.roll - in.roll), tol);
        DOUBLES_EQUAL(in.pitch, out.pitch, tol);
        DOUBLES_EQUAL(0.0, acs::wrap(out.yaw - in.yaw), tol);
        CHECK(out.roll > -kPi && out.roll <= kPi);
        CHECK(out.yaw > -kPi && out.yaw <= kPi);
      }
    }
  }
}

TEST(Euler, NonCanonicalAnglesComeBackCanonical) {
  // The study's trial 5: (90°, 180°, 90°) is seen as (-90°, 0°, -90°).
  const Euler321 out = acs::toEuler321(euler321(kPi / 2, kPi, kPi / 2));
  DOUBLES_EQUAL(-kPi / 2, out.roll, 1e-15);
  DOUBLES_EQUAL(0.0, out.pitch, 1e-15);
  DOUBLES_EQUAL(-kPi / 2, out.yaw, 1e-15);
}

TEST(Euler, GimbalLockIsFiniteExactAndConsistent) {
  const double rolls[] = {-3.0, -1.2, 0.0, 0.4, 2.5, kPi};
  const double yaws[] = {-kPi / 2, -0.3, 0.0, 1.0, 3.1};
  // Exactly at lock and within 1e-13 of it (there sin(pitch) rounds to +-1).
  const double offsets[] = {0.0, 1e-13};
  for (double sign : {1.0, -1.0}) {
    for (double offset : offsets) {
      for (double roll : rolls) {
        for (double yaw : yaws) {
          const double pitch = sign * (kPi / 2 - offset);
          const Quat q = euler321(roll, pitch, yaw);
          const Euler321 out = acs::toEuler321(q);
          CHECK(std::isfinite(out.roll) && std::isfinite(out.yaw));
          CHECK(out.pitch == sign * kPi / 2);
          CHECK(out.roll == 0.0);
          CHECK(out.yaw > -kPi && out.yaw <= kPi);
          // Only yaw -+ roll is observable: Rz(y) Ry(+-pi/2) Rx(r) = Rz(y -+ r) Ry(+-pi/2).
          // yaw to ~20 ulps of pi (measured 1 ulp); the matrix to 10× the measured 1e-13,
          // the pitch offset from lock that the locked solution drops.
          DOUBLES_EQUAL(0.0, acs::wrap(out.yaw - (yaw - sign * roll)), 1e-14);
          CHECK_CLOSE(q.toRotationMatrix(), euler321Matrix(out.roll, out.pitch, out.yaw), 1e-12);
        }
      }
    }
  }
}

TEST(Euler, JustOutsideTheLockBandAllThreeAnglesAreResolved) {
  // |sin(pitch)| = cos(d) ~ 1 - d²/2 < 1 - 1e-12 for d >= 1e-5: not locked. asin and atan2
  // then lose ~eps/d, so each angle holds to ~1e-11.
  for (double d : {1e-5, 1e-4}) {
    for (double sign : {1.0, -1.0}) {
      const Euler321 in{0.7, sign * (kPi / 2 - d), -2.1};
      const Euler321 out = acs::toEuler321(euler321(in.roll, in.pitch, in.yaw));
      DOUBLES_EQUAL(in.roll, out.roll, 1e-9);
      DOUBLES_EQUAL(in.pitch, out.pitch, 2e-11);  // measured 2e-12: 10× that
      DOUBLES_EQUAL(in.yaw, out.yaw, 1e-9);
    }
  }
}

TEST_GROUP(Wrap){};

TEST(Wrap, HalfTurnMapsToPlusPi) {
  CHECK(acs::wrap(kPi) == kPi);
  CHECK(acs::wrap(-kPi) == kPi);
  CHECK(acs::wrap(0.0) == 0.0);
  const double justAboveMinusPi = std::nextafter(-kPi, 0.0);
  CHECK(acs::wrap(justAboveMinusPi) == justAboveMinusPi);
}

namespace {
//! wrap(x) lies in (-pi, pi] and equals a modulo 2 pi.
void checkWrap(double x, double a) {
  const double r = acs::wrap(x);
  CHECK(r > -kPi && r <= kPi);
  // remainder() is exact: only the rounding of x (at most two operations) shows, plus the
  // 2 pi added to map -pi to pi.
  const double ulp = std::nextafter(std::fabs(x), INFINITY) - std::fabs(x);
  DOUBLES_EQUAL(0.0, std::remainder(r - a, 2.0 * kPi), 2.0 * ulp + 4.0 * kEps);
}
}  // namespace

TEST(Wrap, LargeMultiplesOfTwoPi) {
  const double offsets[] = {-kPi, -3.0, -1.0, 0.0, 0.3, 2.0, kPi};
  const double turns[] = {-1e6, -12345.0, -7.0, -1.0, 0.0, 1.0, 3.0, 999.0, 1e6};
  for (double a : offsets) {
    for (double n : turns) {
      checkWrap(a + n * (2.0 * kPi), a);
    }
  }
}

TEST(Wrap, DenseSweepOverFiftyTurns) {
  for (int i = -100000; i <= 100000; ++i) {
    const double x = i * 1e-3 * kPi;  // passes on or next to every odd multiple of pi
    checkWrap(x, x);
  }
}
