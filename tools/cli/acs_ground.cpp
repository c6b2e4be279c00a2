// acs-ground: the ground console's bridge. A Fast DDS participant on every topic and an HTTP
// and WebSocket server for the page; records to MCAP, or replays a recording without a bus.
#include <csignal>
#include <iostream>

#include "ground_flags.hpp"

using namespace acs;

namespace {
volatile std::sig_atomic_t g_stop = 0;
void requestStop(int) { g_stop = 1; }
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "The ground console's bridge: serves the page, streams acs/state, acs/telemetry, "
      "acs/event and the command responses to it, sends its commands (POST /command) on "
      "acs/command; --record FILE writes every topic to MCAP, --replay FILE serves a "
      "recording instead of the bus. Ends cleanly on SIGINT/SIGTERM."};
  app.name("acs-ground");
  tools::GroundFlags flags;
  tools::addGroundFlags(app, flags);
  if (const auto rc = tools::parseCommandLine(app, argc, argv)) {
    return *rc;
  }
  if (const std::string e = tools::finishGroundFlags(flags); !e.empty()) {
    return tools::usageError(app, e);
  }
  std::signal(SIGINT, requestStop);
  std::signal(SIGTERM, requestStop);
  const bus::GroundOutcome outcome = bus::runGround(flags.options, &g_stop, std::cout);
  (outcome.exit_code == 0 ? std::cout : std::cerr) << "acs-ground: " << outcome.summary << '\n';
  return outcome.exit_code;
}
