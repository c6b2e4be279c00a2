// Attitude from the IMU (fsw/README.md, "The CSM vehicle: IMU"): the CDU counts of the three
// gimbal angles give q_PB, and the platform's alignment q_NP gives q_NB = q_NP ⊗ q_PB.
#pragma once

#include <cstdint>

#include "acs/eigen.hpp"
#include "acs/messages.hpp"
#include "acs/so3.hpp"

namespace acs {

enum class ImuStatus : std::uint8_t {
  Ok = 0,
  NoAttitude = 1,       //!< the sample says invalid: the platform is lost
  CountOutOfRange = 2,  //!< a count no CDU reports, or |MGA| beyond 90°
  NonFiniteTime = 3,    //!< t_s is NaN or infinite
};

//! Largest |MGA| count: the middle gimbal angle lies in [-90°, 90°].
constexpr std::int32_t kMaxMiddleCount = 8192;

//! Ok when the sample is valid, its time finite and every count one its gimbal can report.
ImuStatus checkImuSample(const ImuSample& sample);

//! The gimbal angles the counts stand for [rad], inner and outer wrapped to (-π, π] (no check).
Gimbal231 gimbalAngles(const ImuSample& sample);

//! The gimbal angles of the attitude q_NB on a platform aligned at q_NP: of q_NP⁻¹ ⊗ q_NB.
Gimbal231 gimbalAngles(const Quat& q_NP, const Quat& q_NB);

//! AMGB at gimbal angles g times d: the body rate of gimbal rates d taken in the CDUs' order
//! (OGA', IGA', MGA'), for R(q_PB) = Ry(IGA) Rz(MGA) Rx(OGA); written out, with no matrix.
Vec3 amgbTimes(const Gimbal231& g, const Vec3& d);

//! AMGB itself, column by column (for checks: the flight code multiplies with amgbTimes).
inline Mat3 amgb(const Gimbal231& g) {
  Mat3 m;
  for (int j = 0; j < 3; ++j) {
    m.col(j) = amgbTimes(g, Vec3::Unit(j));
  }
  return m;
}

//! The AGC's attitude error [rad] in B: AMGB at `amgb_at` times the wrapped gimbal-angle
//! differences measured minus desired; to first order the rotation from D to B, q ⊖ q_d.
Vec3 gimbalError(const Gimbal231& measured, const Gimbal231& desired, const Gimbal231& amgb_at);

//! q_NB = q_NP ⊗ q_PB(counts) for a unit q_NP (the platform's alignment, a configuration
//! value) when checkImuSample is Ok; q_NB is left alone otherwise.
//! Each angle is within half a count of the truth, so q_NB is within 1.5 counts (geodesic).
ImuStatus imuAttitude(const ImuSample& sample, const Quat& q_NP, Quat& q_NB);

}  // namespace acs
