// The CSM study in process (sim/README.md, "The CSM study"): the csm component (IMU counts,
// rate observer, jets, the csm gains, trapezoidal slews at 0.5 °/s) flying the six study
// targets on sim::CsmPlant, 300 s at 10 Hz, for both platform alignments; the IMU's loss at
// gimbal lock and what the FSW does then; the rate estimator against its design bound;
// determinism.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "acs/csm_vehicle.hpp"
#include "acs/imu_attitude.hpp"
#include "acs/rcs.hpp"
#include "acs/sim/csm_study.hpp"
#include "acs/sim/direct_link.hpp"
#include "acs/sim/trial.hpp"

#include "csm_config.hpp"

#include <CppUTest/TestHarness.h>

using namespace acs;

namespace {

const sim::Timing kTiming{10.0, 300.0};  // 3000 DAP periods
const Euler321 kPlatformN{0.0, 0.0, 0.0};
constexpr double kFinalBoundDeg = 0.5;  // the study's success: within 0.5° of the target
constexpr int kLostTrial = 5;           // body x along -y of N: MGA -90° with P = N

using test::csmConfig;

struct CsmRun {
  sim::TrialResult result;
  sim::RateErrorFigures rate;
};

CsmRun runCsm(ErrorKind kind, const sim::RunSpec& spec, const Euler321& platform,
              std::ostream* csv = nullptr) {
  CsmDapComponent dap;
  CHECK_TRUE(dap.configure(csmConfig(kind, platform)) == Status::Ok);
  sim::DirectLink link(dap);
  sim::CsmPlant plant = sim::trialPlant<sim::CsmPlant>(platform);
  sim::RateErrorAccumulator rate;
  CsmRun run;
  run.result = sim::runTrial(link, plant, 1, spec, kTiming, csv, [&](const StateIn& truth) {
    rate.add(link.telemetry(), truth.omega_BN_B);
  });
  run.rate = rate.result();
  CHECK_TRUE(run.result.outcome.completed);
  CHECK_TRUE(run.result.csm.has_value());
  return run;
}

//! One period of a closed loop as the FSW and the plant saw it.
struct Row {
  ImuSample sample;
  JetCommand command;
  Telemetry telemetry;
  sim::RigidBodyState truth;
};

std::vector<Row> flyRows(const sim::RunSpec& spec, const Euler321& platform,
                         ErrorKind kind = ErrorKind::Manifold, JetLaw law = JetLaw::Pd) {
  CsmDapComponent dap;
  CHECK_TRUE(dap.configure(csmConfig(kind, platform, law)) == Status::Ok);
  sim::DirectLink link(dap);
  sim::CsmPlant plant = sim::trialPlant<sim::CsmPlant>(platform);
  std::vector<Row> rows;
  const sim::LoopOutcome outcome =
      sim::runClosedLoop(link, plant, 1, sim::targetCommand(spec, 1), kTiming,
                         [&](const ImuSample& s, const JetCommand& c) {
                           rows.push_back(Row{s, c, link.telemetry(), plant.body().state()});
                         });
  CHECK_TRUE(outcome.completed);
  return rows;
}

bool finite(const Telemetry& t) {
  return t.attitude_error.allFinite() && t.rate_error.allFinite() && std::isfinite(t.error_angle) &&
         t.torque_B.allFinite() && t.omega_est_B.allFinite();
}

}  // namespace

TEST_GROUP(CsmStudy){};

// With P = N, trial 5's target is the IMU's own gimbal lock: the platform is lost on the way
// for both laws. The manifold law flies the other five to within 0.5°, the IMU aligned.
TEST(CsmStudy, WithThePlatformAtNTrialFiveLosesTheImuAndTheManifoldLawEndsTheOthers) {
  const std::vector<sim::RunSpec> trials = sim::studyTrials();
  for (ErrorKind kind : {ErrorKind::Euler, ErrorKind::Manifold}) {
    for (int i = 1; i <= 6; ++i) {
      const CsmRun r = runCsm(kind, trials[static_cast<std::size_t>(i - 1)], kPlatformN);
      const sim::CsmMetrics& m = *r.result.csm;
      if (i == kLostTrial) {
        CHECK_TRUE(m.imu_lost_s.has_value());
        CHECK_TRUE(m.max_mga_deg >= sim::kPlatformLostMgaDeg);
      } else if (kind == ErrorKind::Manifold) {
        CHECK_FALSE(m.imu_lost_s.has_value());
        CHECK_TRUE(r.result.metrics.final_error_deg < kFinalBoundDeg);
      }
    }
  }
}

// Realigned to 3-2-1 (-40°, 10°, 26°) the six eigenaxis paths keep |MGA| below 40°: the
// manifold law ends all six within 0.5°.
TEST(CsmStudy, WithTheRealignedPlatformTheManifoldLawEndsAllSix) {
  for (const sim::RunSpec& spec : sim::studyTrials()) {
    const CsmRun r = runCsm(ErrorKind::Manifold, spec, sim::kRealignedPlatform321);
    const sim::CsmMetrics& m = *r.result.csm;
    CHECK_FALSE(m.imu_lost_s.has_value());
    CHECK_TRUE(m.max_mga_deg < 40.0);
    CHECK_TRUE(r.result.metrics.final_error_deg < kFinalBoundDeg);
    CHECK_TRUE(m.propellant_kg > 0.0 && m.firings > 0);
  }
}

// A target at yaw 88° with P = N turns the middle gimbal past 85°: the IMU is lost, the FSW
// answers with no firing from the first invalid sample on, enters SAFE five periods later and
// keeps every jet off; nothing is non-finite, and the body coasts (its rate stays the one it
// had when the jets stopped).
TEST(CsmStudy, AYawTargetAt88DegreesLosesTheImuAndTheFswKeepsEveryJetOff) {
  const sim::RunSpec spec = sim::userTarget(1, Euler321{0.0, 0.0, 88.0 * kRadPerDeg});
  const std::vector<Row> rows = flyRows(spec, kPlatformN);
  std::size_t lost = rows.size();
  for (std::size_t k = 0; k < rows.size(); ++k) {
    lost = !rows[k].sample.valid && lost == rows.size() ? k : lost;
  }
  CHECK_TRUE(lost < rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const Row& r = rows[k];
    CHECK_TRUE(finite(r.telemetry));
    CHECK_TRUE(r.truth.q_NB.coeffs().allFinite() && r.truth.omega_BN_B.allFinite());
    if (k < lost) {
      continue;
    }
    CHECK_FALSE(r.sample.valid);  // the loss is for the rest of the run
    for (std::uint16_t ticks : r.command.on_ticks) {
      UNSIGNED_LONGS_EQUAL(0, ticks);
    }
    UNSIGNED_LONGS_EQUAL(0, r.telemetry.jets_on);
    const bool safe = k >= lost + ComponentLimits::kBadToSafe - 1;
    ENUMS_EQUAL_INT(safe ? Mode::Safe : Mode::Track, r.telemetry.mode);
  }
  // Torque-free from the loss on: |H| in N is conserved (to the integrator's 1e-12).
  const auto h_N = [](const sim::RigidBodyState& s) {
    return (s.q_NB * (inertiaFull() * s.omega_BN_B)).eval();
  };
  const Vec3 h_lost = h_N(rows[lost].truth);
  DOUBLES_EQUAL(0.0, (h_N(rows.back().truth) - h_lost).norm(), 1e-9 * h_lost.norm());
  CHECK_TRUE(h_lost.norm() > 0.0);
}

// The estimator's error along the realigned study: within its design bound, the CDU noise's
// worst case through the observer (1.1 × 0.862 s⁻¹ × 1.5 counts = 0.0156 °/s) plus the lag
// behind the unmodelled products of inertia during the ramps (1.55 s × 6.8e-5 rad/s² =
// 0.006 °/s): fsw/README.md, "Rate observer".
TEST(CsmStudy, TheRateEstimatorStaysWithinItsDesignBound) {
  const double bound_deg_s = 0.0156 + 1.55 * 6.8e-5 * kDegPerRad;
  for (const sim::RunSpec& spec : sim::studyTrials()) {
    const CsmRun r = runCsm(ErrorKind::Manifold, spec, sim::kRealignedPlatform321);
    UNSIGNED_LONGS_EQUAL(kTiming.lastStep() + 1, r.rate.steps);
    CHECK_TRUE(r.rate.max_deg_s < bound_deg_s);
    CHECK_TRUE(r.rate.rms_deg_s <= r.rate.max_deg_s && r.rate.rms_deg_s > 0.0);
  }
}

namespace {
//! What the plant checks of every period: counts a CDU reports (|MGA| at most 90°), the IMU
//! lost for good once lost, on-times of 0 or 23-160 whole ticks, and couples whose forces
//! cancel (the net impulse of a period is rounding of ~445 N × 0.1 s); returns whether the
//! IMU was lost.
bool checkPlantRules(const std::vector<Row>& rows) {
  const rcs::JetTable jets = rcs::nominalJets();
  bool lost = false;
  for (const Row& r : rows) {
    CHECK_TRUE(finite(r.telemetry));
    CHECK_TRUE(!lost || !r.sample.valid);
    lost = lost || !r.sample.valid;
    if (r.sample.valid) {
      CHECK_TRUE(checkImuSample(r.sample) == ImuStatus::Ok);
    }
    Vec3 impulse = Vec3::Zero();
    for (std::size_t j = 0; j < jets.size(); ++j) {
      const std::uint16_t ticks = r.command.on_ticks[j];
      CHECK_TRUE(ticks == 0 || (ticks >= rcs::kMinOnTicks && ticks <= rcs::kTicksPerPeriod));
      impulse += ticks * rcs::kTick_s * jets[j].force_B();
    }
    CHECK_TRUE(impulse.norm() < 1e-9);
  }
  return lost;
}
}  // namespace

// The phase-plane law (fsw/README.md, "The phase-plane jet law") on the six realigned slews:
// every period within the plant's rules and the IMU kept, no firing while the errors lie
// between its switch lines and rate lines, and each slew ended inside the deadband's corner
// (√3 · 0.5° = 0.87°, the axes' deadbands together).
TEST(CsmStudy, ThePhasePlaneLawEndsTheRealignedSlewsWithLegalFirings) {
  const double corner_deg = std::sqrt(3.0) * 0.5;
  // The control axes, rows: the unit torques of the roll, A/C and B/D couples.
  const Mat3 C = coupleTorques(jetTorques(rcs::nominalJets()), RollQuads::AC);
  const Mat3 axes = C.colwise().normalized().transpose();
  const double deadband = 0.5 * kRadPerDeg;
  const double rate_lines = 0.5 * kRadPerDeg;
  for (const sim::RunSpec& spec : sim::studyTrials()) {
    const std::vector<Row> rows =
        flyRows(spec, sim::kRealignedPlatform321, ErrorKind::Manifold, JetLaw::PhasePlane);
    CHECK_FALSE(checkPlantRules(rows));
    std::uint32_t fired = 0;
    std::uint32_t coasting = 0;
    for (const Row& r : rows) {
      // Between the switch lines (|e + w/0.6| <= 0.5°) and the rate lines on every axis, the
      // law coasts: no jet fires (the PD would, on any error above its 6 N·m deadband).
      const Vec3 e = axes * r.telemetry.attitude_error;
      const Vec3 w = axes * r.telemetry.rate_error;
      const bool coast = ((e + w / 0.6).cwiseAbs().maxCoeff() <= deadband) &&
                         (w.cwiseAbs().maxCoeff() <= rate_lines);
      coasting += coast ? 1U : 0U;
      for (const std::uint16_t t : r.command.on_ticks) {
        fired += t > 0 ? 1U : 0U;
        CHECK_TRUE(!coast || t == 0);
      }
    }
    CHECK_TRUE(fired > 0);
    CHECK_TRUE(coasting > rows.size() / 2);  // most of the slew is coasting
    CHECK_TRUE(angleBetween(rows.back().truth.q_NB, spec.q_ND) * kDegPerRad < corner_deg);
  }
}

// The AGC's gimbal error (AMGB once a second, KALCMANU's steering) on the same plant: every
// period within the plant's rules; realigned it ends all six slews within 0.5°, and with
// P = N trial 5 loses the IMU as the other laws do.
TEST(CsmStudy, TheGimbalErrorFliesWithinThePlantsRulesAndEndsTheRealignedSlews) {
  const std::vector<sim::RunSpec> trials = sim::studyTrials();
  for (int i = 1; i <= 6; ++i) {
    const sim::RunSpec& spec = trials[static_cast<std::size_t>(i - 1)];
    const std::vector<Row> realigned = flyRows(spec, sim::kRealignedPlatform321, ErrorKind::Gimbal);
    CHECK_FALSE(checkPlantRules(realigned));
    const double final_deg = angleBetween(realigned.back().truth.q_NB, spec.q_ND) * kDegPerRad;
    CHECK_TRUE(final_deg < kFinalBoundDeg);
    const bool lost = checkPlantRules(flyRows(spec, kPlatformN, ErrorKind::Gimbal));
    CHECK_EQUAL(i == kLostTrial, lost);
  }
}

TEST(CsmStudy, DirectRunsAreDeterministic) {
  const sim::RunSpec spec = sim::studyTrials()[5];
  for (ErrorKind kind : {ErrorKind::Euler, ErrorKind::Manifold, ErrorKind::Gimbal}) {
    std::ostringstream first;
    std::ostringstream second;
    runCsm(kind, spec, kPlatformN, &first);
    runCsm(kind, spec, kPlatformN, &second);
    CHECK_TRUE(first.str().size() > 100000);
    CHECK_TRUE(first.str() == second.str());
    CHECK_TRUE(first.str().find("nan") == std::string::npos);
  }
}

namespace {
//! Trial 6 (the largest turn that keeps the IMU with P = N) on the manifold law with jet A1
//! failed off from 0 s, the ground's script played; each command's on-time of A1 and the
//! final geodesic error [deg].
struct FailedOffRun {
  std::vector<std::uint16_t> a1_ticks;
  double final_error_deg = 0.0;
};

FailedOffRun flyWithA1FailedOff(const std::vector<sim::ScriptedCommand>& script) {
  const sim::RunSpec spec = sim::studyTrials()[5];
  CsmDapComponent dap;
  CHECK_TRUE(dap.configure(csmConfig(ErrorKind::Manifold, kPlatformN)) == Status::Ok);
  sim::DirectLink link(dap);
  sim::JetFailures failures;
  failures.off = sim::JetFailure{rcs::jetIndex(0, 1), 0.0};
  sim::CsmPlant plant = sim::trialPlant<sim::CsmPlant>(kPlatformN, failures);
  FailedOffRun run;
  const sim::LoopOutcome outcome = sim::runClosedLoop(
      link, plant, 1, sim::targetCommand(spec, 1), kTiming,
      [&](const ImuSample&, const JetCommand& c) {
        run.a1_ticks.push_back(c.on_ticks[static_cast<std::size_t>(rcs::jetIndex(0, 1))]);
      },
      script);
  CHECK_TRUE(outcome.completed);
  run.final_error_deg = angleBetween(plant.body().state().q_NB, spec.q_ND) * kDegPerRad;
  return run;
}
}  // namespace

// A jet failed off: the FSW that does not know still ends the slew, through the jet's couple
// partner and the other axes' couples; told by SET_JET_ENABLE at step 0 it never commands the
// jet again and ends the slew too.
TEST(CsmStudy, AFailedOffJetStillLetsTheSlewEndToldOrNot) {
  const FailedOffRun unaware = flyWithA1FailedOff({});
  CHECK_TRUE(*std::max_element(unaware.a1_ticks.begin(), unaware.a1_ticks.end()) > 0);
  CHECK_TRUE(unaware.final_error_deg < 0.1);

  sim::ScriptedCommand disable;
  disable.command.seq = 1;
  disable.command.opcode = static_cast<std::uint16_t>(Opcode::SetJetEnable);
  disable.command.args[0] = 0xFFFF - 1;  // every jet but A1 (bit 0)
  const FailedOffRun told = flyWithA1FailedOff({disable});
  for (const std::uint16_t ticks : told.a1_ticks) {
    UNSIGNED_LONGS_EQUAL(0, ticks);
  }
  CHECK_TRUE(told.final_error_deg < 0.1);
}
