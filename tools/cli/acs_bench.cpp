// acs-bench: timing figures of the in-process parts, the csm vehicle's too (tools/README.md,
// "acs-bench"). A benchmark, not a test: each figure is printed with the machine's load.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <optional>
#include <vector>

#include "acs/csm_gains.hpp"
#include "acs/csm_vehicle.hpp"
#include "acs/platform_planner.hpp"
#include "acs/sim/csm_study.hpp"
#include "acs/sim/direct_link.hpp"
#include "acs/sim/trial.hpp"
#include "exit_codes.hpp"
#include "options.hpp"

using namespace acs;
using Clock = std::chrono::steady_clock;

namespace {

struct Figures {
  double median_ns;
  double p9999_ns;
};

// Times each call separately; inputs cycle through a recorded trajectory.
Figures timeCalls(std::size_t calls, const std::function<void(std::size_t)>& call) {
  std::vector<double> ns(calls);
  for (std::size_t i = 0; i < calls; ++i) {
    const auto start = Clock::now();
    call(i);
    const auto stop = Clock::now();
    ns[i] = std::chrono::duration<double, std::nano>(stop - start).count();
  }
  const auto at = [&](double fraction) {
    const auto k = static_cast<std::size_t>(fraction * static_cast<double>(calls - 1));
    std::nth_element(ns.begin(), ns.begin() + static_cast<std::ptrdiff_t>(k), ns.end());
    return ns[k];
  };
  return Figures{at(0.5), at(0.9999)};
}

// The 1-minute load average now: the machine may be shared.
double load() {
  double avg[1] = {0.0};
  return getloadavg(avg, 1) == 1 ? avg[0] : -1.0;
}

void print(const char* what, const Figures& f, std::size_t calls, double target_ns) {
  std::printf(
      "%-34s median %8.1f ns   p99.99 %9.1f ns   (%zu calls; target median <= %.0f ns; "
      "load %.2f)\n",
      what, f.median_ns, f.p9999_ns, calls, target_ns, load());
}

// Every state of a 20 s trial 6 run, the inputs the benchmarks cycle through.
std::vector<StateIn> recordedStates(ErrorKind kind) {
  ComponentConfig c;
  c.controller.error = kind;
  AttitudeControlComponent component;
  component.configure(c);
  sim::DirectLink link(component);
  sim::IdealPlant plant;
  std::vector<StateIn> states;
  sim::runClosedLoop(link, plant, 1, sim::targetCommand(sim::studyTrials()[5], 1), sim::Timing{},
                     [&](const StateIn& s, const TorqueOut&) { states.push_back(s); });
  return states;
}

// The csm study's configuration: the csm gain set, trapezoid slews, the platform at N.
ComponentConfig csmConfig(ErrorKind kind) {
  ComponentConfig c;
  c.controller = csm::controllerConfig(kind);
  c.reference = csm::referenceConfig();
  return c;
}

const sim::Timing kCsmTiming{10.0, 300.0};

// Every IMU sample of a direct 300 s csm trial 6 (129°, MGA up to 45°), manifold law.
std::vector<ImuSample> recordedImuSamples() {
  CsmDapComponent dap;
  dap.configure(csmConfig(ErrorKind::Manifold));
  sim::DirectLink link(dap);
  sim::CsmPlant plant = sim::trialPlant<sim::CsmPlant>(Euler321{0.0, 0.0, 0.0});
  std::vector<ImuSample> samples;
  sim::runClosedLoop(link, plant, 1, sim::targetCommand(sim::studyTrials()[5], 1), kCsmTiming,
                     [&](const ImuSample& s, const JetCommand&) { samples.push_back(s); });
  return samples;
}

// The csm component step on the recorded samples, steps numbered on so none is ignored.
double benchCsmStep(std::size_t calls) {
  const std::vector<ImuSample> samples = recordedImuSamples();
  CsmDapComponent dap;
  dap.configure(csmConfig(ErrorKind::Manifold));
  const TargetIn target = sim::targetCommand(sim::studyTrials()[5], 1);
  dap.step(&samples[0], &target);
  ImuSample s = samples[0];
  double sink = 0.0;
  const Figures f = timeCalls(calls, [&](std::size_t i) {
    const ImuSample& r = samples[i % samples.size()];
    s = r;
    s.step = i + 1;
    sink += dap.step(&s, nullptr).telemetry.jets_on;
  });
  print("csm component step (manifold)", f, calls, 1000);
  return sink;
}

// [ms] This thread's CPU time: on a shared machine the wall time also counts the other
// processes' time slices.
double threadCpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

double medianOf(std::vector<double>& v) {
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

// Direct 300 s csm trials (trial 6, 3001 periods): the median and the maximum of the wall
// time, and the median of the thread's CPU time.
double benchCsmTrial(std::size_t trials) {
  CsmDapComponent dap;
  dap.configure(csmConfig(ErrorKind::Manifold));
  sim::DirectLink link(dap);
  const sim::RunSpec spec = sim::studyTrials()[5];
  std::vector<double> wall_ms;
  std::vector<double> cpu_ms;
  double sink = 0.0;
  for (std::size_t i = 0; i < trials; ++i) {
    sim::CsmPlant plant = sim::trialPlant<sim::CsmPlant>(Euler321{0.0, 0.0, 0.0});
    const auto start = Clock::now();
    const double cpu_start = threadCpu_ms();
    const sim::TrialResult r =
        sim::runTrial(link, plant, static_cast<std::uint32_t>(i + 1), spec, kCsmTiming, nullptr);
    cpu_ms.push_back(threadCpu_ms() - cpu_start);
    wall_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
    sink += r.metrics.final_error_deg;
  }
  const double wall_max = *std::max_element(wall_ms.begin(), wall_ms.end());
  std::printf(
      "direct 300 s csm trial 6 (manifold)  median %8.3f ms   max %11.3f ms   CPU median %.3f ms  "
      "(%zu trials; target median <= 2.5 ms; load %.2f)\n",
      medianOf(wall_ms), wall_max, medianOf(cpu_ms), trials, load());
  return sink;
}

// The controller update of both error kinds on the states of a trial 6 run.
double benchController(std::size_t calls) {
  const Quat q_d = sim::studyTrials()[5].q_ND;
  Vec3 sink = Vec3::Zero();
  for (ErrorKind kind : {ErrorKind::Euler, ErrorKind::Manifold}) {
    const std::vector<StateIn> states = recordedStates(kind);
    ControllerConfig cc;
    cc.error = kind;
    AttitudeController controller;
    controller.configure(cc);
    Reference ref;
    ref.q_ND = q_d;
    const Figures f = timeCalls(calls, [&](std::size_t i) {
      const StateIn& s = states[i % states.size()];
      sink += controller.update(s.q_NB, s.omega_BN_B, ref).torque_B;
    });
    print(kind == ErrorKind::Euler ? "controller update (euler)" : "controller update (manifold)",
          f, calls, 300);
  }
  return sink.norm();
}

// The ideal component step on those states, steps numbered on so none is ignored.
double benchComponentStep(std::size_t calls) {
  const std::vector<StateIn> states = recordedStates(ErrorKind::Manifold);
  AttitudeControlComponent component;
  component.configure(ComponentConfig{});
  const TargetIn target = sim::targetCommand(sim::studyTrials()[5], 1);
  component.step(&states[0], &target);
  StateIn s = states[0];
  Vec3 sink = Vec3::Zero();
  const Figures f = timeCalls(calls, [&](std::size_t i) {
    const StateIn& r = states[i % states.size()];
    s.step = i + 1;
    s.t_s = r.t_s;
    s.q_NB = r.q_NB;
    s.omega_BN_B = r.omega_BN_B;
    sink += component.step(&s, nullptr).command.torque_B;
  });
  print("component step (manifold)", f, calls, 300);
  return sink.norm();
}

// The platform planner on the study's six targets from the identity, in turn.
double benchPlanner(std::size_t calls) {
  const std::vector<sim::RunSpec> trials = sim::studyTrials();
  double sink = 0.0;
  const Figures f = timeCalls(calls, [&](std::size_t i) {
    sink += planPlatform(Quat::Identity(), trials[i % trials.size()].q_ND).max_mga_rad;
  });
  print("platform planner (one slew)", f, calls, 2000);
  return sink;
}

// One RK4 step of the plant under a constant torque, restarted every 1000 steps.
double benchPlantStep(std::size_t calls) {
  sim::RigidBodyPlant plant;
  const Vec3 u(1500.0, -2500.0, 1200.0);
  const Figures f = timeCalls(calls, [&](std::size_t i) {
    if (i % 1000 == 0) {
      plant.setState(sim::RigidBodyState{});
    }
    plant.advance(u, 0.02);
  });
  print("plant RK4 step", f, calls, 400);
  return plant.state().omega_BN_B.norm();
}

// Direct 20 s trials 6 of both error kinds: the median and the maximum.
double benchTrials(std::size_t trials) {
  double sink = 0.0;
  for (ErrorKind kind : {ErrorKind::Euler, ErrorKind::Manifold}) {
    ComponentConfig c;
    c.controller.error = kind;
    AttitudeControlComponent component;
    component.configure(c);
    sim::DirectLink link(component);
    const sim::RunSpec spec = sim::studyTrials()[5];
    std::uint32_t run = 1;
    std::vector<double> us;
    for (std::size_t i = 0; i < trials; ++i) {
      const auto start = Clock::now();
      const sim::TrialResult r = sim::runTrial(link, run++, spec, sim::Timing{}, nullptr);
      us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - start).count());
      sink += r.metrics.final_error_deg;
    }
    const double us_max = *std::max_element(us.begin(), us.end());
    std::printf(
        "direct 20 s trial 6 (%-8s)       median %8.3f ms   max %11.3f ms   (%zu trials; "
        "target <= 2 ms; load %.2f)\n",
        kind == ErrorKind::Euler ? "euler" : "manifold", medianOf(us) / 1000.0, us_max / 1000.0,
        trials, load());
  }
  return sink;
}

struct Options {
  std::size_t calls = 1000000;
  std::size_t trials = 500;
  std::size_t csm_trials = 50;
};

std::optional<int> parse(int argc, char** argv, Options& o) {
  CLI::App app{
      "Times the controller step, the component step (ideal and csm), the plant step, one "
      "direct 20 s trial and one direct 300 s csm trial (median and 99.99th percentile)."};
  app.name("acs-bench");
  app.add_option("--calls", o.calls, "Calls per step benchmark")
      ->check(CLI::Range(1000, 100000000));
  app.add_option("--trials", o.trials, "Direct 20 s trials to time")->check(CLI::Range(10, 100000));
  app.add_option("--csm-trials", o.csm_trials, "Direct 300 s csm trials to time")
      ->check(CLI::Range(10, 100000));
  return tools::parseCommandLine(app, argc, argv);
}

// Every benchmark in turn, each printing its figures; the sum of what they computed.
double run(const Options& o) {
  const Figures clock = timeCalls(o.calls, [](std::size_t) {});
  std::printf("timer overhead (empty call)        median %8.1f ns (included in every figure)\n",
              clock.median_ns);
  return benchController(o.calls) + benchComponentStep(o.calls) + benchPlantStep(o.calls) +
         benchTrials(o.trials) + benchCsmStep(o.calls) + benchCsmTrial(o.csm_trials) +
         benchPlanner(o.calls);
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  if (const auto rc = parse(argc, argv, options)) {
    return *rc;
  }
  // The checksum keeps every timed call from being optimized away.
  std::printf("(checksum %g)\n", run(options));
  return tools::exit_code::kOk;
}
