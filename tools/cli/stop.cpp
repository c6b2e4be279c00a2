#include "stop.hpp"

namespace acs::tools {

namespace {
volatile std::sig_atomic_t g_signal = 0;
void record(int signal) { g_signal = signal; }
}  // namespace

void catchStopSignals() {
  std::signal(SIGINT, record);
  std::signal(SIGTERM, record);
}

int stopSignal() { return g_signal; }

const volatile std::sig_atomic_t* stopFlag() { return &g_signal; }

const char* signalName(int signal) {
  switch (signal) {
    case SIGINT:
      return "SIGINT";
    case SIGTERM:
      return "SIGTERM";
    default:
      return "a signal";
  }
}

}  // namespace acs::tools
