// The platform planner (fsw/README.md, "Platform planner"): the IMU alignment q_NP that keeps
// the middle gimbal angle smallest along an eigenaxis slew, in closed form.
#pragma once

#include "acs/eigen.hpp"

namespace acs {

struct PlatformPlan {
  Quat q_NP = Quat::Identity();  //!< the platform's alignment
  double max_mga_rad = 0.0;      //!< [rad] the largest |MGA| along the slew's path at q_NP
};

//! The alignment for the eigenaxis slew from q_NB0 to q_ND: its y axis p (the inner gimbal's)
//! minimises max |p · x_B| over the arc the body's x axis sweeps, since sin MGA = p · x_B; the
//! result is at most asin(1/3) = 19.47° for any slew.
PlatformPlan planPlatform(const Quat& q_NB0, const Quat& q_ND);

}  // namespace acs
