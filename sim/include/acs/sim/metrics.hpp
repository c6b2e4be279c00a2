// Trial metrics (sim/README.md, "Metrics"), accumulated row by row so a sweep needs no stored
// trajectory.
#pragma once

#include <cstdint>
#include <optional>

#include "acs/eigen.hpp"

namespace acs::sim {

struct Metrics {
  double initial_angle_deg = 0.0;
  double final_error_deg = 0.0;
  std::optional<double> settle_s;    //!< empty if it never stays below 2 % of the initial angle
  std::optional<double> path_ratio;  //!< empty for a zero initial angle
  double max_deviation_deg = 0.0;
  double peak_torque_Nm = 0.0;
  double effort = 0.0;  //!< [N²·m²·s]
};

//! The short geodesic arc from q_0 to q_d on S³, in the frame deviationFromArc needs; built
//! once per trial, not once per row.
struct GeodesicArc {
  GeodesicArc(const Quat& q_0, const Quat& q_d);
  Eigen::Vector4d e1;                            //!< q_0
  Eigen::Vector4d d;                             //!< q_d, the sign of the short arc
  Eigen::Vector4d e2 = Eigen::Vector4d::Zero();  //!< unit, ⟂ e1, in the plane of e1 and d
  double omega = 0.0;                            //!< the arc's length on S³ [rad]
  bool point = false;                            //!< q_0 = ±q_d: the arc is a point
};

//! Closest-point angle [rad] from q to the arc.
double deviationFromArc(const Quat& q, const GeodesicArc& arc);

//! Closest-point angle [rad] from q to the short geodesic arc from q_0 to q_d on S³.
double deviationFromArc(const Quat& q, const Quat& q_0, const Quat& q_d);

class MetricsAccumulator {
 public:
  MetricsAccumulator(const Quat& q_0, const Quat& q_ND, double h_s);

  //! Row k at t_k: the state, and the torque commanded from it (applied only if k < N).
  void add(double t_s, const Quat& q_NB, const Vec3& omega_BN_B, const Vec3& torque_B, bool last);

  Metrics result() const;

 private:
  GeodesicArc arc_;
  Quat q_ND_;
  double h_s_;
  double initial_angle_;  //!< [rad]
  double threshold_;      //!< [rad] 2 % of the initial angle
  std::uint64_t rows_ = 0;
  double last_error_ = 0.0;  //!< [rad]
  double prev_rate_ = 0.0;   //!< [rad/s] |ω| of the previous row
  double prev_t_s_ = 0.0;
  double path_ = 0.0;  //!< [rad] ∫|ω| dt
  bool settled_ = false;
  double settle_s_ = 0.0;
  double max_deviation_ = 0.0;
  double peak_torque_ = 0.0;
  double effort_ = 0.0;
};

}  // namespace acs::sim
