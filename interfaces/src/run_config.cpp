#include "acs/bus/run_config.hpp"

#include <cmath>

#include "acs/bus/run_config_table.hpp"
#include "acs/rcs.hpp"

namespace acs::bus {

namespace {
constexpr double kMaxRateHz = 10000.0;  //!< the largest --rate any tool takes
std::uint8_t octet(bool b) { return b ? 1 : 0; }
template <class E>
std::uint8_t octet(E e) {
  return static_cast<std::uint8_t>(e);
}

// The reason crosses cut to its bound; the mappings of the other fields are wire.hpp's.
std::string onWire(const std::string& reason) { return reason.substr(0, kReasonBytes); }
void take(std::string& reason, const eprosima::fastrtps::fixed_string<kReasonBytes>& w) {
  reason = w.to_string();
}

// A field of the canonical encoding: booleans as an octet, vectors and quaternions as their
// doubles in order, numbers in their IDL size.
template <class T>
void addCanonical(Fnv1a64& h, T value) {
  h.addLittleEndian(value);
}
void addCanonical(Fnv1a64& h, bool value) { h.addLittleEndian(octet(value)); }
void addCanonical(Fnv1a64& h, const wire::Vector3& v) {
  addCanonical(h, v.x());
  addCanonical(h, v.y());
  addCanonical(h, v.z());
}
void addCanonical(Fnv1a64& h, const wire::Quaternion& q) {
  addCanonical(h, q.w());
  addCanonical(h, q.x());
  addCanonical(h, q.y());
  addCanonical(h, q.z());
}

// "error kind 7 is not 0 euler, 1 manifold or 2 gimbal": a numbered setting out of its range.
std::string outOfRange(const char* setting, unsigned value, const char* allowed) {
  return std::string(setting) + " " + std::to_string(value) + " is not " + allowed;
}
}  // namespace

std::uint64_t digestOf(const RunConfig& c) {
  // The canonical encoding: every field after the run number, in the IDL's order, each in its
  // IDL size, little-endian (doubles as their IEEE-754 bits).
  const wire::RunConfig w = toWire(c);
  Fnv1a64 h;
#define ACS_DIGEST_FIELD(field, ...) addCanonical(h, w.field());
  ACS_RUN_CONFIG_SETTINGS(ACS_DIGEST_FIELD)
#undef ACS_DIGEST_FIELD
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

#define ACS_RUN_PUT(field, member, ...) w.field(onWire(m.member));
#define ACS_RUN_TAKE(field, member, ...) take(m.member, w.field());

wire::RunConfig toWire(const RunConfig& m) {
  wire::RunConfig w;
  ACS_RUN_CONFIG_FIELDS(ACS_RUN_PUT)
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
  if (w.error() > octet(ErrorKind::Gimbal)) {
    return outOfRange("error kind", w.error(), "0 euler, 1 manifold or 2 gimbal");
  }
  if (w.error() == octet(ErrorKind::Gimbal) && vehicle != VehicleKind::Csm) {
    return "error kind 2 gimbal needs the csm's IMU (its gimbal angles); this FSW flies the "
           "ideal vehicle";
  }
  if (w.amgb_refresh() > octet(AmgbRefresh::Period)) {
    return outOfRange("AMGB refresh", w.amgb_refresh(), "0 once a second or 1 every period");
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
  if (w.jet_law() > 2) {
    return outOfRange("jet law", w.jet_law(), "0 pd, 1 phase-plane or 2 phase-plane-wide");
  }
  if (vehicle == VehicleKind::Ideal && w.jet_law() != 0) {
    return "jet law " + std::to_string(w.jet_law()) +
           " fires jets: the ideal vehicle has none (0 pd)";
  }
  return {};
}

RunConfig fromWire(const wire::RunConfig& w) {
  RunConfig m;
  ACS_RUN_CONFIG_FIELDS(ACS_RUN_TAKE)
  return m;
}

wire::RunStatus toWire(const RunStatus& m) {
  wire::RunStatus w;
  ACS_RUN_STATUS_FIELDS(ACS_RUN_PUT)
  return w;
}

RunStatus fromWire(const wire::RunStatus& w) {
  RunStatus m;
  ACS_RUN_STATUS_FIELDS(ACS_RUN_TAKE)
  return m;
}

#undef ACS_RUN_TAKE
#undef ACS_RUN_PUT

const char* vehicleName(VehicleKind vehicle) {
  return vehicle == VehicleKind::Csm ? "csm" : "ideal";
}

}  // namespace acs::bus
