#include "acs/bus/wire.hpp"

namespace acs::bus {

namespace {
Vector3 vec(const Vec3& v) {
  Vector3 w;
  w.x(v.x());
  w.y(v.y());
  w.z(v.z());
  return w;
}
Vec3 vec(const Vector3& w) { return Vec3(w.x(), w.y(), w.z()); }
Quaternion quat(const Quat& q) {
  Quaternion w;
  w.w(q.w());
  w.x(q.x());
  w.y(q.y());
  w.z(q.z());
  return w;
}
Quat quat(const Quaternion& w) { return Quat(w.w(), w.x(), w.y(), w.z()); }
}  // namespace

AttitudeState toWire(const StateIn& s) {
  AttitudeState w;
  w.run(s.run);
  w.step(s.step);
  w.time(s.t_s);
  w.q(quat(s.q_NB));
  w.omega(vec(s.omega_BN_B));
  return w;
}

StateIn fromWire(const AttitudeState& w) {
  StateIn s;
  s.run = w.run();
  s.step = w.step();
  s.t_s = w.time();
  s.q_NB = quat(w.q());
  s.omega_BN_B = vec(w.omega());
  return s;
}

TorqueCommand toWire(const TorqueOut& t) {
  TorqueCommand w;
  w.run(t.run);
  w.step(t.step);
  w.torque(vec(t.torque_B));
  return w;
}

TorqueOut fromWire(const TorqueCommand& w) {
  TorqueOut t;
  t.run = w.run();
  t.step = w.step();
  t.torque_B = vec(w.torque());
  return t;
}

AttitudeTarget toWire(const TargetIn& t) {
  AttitudeTarget w;
  w.seq(t.seq);
  w.q_d(quat(t.q_ND));
  w.omega_d(vec(t.omega_DN_D));
  w.omega_dot_d(vec(t.omega_dot_DN_D));
  return w;
}

TargetIn fromWire(const AttitudeTarget& w) {
  TargetIn t;
  t.seq = w.seq();
  t.q_ND = quat(w.q_d());
  t.omega_DN_D = vec(w.omega_d());
  t.omega_dot_DN_D = vec(w.omega_dot_d());
  return t;
}

AcsTelemetry toWire(const Telemetry& t) {
  AcsTelemetry w;
  w.run(t.run);
  w.step(t.step);
  w.mode(static_cast<uint8_t>(t.mode));
  w.faults(t.faults);
  w.attitude_error(vec(t.attitude_error));
  w.rate_error(vec(t.rate_error));
  w.error_angle(t.error_angle);
  w.torque(vec(t.torque_B));
  w.rejected_states(t.rejected_states);
  w.rejected_targets(t.rejected_targets);
  w.stale_steps(t.stale_steps);
  return w;
}

Telemetry fromWire(const AcsTelemetry& w) {
  Telemetry t;
  t.run = w.run();
  t.step = w.step();
  t.mode = static_cast<Mode>(w.mode());
  t.faults = w.faults();
  t.attitude_error = vec(w.attitude_error());
  t.rate_error = vec(w.rate_error());
  t.error_angle = w.error_angle();
  t.torque_B = vec(w.torque());
  t.rejected_states = w.rejected_states();
  t.rejected_targets = w.rejected_targets();
  t.stale_steps = w.stale_steps();
  return t;
}

}  // namespace acs::bus
