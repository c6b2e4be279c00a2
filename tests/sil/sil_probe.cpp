// A test peer on the bus. `watch`: waits for an FSW telemetry mode. `bad-input`: plays a
// plant that sends bad states and a bad target, and checks the FSW's answers.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "acs/bus/dds_link.hpp"
#include "acs/bus/wire.hpp"
#include "support/inputs.hpp"
#include "support/rotations.hpp"

using namespace acs;
using acs::test::stateAt;

namespace {

int fail(const std::string& what) {
  std::fprintf(stderr, "sil_probe: FAIL: %s\n", what.c_str());
  return 1;
}

// The telemetry of one step, skipping older samples (telemetry is best effort).
std::optional<Telemetry> telemetryOf(eprosima::fastdds::dds::DataReader* reader,
                                     std::uint64_t step) {
  while (const auto t = bus::takeNext<bus::wire::AcsTelemetry>(reader, bus::Seconds(2.0))) {
    if (t->step() == step) {
      return bus::fromWire(*t);
    }
  }
  return std::nullopt;
}

int watch(bus::Participant& p, const std::string& mode, double timeout_s) {
  const int wanted = mode == "SAFE" ? 2 : (mode == "TRACK" ? 1 : 0);
  auto* reader = p.reader(bus::TopicId::Telemetry);
  const auto deadline = std::chrono::steady_clock::now() + bus::Seconds(timeout_s);
  while (std::chrono::steady_clock::now() < deadline) {
    if (const auto t = bus::takeNext<bus::wire::AcsTelemetry>(reader, bus::Seconds(0.2))) {
      if (t->mode() == wanted) {
        std::printf("sil_probe: FSW in %s at step %llu\n", mode.c_str(),
                    static_cast<unsigned long long>(t->step()));
        return 0;
      }
    }
  }
  return fail("no telemetry in mode " + mode + " within " + std::to_string(timeout_s) + " s");
}

int badInput(bus::Participant& p) {
  bus::DdsLink link(p, bus::LinkTimeouts{});
  auto* telemetry = p.reader(bus::TopicId::Telemetry);
  if (!link.connect() || !bus::waitForMatch(telemetry, bus::Seconds(10.0))) {
    return fail(link.error());
  }
  const TargetIn target = test::targetAt(test::axisAngle(1.0, Vec3::UnitX()));
  if (!link.command(target)) {
    return fail(link.error());
  }
  struct Case {
    const char* what;
    StateIn state;
    bool answered;
  };
  const Case cases[] = {
      {"valid", stateAt(0, Quat::Identity(), Vec3::Zero()), true},
      {"NaN rate", stateAt(1, Quat::Identity(), Vec3(test::kNaN, 0.0, 0.0)), true},
      {"non-unit quaternion", stateAt(2, Quat(2.0, 0.0, 0.0, 0.0), Vec3::Zero()), true},
      {"valid", stateAt(3, Quat::Identity(), Vec3::Zero()), true},
      {"old step number", stateAt(1, Quat::Identity(), Vec3::Zero()), false},
  };
  std::uint32_t expected_rejections = 0;
  for (const Case& c : cases) {
    if (!link.publish(c.state)) {
      return fail(link.error());
    }
    const auto torque =
        link.awaitTorque(c.state.run, c.state.step, bus::Seconds(c.answered ? 2.0 : 0.3));
    if (c.answered != torque.has_value()) {
      return fail(std::string(c.what) + ": torque " + (torque ? "sent" : "missing"));
    }
    if (torque && !torque->torque_B.allFinite()) {
      return fail(std::string(c.what) + ": non-finite torque");
    }
    expected_rejections += std::string(c.what) == "valid" ? 0 : 1;
    const auto t = telemetryOf(telemetry, c.state.step);
    if (!t || t->rejected_states != expected_rejections) {
      return fail(std::string(c.what) + ": telemetry does not count it");
    }
    std::printf("sil_probe: %-20s answered=%d rejected_states=%u faults=0x%x\n", c.what,
                torque.has_value(), t->rejected_states, t->faults);
  }
  TargetIn zero = target;
  zero.seq = 2;
  zero.q_ND = Quat(0.0, 0.0, 0.0, 0.0);
  if (!link.command(zero)) {
    return fail(link.error());
  }
  const StateIn next = stateAt(4, Quat::Identity(), Vec3::Zero());
  link.publish(next);
  const auto torque = link.awaitTorque(next.run, next.step, bus::Seconds(2.0));
  const auto t = telemetryOf(telemetry, next.step);
  if (!torque || !torque->torque_B.allFinite() || !t || t->rejected_targets != 1 ||
      !(t->faults & fault::kTargetRejected)) {
    return fail("zero-quaternion target: not rejected and counted");
  }
  // The previous target is kept: the error is still the 1 rad roll to it.
  if (std::fabs(t->error_angle - 1.0) > 1e-9) {
    return fail("zero-quaternion target: the previous target was not kept");
  }
  std::printf("sil_probe: zero target rejected, rejected_targets=%u, previous target kept\n",
              t->rejected_targets);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr,
                 "usage: sil_probe DOMAIN watch MODE TIMEOUT_S | sil_probe DOMAIN bad-input\n");
    return 2;
  }
  bus::BusOptions options;
  options.domain = static_cast<std::uint32_t>(std::atoi(argv[1]));
  options.name = "sil-probe";
  bus::Participant p(options);
  if (!p.ok()) {
    return fail(p.error());
  }
  const std::string command = argv[2];
  if (command == "watch" && argc == 5) {
    return watch(p, argv[3], std::atof(argv[4]));
  }
  if (command == "bad-input") {
    return badInput(p);
  }
  std::fprintf(stderr, "sil_probe: unknown command\n");
  return 2;
}
