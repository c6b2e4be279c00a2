// acs-sweep's unit of work: one sample (its draws, then one trial per error kind), and the
// record it leaves, which is all a sweep row and the summary need (tools/README.md, "acs-sweep").
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <ostream>
#include <type_traits>
#include <vector>

#include "acs/component.hpp"
#include "acs/sim/csm_plant.hpp"
#include "acs/sim/dispersions.hpp"
#include "acs/sim/metrics.hpp"
#include "acs/sim/scenario.hpp"

namespace acs::tools {

//! What every worker, on every rank, needs to run any sample.
struct SweepPlan {
  std::vector<ComponentConfig> configs;  //!< one per error kind, in sweep.csv's row order
  sim::Timing timing;  //!< for the csm, the rate only: each sample has its own window
  sim::SweepDesign design;
  bool csm = false;  //!< the csm vehicle (jets, IMU, DAP) at its platform alignment, from rest
  Euler321 platform_321{0.0, 0.0, 0.0};  //!< [rad] csm: the IMU's alignment q_NP
  bool platform_auto = false;   //!< csm: each sample's alignment from the FSW's planner instead
  sim::FailureDesign failures;  //!< csm: the plant's failed jets
};

//! [s] The csm window's margin past its slew, for the DAP to settle.
constexpr double kCsmSettleS = 60.0;

//! A sample's window: the plan's for the ideal vehicle; for the csm, the slew to q_ND from the
//! identity (angle / rate + rate / acceleration, which bounds the trapezoid and the triangle)
//! plus kCsmSettleS, rounded up to the control period.
sim::Timing windowOf(const SweepPlan& plan, const Quat& q_ND);

//! sweep.csv's jet of a record: -1 for none.
constexpr std::int32_t kNoJet = -1;

constexpr std::size_t kMaxKinds = 3;  //!< euler, manifold, gimbal (--error all)

enum class SampleFailure : std::uint8_t {
  None,
  NoPhysicalInertia,  //!< every inertia draw was unphysical
  Stalled,            //!< the component did not answer a state
  Diverged,           //!< the csm plant refused a jet command
};

//! One sample's draws and outcomes. Plain data (trivially copyable), so it travels between
//! ranks as bytes; quaternions are w, x, y, z and the tensor xx, yy, zz, xy, xz, yz.
struct SampleRecord {
  std::uint64_t index = 0;  //!< from 0; sweep.csv's `sample` is index + 1
  SampleFailure failure = SampleFailure::None;
  std::uint8_t failed_kind = 0;   //!< position in SweepPlan::configs, when Stalled
  std::uint64_t failed_step = 0;  //!< the step the trial stopped at, when Stalled or Diverged
  std::uint32_t inertia_redraws = 0;
  double q_ND[4] = {};
  double q_NB_0[4] = {};
  double omega_BN_B_0[3] = {};  //!< [rad/s]
  double J_B[6] = {};           //!< [kg·m²]
  double duration_s = 0.0;      //!< [s] the window of its trials
  sim::Metrics metrics[kMaxKinds] = {};
  sim::CsmMetrics csm[kMaxKinds] = {};  //!< the csm vehicle's own figures; zero for the ideal
  std::int32_t fail_off_jet = kNoJet;   //!< csm: the failed-off jet (rcs::jetIndex), or none
  double fail_off_s = 0.0;              //!< [s] from when
  std::int32_t fail_on_jet = kNoJet;    //!< csm: the failed-on jet, or none
  double fail_on_s = 0.0;               //!< [s] from when
  double detected_s[kMaxKinds] = {-1.0, -1.0};  //!< csm: [s] JET_FAILED_ON's sample; -1: none
  std::uint16_t disabled[kMaxKinds] = {};       //!< csm: the jets it took out (bit per jet)
  double platform_321[3] = {};                  //!< [rad] csm: the alignment flown (3-2-1)
  double planned_mga_deg = 0.0;  //!< [deg] --platform auto: the planner's max |MGA| on the path
  double com_offset_m[3] = {};   //!< [m] csm: the centre of mass offset c_B
  double thrust_scale[rcs::kJets] = {};      //!< csm: each jet's F / 444.8 N
  double misalignment_deg[rcs::kJets] = {};  //!< [deg] csm: each jet's d_j off its nominal
  double valve_delay_ms[rcs::kJets] = {};    //!< [ms] csm: each jet's valve delay
  double on_error_ms[rcs::kJets] = {};       //!< [ms] csm: each jet's on-time error
};
static_assert(std::is_trivially_copyable_v<SampleRecord>, "records are sent as bytes");

Quat targetOf(const SampleRecord& r);

//! Runs samples: one component (the ideal vehicle's or the csm's) and direct link per error
//! kind, reused (a fresh run number
//! resets the component, so no trial sees another's history). One per thread.
class SampleRunner {
 public:
  explicit SampleRunner(const SweepPlan& plan);
  ~SampleRunner();
  SampleRunner(const SampleRunner&) = delete;
  SampleRunner& operator=(const SampleRunner&) = delete;

  //! Sample `index`; with `csv`, each kind's trial CSV goes to csv[kind] as well.
  SampleRecord run(std::uint64_t index, const std::array<std::ostream*, kMaxKinds>& csv = {});

  struct KindLoop;  //!< one error kind's component, link and vehicle

 private:
  const SweepPlan& plan_;
  std::vector<std::unique_ptr<KindLoop>> loops_;
};

}  // namespace acs::tools
