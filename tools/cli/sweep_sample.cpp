#include "sweep_sample.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <string>

#include "acs/csm_vehicle.hpp"
#include "acs/platform_planner.hpp"
#include "acs/sim/direct_link.hpp"
#include "acs/sim/trial.hpp"
#include "acs/so3.hpp"
#include "acs/units.hpp"

namespace acs::tools {

//! One error kind's component and link, and how it flies a sample's trial.
struct SampleRunner::KindLoop {
  virtual ~KindLoop() = default;
  virtual sim::TrialResult fly(std::uint32_t run, const sim::RunSpec& spec,
                               const sim::Timing& timing, std::ostream* csv,
                               const sim::SampleDraw& draw, const sim::JetFailures& failures,
                               const Euler321& platform_321) = 0;
  //! The last trial's JET_FAILED_ON: [s] when (-1: none) and the jets taken out.
  double detected_s = -1.0;
  std::uint16_t disabled = 0;
};

namespace {

template <class Component>
struct ComponentLoop : SampleRunner::KindLoop {
  explicit ComponentLoop(const ComponentConfig& config) { component.configure(config); }
  Component component;
  sim::DirectLink<Component> link{component};
};

// The ideal vehicle from the sample's drawn state and inertia.
struct IdealLoop final : ComponentLoop<AttitudeControlComponent> {
  using ComponentLoop::ComponentLoop;
  sim::TrialResult fly(std::uint32_t run, const sim::RunSpec& spec, const sim::Timing& timing,
                       std::ostream* csv, const sim::SampleDraw& draw,
                       const sim::JetFailures& /*failures*/,
                       const Euler321& /*platform_321*/) override {
    return sim::runTrial(link, run, spec, timing, csv, draw.initial, draw.inertia.J_B);
  }
};

// The csm vehicle as acs-trials flies it (the study's plant at the sample's platform
// alignment), with the sample's drawn inertia and initial rate (nominal and at rest unless
// dispersed); the FSW's JET_FAILED_ON read from its events after every period.
struct CsmLoop final : ComponentLoop<CsmDapComponent> {
  explicit CsmLoop(const ComponentConfig& config) : ComponentLoop(config), config_(config) {}
  sim::TrialResult fly(std::uint32_t run, const sim::RunSpec& spec, const sim::Timing& timing,
                       std::ostream* csv, const sim::SampleDraw& draw,
                       const sim::JetFailures& failures, const Euler321& platform_321) override {
    const Quat q_NP = fromEuler321(platform_321);
    if (q_NP.coeffs() != component.config().csm.q_NP.coeffs()) {
      config_.csm.q_NP = q_NP;
      component.configure(config_);
    }
    sim::CsmPlant plant(draw.inertia.J_B, draw.initial, platform_321, draw.jets.jets, failures,
                        draw.jets.responses);
    detected_s = -1.0;
    disabled = 0;
    return sim::runTrial(link, plant, run, spec, timing, csv, [&](const StateIn&) {
      const DrainResult drained = component.drainEvents(events_);
      for (std::size_t i = 0; i < drained.count; ++i) {
        if (events_[i].id == static_cast<std::uint16_t>(EventId::JetFailedOn)) {
          detected_s = static_cast<double>(events_[i].step) * timing.h();
          disabled = static_cast<std::uint16_t>(events_[i].values[1]);
        }
      }
    });
  }

 private:
  ComponentConfig config_;
  EventBatch events_{};
};

}  // namespace

Quat targetOf(const SampleRecord& r) { return Quat(r.q_ND[0], r.q_ND[1], r.q_ND[2], r.q_ND[3]); }

sim::Timing windowOf(const SweepPlan& plan, const Quat& q_ND) {
  if (!plan.csm) {
    return plan.timing;
  }
  const ReferenceConfig& slew = plan.configs.front().reference;
  const double angle = angleBetween(Quat::Identity(), q_ND);
  const double seconds =
      angle / slew.slew_rate_max + slew.slew_rate_max / slew.slew_accel_max + kCsmSettleS;
  const double periods = std::ceil(seconds * plan.timing.rate_hz);
  return sim::Timing{plan.timing.rate_hz, periods / plan.timing.rate_hz};
}

SampleRunner::SampleRunner(const SweepPlan& plan) : plan_(plan) {
  for (const ComponentConfig& c : plan.configs) {
    if (plan.csm) {
      loops_.push_back(std::make_unique<CsmLoop>(c));
    } else {
      loops_.push_back(std::make_unique<IdealLoop>(c));
    }
  }
}

SampleRunner::~SampleRunner() = default;

namespace {

void store(const Quat& q, double (&out)[4]) {
  out[0] = q.w();
  out[1] = q.x();
  out[2] = q.y();
  out[3] = q.z();
}

void store(const sim::SampleDraw& draw, SampleRecord& r) {
  store(draw.q_ND, r.q_ND);
  store(draw.initial.q_NB, r.q_NB_0);
  for (int i = 0; i < 3; ++i) {
    r.omega_BN_B_0[i] = draw.initial.omega_BN_B(i);
  }
  const Mat3& J = draw.inertia.J_B;
  const double entries[6] = {J(0, 0), J(1, 1), J(2, 2), J(0, 1), J(0, 2), J(1, 2)};
  std::copy(std::begin(entries), std::end(entries), r.J_B);
  r.inertia_redraws = draw.inertia.redraws;
  const sim::JetDraw& jets = draw.jets;
  for (int i = 0; i < 3; ++i) {
    r.com_offset_m[i] = jets.com_offset_B(i);
  }
  const rcs::JetTable nominal = rcs::nominalJets();
  for (std::size_t j = 0; j < jets.jets.size(); ++j) {
    const Vec3& d = jets.jets[j].d_B;
    const Vec3& d0 = nominal[j].d_B;
    r.thrust_scale[j] = jets.responses[j].thrust_scale;
    r.misalignment_deg[j] = std::atan2(d0.cross(d).norm(), d0.dot(d)) * kDegPerRad;
    r.valve_delay_ms[j] = jets.responses[j].delay_s * 1e3;
    r.on_error_ms[j] = jets.responses[j].on_error_s * 1e3;
  }
}

void store(const sim::JetFailures& f, SampleRecord& r) {
  r.fail_off_jet = f.off ? f.off->jet : kNoJet;
  r.fail_off_s = f.off ? f.off->from_s : 0.0;
  r.fail_on_jet = f.on ? f.on->jet : kNoJet;
  r.fail_on_s = f.on ? f.on->from_s : 0.0;
}

}  // namespace

SampleRecord SampleRunner::run(std::uint64_t index,
                               const std::array<std::ostream*, kMaxKinds>& csv) {
  const sim::SampleDraw draw = plan_.design.draw(index);
  SampleRecord r;
  r.index = index;
  store(draw, r);
  if (!draw.inertia.physical) {
    r.failure = SampleFailure::NoPhysicalInertia;
    return r;
  }
  const sim::RunSpec spec{
      "sample" + std::to_string(index + 1), toEuler321(draw.q_ND), draw.q_ND, {}};
  const sim::Timing window = windowOf(plan_, draw.q_ND);
  r.duration_s = window.duration_s;
  const sim::JetFailures failures =
      sim::drawFailures(plan_.failures, plan_.design.seed, index, window.duration_s - kCsmSettleS);
  store(failures, r);
  Euler321 platform = plan_.platform_321;
  if (plan_.platform_auto) {
    const PlatformPlan planned = planPlatform(draw.initial.q_NB, draw.q_ND);
    platform = toEuler321(planned.q_NP);
    r.planned_mga_deg = planned.max_mga_rad * kDegPerRad;
  }
  r.platform_321[0] = platform.roll;
  r.platform_321[1] = platform.pitch;
  r.platform_321[2] = platform.yaw;
  for (std::size_t k = 0; k < loops_.size(); ++k) {
    const sim::TrialResult t = loops_[k]->fly(static_cast<std::uint32_t>(index + 1), spec, window,
                                              csv[k], draw, failures, platform);
    r.metrics[k] = t.metrics;
    r.csm[k] = t.csm.value_or(sim::CsmMetrics{});
    r.detected_s[k] = loops_[k]->detected_s;
    r.disabled[k] = loops_[k]->disabled;
    if (!t.outcome.completed) {
      r.failure = t.outcome.diverged ? SampleFailure::Diverged : SampleFailure::Stalled;
      r.failed_kind = static_cast<std::uint8_t>(k);
      r.failed_step = t.outcome.steps;
      return r;
    }
  }
  return r;
}

}  // namespace acs::tools
