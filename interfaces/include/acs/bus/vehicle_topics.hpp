// Which topics and wire types carry each vehicle's sample and command, and the two service
// samples in its types (ICD.md, "Topics" and "One FSW, one plant"): the one thing FswNodeOf
// and DdsLinkOf need to know about the vehicle they serve.
#pragma once

#include <cmath>
#include <cstdint>

#include "acs/bus/participant.hpp"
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
  //! The FSW's refusal of RUN: no step, a NaN torque.
  static TorqueOut refusal(std::uint32_t run) {
    TorqueOut refusal;
    refusal.run = run;
    refusal.step = kRunRefused;
    refusal.torque_B = Vec3::Constant(std::nan(""));
    return refusal;
  }
};

//! The csm vehicle: acs/imu in, acs/jets out. Its service samples carry no number that could
//! be flown: an invalid IMU sample, no jet on.
template <>
struct VehicleTopics<CsmVehicle> {
  using SampleWire = wire::ImuCounts;
  using CommandWire = wire::JetOnTimes;
  static constexpr TopicId kSample = TopicId::Imu;
  static constexpr TopicId kCommand = TopicId::Jets;
  static constexpr const char* kName = "csm";

  static ImuSample endOfService(std::uint32_t run) {
    ImuSample end;
    end.run = run;
    end.step = kEndOfService;
    end.t_s = std::nan("");
    end.valid = false;
    return end;
  }
  static JetCommand refusal(std::uint32_t run) {
    JetCommand refusal;
    refusal.run = run;
    refusal.step = kRunRefused;
    return refusal;
  }
};

}  // namespace acs::bus
