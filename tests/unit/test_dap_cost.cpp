// Cost of the csm DAP's parts per 0.1 s step on the host (fsw/README.md, "Measured
// figures"): IMU attitude, rate observer (propagate + correct), jet selection, and those
// with the PD law, which is nearly the whole csm step. Each call timed separately (the
// timer's own cost is printed and included); the median and the 99.99th percentile are
// printed. The check is a ceiling far above the expected cost: it catches a part that has
// become pathologically slow, not a busy machine.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <vector>

#include "acs/cdu.hpp"
#include "acs/controller.hpp"
#include "acs/csm_gains.hpp"
#include "acs/imu_attitude.hpp"
#include "acs/jet_selection.hpp"
#include "acs/rate_observer.hpp"
#include "acs/so3.hpp"

// clang-format off
#include <CppUTest/TestHarness.h>  // last: its operator new macro breaks Eigen
// clang-format on

using acs::Quat;
using acs::Vec3;
using Clock = std::chrono::steady_clock;

namespace {

constexpr std::size_t kCalls = 100000;
constexpr double kCeilingNs = 20000.0;  //!< 20 µs: ~50x the expected median

struct Figures {
  double median_ns;
  double p9999_ns;
};

template <typename Call>
Figures timeCalls(const Call& call) {
  std::vector<double> ns(kCalls);
  for (std::size_t i = 0; i < kCalls; ++i) {
    const auto start = Clock::now();
    call(i);
    const auto stop = Clock::now();
    ns[i] = std::chrono::duration<double, std::nano>(stop - start).count();
  }
  const auto at = [&](double fraction) {
    const auto k = static_cast<std::size_t>(fraction * static_cast<double>(kCalls - 1));
    std::nth_element(ns.begin(), ns.begin() + static_cast<std::ptrdiff_t>(k), ns.end());
    return ns[k];
  };
  return Figures{at(0.5), at(0.9999)};
}

void print(const char* what, const Figures& f) {
  std::printf("\n  %-44s median %7.1f ns   p99.99 %8.1f ns", what, f.median_ns, f.p9999_ns);
}

//! IMU samples along a 0.5°/s coast about a skew axis (the counts move ~4.5 a period).
std::vector<acs::ImuSample> samples(std::size_t n) {
  std::vector<acs::ImuSample> out;
  const Vec3 omega = 0.5 * acs::kRadPerDeg * Vec3(0.3, -0.8, 0.52).normalized();
  for (std::size_t k = 0; k < n; ++k) {
    const acs::Gimbal231 g = acs::toGimbal231(acs::Exp(0.1 * static_cast<double>(k) * omega));
    acs::ImuSample s;
    s.step = k;
    s.oga_cnt = acs::cdu::count(g.outer);
    s.iga_cnt = acs::cdu::count(g.inner);
    s.mga_cnt = acs::cdu::count(g.middle);
    s.valid = true;
    out.push_back(s);
  }
  return out;
}

}  // namespace

TEST_GROUP(DapCost){};

TEST(DapCost, PartsOfOneStep) {
  const std::vector<acs::ImuSample> imu = samples(3000);
  std::mt19937 rng(1);
  std::normal_distribution<double> normal(0.0, 300.0);  // [N·m] demands around the minimum
  std::vector<Vec3> demands;
  for (int k = 0; k < 4096; ++k) {
    demands.emplace_back(normal(rng), normal(rng), normal(rng));
  }
  acs::RateObserver observer;
  observer.configure(acs::RateObserverConfig{});
  acs::JetSelector selector;
  CHECK(selector.configure(acs::JetSelectionConfig{}, acs::rcs::nominalJets()) ==
        acs::JetSelectionStatus::Ok);
  acs::AttitudeController law;
  law.configure(acs::csm::controllerConfig(acs::ErrorKind::Manifold));
  acs::Reference ref;
  ref.q_ND = acs::Exp(Vec3(0.5, -0.2, 0.3));
  ref.omega_DN_D = Vec3(0.0, 0.005, 0.006);

  Quat q = Quat::Identity();
  acs::JetSelection jets;
  double sink = 0.0;  // consumed below so no call is optimized away
  const Figures clock = timeCalls([](std::size_t) {});
  const Figures attitude = timeCalls([&](std::size_t i) {
    sink += static_cast<double>(acs::imuAttitude(imu[i % imu.size()], Quat::Identity(), q));
  });
  const Figures estimate = timeCalls([&](std::size_t i) {
    observer.propagate(jets.effect);
    observer.correct(acs::fromGimbal231(acs::gimbalAngles(imu[i % imu.size()])));
  });
  observer.reset();
  const Figures select = timeCalls([&](std::size_t i) {
    sink += static_cast<double>(selector.select(demands[i % demands.size()], jets));
  });
  observer.reset();
  selector.reset();
  const Figures step = timeCalls([&](std::size_t i) {
    if (acs::imuAttitude(imu[i % imu.size()], Quat::Identity(), q) == acs::ImuStatus::Ok) {
      observer.propagate(jets.effect);
      observer.correct(q);
      const acs::ControlOutput u = law.update(observer.attitude(), observer.rate(), ref);
      sink += static_cast<double>(selector.select(u.torque_B, jets));
    }
  });
  sink += observer.rate().norm() + static_cast<double>(jets.jets_on);
  print("timer overhead (empty call, included below)", clock);
  print("IMU attitude (check + q_NP * q_PB)", attitude);
  print("rate observer (propagate + correct)", estimate);
  print("jet selection", select);
  print("IMU + observer + PD law + selection", step);
  std::printf("\n  (%zu calls each; checksum %g)", kCalls, sink);
  CHECK(step.median_ns < kCeilingNs);
  CHECK(attitude.median_ns + estimate.median_ns + select.median_ns < kCeilingNs);
}
