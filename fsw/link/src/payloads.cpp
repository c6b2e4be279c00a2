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

void Reader::f64(double& v) {
  const std::uint64_t bits = le(8);
  std::memcpy(&v, &bits, sizeof v);
}

void Reader::vec3(Vec3& v) {
  for (int i = 0; i < 3; ++i) {
    f64(v[i]);
  }
}

void Reader::quat(Quat& q) {
  double w = 0.0;
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  f64(w);
  f64(x);
  f64(y);
  f64(z);
  q = Quat(w, x, y, z);
}

void Reader::flag(bool& v) {
  const std::uint64_t raw = le(1);
  ok_ = ok_ && raw <= 1;
  v = raw == 1;
}

void Reader::count(std::size_t& n, std::size_t max) {
  n = static_cast<std::size_t>(le(1));
  ok_ = ok_ && n <= max;
  n = ok_ ? n : 0;
}

template <class Io>
void fields(Io& io, StateIn& m) {
  io.u32(m.run);
  io.u64(m.step);
  io.f64(m.t_s);
  io.quat(m.q_NB);
  io.vec3(m.omega_BN_B);
}

template <class Io>
void fields(Io& io, ImuSample& m) {
  io.u32(m.run);
  io.u64(m.step);
  io.f64(m.t_s);
  io.i32(m.oga_cnt);
  io.i32(m.iga_cnt);
  io.i32(m.mga_cnt);
  io.flag(m.valid);
}

template <class Io>
void fields(Io& io, TargetIn& m) {
  io.u32(m.seq);
  io.quat(m.q_ND);
  io.vec3(m.omega_DN_D);
  io.vec3(m.omega_dot_DN_D);
}

template <class Io>
void fields(Io& io, TorqueOut& m) {
  io.u32(m.run);
  io.u64(m.step);
  io.vec3(m.torque_B);
}

template <class Io>
void fields(Io& io, JetCommand& m) {
  io.u32(m.run);
  io.u64(m.step);
  for (std::uint16_t& ticks : m.on_ticks) {
    io.u16(ticks);
  }
}

template <class Io>
void fields(Io& io, CommandIn& m) {
  io.u32(m.seq);
  io.u16(m.opcode);
  for (double& a : m.args) {
    io.f64(a);
  }
}

template <class Io>
void fields(Io& io, CommandResponse& m) {
  io.u32(m.run);
  io.u64(m.step);
  io.u32(m.seq);
  io.u16(m.opcode);
  io.enumeration(m.status, CommandStatus::Duplicate);
  io.u8(m.argument);
}

template <class Io>
void fields(Io& io, EventRecord& m) {
  io.u32(m.run);
  io.u64(m.step);
  io.u16(m.id);
  io.enumeration(m.severity, Severity::Fatal);
  for (double& v : m.values) {
    io.f64(v);
  }
}

template <class Io>
void fields(Io& io, Telemetry& m) {
  io.u32(m.run);
  io.u64(m.step);
  io.enumeration(m.mode, Mode::Safe);
  io.u32(m.faults);
  io.vec3(m.attitude_error);
  io.vec3(m.rate_error);
  io.f64(m.error_angle);
  io.vec3(m.torque_B);
  io.u32(m.rejected_states);
  io.u32(m.rejected_targets);
  io.u32(m.stale_steps);
  io.vec3(m.omega_est_B);
  io.u16(m.jets_on);
  io.u32(m.jet_firings);
  io.u32(m.commands_accepted);
  io.u32(m.commands_rejected);
}

template <class Io>
void fields(Io& io, ComponentConfig& m) {
  ControllerConfig& c = m.controller;
  io.enumeration(c.error, ErrorKind::Manifold);
  io.flag(c.feedback_linearization);
  io.enumeration(c.design_inertia, DesignInertia::Full);
  io.enumeration(c.gains, GainShape::Inertia);
  io.f64(c.k_q);
  io.f64(c.k_w);
  io.flag(c.torque_limited);
  io.vec3(c.torque_limit_B);
  ReferenceConfig& ref = m.reference;
  io.enumeration(ref.kind, ReferenceKind::Slew);
  io.f64(ref.slew_rate_max);
  io.f64(ref.slew_accel_max);
  io.enumeration(ref.profile, SlewProfile::Trapezoid);
  io.quat(m.csm.q_NP);
  RateObserverConfig& o = m.csm.observer;
  io.enumeration(o.design_inertia, DesignInertia::Full);
  io.f64(o.omega_n);
  io.f64(o.zeta);
  io.f64(o.period_s);
  io.enumeration(m.csm.jets.roll_quads, RollQuads::BD);
  io.f64(m.csm.jets.deadband_Nm);
}

template <class Io>
void fields(Io& io, ConfigureRequest& m) {
  io.enumeration(m.vehicle, Vehicle::Csm);
  fields(io, m.config);
}

template <class Io>
void fields(Io& io, ConfigureAnswer& m) {
  io.enumeration(m.status, Status::InvalidVehicle);
}

template void fields(Writer& io, StateIn& m);
template void fields(Writer& io, ImuSample& m);
template void fields(Writer& io, TargetIn& m);
template void fields(Writer& io, TorqueOut& m);
template void fields(Writer& io, JetCommand& m);
template void fields(Writer& io, CommandIn& m);
template void fields(Writer& io, CommandResponse& m);
template void fields(Writer& io, EventRecord& m);
template void fields(Writer& io, Telemetry& m);
template void fields(Writer& io, ComponentConfig& m);
template void fields(Writer& io, ConfigureRequest& m);
template void fields(Writer& io, ConfigureAnswer& m);
template void fields(Reader& io, StateIn& m);
template void fields(Reader& io, ImuSample& m);
template void fields(Reader& io, TargetIn& m);
template void fields(Reader& io, TorqueOut& m);
template void fields(Reader& io, JetCommand& m);
template void fields(Reader& io, CommandIn& m);
template void fields(Reader& io, CommandResponse& m);
template void fields(Reader& io, EventRecord& m);
template void fields(Reader& io, Telemetry& m);
template void fields(Reader& io, ComponentConfig& m);
template void fields(Reader& io, ConfigureRequest& m);
template void fields(Reader& io, ConfigureAnswer& m);

}  // namespace acs::link
