// The IMU as the DAP sees it (sim/README.md, "The CSM vehicle: IMU"): the gimbal angles of
// the body relative to an aligned inertial platform, R(q_PB) = Ry(IGA)·Rz(MGA)·Rx(OGA), each
// read by a CDU as the nearest count of 2⁻¹⁵ revolution. Gimbal lock is physical: once |MGA|
// reaches 85° the platform is lost for the rest of the run.
// Uses only Eigen and fsw's headers, so it builds for the target too.
#pragma once

#include <cstdint>
#include <optional>

#include "acs/eigen.hpp"
#include "acs/messages.hpp"
#include "acs/so3.hpp"

namespace acs::sim {

constexpr double kPlatformLostMgaDeg = 85.0;  //!< [deg] |MGA| at which the platform tumbles

//! The nearest CDU count of a finite angle, wrapped into [-16384, 16383]: +180° reads as
//! -16384, and an angle exactly half-way between two counts rounds away from zero.
std::int32_t cduCount(double angle_rad);

class Imu {
 public:
  //! platform_321: the alignment q_NP (Apollo's REFSMMAT) as 3-2-1 angles; P = N by default.
  explicit Imu(const Euler321& platform_321 = Euler321{0.0, 0.0, 0.0});

  //! The sample of the body attitude q_NB at (run, step, t_s). Once the platform is lost
  //! (|MGA| ≥ 85° on this or an earlier read, or a non-finite attitude) the sample is
  //! invalid and its three counts are 0.
  ImuSample read(const Quat& q_NB, std::uint32_t run, std::uint64_t step, double t_s);

  //! A new run: the platform realigned, no MGA seen yet.
  void reset();

  const Quat& alignment() const { return q_NP_; }  //!< q_NP, platform to inertial

  //! Largest |MGA| [rad] of the reads up to and including the one that lost the platform.
  double maxMga_rad() const { return max_mga_rad_; }

  //! t_s of the read that lost the platform; empty while it is aligned.
  std::optional<double> lostAt_s() const { return lost_at_s_; }

 private:
  Quat q_NP_;
  double max_mga_rad_ = 0.0;
  std::optional<double> lost_at_s_;
};

}  // namespace acs::sim
