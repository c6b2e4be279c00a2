// The PD attitude law (fsw/README.md, "Control law"): u = -K_q e_q - K_w e_w + u_ff, then the
// optional limit; e_q the Euler-angle difference, the Log map, or the AGC's gimbal error.
#pragma once

#include <cstdint>

#include "acs/eigen.hpp"
#include "acs/so3.hpp"

namespace acs {

enum class ErrorKind : std::uint8_t { Euler, Manifold, Gimbal };
//! When the gimbal error's AMGB is evaluated again from the measured gimbal angles: once a
//! second, as the AGC did, or every period.
enum class AmgbRefresh : std::uint8_t { OneHz, Period };
enum class DesignInertia : std::uint8_t { Simplified, Full };
enum class GainShape : std::uint8_t { Scalar, Inertia };  //!< K = k·I or K = k·J_m

struct ControllerConfig {
  ErrorKind error = ErrorKind::Manifold;
  AmgbRefresh amgb_refresh = AmgbRefresh::OneHz;  //!< used by the gimbal kind
  bool feedback_linearization = true;
  DesignInertia design_inertia = DesignInertia::Simplified;
  GainShape gains = GainShape::Scalar;
  double k_q = 50000.0;   //!< [N·m/rad] (scalar) or [1/s²] (inertia: omega_n²)
  double k_w = 100000.0;  //!< [N·m·s/rad] (scalar) or [1/s] (inertia: 2·zeta·omega_n)
  bool torque_limited = false;
  Vec3 torque_limit_B = Vec3::Zero();  //!< [N·m] per body axis, used when torque_limited
};

//! The study's gains for a shape: scalar 5e4 / 1e5; inertia omega_n = 0.5 rad/s, zeta = 0.9.
ControllerConfig defaultControllerConfig(GainShape gains);

//! What the law tracks at one instant; rates are expressed in D.
struct Reference {
  Quat q_ND = Quat::Identity();
  Vec3 omega_DN_D = Vec3::Zero();      //!< [rad/s]
  Vec3 omega_dot_DN_D = Vec3::Zero();  //!< [rad/s²]
  Gimbal231 gimbal_PD{};               //!< [rad] the gimbal kind's desired gimbal angles
};

//! What the gimbal kind measures beyond the attitude: the IMU's gimbal angles from the CDU
//! counts, and the angles AMGB was last evaluated at.
struct GimbalInput {
  Gimbal231 measured{};  //!< [rad]
  Gimbal231 amgb_at{};   //!< [rad]
};

struct ControlOutput {
  Vec3 attitude_error = Vec3::Zero();  //!< [rad] e_q of the configured error kind
  Vec3 rate_error = Vec3::Zero();      //!< [rad/s] e_omega = omega - omega_r, in B
  double error_angle = 0.0;            //!< [rad] geodesic |q ⊖ q_d|, whatever the error kind
  Vec3 torque_B = Vec3::Zero();        //!< [N·m]
};

class AttitudeController {
 public:
  //! Takes a configuration that validControllerConfig accepted.
  void configure(const ControllerConfig& config);

  //! `gimbal` is read by the gimbal kind only.
  ControlOutput update(const Quat& q_NB, const Vec3& omega_BN_B, const Reference& ref,
                       const GimbalInput& gimbal = GimbalInput{}) const;

  //! Rate damping -K_w omega for SAFE mode.
  Vec3 rateDamping(const Vec3& omega_BN_B) const;

  const ControllerConfig& config() const { return config_; }

 private:
  Vec3 limit(const Vec3& u) const;

  ControllerConfig config_{};
  Mat3 J_m_ = Mat3::Identity();  //!< [kg·m²] design inertia
  Mat3 K_q_ = Mat3::Zero();
  Mat3 K_w_ = Mat3::Zero();
};

//! Bound on k_q and k_w: keeps every torque finite for the states and targets the component
//! accepts (fsw/README.md, "Validation and modes").
constexpr double kMaxGain = 1e12;

//! True when every field is in range: 0 < k <= kMaxGain, finite limits > 0 when used.
bool validControllerConfig(const ControllerConfig& config);

}  // namespace acs
