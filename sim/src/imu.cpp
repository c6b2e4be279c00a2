#include "acs/sim/imu.hpp"

#include <algorithm>
#include <cmath>

#include "acs/cdu.hpp"
#include "acs/units.hpp"

namespace acs::sim {

std::int32_t cduCount(double angle_rad) {
  // After wrap the count lies in [-16384, 16384]; only +16384 (+180°) is out of range.
  const long count = std::lround(wrap(angle_rad) / cdu::kRadPerCount);
  return static_cast<std::int32_t>(count > cdu::kMaxCount ? count - cdu::kCountsPerRev : count);
}

Imu::Imu(const Euler321& platform_321) : q_NP_(fromEuler321(platform_321)) {}

void Imu::reset() {
  max_mga_rad_ = 0.0;
  lost_at_s_.reset();
}

ImuSample Imu::read(const Quat& q_NB, std::uint32_t run, std::uint64_t step, double t_s) {
  ImuSample sample;
  sample.run = run;
  sample.step = step;
  sample.t_s = t_s;
  if (lost_at_s_) {
    return sample;
  }
  if (!q_NB.coeffs().allFinite()) {
    lost_at_s_ = t_s;
    return sample;
  }
  const Gimbal231 g = toGimbal231(q_NP_.conjugate() * q_NB);
  max_mga_rad_ = std::max(max_mga_rad_, std::fabs(g.middle));
  if (std::fabs(g.middle) >= kPlatformLostMgaDeg * kRadPerDeg) {
    lost_at_s_ = t_s;
    return sample;
  }
  sample.oga_cnt = cduCount(g.outer);
  sample.iga_cnt = cduCount(g.inner);
  sample.mga_cnt = cduCount(g.middle);
  sample.valid = true;
  return sample;
}

}  // namespace acs::sim
