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
  return Gimbal231{wrap(cdu::angle(s.iga_cnt)), cdu::angle(s.mga_cnt), wrap(cdu::angle(s.oga_cnt))};
}

Gimbal231 gimbalAngles(const Quat& q_NP, const Quat& q_NB) {
  return toGimbal231(q_NP.conjugate() * q_NB);
}

Vec3 amgbTimes(const Gimbal231& g, const Vec3& d) {
  const double c_m = std::cos(g.middle);
  const double c_o = std::cos(g.outer);
  const double s_o = std::sin(g.outer);
  return Vec3(d[0] + std::sin(g.middle) * d[1], c_m * c_o * d[1] + s_o * d[2],
              -c_m * s_o * d[1] + c_o * d[2]);
}

Vec3 gimbalError(const Gimbal231& measured, const Gimbal231& desired, const Gimbal231& amgb_at) {
  const Vec3 difference(wrap(measured.outer - desired.outer), wrap(measured.inner - desired.inner),
                        measured.middle - desired.middle);
  return amgbTimes(amgb_at, difference);
}

ImuStatus imuAttitude(const ImuSample& s, const Quat& q_NP, Quat& q_NB) {
  const ImuStatus status = checkImuSample(s);
  if (status == ImuStatus::Ok) {
    q_NB = q_NP * fromGimbal231(gimbalAngles(s));
  }
  return status;
}

}  // namespace acs
