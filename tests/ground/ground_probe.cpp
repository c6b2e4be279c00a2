// ground_probe: a stand-in for the FSW's side of commands and events, for the console's
// tests of the bridge itself (the bits it sends, a command never answered). It is not the
// FSW: its rule is only what the tests need and says nothing of what the FSW accepts.
//
//   ground_probe --domain D [--respond] [--events N]
//   --respond   answers every acs/command on acs/command_response, at step 100 + seq % 1000:
//               a seq already answered: DUPLICATE; opcode 65535: no answer (an outcome
//               that stays unknown); opcode 65534: OK, 2 s late (a late answer);
//               any other opcode above 5: UNKNOWN_OPCODE; SET_GAINS (3) with an argument <= 0:
//               BAD_ARGUMENT naming it; anything else: OK, and an event {id 100 + opcode,
//               ACTIVITY_HI, args 0-3}. Prints "command SEQ OPCODE BITS0 ... BITS5" per
//               command, each argument's IEEE-754 bits in hex.
//   --events N  publishes N events {id 7, WARNING_LO, values k, 2k, 3k, 4k}, k = 1 … N, first.
// Prints "ready" once its endpoints exist; runs until SIGINT or SIGTERM.
#include <chrono>
#include <cstdio>
#include <cstring>
#include <deque>
#include <set>
#include <string>
#include <thread>

#include "acs/bus/participant.hpp"
#include "acs/bus/wire.hpp"
#include "exit_codes.hpp"
#include "stop.hpp"

using namespace acs;

namespace {

constexpr std::uint16_t kSilent = 65535;
constexpr std::uint16_t kLate = 65534;
constexpr auto kLateBy = std::chrono::seconds(2);
constexpr auto kLastOpcode = static_cast<std::uint16_t>(Opcode::SetJetEnable);

CommandResponse answer(const CommandIn& c, std::set<std::uint32_t>& answered) {
  CommandResponse r{1, 100 + c.seq % 1000, c.seq, c.opcode, CommandStatus::Ok, kNoArgument};
  if (!answered.insert(c.seq).second) {
    r.status = CommandStatus::Duplicate;
  } else if (c.opcode > kLastOpcode && c.opcode != kLate) {
    r.status = CommandStatus::UnknownOpcode;
  } else if (c.opcode == static_cast<std::uint16_t>(Opcode::SetGains)) {
    for (std::uint8_t i = 0; i < 2 && r.status == CommandStatus::Ok; ++i) {
      if (!(c.args[i] > 0.0)) {
        r.status = CommandStatus::BadArgument;
        r.argument = i;
      }
    }
  }
  return r;
}

void print(const CommandIn& c) {
  std::printf("command %u %u", c.seq, c.opcode);
  for (const double a : c.args) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &a, sizeof bits);
    std::printf(" %016llx", static_cast<unsigned long long>(bits));
  }
  std::printf("\n");
  std::fflush(stdout);
}

struct ProbeOptions {
  bus::BusOptions bus;
  bool respond = false;
  int events = 0;
};

bool parse(int argc, char** argv, ProbeOptions& o) {
  o.bus.name = "ground_probe";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--domain" && i + 1 < argc) {
      o.bus.domain = static_cast<std::uint32_t>(std::stoul(argv[++i]));
    } else if (a == "--events" && i + 1 < argc) {
      o.events = std::stoi(argv[++i]);
    } else if (a == "--respond") {
      o.respond = true;
    } else {
      return false;
    }
  }
  return true;
}

void writeEvent(eprosima::fastdds::dds::DataWriter* writer, const EventRecord& e) {
  bus::wire::Event w = bus::toWire(e);
  writer->write(&w);
}

// Answers each command (and raises its event) until a stop signal; a late one when due.
void serve(eprosima::fastdds::dds::DataReader* commands,
           eprosima::fastdds::dds::DataWriter* responses,
           eprosima::fastdds::dds::DataWriter* events) {
  using Clock = std::chrono::steady_clock;
  std::set<std::uint32_t> answered;
  std::deque<std::pair<Clock::time_point, CommandResponse>> late;
  const auto respond = [&](const CommandResponse& r) {
    bus::wire::AcsCommandResponse wr = bus::toWire(r);
    responses->write(&wr);
  };
  while (tools::stopSignal() == 0) {
    while (!late.empty() && late.front().first <= Clock::now()) {
      respond(late.front().second);
      late.pop_front();
    }
    const auto w = bus::takeNext<bus::wire::Command>(commands, bus::Seconds(0.1));
    if (!w) {
      continue;
    }
    const CommandIn c = bus::fromWire(*w);
    print(c);
    if (c.opcode == kSilent) {
      continue;
    }
    const CommandResponse r = answer(c, answered);
    if (c.opcode == kLate) {
      late.emplace_back(Clock::now() + kLateBy, r);
      continue;
    }
    respond(r);
    if (r.status == CommandStatus::Ok) {
      writeEvent(events, {r.run,
                          r.step,
                          static_cast<std::uint16_t>(100 + c.opcode),
                          Severity::ActivityHi,
                          {c.args[0], c.args[1], c.args[2], c.args[3]}});
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  ProbeOptions o;
  if (!parse(argc, argv, o)) {
    std::fprintf(stderr, "usage: ground_probe --domain D [--respond] [--events N]\n");
    return tools::exit_code::kUsage;
  }
  tools::catchStopSignals();
  bus::Participant p(o.bus);
  auto* commands = p.reader(bus::TopicId::Command);
  auto* responses = p.writer(bus::TopicId::CommandResponse);
  auto* events = p.writer(bus::TopicId::Event);
  if (!p.ok() || commands == nullptr || responses == nullptr || events == nullptr) {
    std::fprintf(stderr, "ground_probe: %s\n", p.error().c_str());
    return tools::exit_code::kFailure;
  }
  for (int k = 1; k <= o.events; ++k) {
    writeEvent(events, {1,
                        static_cast<std::uint64_t>(k),
                        7,
                        Severity::WarningLo,
                        {1.0 * k, 2.0 * k, 3.0 * k, 4.0 * k}});
  }
  std::printf("ready\n");
  std::fflush(stdout);
  if (o.respond) {
    serve(commands, responses, events);
  } else {
    while (tools::stopSignal() == 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  }
  return tools::exit_code::kOk;
}
