// acs-bench: timing figures of SPEC §10 for the in-process parts. A benchmark, not a test.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <vector>

#include "acs/sim/direct_link.hpp"
#include "acs/sim/trial.hpp"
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

void print(const char* what, const Figures& f, std::size_t calls, double target_ns) {
  std::printf("%-34s median %8.1f ns   p99.99 %9.1f ns   (%zu calls; target median <= %.0f ns)\n",
              what, f.median_ns, f.p9999_ns, calls, target_ns);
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

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Times the controller step, the component step, the plant step and one direct "
      "20 s trial (median and 99.99th percentile)."};
  app.name("acs-bench");
  std::size_t calls = 1000000;
  std::size_t trials = 500;
  app.add_option("--calls", calls, "Calls per step benchmark")->check(CLI::Range(1000, 100000000));
  app.add_option("--trials", trials, "Direct 20 s trials to time")->check(CLI::Range(10, 100000));
  if (const auto rc = tools::parseCommandLine(app, argc, argv)) {
    return *rc;
  }
  const Figures clock = timeCalls(calls, [](std::size_t) {});
  std::printf("timer overhead (empty call)        median %8.1f ns (included in every figure)\n",
              clock.median_ns);
  const Quat q_d = sim::studyTrials()[5].q_ND;
  Vec3 sink = Vec3::Zero();  // consumed at the end so no call is optimized away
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
  {
    const std::vector<StateIn> states = recordedStates(ErrorKind::Manifold);
    AttitudeControlComponent component;
    component.configure(ComponentConfig{});
    const TargetIn target = sim::targetCommand(sim::studyTrials()[5], 1);
    component.step(&states[0], &target);
    StateIn s = states[0];
    const Figures f = timeCalls(calls, [&](std::size_t i) {
      const StateIn& r = states[i % states.size()];
      s.step = i + 1;
      s.t_s = r.t_s;
      s.q_NB = r.q_NB;
      s.omega_BN_B = r.omega_BN_B;
      sink += component.step(&s, nullptr).command.torque_B;
    });
    print("component step (manifold)", f, calls, 300);
  }
  {
    sim::RigidBodyPlant plant;
    const Vec3 u(1500.0, -2500.0, 1200.0);
    const Figures f = timeCalls(calls, [&](std::size_t i) {
      if (i % 1000 == 0) {
        plant.setState(sim::RigidBodyState{});
      }
      plant.advance(u, 0.02);
    });
    sink += plant.state().omega_BN_B;
    print("plant RK4 step", f, calls, 400);
  }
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
      sink.x() += r.metrics.final_error_deg;
    }
    std::sort(us.begin(), us.end());
    std::printf(
        "direct 20 s trial 6 (%-8s)       median %8.3f ms   max %11.3f ms   (%zu trials; "
        "target <= 2 ms)\n",
        kind == ErrorKind::Euler ? "euler" : "manifold", us[us.size() / 2] / 1000.0,
        us.back() / 1000.0, trials);
  }
  std::printf("(checksum %g)\n", sink.norm());
  return 0;
}
