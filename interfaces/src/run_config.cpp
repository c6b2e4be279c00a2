#include "acs/bus/run_config.hpp"

#include <cmath>

#include "acs/rcs.hpp"

namespace acs::bus {

namespace {
constexpr double kMaxRateHz = 10000.0;  //!< the largest --rate any tool takes
constexpr std::size_t kReasonBytes = 240;

std::uint8_t octet(bool b) { return b ? 1 : 0; }
template <class E>
std::uint8_t octet(E e) {
  return static_cast<std::uint8_t>(e);
}

// "error kind 7 is not 0 euler or 1 manifold": a numbered setting out of its range.
std::string outOfRange(const char* setting, unsigned value, const char* allowed) {
  return std::string(setting) + " " + std::to_string(value) + " is not " + allowed;
}
}  // namespace

std::uint64_t digestOf(const RunConfig& c) {
  // The canonical encoding: every field after the run number, in the IDL's order, each in its
  // IDL size, little-endian (doubles as their IEEE-754 bits).
  const wire::RunConfig w = toWire(c);
  Fnv1a64 h;
  h.addLittleEndian(w.vehicle());
  h.addLittleEndian(octet(w.fsw_defaults()));
  h.addLittleEndian(w.error());
  h.addLittleEndian(octet(w.feedback_linearization()));
  h.addLittleEndian(w.design_inertia());
  h.addLittleEndian(w.gains());
  h.addLittleEndian(w.k_q());
  h.addLittleEndian(w.k_w());
  h.addLittleEndian(octet(w.torque_limited()));
  h.addLittleEndian(w.torque_limit_B().x());
  h.addLittleEndian(w.torque_limit_B().y());
  h.addLittleEndian(w.torque_limit_B().z());
  h.addLittleEndian(w.reference());
  h.addLittleEndian(w.slew_profile());
  h.addLittleEndian(w.slew_rate_max());
  h.addLittleEndian(w.slew_accel_max());
  h.addLittleEndian(w.q_NP().w());
  h.addLittleEndian(w.q_NP().x());
  h.addLittleEndian(w.q_NP().y());
  h.addLittleEndian(w.q_NP().z());
  h.addLittleEndian(w.rate_hz());
  h.addLittleEndian(w.last_step());
  h.addLittleEndian(w.script_commands());
  h.addLittleEndian(w.script_digest());
  return h.value();
}

void addToScriptDigest(Fnv1a64& digest, std::uint64_t step, const CommandIn& command) {
  digest.addLittleEndian(step);
  digest.addLittleEndian(command.seq);
  digest.addLittleEndian(command.opcode);
  for (const double a : command.args) {
    digest.addLittleEndian(a);
  }
}

wire::RunConfig toWire(const RunConfig& c) {
  const ControllerConfig& law = c.component.controller;
  const ReferenceConfig& ref = c.component.reference;
  wire::RunConfig w;
  w.run(c.run);
  w.vehicle(octet(c.vehicle));
  w.fsw_defaults(c.fsw_defaults);
  w.error(octet(law.error));
  w.feedback_linearization(law.feedback_linearization);
  w.design_inertia(octet(law.design_inertia));
  w.gains(octet(law.gains));
  w.k_q(law.k_q);
  w.k_w(law.k_w);
  w.torque_limited(law.torque_limited);
  w.torque_limit_B(toWire(law.torque_limit_B));
  w.reference(octet(ref.kind));
  w.slew_profile(octet(ref.profile));
  w.slew_rate_max(ref.slew_rate_max);
  w.slew_accel_max(ref.slew_accel_max);
  w.q_NP(toWire(c.component.csm.q_NP));
  w.rate_hz(c.rate_hz);
  w.last_step(c.last_step);
  w.script_commands(c.script_commands);
  w.script_digest(c.script_digest);
  return w;
}

std::string refusalOf(const wire::RunConfig& w, VehicleKind vehicle) {
  if (w.vehicle() > octet(VehicleKind::Csm)) {
    return outOfRange("vehicle", w.vehicle(), "0 ideal or 1 csm");
  }
  if (w.vehicle() != octet(vehicle)) {
    return std::string("the run is for the ") + vehicleName(static_cast<VehicleKind>(w.vehicle())) +
           " vehicle; this FSW flies the " + vehicleName(vehicle);
  }
  if (!(w.rate_hz() > 0.0 && w.rate_hz() <= kMaxRateHz)) {
    return "rate " + std::to_string(w.rate_hz()) + " Hz is not in (0, 10000]";
  }
  if (vehicle == VehicleKind::Csm && w.rate_hz() != 1.0 / rcs::kPeriod_s) {
    return "rate " + std::to_string(w.rate_hz()) + " Hz: the csm flies at 10 Hz (its DAP period)";
  }
  if (w.fsw_defaults()) {
    return {};  // the rest is the FSW's own
  }
  if (w.error() > 1) {
    return outOfRange("error kind", w.error(), "0 euler or 1 manifold");
  }
  if (w.design_inertia() > 1) {
    return outOfRange("design inertia", w.design_inertia(), "0 simplified or 1 full");
  }
  if (w.gains() > 1) {
    return outOfRange("gain shape", w.gains(), "0 scalar or 1 inertia");
  }
  if (w.reference() > 1) {
    return outOfRange("reference", w.reference(), "0 step or 1 slew");
  }
  if (w.slew_profile() > 1) {
    return outOfRange("slew profile", w.slew_profile(), "0 quintic or 1 trapezoid");
  }
  return {};
}

RunConfig fromWire(const wire::RunConfig& w) {
  RunConfig c;
  ControllerConfig& law = c.component.controller;
  ReferenceConfig& ref = c.component.reference;
  c.run = w.run();
  c.vehicle = static_cast<VehicleKind>(w.vehicle());
  c.fsw_defaults = w.fsw_defaults();
  law.error = static_cast<ErrorKind>(w.error());
  law.feedback_linearization = w.feedback_linearization();
  law.design_inertia = static_cast<DesignInertia>(w.design_inertia());
  law.gains = static_cast<GainShape>(w.gains());
  law.k_q = w.k_q();
  law.k_w = w.k_w();
  law.torque_limited = w.torque_limited();
  law.torque_limit_B = fromWire(w.torque_limit_B());
  ref.kind = static_cast<ReferenceKind>(w.reference());
  ref.profile = static_cast<SlewProfile>(w.slew_profile());
  ref.slew_rate_max = w.slew_rate_max();
  ref.slew_accel_max = w.slew_accel_max();
  c.component.csm.q_NP = fromWire(w.q_NP());
  c.rate_hz = w.rate_hz();
  c.last_step = w.last_step();
  c.script_commands = w.script_commands();
  c.script_digest = w.script_digest();
  return c;
}

wire::RunStatus toWire(const RunStatus& s) {
  wire::RunStatus w;
  w.run(s.run);
  w.config_digest(s.config_digest);
  w.status(octet(s.verdict));
  w.reason(s.reason.substr(0, kReasonBytes));
  return w;
}

RunStatus fromWire(const wire::RunStatus& w) {
  RunStatus s;
  s.run = w.run();
  s.config_digest = w.config_digest();
  s.verdict = static_cast<RunVerdict>(w.status());
  s.reason = w.reason().to_string();
  return s;
}

const char* vehicleName(VehicleKind vehicle) {
  return vehicle == VehicleKind::Csm ? "csm" : "ideal";
}

}  // namespace acs::bus
