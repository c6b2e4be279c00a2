// The CSM's IMU: gimbal angles read as CDU counts (round trips, roundings, the wrap at
// ±180°), the platform lost for good at |MGA| = 85°, and the platform alignment q_NP, all
// against gimbal angles read off elementary rotation matrices (no so3 code on the expected
// side).
#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <initializer_list>

#include "acs/cdu.hpp"
#include "acs/sim/imu.hpp"
#include "support/rotations.hpp"

#include "support/check.hpp"  // last: it includes CppUTest

using namespace acs;
using acs::sim::cduCount;
using acs::sim::Imu;
using acs::test::euler321Matrix;

namespace {

constexpr double kCountDeg = 360.0 / 32768.0;  // [deg] 0.010986328125, exact in binary
constexpr double kCountRad = 2.0 * kPi / 32768.0;

struct Angles {
  double inner, middle, outer;  // [rad]
};

// R = Ry(inner) Rz(middle) Rx(outer) read off the matrix: R(1,0) = sin(middle),
// R(0,0), R(2,0) = cos(middle)(cos, −sin)(inner), R(1,1), R(1,2) = cos(middle)(cos, −sin)(outer).
Angles gimbalsOf(const Mat3& R) {
  return {std::atan2(-R(2, 0), R(0, 0)), std::asin(R(1, 0)), std::atan2(-R(1, 2), R(1, 1))};
}

Mat3 gimbalMatrix(double inner, double middle, double outer) {
  return test::rotY(inner) * test::rotZ(middle) * test::rotX(outer);
}

Quat quatOf(const Mat3& R) { return Quat(R); }

// A count reads the angle to within half a count, modulo one revolution.
bool readsAngle(std::int32_t count, double angle_rad) {
  const double off = std::remainder(count - angle_rad / kCountRad, 32768.0);
  return cdu::inRange(count) && std::fabs(off) <= 0.5 + 1e-9;
}

bool readsAngles(const ImuSample& s, const Angles& a) {
  return s.valid && readsAngle(s.iga_cnt, a.inner) && readsAngle(s.mga_cnt, a.middle) &&
         readsAngle(s.oga_cnt, a.outer);
}

bool countsZero(const ImuSample& s) { return s.oga_cnt == 0 && s.iga_cnt == 0 && s.mga_cnt == 0; }

}  // namespace

TEST_GROUP(Imu){};

TEST(Imu, GimbalAnglesRoundTripToWithinHalfACountAwayFromLock) {
  Imu imu;
  const double d = kRadPerDeg;
  for (const double inner : {-179.999, -120.0, -45.0, 0.0, 30.0, 90.0, 150.0, 179.999}) {
    for (const double middle : {-80.0, -45.0, -10.0, 0.0, 20.0, 60.0, 84.0}) {
      for (const double outer : {-179.999, -100.0, -5.0, 0.0, 0.3, 75.0, 179.999}) {
        const ImuSample s =
            imu.read(quatOf(gimbalMatrix(inner * d, middle * d, outer * d)), 3, 7, 0.7);
        CHECK_TRUE(readsAngles(s, Angles{inner * d, middle * d, outer * d}));
        CHECK_TRUE(s.run == 3 && s.step == 7 && s.t_s == 0.7);
      }
    }
  }
  CHECK_FALSE(imu.lostAt_s().has_value());
  DOUBLES_EQUAL(84.0 * d, imu.maxMga_rad(), 1e-12);
}

TEST(Imu, CountsAreTheNearestWrappedIntoRange) {
  // (angle [deg], count) worked out by hand from 1 count = 0.010986328125°.
  const struct {
    double deg;
    std::int32_t count;
  } cases[] = {
      {0.0, 0},
      {kCountDeg, 1},
      {0.49 * kCountDeg, 0},
      {0.51 * kCountDeg, 1},
      {-0.51 * kCountDeg, -1},
      {45.0, 4096},
      {90.0, 8192},
      {-90.0, -8192},
      {179.99, 16383},    // 16383.09
      {179.995, -16384},  // 16383.545 rounds to 16384, which is −180°
      {180.0, -16384},
      {-180.0, -16384},
      {-179.995, -16384},  // −16383.545
      {-179.99, -16383},
      {360.0 + kCountDeg, 1},
      {-359.99, 1},  // +0.01° = 0.91 count
      {(2.5 - 1e-6) * kCountDeg, 2},
      {(2.5 + 1e-6) * kCountDeg, 3},
  };
  for (const auto& c : cases) {
    LONGS_EQUAL(c.count, cduCount(c.deg * kRadPerDeg));
  }
}

TEST(Imu, HalfCountsRoundAwayFromZero) {
  const struct {
    double counts;
    std::int32_t count;
  } cases[] = {{0.5, 1}, {-0.5, -1}, {2.5, 3}, {-2.5, -3}, {10.5, 11}, {-10.5, -11}};
  for (const auto& c : cases) {
    const double angle = c.counts * cdu::kRadPerCount;
    CHECK_TRUE(angle / cdu::kRadPerCount == c.counts);  // the case is an exact half count
    LONGS_EQUAL(c.count, cduCount(angle));
  }
}

TEST(Imu, PlatformIsLostAtMga85AndStaysLost) {
  const double d = kRadPerDeg;
  const auto at = [&](double middle_deg) {
    return quatOf(gimbalMatrix(30.0 * d, middle_deg * d, -20.0 * d));
  };
  Imu imu;
  CHECK_TRUE(imu.read(at(80.0), 1, 0, 0.0).valid);
  CHECK_TRUE(imu.read(at(85.0 - 1e-9), 1, 1, 0.1).valid);
  CHECK_FALSE(imu.lostAt_s().has_value());
  const ImuSample lost = imu.read(at(85.0 + 1e-9), 1, 2, 0.2);
  CHECK_FALSE(lost.valid);
  CHECK_TRUE(countsZero(lost));
  CHECK_TRUE(imu.lostAt_s().has_value());
  DOUBLES_EQUAL(0.2, *imu.lostAt_s(), 0.0);
  // MGA comes back: still lost, counts still 0, nothing more is seen.
  for (const double middle : {89.0, 60.0, 0.0}) {
    const ImuSample s = imu.read(at(middle), 1, 3, 0.3);
    CHECK_FALSE(s.valid);
    CHECK_TRUE(countsZero(s));
  }
  DOUBLES_EQUAL(0.2, *imu.lostAt_s(), 0.0);
  DOUBLES_EQUAL((85.0 + 1e-9) * d, imu.maxMga_rad(), 1e-13);
  // A new run: aligned again; the negative side is lost the same way.
  imu.reset();
  CHECK_FALSE(imu.lostAt_s().has_value());
  CHECK_TRUE(readsAngles(imu.read(at(60.0), 2, 0, 0.0), Angles{30.0 * d, 60.0 * d, -20.0 * d}));
  DOUBLES_EQUAL(60.0 * d, imu.maxMga_rad(), 1e-12);
  CHECK_TRUE(imu.read(at(-85.0 + 1e-9), 2, 1, 0.1).valid);
  CHECK_FALSE(imu.read(at(-85.0 - 1e-9), 2, 2, 0.2).valid);
  DOUBLES_EQUAL(0.2, *imu.lostAt_s(), 0.0);
}

TEST(Imu, ANonFiniteAttitudeLosesThePlatform) {
  Imu imu;
  const ImuSample s = imu.read(Quat(test::kNaN, 0.0, 0.0, 0.0), 1, 4, 0.4);
  CHECK_FALSE(s.valid);
  CHECK_TRUE(countsZero(s));
  DOUBLES_EQUAL(0.4, *imu.lostAt_s(), 0.0);
  CHECK_FALSE(imu.read(Quat::Identity(), 1, 5, 0.5).valid);
}

TEST(Imu, PlatformAlignmentChangesTheGimbalAngles) {
  // The study's realigned platform, 3-2-1 (roll −40°, pitch 10°, yaw 26°), and the six
  // trial targets as 3-2-1 angles.
  const double d = kRadPerDeg;
  const Mat3 R_NP = euler321Matrix(-40.0 * d, 10.0 * d, 26.0 * d);
  const Mat3 targets[] = {
      euler321Matrix(0.1, -0.1, 0.2),          euler321Matrix(0.0, 45 * d, 0.0),
      euler321Matrix(90 * d, 0.0, 0.0),        euler321Matrix(0.0, 90 * d, 0.0),
      euler321Matrix(90 * d, 180 * d, 90 * d), euler321Matrix(90 * d, 45 * d, -60 * d)};
  for (const Mat3& R_NB : targets) {
    Imu aligned(Euler321{-40.0 * d, 10.0 * d, 26.0 * d});
    Imu identity;
    const Angles a = gimbalsOf(R_NP.transpose() * R_NB);
    const Angles i = gimbalsOf(R_NB);
    const Quat q_NB = quatOf(R_NB);
    CHECK_TRUE(std::fabs(a.middle - i.middle) > 2.0 * kCountRad);  // the case tells them apart
    CHECK_TRUE(readsAngles(aligned.read(q_NB, 1, 0, 0.0), a));
    DOUBLES_EQUAL(std::fabs(a.middle), aligned.maxMga_rad(), 1e-12);
    if (std::fabs(i.middle) < 85.0 * d) {
      CHECK_TRUE(readsAngles(identity.read(q_NB, 1, 0, 0.0), i));
    } else {
      CHECK_FALSE(identity.read(q_NB, 1, 0, 0.0).valid);  // trial 5 with P = N: body x on −y
    }
  }
}

TEST(Imu, Trial5PathLosesThePlatformUnlessRealigned) {
  // The eigenaxis path from the identity to trial 5's target, read at 300 points.
  const double d = kRadPerDeg;
  const Eigen::AngleAxisd path(euler321Matrix(90 * d, 180 * d, 90 * d));
  const Mat3 R_NP = euler321Matrix(-40.0 * d, 10.0 * d, 26.0 * d);
  Imu identity;
  Imu aligned(Euler321{-40.0 * d, 10.0 * d, 26.0 * d});
  double first_lost_s = -1.0;
  double max_aligned = 0.0;
  for (int k = 0; k <= 300; ++k) {
    const double t_s = 0.1 * k;
    const Mat3 R_NB = Eigen::AngleAxisd(path.angle() * k / 300.0, path.axis()).toRotationMatrix();
    const Angles i = gimbalsOf(R_NB);
    if (first_lost_s < 0.0 && std::fabs(i.middle) >= 85.0 * d) {
      first_lost_s = t_s;
    }
    max_aligned = std::max(max_aligned, std::fabs(gimbalsOf(R_NP.transpose() * R_NB).middle));
    CHECK_EQUAL(first_lost_s < 0.0, identity.read(quatOf(R_NB), 1, k, t_s).valid);
    CHECK_TRUE(aligned.read(quatOf(R_NB), 1, k, t_s).valid);
  }
  CHECK_TRUE(first_lost_s > 0.0);
  DOUBLES_EQUAL(first_lost_s, *identity.lostAt_s(), 0.0);
  CHECK_FALSE(aligned.lostAt_s().has_value());
  CHECK_TRUE(max_aligned < 40.0 * d);
  DOUBLES_EQUAL(max_aligned, aligned.maxMga_rad(), 1e-12);
}
