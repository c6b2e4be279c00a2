// acs-ground: the ground console's bridge. A Fast DDS participant on every topic and an HTTP
// and WebSocket server for the page; records to MCAP, or replays a recording without a bus.
#include <iostream>

#include "exit_codes.hpp"
#include "ground_flags.hpp"
#include "stop.hpp"

using namespace acs;

namespace {

std::optional<int> parse(int argc, char** argv, tools::GroundFlags& flags) {
  CLI::App app{
      "The ground console's bridge: serves the page, streams acs/state, acs/telemetry, "
      "acs/event and the command responses to it, sends its commands (POST /command) on "
      "acs/command; --record FILE writes every topic to MCAP, --replay FILE serves a "
      "recording instead of the bus. Ends cleanly on SIGINT/SIGTERM (exit 0)."};
  app.name("acs-ground");
  tools::addGroundFlags(app, flags);
  if (const auto rc = tools::parseCommandLine(app, argc, argv)) {
    return rc;
  }
  if (const std::string e = tools::finishGroundFlags(flags); !e.empty()) {
    return tools::usageError(app, e);
  }
  return std::nullopt;
}

// Stopping is the bridge's normal end, so a signal is exit 0, not 128 + N.
int report(const ground::GroundOutcome& outcome) {
  (outcome.end == ground::GroundEnd::Stopped ? std::cout : std::cerr)
      << "acs-ground: " << outcome.summary << '\n';
  switch (outcome.end) {
    case ground::GroundEnd::Stopped:
      return tools::exit_code::kOk;
    case ground::GroundEnd::BadInput:
      return tools::exit_code::kUsage;
    case ground::GroundEnd::Failed:
      break;
  }
  return tools::exit_code::kFailure;
}

}  // namespace

int main(int argc, char** argv) {
  tools::GroundFlags flags;
  if (const auto rc = parse(argc, argv, flags)) {
    return *rc;
  }
  tools::catchStopSignals();
  return report(ground::runGround(flags.options, tools::stopFlag(), std::cout));
}
