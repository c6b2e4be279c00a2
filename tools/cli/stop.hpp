// SIGINT and SIGTERM ask a tool to stop rather than kill it: the handler only records the
// signal; the work loops look at it, abandon the step in progress, remove what is half
// written, report in one line, and exit with exit_code::kSignalBase + the signal.
#pragma once

#include <csignal>

namespace acs::tools {

//! Installs the handlers (once per process).
void catchStopSignals();

//! The signal that asked to stop, or 0.
int stopSignal();

//! The recorded signal as a flag for loops that poll one (non-zero: stop).
const volatile std::sig_atomic_t* stopFlag();

//! "SIGINT", "SIGTERM" or "a signal".
const char* signalName(int signal);

//! Wraps a link of the closed loop so that a stop request ends the run at the next step.
template <class Link>
class StoppableLink {
 public:
  explicit StoppableLink(Link& link) : link_(link) {}
  template <class Target>
  bool command(const Target& target) {
    return stopSignal() == 0 && link_.command(target);
  }
  template <class Command>
  bool send(const Command& command) {
    return stopSignal() == 0 && link_.send(command);
  }
  template <class Sample, class Command>
  bool exchange(const Sample& sample, Command& command) {
    return stopSignal() == 0 && link_.exchange(sample, command);
  }

 private:
  Link& link_;
};

}  // namespace acs::tools
