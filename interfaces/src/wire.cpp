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

namespace {

// Every field of the struct into its wire field (acs/message_table.hpp); the wire-only ones
// are the caller's.
#define ACS_WIRE_PUT(field, ...) w.field(onWire(m.field));
#define ACS_WIRE_PUT_ALL(fsw, idl, rows, about)       \
  wire::idl made(const fsw& m) {                      \
    wire::idl w;                                      \
    rows(ACS_WIRE_PUT, ACS_DICTIONARY_SKIP) return w; \
  }
ACS_MESSAGES(ACS_WIRE_PUT_ALL)
#undef ACS_WIRE_PUT_ALL
#undef ACS_WIRE_PUT

}  // namespace

#define ACS_WIRE_TAKE(field, ...) take(m.field, w.field());
#define ACS_WIRE_TAKE_ALL(fsw, idl, rows, about)       \
  fsw fromWire(const wire::idl& w) {                   \
    fsw m;                                             \
    rows(ACS_WIRE_TAKE, ACS_DICTIONARY_SKIP) return m; \
  }
ACS_MESSAGES(ACS_WIRE_TAKE_ALL)
#undef ACS_WIRE_TAKE_ALL
#undef ACS_WIRE_TAKE

wire::AttitudeState toWire(const StateIn& s) { return made(s); }
wire::ImuCounts toWire(const ImuSample& s) { return made(s); }
wire::AttitudeTarget toWire(const TargetIn& t) { return made(t); }
wire::AcsTelemetry toWire(const Telemetry& t) { return made(t); }
wire::Command toWire(const CommandIn& c) { return made(c); }
wire::AcsCommandResponse toWire(const CommandResponse& r) { return made(r); }
wire::Event toWire(const EventRecord& e) { return made(e); }

wire::TorqueCommand toWire(const TorqueOut& t, std::uint64_t config_digest) {
  wire::TorqueCommand w = made(t);
  w.config_digest(config_digest);
  return w;
}

wire::JetOnTimes toWire(const JetCommand& j, std::uint64_t config_digest) {
  wire::JetOnTimes w = made(j);
  w.config_digest(config_digest);
  return w;
}

}  // namespace acs::bus
