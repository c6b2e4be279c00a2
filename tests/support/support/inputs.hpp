// Inputs of the flight library for tests: configurations, the ideal vehicle's states and
// targets at a step, references, and the control law's answer computed on its own.
#pragma once

#include <cstdint>
#include <vector>

#include "acs/component.hpp"
#include "acs/controller.hpp"

namespace acs::test {

constexpr double kH = 1.0 / 50.0;      //!< [s] the ideal vehicle's control period (50 Hz)
constexpr std::uint32_t kTestRun = 7;  //!< the run number of states made here

//! The study's configuration (its defaults) with the given error and reference kinds.
inline ComponentConfig componentConfig(ErrorKind error,
                                       ReferenceKind reference = ReferenceKind::Step) {
  ComponentConfig c{};
  c.controller.error = error;
  c.reference.kind = reference;
  return c;
}

//! A measured state of run kTestRun at `step`, at t = step · h (a product, never a sum).
inline StateIn stateAt(std::uint64_t step, const Quat& q_NB,
                       const Vec3& omega_BN_B = Vec3::Zero()) {
  StateIn s;
  s.run = kTestRun;
  s.step = step;
  s.t_s = static_cast<double>(step) * kH;
  s.q_NB = q_NB;
  s.omega_BN_B = omega_BN_B;
  return s;
}

//! A target (sequence 1) with its rates in D.
inline TargetIn targetAt(const Quat& q_ND, const Vec3& omega_DN_D = Vec3::Zero(),
                         const Vec3& omega_dot_DN_D = Vec3::Zero()) {
  TargetIn t;
  t.seq = 1;
  t.q_ND = q_ND;
  t.omega_DN_D = omega_DN_D;
  t.omega_dot_DN_D = omega_dot_DN_D;
  return t;
}

//! A reference at rest at q_ND.
inline Reference restAt(const Quat& q_ND) {
  Reference r;
  r.q_ND = q_ND;
  return r;
}

//! What a step reference makes of a target: the target, normalized.
inline Reference referenceOf(const TargetIn& t) {
  Reference r;
  r.q_ND = t.q_ND.normalized();
  r.omega_DN_D = t.omega_DN_D;
  r.omega_dot_DN_D = t.omega_dot_DN_D;
  return r;
}

//! The law's output for one state and reference, by an AttitudeController of its own.
inline ControlOutput lawOutput(const ControllerConfig& c, const Quat& q_NB, const Vec3& omega_BN_B,
                               const Reference& ref) {
  AttitudeController law;
  law.configure(c);
  return law.update(q_NB, omega_BN_B, ref);
}

//! Copies of one good input, each changed by one edit: the bad inputs of a validation test.
template <class Input>
class Variants {
 public:
  explicit Variants(const Input& good) : good_(good) {}
  template <class Edit>
  void add(Edit edit) {
    Input v = good_;
    edit(v);
    all_.push_back(v);
  }
  const std::vector<Input>& all() const { return all_; }

 private:
  Input good_;
  std::vector<Input> all_;
};

}  // namespace acs::test
