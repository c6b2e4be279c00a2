// References (fsw/README.md, "Reference"): a step to the commanded target, or a rest-to-rest
// eigenaxis slew from the attitude at command time, with a quintic or a trapezoidal-rate
// angle profile under rate and acceleration limits.
#pragma once

#include <cstdint>

#include "acs/controller.hpp"
#include "acs/units.hpp"

namespace acs {

enum class ReferenceKind : std::uint8_t { Step, Slew };

//! Angle profile of a slew: the quintic (smooth acceleration), or constant acceleration,
//! coast at the rate limit, constant deceleration (fsw/README.md, "Reference").
enum class SlewProfile : std::uint8_t { Quintic, Trapezoid };

struct ReferenceConfig {
  ReferenceKind kind = ReferenceKind::Step;
  double slew_rate_max = 20.0 * kRadPerDeg;  //!< [rad/s]
  double slew_accel_max = 4.0 * kRadPerDeg;  //!< [rad/s²]
  SlewProfile profile = SlewProfile::Quintic;
};

//! True when the kind and profile are known and, for a slew, both limits are finite and
//! positive.
bool validReferenceConfig(const ReferenceConfig& config);

class ReferenceGenerator {
 public:
  void configure(const ReferenceConfig& config) { config_ = config; }

  //! Commands a target at time t_s [s] while the body is at q_now.
  void command(const Reference& target, const Quat& q_now, double t_s);

  //! The reference at time t_s [s]; a slew holds its end point once complete.
  Reference at(double t_s) const;

  //! KALCMANU's steering of `r`, at(t_s), for a platform aligned at q_NP: the desired gimbal
  //! angles of the path at each whole second of the slew, linearly interpolated in between (the
  //! DAP's increments), and q_ND their attitude; the rates stay at()'s.
  void steer(double t_s, const Quat& q_NP, Reference& r) const;

  double slewDuration() const { return duration_s_; }  //!< [s], 0 for a step

 private:
  //! Angle travelled along the axis at some time, and its first two derivatives.
  struct Travel {
    double angle;  //!< [rad] in [0, angle_]
    double rate;   //!< [rad/s]
    double accel;  //!< [rad/s²]
  };
  Travel travel(double elapsed_s) const;  //!< of the configured profile
  Travel quintic(double elapsed_s) const;
  Travel trapezoid(double elapsed_s) const;
  //! q_ND of the slew's path at `elapsed_s` [s] after its start (its end point after it).
  Quat pathAttitude(double elapsed_s) const;

  ReferenceConfig config_{};
  Reference target_{};
  Quat q_start_ = Quat::Identity();
  Vec3 axis_ = Vec3::UnitX();  //!< unit eigenaxis, same in the start frame and in D
  double angle_ = 0.0;         //!< [rad] total slew angle
  double t_start_s_ = 0.0;
  double duration_s_ = 0.0;
  double ramp_s_ = 0.0;  //!< [s] trapezoid: time at constant acceleration, each end
};

}  // namespace acs
