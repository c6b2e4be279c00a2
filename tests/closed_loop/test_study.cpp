// The closed loop: the study's finding, feedback linearization through the plant, sign
// invariance, determinism, and the plant's accuracy (sim/README.md, "Plant") against an
// independent truth loop.
#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

#include "acs/sim/direct_link.hpp"
#include "acs/sim/trial.hpp"
#include "support/inputs.hpp"
#include "support/rotations.hpp"
#include "truth.hpp"

#include "support/check.hpp"  // last: it includes CppUTest

using namespace acs;
using acs::test::negated;

namespace {

const sim::Timing kTiming{};  // 50 Hz, 20 s

ComponentConfig studyConfig(ErrorKind kind) { return test::componentConfig(kind); }

sim::TrialResult runDirect(const ComponentConfig& config, const sim::RunSpec& spec,
                           std::ostream* csv = nullptr) {
  AttitudeControlComponent component;
  CHECK_TRUE(component.configure(config) == Status::Ok);
  sim::DirectLink link(component);
  return sim::runTrial(link, 1, spec, kTiming, csv);
}

std::string trialCsv(const ComponentConfig& config, const sim::RunSpec& spec) {
  std::ostringstream csv;
  runDirect(config, spec, &csv);
  return csv.str();
}

// A link that hands the FSW -q on every other step (and can negate the target too).
struct SignFlippingLink {
  sim::DirectLink<AttitudeControlComponent> inner;
  bool flip_target;
  bool send(const CommandIn& c) { return inner.send(c); }
  bool command(TargetIn t) {
    if (flip_target) {
      t.q_ND = negated(t.q_ND);
    }
    return inner.command(t);
  }
  bool exchange(StateIn s, TorqueOut& torque) {
    if (s.step % 2 == 1) {
      s.q_NB = negated(s.q_NB);
    }
    return inner.exchange(s, torque);
  }
};

}  // namespace

TEST_GROUP(Study){};

TEST(Study, ManifoldSettlesEveryTrialWithinFiveHundredthsOfADegree) {
  // The study's claim is 0.05°; the loop is deterministic and ends trial 5, the worst, at
  // 0.0039°: the regression bound is 2× that.
  constexpr double kClaim_deg = 0.05;
  constexpr double kRegression_deg = 0.008;
  for (const sim::RunSpec& spec : sim::studyTrials()) {
    const sim::Metrics m = runDirect(studyConfig(ErrorKind::Manifold), spec).metrics;
    CHECK_AT_MOST(m.final_error_deg, kClaim_deg);
    CHECK_AT_MOST(m.final_error_deg, kRegression_deg);
    CHECK_TRUE(m.settle_s.has_value());
  }
}

TEST(Study, EulerEndsTrialsThreeToSixMoreThanOneDegreeOff) {
  const std::vector<sim::RunSpec> trials = sim::studyTrials();
  for (std::size_t i = 2; i < trials.size(); ++i) {
    const sim::Metrics m = runDirect(studyConfig(ErrorKind::Euler), trials[i]).metrics;
    CHECK_TRUE(m.final_error_deg > 1.0);
    CHECK_FALSE(m.settle_s.has_value());
  }
}

TEST(Study, FeedbackLinearizationGivesLinearErrorDynamicsWithTheFullInertia) {
  // With J_m = J_full the law makes J ė_ω = −K_q e_q − K_ω e_ω at every t_k⁺, where
  // ė_ω = ω̇ + ω × ω_r − α_r and ω̇ is the plant's own dynamics under the held torque. On a
  // slew from the identity, so the feedforward is exercised; the reference is rebuilt here
  // from the slew's quintic (fsw/README.md, "Reference"). With J_simp the identity must fail.
  const sim::RunSpec spec = sim::studyTrials()[5];
  for (DesignInertia inertia : {DesignInertia::Full, DesignInertia::Simplified}) {
    ComponentConfig c = studyConfig(ErrorKind::Manifold);
    c.controller.design_inertia = inertia;
    c.reference.kind = ReferenceKind::Slew;
    const Vec3 rotation = Log(spec.q_ND);
    const double Theta = rotation.norm();
    const Vec3 axis = rotation / Theta;
    const double T =
        std::fmax(15.0 / 8.0 * Theta / c.reference.slew_rate_max,
                  std::sqrt(10.0 / std::sqrt(3.0) * Theta / c.reference.slew_accel_max));
    AttitudeControlComponent component;
    CHECK_TRUE(component.configure(c) == Status::Ok);
    sim::DirectLink link(component);
    sim::IdealPlant plant;
    const Mat3 J = inertiaFull();
    double worst = 0.0;
    sim::runClosedLoop(
        link, plant, 1, sim::targetCommand(spec, 1), kTiming,
        [&](const StateIn& s, const TorqueOut& command) {
          const Vec3& u = command.torque_B;
          const double tau = std::fmin(s.t_s / T, 1.0);
          const double angle =
              Theta * (10 * std::pow(tau, 3) - 15 * std::pow(tau, 4) + 6 * std::pow(tau, 5));
          const double rate =
              Theta * (30 * tau * tau - 60 * std::pow(tau, 3) + 30 * std::pow(tau, 4)) / T;
          const double accel =
              Theta * (60 * tau - 180 * tau * tau + 120 * std::pow(tau, 3)) / (T * T);
          const Quat q_d = test::axisAngle(angle, axis);
          const Mat3 R_BD = s.q_NB.toRotationMatrix().transpose() * q_d.toRotationMatrix();
          const Vec3 omega_r = R_BD * (rate * axis);
          const Vec3 alpha_r = R_BD * (accel * axis);
          const Vec3 e_q = minus(s.q_NB, q_d);
          const Vec3 e_w = s.omega_BN_B - omega_r;
          const Vec3 omega_dot = plant.body().angularAcceleration(s.omega_BN_B, u);
          const Vec3 feedback = -c.controller.k_q * e_q - c.controller.k_w * e_w;
          const Vec3 residual = J * (omega_dot + s.omega_BN_B.cross(omega_r) - alpha_r) - feedback;
          worst = std::fmax(worst, residual.norm() / (feedback.norm() + 1.0));
        });
    // Measured: 2.3e-11 with J_full (the bound, 44× that, is rounding of 1e5-sized terms);
    // 7.8 with J_simp, whose bound is a tenth of that.
    if (inertia == DesignInertia::Full) {
      CHECK_AT_MOST(worst, 1e-9);
    } else {
      CHECK_AT_LEAST(worst, 0.78);
    }
  }
}

TEST(Study, NegatingTheMeasuredOrTargetQuaternionChangesNothing) {
  for (ErrorKind kind : {ErrorKind::Euler, ErrorKind::Manifold}) {
    for (const sim::RunSpec& spec : sim::studyTrials()) {
      const std::string plain = trialCsv(studyConfig(kind), spec);
      for (bool flip_target : {false, true}) {
        AttitudeControlComponent component;
        CHECK_TRUE(component.configure(studyConfig(kind)) == Status::Ok);
        SignFlippingLink link{sim::DirectLink(component), flip_target};
        std::ostringstream csv;
        sim::runTrial(link, 1, spec, kTiming, &csv);
        CHECK_TRUE(csv.str() == plain);  // no unwinding: the same bits
      }
    }
  }
}

TEST(Study, RunsAreDeterministicAndAResetComponentRepeatsAFreshOne) {
  const sim::RunSpec spec = sim::studyTrials()[5];
  for (ErrorKind kind : {ErrorKind::Euler, ErrorKind::Manifold}) {
    const std::string first = trialCsv(studyConfig(kind), spec);
    CHECK_EQUAL(first, trialCsv(studyConfig(kind), spec));
    // One component serving runs 1, 2, 3 (reset by the run number) gives the same bytes.
    AttitudeControlComponent component;
    CHECK_TRUE(component.configure(studyConfig(kind)) == Status::Ok);
    sim::DirectLink link(component);
    for (std::uint32_t run = 1; run <= 3; ++run) {
      std::ostringstream csv;
      sim::runTrial(link, run, spec, kTiming, &csv);
      CHECK_TRUE(csv.str() == first);
    }
  }
}

TEST(Study, ClosedLoopMatchesAnIndependentAdaptiveTruth) {
  // The same ZOH closed loop with Dormand–Prince at 1e-12 per period; manifold on every
  // trial, Euler on trials 1–3 (4–6 are chaotic under Euler error). The budgets are the
  // plant's accuracy requirement; the regression bounds hold what the loop achieves.
  constexpr double kBudget_rad = 1e-6;
  constexpr double kBudget_rad_s = 1e-8;
  constexpr double kBudgetTorque = 1e-6;  // of the run's peak torque
  // Measured worst over the nine runs: 1.0e-10 rad, 8.6e-11 rad/s, 8.7e-11 of the peak
  // torque; the bounds are 10× that. A third-order plant (dexp⁻¹ without its
  // Θ × (Θ × ω) / 12 term) is 9.2e-9 rad and 3.9e-9 rad/s off.
  constexpr double kRegression_rad = 1e-9;
  constexpr double kRegression_rad_s = 9e-10;
  constexpr double kRegressionTorque = 9e-10;
  const std::vector<sim::RunSpec> trials = sim::studyTrials();
  test::BudgetedWorst e_q("attitude error [rad] within its budget", kBudget_rad);
  test::BudgetedWorst e_w("rate error [rad/s] within its budget", kBudget_rad_s);
  test::BudgetedWorst e_u("torque error [of the peak] within its budget", kBudgetTorque);
  for (ErrorKind kind : {ErrorKind::Manifold, ErrorKind::Euler}) {
    const std::size_t count = kind == ErrorKind::Manifold ? trials.size() : 3;
    for (std::size_t i = 0; i < count; ++i) {
      std::vector<StateIn> states;
      std::vector<Vec3> torques;
      AttitudeControlComponent ours;
      CHECK_TRUE(ours.configure(studyConfig(kind)) == Status::Ok);
      sim::DirectLink link(ours);
      sim::IdealPlant plant;
      sim::runClosedLoop(link, plant, 1, sim::targetCommand(trials[i], 1), kTiming,
                         [&](const StateIn& s, const TorqueOut& u) {
                           states.push_back(s);
                           torques.push_back(u.torque_B);
                         });
      double peak = 0.0;
      for (const Vec3& u : torques) {
        peak = std::fmax(peak, u.norm());
      }
      AttitudeControlComponent theirs;
      CHECK_TRUE(theirs.configure(studyConfig(kind)) == Status::Ok);
      LockstepExecutive executive(theirs);
      executive.onTarget(sim::targetCommand(trials[i], 1));
      test::State7 x = test::toState7(Quat::Identity(), Vec3::Zero());
      for (std::size_t k = 0; k < states.size(); ++k) {
        StateIn s;
        s.run = 1;
        s.step = k;
        s.t_s = kTiming.time(k);
        s.q_NB = test::attitudeOf(x);
        s.omega_BN_B = test::rateOf(x);
        const Vec3 u = executive.onSample(s).command.torque_B;
        e_q.add(angleBetween(states[k].q_NB, s.q_NB));
        e_w.add((states[k].omega_BN_B - s.omega_BN_B).norm());
        e_u.add((torques[k] - u).norm() / peak);
        x = test::integrateDopri(x, kTiming.h(), inertiaFull(), u, 1e-12);
      }
    }
  }
  std::printf(
      "\n  closed loop vs truth, 9 trials: worst %.2e rad, %.2e rad/s, %.2e of peak torque\n",
      e_q.worst(), e_w.worst(), e_u.worst());
  CHECK_AT_MOST(e_q.worst(), kRegression_rad);
  CHECK_AT_MOST(e_w.worst(), kRegression_rad_s);
  CHECK_AT_MOST(e_u.worst(), kRegressionTorque);
}
