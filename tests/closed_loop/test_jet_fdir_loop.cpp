// Failed-on jets in the closed loop (fsw/README.md, "Failed-on jets"): the csm DAP on the CSM
// plant never isolates a jet on the study's nominal trials, isolates each failed-on jet within
// the stated bound and still ends the slew, and a failed-off jet is never taken for one.
#include <cmath>
#include <cstdint>
#include <vector>

#include "acs/csm_vehicle.hpp"
#include "acs/jet_fdir.hpp"
#include "acs/rcs.hpp"
#include "acs/sim/csm_study.hpp"
#include "acs/sim/direct_link.hpp"
#include "acs/sim/trial.hpp"

#include "csm_config.hpp"

#include <CppUTest/TestHarness.h>

using namespace acs;

namespace {

const Euler321 kPlatformN{0.0, 0.0, 0.0};

using test::csmConfig;

//! What a run's FDIR did, read from its JET_FAILED_ON events.
struct FdirRun {
  int events = 0;
  double jet = -1.0;
  double disabled = 0.0;
  double candidates = 0.0;
  double detected_s = -1.0;  //!< [s] the event's step times h
  double final_error_deg = 0.0;
  bool imu_lost = false;
  sim::TrialResult result;
};

FdirRun fly(ErrorKind kind, const sim::RunSpec& spec, const Euler321& platform,
            const sim::JetFailures& failures, const sim::Timing& timing) {
  CsmDapComponent dap;
  CHECK_TRUE(dap.configure(csmConfig(kind, platform)) == Status::Ok);
  sim::DirectLink link(dap);
  sim::CsmPlant plant(inertiaFull(), sim::RigidBodyState{}, platform, rcs::nominalJets(), failures);
  FdirRun run;
  EventBatch batch;
  run.result = sim::runTrial(link, plant, 1, spec, timing, nullptr, [&](const StateIn&) {
    const DrainResult d = dap.drainEvents(batch);
    for (std::size_t i = 0; i < d.count; ++i) {
      if (batch[i].id == static_cast<std::uint16_t>(EventId::JetFailedOn)) {
        ++run.events;
        run.jet = batch[i].values[0];
        run.disabled = batch[i].values[1];
        run.candidates = batch[i].values[2];
        run.detected_s = static_cast<double>(batch[i].step) * timing.h();
      }
    }
  });
  CHECK_TRUE(run.result.outcome.completed);
  run.final_error_deg = run.result.metrics.final_error_deg;
  run.imu_lost = run.result.csm->imu_lost_s.has_value();
  return run;
}

//! The jets whose torque has jet j's direction in the design table, computed apart from the
//! FDIR: the axial jets pair across the vehicle (A1 with C2), the roll jets of one sense are four.
unsigned sameTorque(int jet) {
  const rcs::JetTable jets = rcs::nominalJets();
  const Vec3 t = jets[static_cast<std::size_t>(jet)].torque_B().normalized();
  unsigned mask = 0;
  for (int j = 0; j < rcs::kJets; ++j) {
    if (jets[static_cast<std::size_t>(j)].torque_B().normalized().dot(t) > 1.0 - 1e-9) {
      mask |= 1U << j;
    }
  }
  return mask;
}

int bits(unsigned mask) {
  int n = 0;
  for (; mask != 0U; mask &= mask - 1U) {
    ++n;
  }
  return n;
}

const sim::Timing kTiming{10.0, 300.0};
constexpr double kFinalBoundDeg = 0.5;  // the study's success: within 0.5° of the target
constexpr double kConvergedDeg = 0.1;   // the sweep's: within 0.1°
constexpr double kArmedS = JetFdirLimits::kArmPeriods * rcs::kPeriod_s;

}  // namespace

TEST_GROUP(JetFdirLoop){};

// Six trials, both laws, both alignments: CDU quantisation, the observer's noise, the design
// inertia's mismatch and the Euler law's saturated tumbles never add up to a failed-on jet.
TEST(JetFdirLoop, TheNominalStudyNeverIsolatesAJet) {
  for (const Euler321& platform : {kPlatformN, sim::kRealignedPlatform321}) {
    for (ErrorKind kind : {ErrorKind::Euler, ErrorKind::Manifold}) {
      for (const sim::RunSpec& spec : sim::studyTrials()) {
        LONGS_EQUAL(0, fly(kind, spec, platform, {}, kTiming).events);
      }
    }
  }
}

// Each of the sixteen jets failed on, during trial 6's coast (30 s) and before the detector is
// armed (0 s): one JET_FAILED_ON within the bound, its set the jets of the same torque, and the
// manifold law still ends the slew within the sweep's 0.1° with the IMU kept (a stuck roll jet
// ends 0.10°-0.11° off unless the law damps the period's mean rate).
TEST(JetFdirLoop, EachFailedOnJetIsIsolatedWithinTheBoundAndTheSlewEnds) {
  const sim::RunSpec spec = sim::studyTrials()[5];
  for (const double from_s : {0.0, 30.0}) {
    for (int jet = 0; jet < rcs::kJets; ++jet) {
      sim::JetFailures f;
      f.on = sim::JetFailure{jet, from_s};
      const FdirRun r = fly(ErrorKind::Manifold, spec, sim::kRealignedPlatform321, f, kTiming);
      LONGS_EQUAL(1, r.events);
      const unsigned expected = sameTorque(jet);
      UNSIGNED_LONGS_EQUAL(expected, static_cast<unsigned>(r.disabled));
      LONGS_EQUAL(bits(expected), static_cast<int>(r.candidates));
      CHECK_TRUE(((expected >> static_cast<int>(r.jet)) & 1U) != 0U);
      CHECK_TRUE(r.detected_s >= from_s);
      CHECK_TRUE(r.detected_s - std::fmax(from_s, kArmedS) <= JetFdirLimits::kBound_s);
      CHECK_TRUE(r.final_error_deg < kConvergedDeg);
      CHECK_FALSE(r.imu_lost);
    }
  }
}

// A failed-off jet leaves a residual against its own torque whenever it is commanded; the
// detector explains it by the commanded firings and never takes it for a failed-on jet.
TEST(JetFdirLoop, AFailedOffJetIsNeverTakenForAFailedOnOne) {
  const sim::RunSpec spec = sim::studyTrials()[5];
  for (ErrorKind kind : {ErrorKind::Euler, ErrorKind::Manifold}) {
    for (int jet = 0; jet < rcs::kJets; ++jet) {
      sim::JetFailures f;
      f.off = sim::JetFailure{jet, 0.0};
      const FdirRun r = fly(kind, spec, sim::kRealignedPlatform321, f, kTiming);
      LONGS_EQUAL(0, r.events);
      CHECK_TRUE(kind == ErrorKind::Euler || r.final_error_deg < kFinalBoundDeg);
    }
  }
}
