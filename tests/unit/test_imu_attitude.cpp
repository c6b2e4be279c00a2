// CDU counts and the attitude from the IMU (fsw/README.md, "The CSM vehicle: IMU"). Expected
// counts are rounded by hand below; reconstructed attitudes are checked against Eigen's
// AngleAxis products and against the quantization bound.
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include "acs/cdu.hpp"
#include "acs/imu_attitude.hpp"
#include "acs/so3.hpp"
#include "acs/units.hpp"

// clang-format off
#include <CppUTest/TestHarness.h>  // last: its operator new macro breaks Eigen
// clang-format on

using acs::Gimbal231;
using acs::ImuSample;
using acs::ImuStatus;
using acs::kPi;
using acs::kRadPerDeg;
using acs::Quat;
using acs::Vec3;
namespace cdu = acs::cdu;

namespace {

constexpr double kEps = DBL_EPSILON;
constexpr double kCount = 2.0 * kPi / 32768.0;  //!< [rad] one count, written out

ImuSample sample(std::int32_t oga, std::int32_t iga, std::int32_t mga) {
  ImuSample s;
  s.oga_cnt = oga;
  s.iga_cnt = iga;
  s.mga_cnt = mga;
  s.valid = true;
  return s;
}

//! The platform alignment the CSM study flies with: 3-2-1 (-40°, 10°, 26°).
Quat realigned() {
  return Quat(Eigen::AngleAxisd(26.0 * kRadPerDeg, Vec3::UnitZ()) *
              Eigen::AngleAxisd(10.0 * kRadPerDeg, Vec3::UnitY()) *
              Eigen::AngleAxisd(-40.0 * kRadPerDeg, Vec3::UnitX()));
}

}  // namespace

TEST_GROUP(Cdu){};

TEST(Cdu, OneCountIsTwoToTheMinusFifteenRevolution) {
  DOUBLES_EQUAL(kCount, cdu::kRadPerCount, 0.0);
  DOUBLES_EQUAL(0.010986328125, cdu::kRadPerCount * acs::kDegPerRad, 1e-15);  // 360/32768
  // A count times a power of two is exact: 8192 counts are pi/2 to the last bit.
  CHECK(cdu::angle(8192) == kPi / 2);
  CHECK(cdu::angle(-16384) == -kPi);
  CHECK(cdu::angle(0) == 0.0);
}

TEST(Cdu, RangeIsSixteenBitsSigned) {
  CHECK(cdu::inRange(-16384) && cdu::inRange(16383) && cdu::inRange(0));
  CHECK_FALSE(cdu::inRange(16384));
  CHECK_FALSE(cdu::inRange(-16385));
}

TEST(Cdu, CountsAreTheNearestCount) {
  // Hand roundings: angle / (360°/32768) and its nearest integer.
  struct Case {
    double angle_rad;
    std::int32_t count;
  };
  const Case cases[] = {
      {0.0, 0},
      {0.4 * kCount, 0},
      {0.6 * kCount, 1},
      {-0.6 * kCount, -1},
      {0.5 * kCount, 1},                // a tie rounds away from zero
      {-0.5 * kCount, -1},              // (0.5 count is exact: a power of two times the count)
      {0.3 * kRadPerDeg, 27},           // 27.307
      {-0.3 * kRadPerDeg, -27},         // -27.307
      {10.0 * kRadPerDeg, 910},         // 910.222
      {33.333 * kRadPerDeg, 3034},      // 3034.044
      {-45.0 * kRadPerDeg, -4096},      // exact
      {90.0 * kRadPerDeg, 8192},        // exact
      {179.99 * kRadPerDeg, 16383},     // 16383.090
      {179.995 * kRadPerDeg, -16384},   // 16383.545 rounds to 16384, which reads as -16384
      {-179.995 * kRadPerDeg, -16384},  // -16383.545
      {kPi, -16384},                    // +pi and -pi are one angle
      {-kPi, -16384},
      {370.0 * kRadPerDeg, 910},  // modulo one revolution
      {-350.0 * kRadPerDeg, 910},
      {1000.0, 5077},  // 1000 - 159·2π = 0.97354 rad: 5077.175
  };
  for (const Case& c : cases) {
    LONGS_EQUAL(c.count, cdu::count(c.angle_rad));
  }
}

TEST(Cdu, ANonFiniteAngleReadsAsZero) {
  LONGS_EQUAL(0, cdu::count(std::numeric_limits<double>::quiet_NaN()));
  LONGS_EQUAL(0, cdu::count(std::numeric_limits<double>::infinity()));
  LONGS_EQUAL(0, cdu::count(-std::numeric_limits<double>::infinity()));
}

TEST(Cdu, EveryAngleIsWithinHalfACountOfItsCountAndInRange) {
  // A dense sweep over three turns, offset so no sample sits on a tie.
  constexpr int kSamples = 200000;
  for (int i = 0; i <= kSamples; ++i) {
    const double a = -3.0 * kPi + 6.0 * kPi * (i + 0.37) / kSamples;
    const std::int32_t c = cdu::count(a);
    CHECK(cdu::inRange(c));
    // Half a count plus the rounding of a / count (a few ulps of 3pi).
    DOUBLES_EQUAL(0.0, acs::wrap(cdu::angle(c) - a), 0.5 * kCount + 1e-14);
  }
}

TEST_GROUP(ImuAttitude){};

TEST(ImuAttitude, AValidSampleWithCountsInRangeIsAccepted) {
  for (std::int32_t mga : {-8192, -1, 0, 8192}) {
    for (std::int32_t other : {-16384, 0, 16383}) {
      CHECK(acs::checkImuSample(sample(other, other, mga)) == ImuStatus::Ok);
    }
  }
}

TEST(ImuAttitude, AnInvalidSampleIsNoAttitudeWhateverItsCounts) {
  ImuSample s = sample(100, 200, 300);
  s.valid = false;
  CHECK(acs::checkImuSample(s) == ImuStatus::NoAttitude);
  s.mga_cnt = 9000;
  CHECK(acs::checkImuSample(s) == ImuStatus::NoAttitude);
}

TEST(ImuAttitude, EachCountOutOfRangeIsRejectedAndLeavesTheAttitudeAlone) {
  const ImuSample bad[] = {sample(16384, 0, 0),  sample(-16385, 0, 0), sample(0, 16384, 0),
                           sample(0, -16385, 0), sample(0, 0, 8193),   sample(0, 0, -8193),
                           sample(0, 0, 16383),  sample(0, 0, -16384)};
  const Quat before(0.5, 0.5, -0.5, 0.5);
  for (const ImuSample& s : bad) {
    CHECK(acs::checkImuSample(s) == ImuStatus::CountOutOfRange);
    Quat q = before;
    CHECK(acs::imuAttitude(s, Quat::Identity(), q) == ImuStatus::CountOutOfRange);
    CHECK(q.coeffs() == before.coeffs());
  }
  ImuSample lost = sample(1, 2, 3);
  lost.valid = false;
  Quat q = before;
  CHECK(acs::imuAttitude(lost, Quat::Identity(), q) == ImuStatus::NoAttitude);
  CHECK(q.coeffs() == before.coeffs());
}

TEST(ImuAttitude, ANonFiniteTimeIsRejected) {
  for (double t :
       {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
        -std::numeric_limits<double>::infinity()}) {
    ImuSample s = sample(1, 2, 3);
    s.t_s = t;
    Quat q = Quat::Identity();
    CHECK(acs::imuAttitude(s, Quat::Identity(), q) == ImuStatus::NonFiniteTime);
    CHECK(q.coeffs() == Quat::Identity().coeffs());
  }
}

TEST(ImuAttitude, CountsMapToTheirGimbalAngles) {
  const Gimbal231 g = acs::gimbalAngles(sample(-300, 4096, 8192));
  CHECK(g.outer == -300.0 * kCount);
  CHECK(g.inner == kPi / 4);
  CHECK(g.middle == kPi / 2);
}

TEST(ImuAttitude, ReconstructionIsThePlatformTimesTheGimbalProduct) {
  // q_NB = q_NP ⊗ Ry(IGA) Rz(MGA) Rx(OGA), built here by Eigen; a few ulps.
  const Quat platforms[] = {Quat::Identity(), realigned()};
  const std::int32_t counts[] = {-16384, -9000, -2731, 0, 517, 8192, 16383};
  for (const Quat& q_NP : platforms) {
    for (std::int32_t oga : counts) {
      for (std::int32_t iga : counts) {
        for (std::int32_t mga : {-8192, -5000, -13, 0, 2222, 8191}) {
          Quat q_NB;
          CHECK(acs::imuAttitude(sample(oga, iga, mga), q_NP, q_NB) == ImuStatus::Ok);
          const Quat expected = q_NP * Quat(Eigen::AngleAxisd(iga * kCount, Vec3::UnitY()) *
                                            Eigen::AngleAxisd(mga * kCount, Vec3::UnitZ()) *
                                            Eigen::AngleAxisd(oga * kCount, Vec3::UnitX()));
          DOUBLES_EQUAL(0.0, acs::angleBetween(expected, q_NB), 16.0 * kEps);
        }
      }
    }
  }
}

TEST(ImuAttitude, QuantizationErrorIsAtMostHalfACountPerAxis) {
  // Each gimbal angle is read within half a count. The geodesic distance is bi-invariant, so
  // |R(i+di) R(m+dm) R(o+do) ⊖ R(i) R(m) R(o)| <= |di| + |dm| + |do| <= 1.5 counts exactly,
  // whatever q_NP; the bound is reached only where the three axes line up (at lock). Plus
  // the rounding of the products and of Log (1e-15 rad).
  std::mt19937 rng(77);
  std::normal_distribution<double> normal;
  double worst = 0.0;
  for (const Quat& q_NP : {Quat::Identity(), realigned()}) {
    for (int n = 0; n < 20000; ++n) {
      const Quat q_NB = Quat(normal(rng), normal(rng), normal(rng), normal(rng)).normalized();
      const Gimbal231 g = acs::toGimbal231(q_NP.conjugate() * q_NB);
      if (std::fabs(g.middle) >= 85.0 * kRadPerDeg) {
        continue;  // the platform would be lost there
      }
      const ImuSample s = sample(cdu::count(g.outer), cdu::count(g.inner), cdu::count(g.middle));
      const Gimbal231 read = acs::gimbalAngles(s);
      DOUBLES_EQUAL(0.0, acs::wrap(read.inner - g.inner), 0.5 * kCount + 1e-15);
      DOUBLES_EQUAL(0.0, read.middle - g.middle, 0.5 * kCount + 1e-15);
      DOUBLES_EQUAL(0.0, acs::wrap(read.outer - g.outer), 0.5 * kCount + 1e-15);
      Quat q_read;
      CHECK(acs::imuAttitude(s, q_NP, q_read) == ImuStatus::Ok);
      const double error = acs::angleBetween(q_read, q_NB);
      CHECK(error <= 1.5 * kCount + 1e-15);
      worst = std::fmax(worst, error);
    }
  }
  // The test measures quantization, not rounding: some attitudes come close to a count off
  // (orthogonal axes give up to sqrt(3)/2 count).
  CHECK(worst > 0.6 * kCount);
}
