// Mapping between fsw's plain messages and the generated IDL types. Doubles are copied
// unchanged (CDR carries IEEE-754 bits), so a value crosses the bus bit for bit.
#pragma once

#include <cstdint>
#include <type_traits>

#include "acs.h"
#include "acs/messages.hpp"

namespace acs::bus {

//! The generated types (IDL module acs, ICD.md), always spelled wire::… in the bus code so
//! that they read apart from fsw's types (wire::Quaternion beside Quat).
namespace wire {
using ::acs::AcsCommandResponse;
using ::acs::AcsTelemetry;
using ::acs::AttitudeState;
using ::acs::AttitudeTarget;
using ::acs::Command;
using ::acs::Event;
using ::acs::ImuCounts;
using ::acs::JetOnTimes;
using ::acs::Quaternion;
using ::acs::RunConfig;
using ::acs::RunEnd;
using ::acs::RunStatus;
using ::acs::TorqueCommand;
using ::acs::Vector3;
}  // namespace wire

// The building blocks every message maps its vectors and quaternions with.
wire::Vector3 toWire(const Vec3& v);
Vec3 fromWire(const wire::Vector3& w);
wire::Quaternion toWire(const Quat& q);
Quat fromWire(const wire::Quaternion& w);

//! One field each way, for the mappings expanded from the declared rows: scalars and arrays
//! as they are, enums as their octet, vectors and quaternions by the mappings above.
template <class T>
auto onWire(const T& value) {
  if constexpr (std::is_enum_v<T>) {
    static_assert(sizeof(T) == 1, "an enum crosses as an octet");
    return static_cast<std::uint8_t>(value);
  } else if constexpr (std::is_same_v<T, Vec3> || std::is_same_v<T, Quat>) {
    return toWire(value);
  } else {
    return value;
  }
}
template <class T, class W>
void take(T& field, const W& value) {
  if constexpr (std::is_enum_v<T>) {
    field = static_cast<T>(value);
  } else if constexpr (std::is_same_v<T, Vec3> || std::is_same_v<T, Quat>) {
    field = fromWire(value);
  } else {
    field = value;
  }
}

wire::AttitudeState toWire(const StateIn& s);
StateIn fromWire(const wire::AttitudeState& w);

//! The FSW's answer stamped with the digest of the run configuration it flies (ICD.md, "Run
//! configuration"); fromWire leaves the digest to the plant's check.
wire::TorqueCommand toWire(const TorqueOut& t, std::uint64_t config_digest);
TorqueOut fromWire(const wire::TorqueCommand& w);

wire::ImuCounts toWire(const ImuSample& s);
ImuSample fromWire(const wire::ImuCounts& w);

wire::JetOnTimes toWire(const JetCommand& j, std::uint64_t config_digest);
JetCommand fromWire(const wire::JetOnTimes& w);

wire::AttitudeTarget toWire(const TargetIn& t);
TargetIn fromWire(const wire::AttitudeTarget& w);

wire::AcsTelemetry toWire(const Telemetry& t);
Telemetry fromWire(const wire::AcsTelemetry& w);

wire::Command toWire(const CommandIn& c);
CommandIn fromWire(const wire::Command& w);

//! The status and argument octets cross unchanged, so an unknown status reaches the ground.
wire::AcsCommandResponse toWire(const CommandResponse& r);
CommandResponse fromWire(const wire::AcsCommandResponse& w);

wire::Event toWire(const EventRecord& e);
EventRecord fromWire(const wire::Event& w);

}  // namespace acs::bus
