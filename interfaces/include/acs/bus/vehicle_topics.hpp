// Which topics and wire types carry each vehicle's sample and command, and the end of service
// in its types (ICD.md, "Topics" and "One FSW, one plant"): the one thing FswNodeOf
// and DdsLinkOf need to know about the vehicle they serve.
#pragma once

#include <cmath>
#include <cstdint>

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

  //! The plant's end of service after RUN: no step, every other field NaN.
  static StateIn endOfService(std::uint32_t run) {
    StateIn end;
    end.run = run;
    end.step = kEndOfService;
    end.t_s = std::nan("");
    end.q_NB = Quat(end.t_s, end.t_s, end.t_s, end.t_s);
    end.omega_BN_B = Vec3::Constant(end.t_s);
    return end;
  }
};

//! The csm vehicle: acs/imu in, acs/jets out. Its end of service carries no number that could
//! be flown: an invalid IMU sample.
template <>
struct VehicleTopics<CsmVehicle> {
  using SampleWire = wire::ImuCounts;
  using CommandWire = wire::JetOnTimes;
  static constexpr TopicId kSample = TopicId::Imu;
  static constexpr TopicId kCommand = TopicId::Jets;
  static constexpr const char* kName = "csm";
  static constexpr VehicleKind kKind = VehicleKind::Csm;

  static ImuSample endOfService(std::uint32_t run) {
    ImuSample end;
    end.run = run;
    end.step = kEndOfService;
    end.t_s = std::nan("");
    end.valid = false;
    return end;
  }
};

}  // namespace acs::bus
