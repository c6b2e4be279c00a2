// The csm vehicle of the component (fsw/README.md, "The CSM vehicle"): the IMU's CDU counts
// in, the attitude from them and the platform's alignment, the body rate from the rate
// observer, and the 16 RCS jets out, one 0.1 s DAP period a step (10 Hz). The component
// brings validation, modes, the reference and the law.
#pragma once

#include <cstdint>
#include <optional>

#include "acs/component.hpp"
#include "acs/jet_fdir.hpp"
#include "acs/jet_selection.hpp"
#include "acs/messages.hpp"
#include "acs/rate_observer.hpp"

namespace acs {

class CsmVehicle {
 public:
  using Sample = ImuSample;
  using Command = JetCommand;

  //! Periods the observer dead-reckons over between two samples; a longer gap restarts it.
  static constexpr std::uint64_t kMaxCoastPeriods = 100;

  //! q_NP finite and unit within ComponentLimits::kQuatNormTolerance, the observer's gains
  //! and the jet selection's configuration valid.
  static bool validConfig(const ComponentConfig& config);

  //! Takes a configuration validConfig accepted (q_NP renormalized), then resets.
  void configure(const ComponentConfig& config);
  //! Its part of the configuration, as configured.
  void fillConfig(ComponentConfig& config) const { config.csm = config_; }

  //! A new run: no estimate, no remainders, no jet firing, IMU_LOST not raised.
  void reset();

  //! Advances the observer to the sample's step with the jets of the command that answered
  //! the previous sample (none fired in the periods between), then checks the sample: invalid
  //! (lost platform, counts out of range, non-finite time) says why and the observer
  //! dead-reckons; valid corrects the observer and gives its attitude and rate, and the MGA.
  std::optional<StateRejectReason> accept(const ImuSample& sample, Estimate& estimate);

  //! The jets' on-times for a torque demand [N·m], by the jet selection.
  JetCommand actuate(const Vec3& torque_B);
  //! The law's output by the configured jet law: its torque through the jet selection (PD),
  //! or its errors, in the control axes, through the phase plane of each axis.
  JetCommand actuateLaw(const ControlOutput& law);
  //! No firing (remainders dropped).
  JetCommand off();
  //! A bad or missing sample: no firing (holding a pulse train has no meaning).
  JetCommand hold(const JetCommand& /*last*/) { return off(); }
  //! SAFE damps through the jets only on a valid attitude; with none (IMU lost) all are off.
  static bool dampsInSafe(Input input) { return input == Input::Valid; }
  //! The period average Σ τ_j (r_j × F_j) / h of a command [N·m].
  Vec3 torqueOf(const JetCommand& command) const;
  //! IMU_LOST the first time in a run that a sample says the platform is lost, with the MGA
  //! and step of the last valid sample.
  void rejected(StateRejectReason reason, const Estimate& last_valid, EventLog& events);
  //! JET_FAILED_ON on the sample whose correction isolated a failed-on jet.
  void accepted(EventLog& events);
  //! CLEAR_COUNTERS: jet_firings back to zero.
  static void clearCounters(Telemetry& telemetry) { telemetry.jet_firings = 0; }
  //! SET_JET_ENABLE: the jets the selection may fire from this step on (all, after reset()),
  //! less those the FDIR isolated.
  static constexpr bool kHasJets = true;
  void enableJets(JetMask enabled);
  //! jets_on of this period and jet_firings += the jets that started in it, for the command
  //! last made.
  void countFirings(Telemetry& telemetry) const;

  const RateObserver& observer() const { return observer_; }
  const JetFdir& fdir() const { return fdir_; }

 private:
  //! The observer from the step it is at to `step`: the answered jets, then coasting.
  void propagateTo(std::uint64_t step);
  //! Remembers what a command for the sample just seen fires (a period without a sample
  //! sends no command, so what fired before it stays the observer's input).
  void fired(const JetSelection& selection);
  //! The command of the selection just made, remembered for the observer.
  JetCommand commandOfSelection();

  CsmConfig config_{};  //!< as configured
  Quat q_NP_ = Quat::Identity();
  RateObserver observer_{};
  JetSelector selector_{};
  JetSelection selection_{};              //!< the last selection (a member: off the step's stack)
  Mat3 control_axes_ = Mat3::Identity();  //!< rows: the unit axes of the control couples, in B
  Vec3 axis_accel_ = Vec3::Zero();        //!< [rad/s²] a couple's about its axis, design inertia
  std::uint64_t observer_step_ = 0;       //!< the step of the last sample seen
  bool seen_sample_ = false;              //!< a sample since reset: observer_step_ is meaningful
  bool answering_ = false;                //!< a sample seen, its command not made yet
  JetImpulse fired_{};                    //!< the jets of the command answering observer_step_
  OnTicks fired_ticks_{};                 //!< and their on-times
  Vec3 last_moment_B_ = Vec3::Zero();  //!< [N·m·s²] M of the period last propagated, stuck jet too
  JetFdir fdir_{};
  JetMask ground_enabled_ = kAllJets;  //!< SET_JET_ENABLE's mask
  bool isolated_now_ = false;          //!< the FDIR isolated on the sample just accepted
  bool imu_lost_raised_ = false;
};

extern template class Component<CsmVehicle>;

//! The csm vehicle's component: the DAP.
using CsmDapComponent = Component<CsmVehicle>;

}  // namespace acs
