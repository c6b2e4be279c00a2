// Which topics and wire types carry each vehicle's sample and command (ICD.md, "Topics"): the
// one thing FswNodeOf and DdsLinkOf need to know about the vehicle they serve.
#pragma once

#include "acs/bus/participant.hpp"
#include "acs/bus/run_config.hpp"
#include "acs/bus/wire.hpp"
#include "acs/component.hpp"
#include "acs/csm_vehicle.hpp"

namespace acs::bus {

template <class Vehicle>
struct VehicleTopics;

//! The ideal vehicle: acs/state in, acs/torque out.
template <>
struct VehicleTopics<IdealVehicle> {
  using SampleWire = wire::AttitudeState;
  using CommandWire = wire::TorqueCommand;
  static constexpr TopicId kSample = TopicId::State;
  static constexpr TopicId kCommand = TopicId::Torque;
  static constexpr const char* kName = "ideal";  //!< as --vehicle spells it
  static constexpr VehicleKind kKind = VehicleKind::Ideal;
};

//! The csm vehicle: acs/imu in, acs/jets out.
template <>
struct VehicleTopics<CsmVehicle> {
  using SampleWire = wire::ImuCounts;
  using CommandWire = wire::JetOnTimes;
  static constexpr TopicId kSample = TopicId::Imu;
  static constexpr TopicId kCommand = TopicId::Jets;
  static constexpr const char* kName = "csm";
  static constexpr VehicleKind kKind = VehicleKind::Csm;
};

}  // namespace acs::bus
