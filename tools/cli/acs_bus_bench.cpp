// acs-bus-bench: the floors under SIL. `--role echo` is a minimal FSW (it accepts each declared
// run and answers every acs/state with an acs/torque of the same run, step and configuration
// digest), `--role ping` declares a run and times them: a raw Fast DDS ping-pong with the SIL's
// own message types, topics, QoS and transport, but no component and no plant (`--baseline`:
// the bus before its latency work, on both sides). `--role udp-echo` and `udp-ping` do the same
// with bare UDP datagrams on loopback: the operating system's floor.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <optional>
#include <string>

#include "acs/bus/dds_link.hpp"
#include "acs/bus/run_config.hpp"
#include "acs/bus/wire.hpp"
#include "bus_options.hpp"
#include "exit_codes.hpp"
#include "options.hpp"
#include "spread.hpp"
#include "stop.hpp"

using namespace acs;
using Clock = std::chrono::steady_clock;

namespace {

// About an RTPS datagram carrying one state sample (headers and the 80-byte payload).
constexpr std::size_t kUdpBytes = 136;

// The FSW's word on a declared run, by the FSW's rules: accepted with the digest of what it
// flies (free flight flies the echo's own settings, the defaults), or refused with the reason.
bus::RunStatus answerTo(const bus::wire::RunConfig& declared) {
  const std::string reason = bus::refusalOf(declared, bus::VehicleKind::Ideal);
  if (!reason.empty()) {
    return {declared.run(), 0, bus::RunVerdict::Refused, reason};
  }
  bus::RunConfig flown = bus::fromWire(declared);
  if (flown.fsw_defaults) {
    flown.component = ComponentConfig{};
    flown.fsw_defaults = false;  // the digest says what is flown
  }
  return {declared.run(), bus::digestOf(flown), bus::RunVerdict::Accepted, ""};
}

// A minimal FSW: the endpoints a plant's DdsLink waits for, each declared run accepted, each
// state of the accepted run answered with a zero torque carrying its (run, step, digest).
int echo(bus::Participant& p) {
  auto* states = p.reader(bus::TopicId::State);
  auto* torques = p.writer(bus::TopicId::Torque);
  auto* targets = p.reader(bus::TopicId::Target);
  auto* commands = p.reader(bus::TopicId::Command);
  auto* responses = p.writer(bus::TopicId::CommandResponse);
  auto* configs = p.reader(bus::TopicId::RunConfig);
  auto* statuses = p.writer(bus::TopicId::RunStatus);
  auto* ends = p.reader(bus::TopicId::RunEnd);  // matched for the plant's link; nothing to do
  if (states == nullptr || torques == nullptr || targets == nullptr || commands == nullptr ||
      responses == nullptr || configs == nullptr || statuses == nullptr || ends == nullptr) {
    std::cerr << "acs-bus-bench: " << p.error() << '\n';
    return tools::exit_code::kFailure;
  }
  std::optional<bus::RunStatus> accepted;
  bool matched = false;
  while (tools::stopSignal() == 0) {
    while (const auto c = bus::takeNext<bus::wire::RunConfig>(configs, bus::Seconds(0.0))) {
      const bus::RunStatus status = answerTo(*c);
      if (status.verdict == bus::RunVerdict::Accepted) {
        accepted = status;
      }
      bus::waitForMatch(statuses, bus::Seconds(2.0));  // the plant's reader may still be unknown
      bus::wire::RunStatus sample = bus::toWire(status);
      statuses->write(&sample);
    }
    const auto s = bus::takeNext<bus::wire::AttitudeState>(states, bus::Seconds(0.1));
    if (s && accepted && s->run() == accepted->run) {
      matched = matched || bus::waitForMatch(torques, bus::Seconds(2.0));
      bus::wire::TorqueCommand t;
      t.run(s->run());
      t.step(s->step());
      t.config_digest(accepted->config_digest);
      torques->write(&t);
    }
  }
  return 0;
}

void printSpread(const char* what, std::uint64_t samples, const std::vector<double>& us) {
  const tools::Spread rt = tools::spreadOf(us);
  std::printf("%s: %llu round trips; median %.0f us p99 %.0f us max %.0f us\n", what,
              static_cast<unsigned long long>(samples), rt.median, rt.p99, rt.max);
}

int ping(bus::Participant& p, std::uint64_t samples, bool baseline) {
  bus::DdsLink link(p, bus::LinkTimeouts{});
  if (!link.connect()) {
    std::cerr << "acs-bus-bench: " << link.error() << '\n';
    return tools::exit_code::kNoPeer;
  }
  bus::RunConfig config;
  config.run = 1;
  config.last_step = samples - 1;
  if (!link.declare(config)) {
    std::cerr << "acs-bus-bench: " << link.error() << '\n';
    return link.refused() ? tools::exit_code::kNoPeer : tools::exit_code::kStalled;
  }
  StateIn s;
  s.run = config.run;
  for (std::uint64_t k = 0; k < samples; ++k) {
    s.step = k;
    TorqueOut torque;
    if (!link.exchange(s, torque)) {
      std::cerr << "acs-bus-bench: " << link.error() << '\n';
      return tools::exit_code::kStalled;
    }
  }
  link.endService();
  printSpread(baseline ? "raw Fast DDS ping-pong, baseline bus" : "raw Fast DDS ping-pong", samples,
              link.roundTripsUs());
  return 0;
}

// The echo's port: above the ports Fast DDS gives the domain's participants (7400 + 250·d
// + 0 … 11 + 2·id), so that the UDP floor runs beside DDS on the same domain.
std::uint16_t udpPort(unsigned domain) {
  return static_cast<std::uint16_t>(7400 + 250 * domain + 200);
}

int udpSocket(std::uint16_t port, double timeout_s) {
  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(port);
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  timeval tv{};
  tv.tv_sec = static_cast<time_t>(timeout_s);
  tv.tv_usec = static_cast<suseconds_t>((timeout_s - static_cast<double>(tv.tv_sec)) * 1e6);
  if (fd < 0 || setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv) != 0 ||
      bind(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) {
    std::cerr << "acs-bus-bench: cannot bind a UDP socket to 127.0.0.1:" << port << ": "
              << std::strerror(errno) << '\n';
    if (fd >= 0) {
      close(fd);
    }
    return -1;
  }
  return fd;
}

int udpEcho(unsigned domain) {
  const int fd = udpSocket(udpPort(domain), 0.1);  // wakes to look at the stop flag
  if (fd < 0) {
    return tools::exit_code::kFailure;
  }
  std::array<char, kUdpBytes> buffer{};
  while (tools::stopSignal() == 0) {
    sockaddr_in from{};
    socklen_t length = sizeof from;
    const ssize_t n =
        recvfrom(fd, buffer.data(), buffer.size(), 0, reinterpret_cast<sockaddr*>(&from), &length);
    if (n > 0) {
      sendto(fd, buffer.data(), static_cast<std::size_t>(n), 0,
             reinterpret_cast<const sockaddr*>(&from), length);
    }
  }
  close(fd);
  return 0;
}

int udpPing(unsigned domain, std::uint64_t samples) {
  const int fd = udpSocket(0, 2.0);
  if (fd < 0) {
    return tools::exit_code::kFailure;
  }
  sockaddr_in echo{};
  echo.sin_family = AF_INET;
  echo.sin_port = htons(udpPort(domain));
  echo.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  std::array<char, kUdpBytes> buffer{};
  std::vector<double> us;
  for (std::uint64_t k = 0; k < samples; ++k) {
    std::memcpy(buffer.data(), &k, sizeof k);
    const auto start = Clock::now();
    bool sent = sendto(fd, buffer.data(), buffer.size(), 0,
                       reinterpret_cast<const sockaddr*>(&echo), sizeof echo) >= 0;
    std::uint64_t answer = ~k;
    while (sent && answer != k) {  // a late answer to an earlier datagram is dropped
      sent = recv(fd, buffer.data(), buffer.size(), 0) == static_cast<ssize_t>(buffer.size());
      std::memcpy(&answer, buffer.data(), sizeof answer);
    }
    if (!sent) {
      std::cerr << "acs-bus-bench: no UDP echo on 127.0.0.1:" << udpPort(domain)
                << " within 2 s (is acs-bus-bench --role udp-echo running with --domain " << domain
                << "?)\n";
      close(fd);
      return tools::exit_code::kStalled;
    }
    us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - start).count());
  }
  close(fd);
  printSpread("raw UDP ping-pong (loopback)", samples, us);
  return 0;
}

struct Options {
  tools::BusFlags bus;
  std::string role;
  std::uint64_t samples = 10000;
  bool baseline = false;
};

std::optional<int> parse(int argc, char** argv, Options& o) {
  CLI::App app{
      "Round-trip floors under SIL: a raw Fast DDS ping-pong on the SIL's topics and QoS, and "
      "a bare UDP ping-pong on loopback."};
  app.name("acs-bus-bench");
  tools::addBusFlags(app, o.bus);
  app.add_option("--role", o.role,
                 "echo (answers states), ping (times round trips), udp-echo, udp-ping")
      ->required()
      ->check(CLI::IsMember({"echo", "ping", "udp-echo", "udp-ping"}));
  app.add_option("--samples", o.samples, "Round trips to time")->check(CLI::Range(1, 100000000));
  app.add_flag("--baseline", o.baseline,
               "The bus before its latency work (polled waits, timers per sample); give it to "
               "both echo and ping");
  return tools::parseCommandLine(app, argc, argv);
}

// The role's ping-pong until its samples are done or a stop signal; its exit code.
int run(const Options& o) {
  if (o.role == "udp-echo") {
    return udpEcho(o.bus.domain);
  }
  if (o.role == "udp-ping") {
    return udpPing(o.bus.domain, o.samples);
  }
  bus::BusOptions options = tools::busOptions(o.bus, "acs-bus-bench");
  options.name += "-" + o.role;
  options.baseline = o.baseline;
  bus::Participant p(options);
  if (!p.ok()) {
    std::cerr << "acs-bus-bench: " << p.error() << '\n';
    return tools::exit_code::kFailure;
  }
  return o.role == "echo" ? echo(p) : ping(p, o.samples, o.baseline);
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  if (const auto rc = parse(argc, argv, options)) {
    return *rc;
  }
  tools::catchStopSignals();
  return run(options);
}
