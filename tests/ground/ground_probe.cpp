// ground_probe: a stand-in for the FSW's side of commands and events, for the console's
// tests while the FSW does not answer commands yet. It is not the FSW: its rule is only what
// the tests need and says nothing of what the FSW accepts.
//
//   ground_probe --domain D [--respond] [--events N]
//   --respond   answers every acs/command on acs/command_response, at step 100 + seq % 1000:
//               a seq already answered: DUPLICATE; opcode 65535: no answer (the LOST path);
//               opcode above 5: UNKNOWN_OPCODE; SET_GAINS (3) with an argument <= 0:
//               BAD_ARGUMENT naming it; anything else: OK, and an event {id 100 + opcode,
//               ACTIVITY_HI, args 0-3}. Prints "command SEQ OPCODE BITS0 ... BITS5" per
//               command, each argument's IEEE-754 bits in hex.
//   --events N  publishes N events {id 7, WARNING_LO, values k, 2k, 3k, 4k}, k = 1 … N, first.
// Prints "ready" once its endpoints exist; runs until SIGINT or SIGTERM.
#include <csignal>
#include <cstdio>
#include <cstring>
#include <set>
#include <string>
#include <thread>

#include "acs/bus/participant.hpp"
#include "acs/bus/wire.hpp"

using namespace acs;

namespace {

volatile std::sig_atomic_t g_stop = 0;
void requestStop(int) { g_stop = 1; }

constexpr std::uint16_t kSilent = 65535;
constexpr std::uint16_t kLastOpcode = 5;

CommandResponse answer(const CommandIn& c, std::set<std::uint32_t>& answered) {
  CommandResponse r{1, 100 + c.seq % 1000, c.seq, c.opcode, CommandStatus::Ok, kNoArgument};
  if (!answered.insert(c.seq).second) {
    r.status = CommandStatus::Duplicate;
  } else if (c.opcode > kLastOpcode) {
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

}  // namespace

int main(int argc, char** argv) {
  bus::BusOptions options;
  options.name = "ground_probe";
  bool respond = false;
  int events = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--domain" && i + 1 < argc) {
      options.domain = static_cast<std::uint32_t>(std::stoul(argv[++i]));
    } else if (a == "--events" && i + 1 < argc) {
      events = std::stoi(argv[++i]);
    } else if (a == "--respond") {
      respond = true;
    } else {
      std::fprintf(stderr, "usage: ground_probe --domain D [--respond] [--events N]\n");
      return 2;
    }
  }
  std::signal(SIGINT, requestStop);
  std::signal(SIGTERM, requestStop);
  bus::Participant p(options);
  auto* commands = p.reader(bus::TopicId::Command);
  auto* responses = p.writer(bus::TopicId::CommandResponse);
  auto* eventWriter = p.writer(bus::TopicId::Event);
  if (!p.ok() || commands == nullptr || responses == nullptr || eventWriter == nullptr) {
    std::fprintf(stderr, "ground_probe: %s\n", p.error().c_str());
    return 1;
  }
  for (int k = 1; k <= events; ++k) {
    EventRecord e{1,
                  static_cast<std::uint64_t>(k),
                  7,
                  Severity::WarningLo,
                  {1.0 * k, 2.0 * k, 3.0 * k, 4.0 * k}};
    bus::wire::Event w = bus::toWire(e);
    eventWriter->write(&w);
  }
  std::printf("ready\n");
  std::fflush(stdout);
  std::set<std::uint32_t> answered;
  while (g_stop == 0) {
    const auto w = bus::takeNext<bus::wire::Command>(commands, bus::Seconds(0.1));
    if (!w || !respond) {
      continue;
    }
    const CommandIn c = bus::fromWire(*w);
    print(c);
    if (c.opcode == kSilent) {
      continue;
    }
    const CommandResponse r = answer(c, answered);
    bus::wire::AcsCommandResponse wr = bus::toWire(r);
    responses->write(&wr);
    if (r.status == CommandStatus::Ok) {
      EventRecord e{r.run,
                    r.step,
                    static_cast<std::uint16_t>(100 + c.opcode),
                    Severity::ActivityHi,
                    {c.args[0], c.args[1], c.args[2], c.args[3]}};
      bus::wire::Event we = bus::toWire(e);
      eventWriter->write(&we);
    }
  }
  return 0;
}
