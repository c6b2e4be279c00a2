// A test peer on the bus. `watch`: waits for an FSW telemetry mode. `bad-input`: plays a
// plant that sends bad states and a bad target, and checks the FSW's answers.
// `second-plant`: plays two plants, the second one's target and state arriving while the
// first one's run is in progress, and checks that the FSW refuses and counts them.
// `refused-config`: declares runs the FSW cannot fly and checks the refusals' reasons.
// `handover`: a run declared while another plant ends its service is served, not refused.
// `run-end`: the end of service of the run in force ends it once its last state is served;
// another run's is ignored.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <thread>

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

// A run of the FSW's own settings (its flags) that no step ends.
bus::RunConfig probeRun(std::uint32_t run) {
  bus::RunConfig c;
  c.run = run;
  c.fsw_defaults = true;
  c.last_step = 1000000;
  return c;
}

int badInput(bus::Participant& p) {
  bus::DdsLink link(p, bus::LinkTimeouts{});
  auto* telemetry = p.reader(bus::TopicId::Telemetry);
  if (!link.connect() || !bus::waitForMatch(telemetry, bus::Seconds(10.0)) ||
      !link.declare(probeRun(test::kTestRun))) {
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
  // The largest step number is a step like any other: a valid state there is flown.
  const StateIn last = stateAt(std::numeric_limits<std::uint64_t>::max(), Quat::Identity());
  link.publish(last);
  const auto answer = link.awaitTorque(last.run, last.step, bus::Seconds(2.0));
  const auto at_last = telemetryOf(telemetry, last.step);
  if (!answer || !at_last || at_last->rejected_states != t->rejected_states ||
      (at_last->faults & fault::kStateRejected) != 0 || at_last->law_valid != 1) {
    return fail("the state at step 2^64 - 1 was not flown as a valid state");
  }
  std::printf("sil_probe: step %llu answered, law_valid=%u\n",
              static_cast<unsigned long long>(at_last->step), at_last->law_valid);
  return 0;
}

bus::BusOptions probeOptions(std::uint32_t domain, const std::string& name) {
  bus::BusOptions options;
  options.domain = domain;
  options.name = name;
  return options;
}

//! Plants A and B, each on its own participant (as two acs-plant processes are).
struct TwoPlants {
  explicit TwoPlants(std::uint32_t domain)
      : pa(probeOptions(domain, "sil-probe plant A")),
        pb(probeOptions(domain, "sil-probe plant B")) {}
  bus::Participant pa;
  bus::Participant pb;
  bus::DdsLink a{pa, bus::LinkTimeouts{}};
  bus::DdsLink b{pb, bus::LinkTimeouts{}};
};

StateIn restState(std::uint32_t run, std::uint64_t step) {
  StateIn s;
  s.run = run;
  s.step = step;
  s.t_s = 0.02 * static_cast<double>(step);
  return s;
}

// Plants A (1 rad roll target) and B (its own participant, 0.5 rad pitch targets): A's run is
// declared and served; both send a target; A's run begins; B declares its run and sends a
// second target and a state all the same (as a plant that ignores the handshake would), and A
// its next state. B must get no torque but a refusal of its run; A's next step must still
// track A's target (error angle 1 rad: B's would give 0.5) and its telemetry count B's state
// and the target B sent during the run.
int secondPlant(std::uint32_t domain) {
  TwoPlants plants(domain);
  bus::DdsLink& a = plants.a;
  bus::DdsLink& b = plants.b;
  auto* telemetry = plants.pa.reader(bus::TopicId::Telemetry);
  if (!a.connect() || !b.connect() || !bus::waitForMatch(telemetry, bus::Seconds(10.0))) {
    return fail(a.error() + b.error());
  }
  TargetIn target_a;
  target_a.seq = 1;
  target_a.q_ND = Quat(std::cos(0.5), std::sin(0.5), 0.0, 0.0);
  TargetIn target_b;
  target_b.seq = 1;
  target_b.q_ND = Quat(std::cos(0.25), 0.0, std::sin(0.25), 0.0);
  TorqueOut torque;
  if (!a.declare(probeRun(11)) || !a.command(target_a) || !b.command(target_b) ||
      !a.exchange(restState(11, 0), torque)) {
    return fail("plant A's first step: " + a.error() + b.error());
  }
  target_b.seq = 2;
  if (!b.command(target_b) || !b.publishConfig(probeRun(22))) {
    return fail("plant B's second target and its run: " + b.error());
  }
  // B's state comes while A's run goes on. The FSW holds it until A is heard again, then
  // refuses it. B's samples and A's are on different writers, so which arrives first is not
  // fixed: A steps on (at most 50 steps) until B is told and A's telemetry has counted B's
  // state and both its targets; the counters then must be exactly those.
  bus::wire::AttitudeState b_state = bus::toWire(restState(22, 0));
  auto* b_writer = plants.pb.writer(bus::TopicId::State);
  if (b_writer == nullptr || !bus::waitForMatch(b_writer, bus::Seconds(10.0)) ||
      !b_writer->write(&b_state)) {
    return fail("plant B's state not written");
  }
  std::optional<Telemetry> t;
  std::uint32_t faults = 0;  // of all of A's steps since the first
  bool refused = false;
  const auto counted = [&] { return t && t->rejected_states >= 1 && t->rejected_targets >= 1; };
  for (std::uint64_t step = 1; step <= 50 && !(refused && counted()); ++step) {
    if (!a.exchange(restState(11, step), torque)) {
      return fail("plant A's step " + std::to_string(step) + ": " + a.error());
    }
    if (b.awaitTorque(22, 0, bus::Seconds(0.02))) {
      return fail("plant B was answered while plant A's run was in progress");
    }
    refused = refused || b.error().find("refused run 22") != std::string::npos;
    t = telemetryOf(telemetry, step);
    if (!t || t->run != 11) {
      return fail("no telemetry of plant A's step " + std::to_string(step));
    }
    faults |= t->faults;
  }
  if (!refused) {
    return fail("plant B was not told it was refused: " + b.error());
  }
  std::printf("sil_probe: plant B: %s\n", b.error().c_str());
  std::printf(
      "sil_probe: plant A step %llu: error_angle=%.9f rejected_states=%u "
      "rejected_targets=%u faults since step 1=0x%x\n",
      static_cast<unsigned long long>(t->step), t->error_angle, t->rejected_states,
      t->rejected_targets, faults);
  // A's states and targets are valid: the rejections are B's state and its second target, and
  // its first when the FSW took it after A's first state (before it, the FSW's summary counts
  // it but no run's telemetry; the script checks that summary's total of two).
  if (std::fabs(t->error_angle - 1.0) > 1e-9) {
    return fail("plant B's target replaced plant A's");
  }
  if (t->rejected_states != 1 || t->rejected_targets < 1 || t->rejected_targets > 2 ||
      (faults & fault::kStateIgnored) == 0 || (faults & fault::kTargetRejected) == 0) {
    return fail("plant B's state and target are not counted in plant A's telemetry");
  }
  return 0;
}

// A run declared with a gain the law cannot take (k_q = -1) is refused with the reason, and
// a run declared for the other vehicle likewise; neither is flown.
int refusedConfig(bus::Participant& p) {
  bus::DdsLink link(p, bus::LinkTimeouts{});
  if (!link.connect()) {
    return fail(link.error());
  }
  bus::RunConfig bad = probeRun(31);
  bad.fsw_defaults = false;
  bad.component.controller.k_q = -1.0;
  if (link.declare(bad) || !link.refused() ||
      link.error().find("refused run 31: the controller settings are invalid") ==
          std::string::npos) {
    return fail("a gain of -1 was not refused with its reason: " + link.error());
  }
  std::printf("sil_probe: %s\n", link.error().c_str());
  bus::DdsLink other(p, bus::LinkTimeouts{});
  if (!other.connect()) {
    return fail(other.error());
  }
  bus::RunConfig csm = probeRun(32);
  csm.vehicle = bus::VehicleKind::Csm;
  csm.rate_hz = 10.0;
  if (other.declare(csm) || !other.refused() ||
      other.error().find("the run is for the csm vehicle; this FSW flies the ideal") ==
          std::string::npos) {
    return fail("a csm run was not refused by the ideal FSW: " + other.error());
  }
  std::printf("sil_probe: %s\n", other.error().c_str());
  return 0;
}

// Plant A's one-step run completes; plant B declares its run while A is still served (held);
// then A ends its service: B's run must be adopted, not refused.
int handover(std::uint32_t domain) {
  TwoPlants plants(domain);
  bus::DdsLink& a = plants.a;
  bus::DdsLink& b = plants.b;
  bus::RunConfig one_step = probeRun(41);
  one_step.last_step = 0;
  TorqueOut torque;
  if (!a.connect() || !b.connect() || !a.declare(one_step) ||
      !a.exchange(restState(41, 0), torque) || !b.publishConfig(probeRun(42))) {
    return fail("plant A's run and plant B's declaration: " + a.error() + b.error());
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // the FSW holds B's first
  a.endService();
  if (!b.awaitAnswer(bus::Seconds(5.0))) {
    return fail("plant B's run after plant A's end of service: " + b.error());
  }
  std::printf("sil_probe: plant B's run 42 adopted after plant A ended its service\n");
  return 0;
}

// Writes an end of service as the plant's link does, on a writer of its own, and waits until
// the FSW has it.
bool writeRunEnd(eprosima::fastdds::dds::DataWriter* writer, std::uint32_t run,
                 std::uint64_t last_step, std::uint64_t digest) {
  bus::wire::RunEnd end;
  end.run(run);
  end.last_step(last_step);
  end.config_digest(digest);
  return writer->write(&end) &&
         writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(5.0)) ==
             ReturnCode_t::RETCODE_OK;
}

// Plant A's run 51 (of a million steps) in progress: an end of service of another run is
// ignored (step 4 is still answered); one naming step 6 while step 4 is the last served waits
// for steps 5 and 6, which are answered, and then ends the service: the run counts as
// completed (the script checks the FSW's summary) and plant B's run is adopted.
int runEnd(std::uint32_t domain) {
  TwoPlants plants(domain);
  bus::DdsLink& a = plants.a;
  bus::DdsLink& b = plants.b;
  auto* ends = plants.pa.writer(bus::TopicId::RunEnd);
  TorqueOut torque;
  if (ends == nullptr || !a.connect() || !b.connect() || !a.declare(probeRun(51)) ||
      !bus::waitForMatch(ends, bus::Seconds(10.0))) {
    return fail("plant A's run: " + a.error());
  }
  for (std::uint64_t step = 0; step <= 3; ++step) {
    if (!a.exchange(restState(51, step), torque)) {
      return fail("plant A's step " + std::to_string(step) + ": " + a.error());
    }
  }
  // Each end is acknowledged (in the FSW's reader); the pause lets the idle FSW take it.
  const auto taken = [] { std::this_thread::sleep_for(std::chrono::milliseconds(100)); };
  if (!writeRunEnd(ends, 50, 3, a.digest())) {
    return fail("the end of service of run 50 not acknowledged");
  }
  taken();
  if (!a.exchange(restState(51, 4), torque)) {
    return fail("an end of service of run 50 ended run 51: " + a.error());
  }
  if (!writeRunEnd(ends, 51, 6, a.digest())) {
    return fail("plant A's end of service not acknowledged");
  }
  taken();  // at step 4 served
  for (std::uint64_t step = 5; step <= 6; ++step) {
    if (!a.exchange(restState(51, step), torque)) {
      return fail("step " + std::to_string(step) + " before the end of service: " + a.error());
    }
  }
  if (!b.declare(probeRun(52))) {
    return fail("plant B's run after plant A's end of service: " + b.error());
  }
  std::printf("sil_probe: run 51 served to step 6 after its end of service came; run 52 adopted\n");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(
        stderr,
        "usage: sil_probe DOMAIN watch MODE TIMEOUT_S | sil_probe DOMAIN bad-input | "
        "sil_probe DOMAIN second-plant | sil_probe DOMAIN refused-config | sil_probe DOMAIN "
        "handover | sil_probe DOMAIN run-end\n");
    return 2;
  }
  const auto domain = static_cast<std::uint32_t>(std::atoi(argv[1]));
  const std::string command = argv[2];
  if (command == "second-plant") {
    return secondPlant(domain);
  }
  if (command == "handover") {
    return handover(domain);
  }
  if (command == "run-end") {
    return runEnd(domain);
  }
  bus::Participant p(probeOptions(domain, "sil-probe"));
  if (!p.ok()) {
    return fail(p.error());
  }
  if (command == "watch" && argc == 5) {
    return watch(p, argv[3], std::atof(argv[4]));
  }
  if (command == "bad-input") {
    return badInput(p);
  }
  if (command == "refused-config") {
    return refusedConfig(p);
  }
  std::fprintf(stderr, "sil_probe: unknown command\n");
  return 2;
}
