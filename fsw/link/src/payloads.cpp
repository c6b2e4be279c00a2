#include "acs/link/payloads.hpp"

#include <cstring>

namespace acs::link {

void Writer::le(std::uint64_t value, std::size_t bytes) {
  if (!ok_ || capacity_ - size_ < bytes) {
    ok_ = false;
    return;
  }
  for (std::size_t i = 0; i < bytes; ++i) {
    buffer_[size_++] = static_cast<std::uint8_t>(value >> (8 * i));
  }
}

void Writer::f64(double v) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &v, sizeof bits);
  u64(bits);
}

void Writer::vec3(const Vec3& v) {
  for (int i = 0; i < 3; ++i) {
    f64(v[i]);
  }
}

void Writer::quat(const Quat& q) {
  f64(q.w());
  f64(q.x());
  f64(q.y());
  f64(q.z());
}

std::uint64_t Reader::le(std::size_t bytes) {
  if (!ok_ || size_ - read_ < bytes) {
    ok_ = false;
    return 0;
  }
  std::uint64_t value = 0;
  for (std::size_t i = 0; i < bytes; ++i) {
    value |= static_cast<std::uint64_t>(data_[read_++]) << (8 * i);
  }
  return value;
}

double Reader::f64() {
  const std::uint64_t bits = u64();
  double v = 0.0;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}

Vec3 Reader::vec3() {
  Vec3 v;
  for (int i = 0; i < 3; ++i) {
    v[i] = f64();
  }
  return v;
}

Quat Reader::quat() {
  const double w = f64();
  const double x = f64();
  const double y = f64();
  const double z = f64();
  return Quat(w, x, y, z);
}

bool Reader::flag() {
  const std::uint8_t v = u8();
  if (v > 1) {
    ok_ = false;
  }
  return v == 1;
}

void put(Writer& w, const StateIn& m) {
  w.u32(m.run);
  w.u64(m.step);
  w.f64(m.t_s);
  w.quat(m.q_NB);
  w.vec3(m.omega_BN_B);
}

void get(Reader& r, StateIn& m) {
  m.run = r.u32();
  m.step = r.u64();
  m.t_s = r.f64();
  m.q_NB = r.quat();
  m.omega_BN_B = r.vec3();
}

void put(Writer& w, const ImuSample& m) {
  w.u32(m.run);
  w.u64(m.step);
  w.f64(m.t_s);
  w.i32(m.oga_cnt);
  w.i32(m.iga_cnt);
  w.i32(m.mga_cnt);
  w.u8(m.valid ? 1 : 0);
}

void get(Reader& r, ImuSample& m) {
  m.run = r.u32();
  m.step = r.u64();
  m.t_s = r.f64();
  m.oga_cnt = r.i32();
  m.iga_cnt = r.i32();
  m.mga_cnt = r.i32();
  m.valid = r.flag();
}

void put(Writer& w, const TargetIn& m) {
  w.u32(m.seq);
  w.quat(m.q_ND);
  w.vec3(m.omega_DN_D);
  w.vec3(m.omega_dot_DN_D);
}

void get(Reader& r, TargetIn& m) {
  m.seq = r.u32();
  m.q_ND = r.quat();
  m.omega_DN_D = r.vec3();
  m.omega_dot_DN_D = r.vec3();
}

void put(Writer& w, const TorqueOut& m) {
  w.u32(m.run);
  w.u64(m.step);
  w.vec3(m.torque_B);
}

void get(Reader& r, TorqueOut& m) {
  m.run = r.u32();
  m.step = r.u64();
  m.torque_B = r.vec3();
}

void put(Writer& w, const JetCommand& m) {
  w.u32(m.run);
  w.u64(m.step);
  for (const std::uint16_t ticks : m.on_ticks) {
    w.u16(ticks);
  }
}

void get(Reader& r, JetCommand& m) {
  m.run = r.u32();
  m.step = r.u64();
  for (std::uint16_t& ticks : m.on_ticks) {
    ticks = r.u16();
  }
}

void put(Writer& w, const CommandIn& m) {
  w.u32(m.seq);
  w.u16(m.opcode);
  for (const double a : m.args) {
    w.f64(a);
  }
}

void get(Reader& r, CommandIn& m) {
  m.seq = r.u32();
  m.opcode = r.u16();
  for (double& a : m.args) {
    a = r.f64();
  }
}

void put(Writer& w, const CommandResponse& m) {
  w.u32(m.run);
  w.u64(m.step);
  w.u32(m.seq);
  w.u16(m.opcode);
  w.u8(static_cast<std::uint8_t>(m.status));
  w.u8(m.argument);
}

void get(Reader& r, CommandResponse& m) {
  m.run = r.u32();
  m.step = r.u64();
  m.seq = r.u32();
  m.opcode = r.u16();
  m.status = r.enumeration(CommandStatus::Duplicate);
  m.argument = r.u8();
}

void put(Writer& w, const EventRecord& m) {
  w.u32(m.run);
  w.u64(m.step);
  w.u16(m.id);
  w.u8(static_cast<std::uint8_t>(m.severity));
  for (const double v : m.values) {
    w.f64(v);
  }
}

void get(Reader& r, EventRecord& m) {
  m.run = r.u32();
  m.step = r.u64();
  m.id = r.u16();
  m.severity = r.enumeration(Severity::Fatal);
  for (double& v : m.values) {
    v = r.f64();
  }
}

void put(Writer& w, const Telemetry& m) {
  w.u32(m.run);
  w.u64(m.step);
  w.u8(static_cast<std::uint8_t>(m.mode));
  w.u32(m.faults);
  w.vec3(m.attitude_error);
  w.vec3(m.rate_error);
  w.f64(m.error_angle);
  w.vec3(m.torque_B);
  w.u32(m.rejected_states);
  w.u32(m.rejected_targets);
  w.u32(m.stale_steps);
  w.vec3(m.omega_est_B);
  w.u16(m.jets_on);
  w.u32(m.jet_firings);
  w.u32(m.commands_accepted);
  w.u32(m.commands_rejected);
}

void get(Reader& r, Telemetry& m) {
  m.run = r.u32();
  m.step = r.u64();
  m.mode = r.enumeration(Mode::Safe);
  m.faults = r.u32();
  m.attitude_error = r.vec3();
  m.rate_error = r.vec3();
  m.error_angle = r.f64();
  m.torque_B = r.vec3();
  m.rejected_states = r.u32();
  m.rejected_targets = r.u32();
  m.stale_steps = r.u32();
  m.omega_est_B = r.vec3();
  m.jets_on = r.u16();
  m.jet_firings = r.u32();
  m.commands_accepted = r.u32();
  m.commands_rejected = r.u32();
}

void put(Writer& w, const ComponentConfig& m) {
  const ControllerConfig& c = m.controller;
  w.u8(static_cast<std::uint8_t>(c.error));
  w.u8(c.feedback_linearization ? 1 : 0);
  w.u8(static_cast<std::uint8_t>(c.design_inertia));
  w.u8(static_cast<std::uint8_t>(c.gains));
  w.f64(c.k_q);
  w.f64(c.k_w);
  w.u8(c.torque_limited ? 1 : 0);
  w.vec3(c.torque_limit_B);
  const ReferenceConfig& ref = m.reference;
  w.u8(static_cast<std::uint8_t>(ref.kind));
  w.f64(ref.slew_rate_max);
  w.f64(ref.slew_accel_max);
  w.u8(static_cast<std::uint8_t>(ref.profile));
  w.quat(m.csm.q_NP);
  const RateObserverConfig& o = m.csm.observer;
  w.u8(static_cast<std::uint8_t>(o.design_inertia));
  w.f64(o.omega_n);
  w.f64(o.zeta);
  w.f64(o.period_s);
  w.u8(static_cast<std::uint8_t>(m.csm.jets.roll_quads));
  w.f64(m.csm.jets.deadband_Nm);
}

void get(Reader& r, ComponentConfig& m) {
  ControllerConfig& c = m.controller;
  c.error = r.enumeration(ErrorKind::Manifold);
  c.feedback_linearization = r.flag();
  c.design_inertia = r.enumeration(DesignInertia::Full);
  c.gains = r.enumeration(GainShape::Inertia);
  c.k_q = r.f64();
  c.k_w = r.f64();
  c.torque_limited = r.flag();
  c.torque_limit_B = r.vec3();
  ReferenceConfig& ref = m.reference;
  ref.kind = r.enumeration(ReferenceKind::Slew);
  ref.slew_rate_max = r.f64();
  ref.slew_accel_max = r.f64();
  ref.profile = r.enumeration(SlewProfile::Trapezoid);
  m.csm.q_NP = r.quat();
  RateObserverConfig& o = m.csm.observer;
  o.design_inertia = r.enumeration(DesignInertia::Full);
  o.omega_n = r.f64();
  o.zeta = r.f64();
  o.period_s = r.f64();
  m.csm.jets.roll_quads = r.enumeration(RollQuads::BD);
  m.csm.jets.deadband_Nm = r.f64();
}

void put(Writer& w, const ConfigureRequest& m) {
  w.u8(static_cast<std::uint8_t>(m.vehicle));
  put(w, m.config);
}

void get(Reader& r, ConfigureRequest& m) {
  m.vehicle = r.enumeration(Vehicle::Csm);
  get(r, m.config);
}

void put(Writer& w, const ConfigureAnswer& m) { w.u8(static_cast<std::uint8_t>(m.status)); }

void get(Reader& r, ConfigureAnswer& m) { m.status = r.enumeration(Status::InvalidVehicle); }

}  // namespace acs::link
