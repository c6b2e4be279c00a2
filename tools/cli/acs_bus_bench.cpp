// acs-bus-bench: the floor under SIL — a raw Fast DDS ping-pong with the SIL's own message
// types, topics, QoS and transport, but no component and no plant. `--role echo` answers
// every acs/state with an acs/torque of the same (run, step); `--role ping` times them.
#include <csignal>
#include <cstdio>
#include <iostream>

#include "acs/bus/dds_link.hpp"
#include "acs/bus/wire.hpp"
#include "options.hpp"

using namespace acs;

namespace {
volatile std::sig_atomic_t g_stop = 0;
void requestStop(int) { g_stop = 1; }

int echo(bus::Participant& p) {
  auto* states = p.reader(bus::TopicId::State);
  auto* torques = p.writer(bus::TopicId::Torque);
  auto* targets = p.reader(bus::TopicId::Target);  // the endpoints an FSW has, so ping can match
  if (states == nullptr || torques == nullptr || targets == nullptr) {
    std::cerr << "acs-bus-bench: " << p.error() << '\n';
    return 1;
  }
  bool matched = false;
  while (g_stop == 0) {
    if (const auto s = bus::takeNext<bus::wire::AttitudeState>(states, bus::Seconds(0.1))) {
      matched = matched || bus::waitForMatch(torques, bus::Seconds(2.0));
      bus::wire::TorqueCommand t;
      t.run(s->run());
      t.step(s->step());
      torques->write(&t);
    }
  }
  return 0;
}

int ping(bus::Participant& p, std::uint64_t samples) {
  bus::DdsLink link(p, bus::LinkTimeouts{});
  if (!link.connect()) {
    std::cerr << "acs-bus-bench: " << link.error() << '\n';
    return 3;
  }
  StateIn s;
  s.run = 1;
  for (std::uint64_t k = 0; k < samples; ++k) {
    s.step = k;
    TorqueOut torque;
    if (!link.exchange(s, torque)) {
      std::cerr << "acs-bus-bench: " << link.error() << '\n';
      return 4;
    }
  }
  const tools::Spread rt = tools::spreadOf(link.roundTripsUs());
  std::printf(
      "raw ping-pong: %llu round trips; median %.0f us p99 %.0f us max %.0f us; "
      "discovery %.3f s\n",
      static_cast<unsigned long long>(samples), rt.median, rt.p99, rt.max, link.discoverySeconds());
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Raw Fast DDS ping-pong on the SIL's topics and QoS: the round-trip floor."};
  app.name("acs-bus-bench");
  tools::BusFlags bus;
  std::string role;
  std::uint64_t samples = 10000;
  tools::addBusFlags(app, bus);
  app.add_option("--role", role, "echo (answers states) or ping (times round trips)")
      ->required()
      ->check(CLI::IsMember({"echo", "ping"}));
  app.add_option("--samples", samples, "Round trips to time")->check(CLI::Range(1, 100000000));
  if (const auto rc = tools::parseCommandLine(app, argc, argv)) {
    return *rc;
  }
  std::signal(SIGINT, requestStop);
  std::signal(SIGTERM, requestStop);
  bus::BusOptions options;
  options.domain = bus.domain;
  options.name = "acs-bus-bench-" + role;
  options.interfaces = bus.interfaces;
  options.peers = bus.peers;
  bus::Participant p(options);
  if (!p.ok()) {
    std::cerr << "acs-bus-bench: " << p.error() << '\n';
    return 1;
  }
  return role == "echo" ? echo(p) : ping(p, samples);
}
