// Mapping between fsw's plain messages and the generated IDL types. Doubles are copied
// unchanged (CDR carries IEEE-754 bits), so a value crosses the bus bit for bit.
#pragma once

#include "acs.h"
#include "acs/messages.hpp"

namespace acs::bus {

AttitudeState toWire(const StateIn& s);
StateIn fromWire(const AttitudeState& w);

TorqueCommand toWire(const TorqueOut& t);
TorqueOut fromWire(const TorqueCommand& w);

AttitudeTarget toWire(const TargetIn& t);
TargetIn fromWire(const AttitudeTarget& w);

AcsTelemetry toWire(const Telemetry& t);
Telemetry fromWire(const AcsTelemetry& w);

}  // namespace acs::bus
