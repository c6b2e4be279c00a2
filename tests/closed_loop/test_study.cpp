// The closed loop: the study's finding, feedback linearization through the plant, sign
// invariance, determinism, and the §4 accuracy against an independent truth loop.
#include <cmath>
#include <sstream>
#include <vector>

#include "acs/sim/direct_link.hpp"
#include "acs/sim/trial.hpp"
#include "truth.hpp"

#include <CppUTest/TestHarness.h>

using namespace acs;

namespace {

const sim::Timing kTiming{};  // 50 Hz, 20 s

ComponentConfig studyConfig(ErrorKind kind) {
  ComponentConfig c;
  c.controller.error = kind;
  return c;
}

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
      t.q_ND.coeffs() = -t.q_ND.coeffs();
    }
    return inner.command(t);
  }
  bool exchange(StateIn s, TorqueOut& torque) {
    if (s.step % 2 == 1) {
      s.q_NB.coeffs() = -s.q_NB.coeffs();
    }
    return inner.exchange(s, torque);
  }
};

}  // namespace

TEST_GROUP(Study){};

TEST(Study, ManifoldSettlesEveryTrialWithinFiveHundredthsOfADegree) {
  for (const sim::RunSpec& spec : sim::studyTrials()) {
    const sim::Metrics m = runDirect(studyConfig(ErrorKind::Manifold), spec).metrics;
    CHECK_TRUE(m.final_error_deg < 0.05);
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
  // from SPEC §5.1's quintic. With J_simp the identity must fail.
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
          const Quat q_d(Eigen::AngleAxisd(angle, axis));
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
    if (inertia == DesignInertia::Full) {
      CHECK_TRUE(worst < 1e-9);
    } else {
      CHECK_TRUE(worst > 1e-3);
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
  // SPEC §4: the same ZOH closed loop with Dormand–Prince at 1e-12 per period; manifold on
  // every trial, Euler on trials 1–3 (4–6 are chaotic under Euler error).
  const std::vector<sim::RunSpec> trials = sim::studyTrials();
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
      test::State7 x;
      x << 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0;
      for (std::size_t k = 0; k < states.size(); ++k) {
        StateIn s;
        s.run = 1;
        s.step = k;
        s.t_s = kTiming.time(k);
        s.q_NB = Quat(x[0], x[1], x[2], x[3]).normalized();
        s.omega_BN_B = x.tail<3>();
        const Vec3 u = executive.onSample(s).command.torque_B;
        CHECK_TRUE(angleBetween(states[k].q_NB, s.q_NB) <= 1e-6);
        CHECK_TRUE((states[k].omega_BN_B - s.omega_BN_B).norm() <= 1e-8);
        CHECK_TRUE((torques[k] - u).norm() <= 1e-6 * peak);
        x = test::integrateDopri(x, kTiming.h(), inertiaFull(), u, 1e-12);
      }
    }
  }
}
