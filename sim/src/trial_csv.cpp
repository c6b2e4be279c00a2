#include "acs/sim/trial_csv.hpp"

#include <cstdio>

#include "acs/so3.hpp"

namespace acs::sim {

std::string exact(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

namespace {
std::string joined(std::initializer_list<double> values) {
  std::string s;
  for (double v : values) {
    s += ',';
    s += exact(v);
  }
  return s;
}
std::string eulerDegColumns(const Quat& q) {
  const Euler321 e = toEuler321(q);
  return joined({e.roll * kDegPerRad, e.pitch * kDegPerRad, e.yaw * kDegPerRad});
}
}  // namespace

TrialCsvWriter::TrialCsvWriter(std::ostream& out, const Quat& q_ND, const char* extra_header)
    : out_(out),
      q_ND_(q_ND),
      q_d_columns_(joined({q_ND.w(), q_ND.x(), q_ND.y(), q_ND.z()})),
      euler_d_columns_(eulerDegColumns(q_ND)) {
  out_ << "t,step,qw,qx,qy,qz,wx,wy,wz,ux,uy,uz,qdw,qdx,qdy,qdz,roll_deg,pitch_deg,yaw_deg,"
          "roll_d_deg,pitch_d_deg,yaw_d_deg,error_deg"
       << extra_header << '\n';
}

void TrialCsvWriter::row(const StateIn& s, const Vec3& u, const std::string& extra) {
  const Quat& q = s.q_NB;
  const Vec3& w = s.omega_BN_B;
  out_ << exact(s.t_s) << ',' << s.step
       << joined({q.w(), q.x(), q.y(), q.z(), w.x(), w.y(), w.z(), u.x(), u.y(), u.z()})
       << q_d_columns_ << eulerDegColumns(q) << euler_d_columns_
       << joined({angleBetween(q, q_ND_) * kDegPerRad}) << extra << '\n';
}

}  // namespace acs::sim
