#include "acs/so3.hpp"

#include <cmath>

namespace acs {

namespace {
// Below these the Taylor forms are exact to rounding and avoid dividing by a tiny angle.
constexpr double kExpTaylorAngle = 1e-4;  //!< [rad] next term ~ theta^6 / 46080
constexpr double kLogTaylorNorm = 1e-5;   //!< |v|; next term ~ |v|^4 / 5
constexpr double kGimbalLockSine = 1.0 - 1e-12;
}  // namespace

Quat Exp(const Vec3& phi) {
  const double theta2 = phi.squaredNorm();
  const double theta = std::sqrt(theta2);
  double w = 0.0;
  double k = 0.0;  // sin(theta/2) / theta
  if (theta < kExpTaylorAngle) {
    w = 1.0 - theta2 / 8.0 + theta2 * theta2 / 384.0;
    k = 0.5 - theta2 / 48.0 + theta2 * theta2 / 3840.0;
  } else {
    w = std::cos(0.5 * theta);
    k = std::sin(0.5 * theta) / theta;
  }
  return Quat(w, k * phi.x(), k * phi.y(), k * phi.z());
}

Vec3 Log(const Quat& q) {
  // q and -q are one attitude: take the representative with w >= 0, so |Log| <= pi. At a
  // half turn (w = 0) pick the v whose first non-zero component is positive, so that
  // Log(q) = Log(-q) holds there too.
  const Vec3& u = q.vec();
  const double lead = u.x() != 0.0 ? u.x() : (u.y() != 0.0 ? u.y() : u.z());
  const double sign = (q.w() < 0.0 || (q.w() == 0.0 && lead < 0.0)) ? -1.0 : 1.0;
  const double w = sign * q.w();
  const Vec3 v = sign * q.vec();
  const double n2 = v.squaredNorm();
  const double n = std::sqrt(n2);
  if (n < kLogTaylorNorm) {
    return (2.0 / w) * (1.0 - n2 / (3.0 * w * w)) * v;
  }
  return (2.0 * std::atan2(n, w) / n) * v;
}

Vec3 minus(const Quat& q, const Quat& q_d) { return Log(q_d.conjugate() * q); }

double angleBetween(const Quat& a, const Quat& b) { return minus(a, b).norm(); }

double wrap(double angle) {
  if (angle > -kPi && angle <= kPi) {
    return angle;  // what remainder gives here, without its cost (atan2 and asin land here)
  }
  const double r = std::remainder(angle, 2.0 * kPi);  // in [-pi, pi]
  return r <= -kPi ? r + 2.0 * kPi : r;
}

Euler321 toEuler321(const Quat& q) {
  const double w = q.w();
  const double x = q.x();
  const double y = q.y();
  const double z = q.z();
  const double s = 2.0 * (w * y - x * z);
  if (std::fabs(s) >= kGimbalLockSine) {
    // Only yaw - roll is observable at lock: roll = 0 and R = Rz(yaw) Ry(+-pi/2).
    const double yaw = std::atan2(2.0 * (w * z - x * y), 1.0 - 2.0 * (x * x + z * z));
    return Euler321{0.0, std::copysign(kPi / 2.0, s), wrap(yaw)};
  }
  const double roll = std::atan2(2.0 * (w * x + y * z), 1.0 - 2.0 * (x * x + y * y));
  const double yaw = std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
  return Euler321{wrap(roll), std::asin(s), wrap(yaw)};
}

Quat fromEuler321(const Euler321& e) {
  const double cr = std::cos(0.5 * e.roll);
  const double sr = std::sin(0.5 * e.roll);
  const double cp = std::cos(0.5 * e.pitch);
  const double sp = std::sin(0.5 * e.pitch);
  const double cy = std::cos(0.5 * e.yaw);
  const double sy = std::sin(0.5 * e.yaw);
  return Quat(cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy,
              cr * cp * sy - sr * sp * cy);
}

Gimbal231 toGimbal231(const Quat& q) {
  const double w = q.w();
  const double x = q.x();
  const double y = q.y();
  const double z = q.z();
  const double s = 2.0 * (x * y + w * z);  // R(1,0) = sin(middle)
  if (std::fabs(s) >= kGimbalLockSine) {
    // Only inner ± outer is observable at lock: outer = 0, R(0,2) and R(2,2) give inner.
    const double inner = std::atan2(2.0 * (x * z + w * y), 1.0 - 2.0 * (x * x + y * y));
    return Gimbal231{wrap(inner), std::copysign(kPi / 2.0, s), 0.0};
  }
  const double inner = std::atan2(-2.0 * (x * z - w * y), 1.0 - 2.0 * (y * y + z * z));
  const double outer = std::atan2(-2.0 * (y * z - w * x), 1.0 - 2.0 * (x * x + z * z));
  return Gimbal231{wrap(inner), std::asin(s), wrap(outer)};
}

Quat fromGimbal231(const Gimbal231& g) {
  const Quat inner(std::cos(0.5 * g.inner), 0.0, std::sin(0.5 * g.inner), 0.0);
  const Quat middle(std::cos(0.5 * g.middle), 0.0, 0.0, std::sin(0.5 * g.middle));
  const Quat outer(std::cos(0.5 * g.outer), std::sin(0.5 * g.outer), 0.0, 0.0);
  return inner * middle * outer;
}

Mat3 skew(const Vec3& a) {
  Mat3 m;
  m << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return m;
}

}  // namespace acs
