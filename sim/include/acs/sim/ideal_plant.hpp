// The study's vehicle seen from the plant: the sensor reads the rigid body's true state, the
// actuator holds the commanded torque over the period.
#pragma once

#include <string>

#include "acs/component.hpp"
#include "acs/messages.hpp"
#include "acs/sim/plant.hpp"
#include "acs/sim/trial_csv.hpp"

namespace acs::sim {

//! Why a body's run stops when it ran away: what diverged() of every vehicle tells first.
inline std::string runawayCause() {
  return "the plant diverged: its state is non-finite or spins faster than " +
         exact(ComponentLimits::kMaxRate) + " rad/s (what the FSW accepts)";
}

class IdealPlant {
 public:
  using Sample = StateIn;
  using Command = TorqueOut;

  explicit IdealPlant(const Mat3& J_B = inertiaFull(), const RigidBodyState& initial = {})
      : body_(J_B, initial) {}

  StateIn sense(std::uint32_t run, std::uint64_t step, double t_s) const {
    StateIn s;
    s.run = run;
    s.step = step;
    s.t_s = t_s;
    s.q_NB = body_.state().q_NB;
    s.omega_BN_B = body_.state().omega_BN_B;
    return s;
  }

  void actuate(const TorqueOut& command, double h) { body_.advance(command.torque_B, h); }

  //! Non-finite, or spinning faster than the FSW accepts a state (ComponentLimits::kMaxRate).
  bool diverged() const {
    const RigidBodyState& s = body_.state();
    return !(s.q_NB.coeffs().allFinite() && s.omega_BN_B.norm() <= ComponentLimits::kMaxRate);
  }
  //! Why diverged() is true, in words.
  static std::string divergence() { return runawayCause(); }

  const RigidBodyPlant& body() const { return body_; }
  static Vec3 torqueOf(const TorqueOut& command) { return command.torque_B; }
  //! The trial CSV has no columns beyond the 23 of every vehicle.
  static const char* csvHeader() { return ""; }
  static std::string csvColumns(const StateIn& /*sample*/, const TorqueOut& /*command*/) {
    return {};
  }

 private:
  RigidBodyPlant body_;
};

}  // namespace acs::sim
