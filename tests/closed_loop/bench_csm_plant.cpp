// The cost of the CSM's plant side per DAP period (jets on the body, then the IMU read), and
// of a whole 300 s trial's worth of it. Ignored by CTest (timings are no pass/fail matter on a
// shared machine); run by hand: csm_plant_tests -ri -g CsmPlantBenchmark -v
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <vector>

#include "acs/sim/imu.hpp"
#include "acs/sim/rcs_actuator.hpp"
#include "truth.hpp"

#include "support/check.hpp"  // last: it includes CppUTest

using namespace acs;
using Clock = std::chrono::steady_clock;

namespace {

constexpr int kPeriods = 3000;  // a 300 s trial

double medianOf(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

// 4 jets: a pitch couple for 100 ticks and a yaw couple for 41 (pieces of 41, 59 and 60 ticks,
// 2 RK4 sub-steps each), pushing + on even periods and − on odd ones so that the rates stay
// near 1 °/s.
JetCommand fourJets(int k) {
  const int plus = k % 2 == 0 ? 1 : 2;
  const int minus = 3 - plus;
  JetCommand c;
  c.on_ticks[rcs::jetIndex(0, plus)] = 100;
  c.on_ticks[rcs::jetIndex(2, minus)] = 100;
  c.on_ticks[rcs::jetIndex(1, plus)] = 41;
  c.on_ticks[rcs::jetIndex(3, minus)] = 41;
  return c;
}

JetCommand noJets(int /*k*/) { return JetCommand{}; }

struct TrialTiming {
  double period_median_us;  //!< one period: the command applied, then the IMU read
  double trial_ms;          //!< the whole 3000 periods, in CPU time (the machine is shared)
};

// One trial from a slow tumble, each period timed apart and the whole timed together.
template <class Commands>
TrialTiming timeTrial(Commands commands) {
  sim::RigidBodyState start;
  start.omega_BN_B = test::slowTumbleRate();
  sim::RigidBodyPlant body(inertiaFull(), start);
  sim::RcsActuator rcs;
  sim::Imu imu;
  std::vector<double> us(kPeriods);
  int valid = 0;
  const std::clock_t begin = std::clock();
  for (int k = 0; k < kPeriods; ++k) {
    const Clock::time_point t0 = Clock::now();
    (void)rcs.apply(commands(k), body);
    valid += imu.read(body.state().q_NB, 1, static_cast<std::uint64_t>(k), 0.1 * k).valid;
    us[static_cast<std::size_t>(k)] =
        std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
  }
  const double trial_ms = 1e3 * static_cast<double>(std::clock() - begin) / CLOCKS_PER_SEC;
  CHECK_TRUE(valid > 0);
  return TrialTiming{medianOf(us), trial_ms};
}

// Medians over `runs` trials of the per-period median and of the whole trial.
template <class Commands>
TrialTiming medianTiming(Commands commands, int runs) {
  std::vector<double> period_us;
  std::vector<double> trial_ms;
  for (int r = 0; r < runs; ++r) {
    const TrialTiming t = timeTrial(commands);
    period_us.push_back(t.period_median_us);
    trial_ms.push_back(t.trial_ms);
  }
  return TrialTiming{medianOf(period_us), medianOf(trial_ms)};
}

}  // namespace

TEST_GROUP(CsmPlantBenchmark){};

IGNORE_TEST(CsmPlantBenchmark, PeriodAndTrialCost) {
  const TrialTiming none = medianTiming(noJets, 21);
  const TrialTiming four = medianTiming(fourJets, 21);
  std::printf(
      "\nCSM plant side, median of 21 trials of 3000 periods (jets + IMU read; trial in CPU "
      "time):\n"
      "  no jets: %.2f us per period, %.2f ms per trial\n"
      "  4 jets:  %.2f us per period, %.2f ms per trial\n",
      none.period_median_us, none.trial_ms, four.period_median_us, four.trial_ms);
}
