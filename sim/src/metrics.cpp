#include "acs/sim/metrics.hpp"

#include <algorithm>
#include <cmath>

#include "acs/so3.hpp"

namespace acs::sim {

namespace {
constexpr double kSettleFraction = 0.02;
}

// The arc is p(s) = cos(s) e1 + sin(s) e2, s in [0, Ω], on the great circle through q_0 and
// q_d (q_d's sign chosen for the short arc).
GeodesicArc::GeodesicArc(const Quat& q_0, const Quat& q_d_any)
    : e1(q_0.coeffs()),
      d(e1.dot(q_d_any.coeffs()) < 0.0 ? Eigen::Vector4d(-q_d_any.coeffs()) : q_d_any.coeffs()) {
  const Eigen::Vector4d perp = d - e1.dot(d) * e1;
  const double perp_norm = perp.norm();
  point = perp_norm < 1e-15;  // start equals target
  if (!point) {
    e2 = perp / perp_norm;
    omega = std::atan2(perp_norm, e1.dot(d));
  }
}

double deviationFromArc(const Quat& q, const GeodesicArc& arc) {
  // |p(s)·q| = r |cos(s - s*)| peaks where s ≡ s* (mod π); otherwise the end point with the
  // larger |p·q| is closest.
  const Eigen::Vector4d& x = q.coeffs();
  // Rotation angle between x and a unit p, either sign: twice their angle φ on S³, with
  // φ/2 = atan2(|x − p|, |x + p|), well conditioned near zero too.
  const auto angleTo = [&x](const Eigen::Vector4d& p) {
    const Eigen::Vector4d sp = p.dot(x) < 0.0 ? Eigen::Vector4d(-p) : p;
    return 4.0 * std::atan2((x - sp).norm(), (x + sp).norm());
  };
  if (arc.point) {
    return angleTo(arc.e1);
  }
  double s = std::atan2(x.dot(arc.e2), x.dot(arc.e1));
  if (s < 0.0) {
    s += kPi;  // |cos| has period π
  }
  if (s > arc.omega) {
    return angleTo(std::fabs(x.dot(arc.d)) > std::fabs(x.dot(arc.e1)) ? arc.d : arc.e1);
  }
  return angleTo(std::cos(s) * arc.e1 + std::sin(s) * arc.e2);
}

double deviationFromArc(const Quat& q, const Quat& q_0, const Quat& q_d) {
  return deviationFromArc(q, GeodesicArc(q_0, q_d));
}

MetricsAccumulator::MetricsAccumulator(const Quat& q_0, const Quat& q_ND, double h_s)
    : arc_(q_0, q_ND),
      q_ND_(q_ND),
      h_s_(h_s),
      initial_angle_(angleBetween(q_0, q_ND)),
      threshold_(kSettleFraction * initial_angle_) {}

void MetricsAccumulator::add(double t_s, const Quat& q, const Vec3& omega, const Vec3& u,
                             bool last) {
  const double error = angleBetween(q, q_ND_);
  const double rate = omega.norm();
  const double torque = u.norm();
  if (rows_ > 0) {
    path_ += 0.5 * (rate + prev_rate_) * (t_s - prev_t_s_);
  }
  // settle: the first row from which the error stays below the threshold to the end.
  if (!(error < threshold_)) {
    settled_ = false;
  } else if (!settled_) {
    settled_ = true;
    settle_s_ = t_s;
  }
  max_deviation_ = std::max(max_deviation_, deviationFromArc(q, arc_));
  peak_torque_ = std::max(peak_torque_, torque);
  if (!last) {
    effort_ += torque * torque * h_s_;
  }
  last_error_ = error;
  prev_rate_ = rate;
  prev_t_s_ = t_s;
  ++rows_;
}

Metrics MetricsAccumulator::result() const {
  Metrics m;
  m.initial_angle_deg = initial_angle_ * kDegPerRad;
  m.final_error_deg = last_error_ * kDegPerRad;
  if (settled_) {
    m.settle_s = settle_s_;
  }
  if (initial_angle_ > 0.0) {
    m.path_ratio = path_ / initial_angle_;
  }
  m.max_deviation_deg = max_deviation_ * kDegPerRad;
  m.peak_torque_Nm = peak_torque_;
  m.effort = effort_;
  return m;
}

}  // namespace acs::sim
