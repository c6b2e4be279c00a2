#include "acs/bus/wire.hpp"

namespace acs::bus {

wire::Vector3 toWire(const Vec3& v) {
  wire::Vector3 w;
  w.x(v.x());
  w.y(v.y());
  w.z(v.z());
  return w;
}
Vec3 fromWire(const wire::Vector3& w) { return Vec3(w.x(), w.y(), w.z()); }
wire::Quaternion toWire(const Quat& q) {
  wire::Quaternion w;
  w.w(q.w());
  w.x(q.x());
  w.y(q.y());
  w.z(q.z());
  return w;
}
Quat fromWire(const wire::Quaternion& w) { return Quat(w.w(), w.x(), w.y(), w.z()); }

wire::AttitudeState toWire(const StateIn& s) {
  wire::AttitudeState w;
  w.run(s.run);
  w.step(s.step);
  w.t_s(s.t_s);
  w.q_NB(toWire(s.q_NB));
  w.omega_BN_B(toWire(s.omega_BN_B));
  return w;
}

StateIn fromWire(const wire::AttitudeState& w) {
  StateIn s;
  s.run = w.run();
  s.step = w.step();
  s.t_s = w.t_s();
  s.q_NB = fromWire(w.q_NB());
  s.omega_BN_B = fromWire(w.omega_BN_B());
  return s;
}

wire::TorqueCommand toWire(const TorqueOut& t, std::uint64_t config_digest) {
  wire::TorqueCommand w;
  w.run(t.run);
  w.step(t.step);
  w.torque_B(toWire(t.torque_B));
  w.config_digest(config_digest);
  return w;
}

TorqueOut fromWire(const wire::TorqueCommand& w) {
  TorqueOut t;
  t.run = w.run();
  t.step = w.step();
  t.torque_B = fromWire(w.torque_B());
  return t;
}

wire::ImuCounts toWire(const ImuSample& s) {
  wire::ImuCounts w;
  w.run(s.run);
  w.step(s.step);
  w.t_s(s.t_s);
  w.oga_cnt(s.oga_cnt);
  w.iga_cnt(s.iga_cnt);
  w.mga_cnt(s.mga_cnt);
  w.valid(s.valid);
  return w;
}

ImuSample fromWire(const wire::ImuCounts& w) {
  ImuSample s;
  s.run = w.run();
  s.step = w.step();
  s.t_s = w.t_s();
  s.oga_cnt = w.oga_cnt();
  s.iga_cnt = w.iga_cnt();
  s.mga_cnt = w.mga_cnt();
  s.valid = w.valid();
  return s;
}

wire::JetOnTimes toWire(const JetCommand& j, std::uint64_t config_digest) {
  wire::JetOnTimes w;
  w.run(j.run);
  w.step(j.step);
  w.on_ticks(j.on_ticks);
  w.config_digest(config_digest);
  return w;
}

JetCommand fromWire(const wire::JetOnTimes& w) {
  JetCommand j;
  j.run = w.run();
  j.step = w.step();
  j.on_ticks = w.on_ticks();
  return j;
}

wire::AttitudeTarget toWire(const TargetIn& t) {
  wire::AttitudeTarget w;
  w.seq(t.seq);
  w.q_ND(toWire(t.q_ND));
  w.omega_DN_D(toWire(t.omega_DN_D));
  w.omega_dot_DN_D(toWire(t.omega_dot_DN_D));
  return w;
}

TargetIn fromWire(const wire::AttitudeTarget& w) {
  TargetIn t;
  t.seq = w.seq();
  t.q_ND = fromWire(w.q_ND());
  t.omega_DN_D = fromWire(w.omega_DN_D());
  t.omega_dot_DN_D = fromWire(w.omega_dot_DN_D());
  return t;
}

wire::AcsTelemetry toWire(const Telemetry& t) {
  wire::AcsTelemetry w;
  w.run(t.run);
  w.step(t.step);
  w.mode(static_cast<uint8_t>(t.mode));
  w.faults(t.faults);
  w.attitude_error(toWire(t.attitude_error));
  w.rate_error(toWire(t.rate_error));
  w.error_angle(t.error_angle);
  w.torque_B(toWire(t.torque_B));
  w.rejected_states(t.rejected_states);
  w.rejected_targets(t.rejected_targets);
  w.stale_steps(t.stale_steps);
  w.omega_est_B(toWire(t.omega_est_B));
  w.jets_on(t.jets_on);
  w.jet_firings(t.jet_firings);
  w.commands_accepted(t.commands_accepted);
  w.commands_rejected(t.commands_rejected);
  w.law_valid(t.law_valid);
  return w;
}

Telemetry fromWire(const wire::AcsTelemetry& w) {
  Telemetry t;
  t.run = w.run();
  t.step = w.step();
  t.mode = static_cast<Mode>(w.mode());
  t.faults = w.faults();
  t.attitude_error = fromWire(w.attitude_error());
  t.rate_error = fromWire(w.rate_error());
  t.error_angle = w.error_angle();
  t.torque_B = fromWire(w.torque_B());
  t.rejected_states = w.rejected_states();
  t.rejected_targets = w.rejected_targets();
  t.stale_steps = w.stale_steps();
  t.omega_est_B = fromWire(w.omega_est_B());
  t.jets_on = w.jets_on();
  t.jet_firings = w.jet_firings();
  t.commands_accepted = w.commands_accepted();
  t.commands_rejected = w.commands_rejected();
  t.law_valid = w.law_valid();
  return t;
}

wire::Command toWire(const CommandIn& c) {
  wire::Command w;
  w.seq(c.seq);
  w.opcode(c.opcode);
  w.args(c.args);
  return w;
}

CommandIn fromWire(const wire::Command& w) {
  CommandIn c;
  c.seq = w.seq();
  c.opcode = w.opcode();
  c.args = w.args();
  return c;
}

wire::AcsCommandResponse toWire(const CommandResponse& r) {
  wire::AcsCommandResponse w;
  w.run(r.run);
  w.step(r.step);
  w.seq(r.seq);
  w.opcode(r.opcode);
  w.status(static_cast<uint8_t>(r.status));
  w.argument(r.argument);
  return w;
}

CommandResponse fromWire(const wire::AcsCommandResponse& w) {
  CommandResponse r;
  r.run = w.run();
  r.step = w.step();
  r.seq = w.seq();
  r.opcode = w.opcode();
  r.status = static_cast<CommandStatus>(w.status());
  r.argument = w.argument();
  return r;
}

wire::Event toWire(const EventRecord& e) {
  wire::Event w;
  w.run(e.run);
  w.step(e.step);
  w.id(e.id);
  w.severity(static_cast<uint8_t>(e.severity));
  w.values(e.values);
  return w;
}

EventRecord fromWire(const wire::Event& w) {
  EventRecord e;
  e.run = w.run();
  e.step = w.step();
  e.id = w.id();
  e.severity = static_cast<Severity>(w.severity());
  e.values = w.values();
  return e;
}

}  // namespace acs::bus
