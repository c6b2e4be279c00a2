#include "acs/imu_attitude.hpp"

#include <cmath>

#include "acs/cdu.hpp"

namespace acs {

ImuStatus checkImuSample(const ImuSample& s) {
  if (!s.valid) {
    return ImuStatus::NoAttitude;
  }
  if (!std::isfinite(s.t_s)) {
    return ImuStatus::NonFiniteTime;
  }
  const bool counts = cdu::inRange(s.oga_cnt) && cdu::inRange(s.iga_cnt) &&
                      s.mga_cnt >= -kMaxMiddleCount && s.mga_cnt <= kMaxMiddleCount;
  return counts ? ImuStatus::Ok : ImuStatus::CountOutOfRange;
}

Gimbal231 gimbalAngles(const ImuSample& s) {
  return Gimbal231{cdu::angle(s.iga_cnt), cdu::angle(s.mga_cnt), cdu::angle(s.oga_cnt)};
}

ImuStatus imuAttitude(const ImuSample& s, const Quat& q_NP, Quat& q_NB) {
  const ImuStatus status = checkImuSample(s);
  if (status == ImuStatus::Ok) {
    q_NB = q_NP * fromGimbal231(gimbalAngles(s));
  }
  return status;
}

}  // namespace acs
