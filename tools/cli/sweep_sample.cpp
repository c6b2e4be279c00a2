#include "sweep_sample.hpp"

#include <algorithm>
#include <iterator>
#include <string>

#include "acs/sim/direct_link.hpp"
#include "acs/sim/trial.hpp"
#include "acs/so3.hpp"

namespace acs::tools {

struct SampleRunner::KindLoop {
  explicit KindLoop(const ComponentConfig& config) { component.configure(config); }
  AttitudeControlComponent component;
  sim::DirectLink<AttitudeControlComponent> link{component};
};

Quat targetOf(const SampleRecord& r) { return Quat(r.q_ND[0], r.q_ND[1], r.q_ND[2], r.q_ND[3]); }

SampleRunner::SampleRunner(const SweepPlan& plan) : plan_(plan) {
  for (const ComponentConfig& c : plan.configs) {
    loops_.push_back(std::make_unique<KindLoop>(c));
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
  for (std::size_t k = 0; k < loops_.size(); ++k) {
    const sim::TrialResult t =
        sim::runTrial(loops_[k]->link, static_cast<std::uint32_t>(index + 1), spec, plan_.timing,
                      csv[k], draw.initial, draw.inertia.J_B);
    r.metrics[k] = t.metrics;
    if (!t.outcome.completed) {
      r.failure = SampleFailure::Stalled;
      r.failed_kind = static_cast<std::uint8_t>(k);
      r.failed_step = t.outcome.steps;
      return r;
    }
  }
  return r;
}

}  // namespace acs::tools
