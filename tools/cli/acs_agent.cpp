// acs-agent: the target image on the DDS bus. Bridges the serial link to acs-fsw-m7 (QEMU's
// UART or a board's) to the FSW's topics: the FSW node of acs-fsw serves a component whose
// configure(), reset() and step() are frames to the target and back, so that the run rules,
// the one-FSW-per-run checks, run status and answers are acs-fsw's own.
#include <csignal>
#include <exception>
#include <iostream>
#include <vector>

#include "acs/bus/fsw_node.hpp"
#include "acs/bus/remote_component.hpp"
#include "agent_link.hpp"
#include "bus_options.hpp"
#include "exit_codes.hpp"
#include "fsw_flags.hpp"
#include "spread.hpp"

using namespace acs;

namespace {

// A signal's number, or kLinkFailed: the serve loop's stop flag.
// NOLINTNEXTLINE(cppcoreguidelines-avoid-non-const-global-variables): a signal handler's flag
volatile std::sig_atomic_t g_stop = 0;
constexpr std::sig_atomic_t kLinkFailed = -1;
void onSignal(int signal) { g_stop = signal; }

struct Options : tools::FswFlags {
  tools::LinkOptions link;
};

std::optional<int> parse(int argc, char** argv, Options& o) {
  CLI::App app{
      "The target on the bus: connects to acs-fsw-m7's UART (--uart) and serves the runs as "
      "acs-fsw does (the same flags and topics), each configuration, new run and step a "
      "request frame to the target, answered in lockstep. A request is sent again after a "
      "Nak, a damaged answer or --reply-timeout-ms, at most --retries times; then, or when "
      "the target resets or its link closes, the agent leaves the bus (exit 4)."};
  app.name("acs-agent");
  tools::addFswFlags(app, o);
  app.add_option("--uart", o.link.uart,
                 "The target's UART: unix:PATH or tcp:HOST:PORT (QEMU's -serial socket), or a "
                 "serial device such as /dev/ttyACM0")
      ->required()
      ->check(tools::nonEmptyPath());
  app.add_option("--baud", o.link.baud, "A serial device's baud rate")
      ->check(tools::oneOf({"9600", "57600", "115200", "230400", "460800", "921600"}))
      ->capture_default_str();
  unsigned long long reply_ms = 1000;
  unsigned long long connect_ms = 10000;
  app.add_option("--reply-timeout-ms", reply_ms, "Wait for an answer before sending again [ms]")
      ->check(tools::wholeNumberIn(1, 600000))
      ->capture_default_str();
  app.add_option("--retries", o.link.retries, "Sends after the first, per request")
      ->check(tools::wholeNumberIn(0, 100))
      ->capture_default_str();
  app.add_option("--connect-timeout-ms", connect_ms, "Wait for the socket's listener [ms]")
      ->check(tools::wholeNumberIn(0, 600000))
      ->capture_default_str();
  app.add_option("--corrupt-rate", o.link.faults.corrupt_rate,
                 "Test mode: the probability that a frame sent or received gets one bit "
                 "flipped")
      ->check(tools::numberIn(0.0, 0.5, true))
      ->capture_default_str();
  app.add_option("--drop-rate", o.link.faults.drop_rate,
                 "Test mode: the probability that a frame is not sent")
      ->check(tools::numberIn(0.0, 0.5, true))
      ->capture_default_str();
  app.add_option("--fault-seed", o.link.faults.seed, "Test mode: the generator's seed")
      ->check(tools::wholeNumberIn(0, 18446744073709551615ULL))
      ->capture_default_str();
  if (const auto rc = tools::parseCommandLine(app, argc, argv)) {
    return rc;
  }
  if (const std::string e = tools::applyFswFlags(app, o); !e.empty()) {
    return tools::usageError(app, e);
  }
  if (const std::string e = tools::uartSpecError(o.link.uart); !e.empty()) {
    return tools::usageError(app, e);
  }
  o.link.reply_timeout = std::chrono::milliseconds(reply_ms);
  o.link.connect_timeout = std::chrono::milliseconds(connect_ms);
  return std::nullopt;
}

// The component on the target, one request per call.
template <class Vehicle>
class TargetComponent final : public bus::RemoteComponent<Vehicle> {
 public:
  using typename bus::RemoteComponent<Vehicle>::Sample;
  using typename bus::RemoteComponent<Vehicle>::Out;
  using Command = typename Vehicle::Command;

  TargetComponent(tools::SerialLink& link, link::Vehicle kind) : link_(link), kind_(kind) {}

  // A configuration the link could not carry is taken as accepted: the agent then leaves the
  // bus, and the plant sees its FSW gone (a refusal would give a reason that is not the cause).
  Status configure(const ComponentConfig& config) override {
    link::ConfigureAnswer answer;
    return call(link::MessageType::Configure, link::ConfigureRequest{kind_, config},
                link::MessageType::ConfigureAck, answer)
               ? answer.status
               : Status::Ok;
  }

  Out step(const Sample* sample, const TargetIn* target, const CommandIn* commands,
           std::size_t command_count) override {
    link::StepRequest<Sample> request;
    request.has_sample = sample != nullptr;
    request.sample = sample != nullptr ? *sample : Sample{};
    request.has_target = target != nullptr;
    request.target = target != nullptr ? *target : TargetIn{};
    request.command_count = std::min(command_count, request.commands.size());
    // NOLINTNEXTLINE(cppcoreguidelines-pro-bounds-pointer-arithmetic): the caller's count commands
    std::copy(commands, commands + request.command_count, request.commands.begin());
    answer_.event_count = 0;
    if (!call(link::MessageType::Step, request, link::MessageType::StepAnswer, answer_)) {
      return Out{};  // not answered: the plant gets no command for this sample
    }
    step_ticks_.push_back(static_cast<double>(answer_.step_ticks));
    return answer_.out;
  }

  void reset() override {
    std::vector<std::uint8_t> none;
    link::FrameView answer;
    if (!link_.call(link::MessageType::Reset, none, link::MessageType::ResetAck, answer)) {
      g_stop = kLinkFailed;
    }
  }

  //! The SysTick ticks of each step the target answered.
  const std::vector<double>& stepTicks() const { return step_ticks_; }

  DrainResult drainEvents(EventBatch& out) override {
    std::copy(answer_.events.begin(),
              answer_.events.begin() + static_cast<std::ptrdiff_t>(answer_.event_count),
              out.begin());
    DrainResult drained;
    drained.count = answer_.event_count;
    answer_.event_count = 0;
    return drained;
  }

 private:
  template <class Request, class Answer>
  bool call(link::MessageType type, const Request& request, link::MessageType answer_type,
            Answer& answer) {
    std::vector<std::uint8_t> payload(link::kMaxPayload);
    link::Writer w(payload.data(), payload.size());
    link::put(w, request);
    payload.resize(w.size());
    link::FrameView frame;
    if (link_.call(type, payload, answer_type, frame) && link::decodeMessage(frame, answer)) {
      return true;
    }
    if (!link_.failed()) {
      std::cerr << "acs-agent: the target's answer to a request of type " << static_cast<int>(type)
                << " did not decode\n";
    }
    g_stop = kLinkFailed;
    return false;
  }

  tools::SerialLink& link_;
  link::Vehicle kind_;
  link::StepAnswer<Command> answer_{};
  std::vector<double> step_ticks_;
};

int report(const Options& o, const bus::FswNodeReport& r, const tools::SerialLink& link,
           const std::vector<double>& step_ticks) {
  std::cerr << "acs-agent: domain " << o.bus.domain << ", " << bus::summaryOf(r) << '\n';
  std::cerr << "acs-agent: link " << o.link.uart << ": " << tools::summaryOf(link.report()) << '\n';
  const tools::Spread ticks = tools::spreadOf(step_ticks);
  std::cerr << "acs-agent: target steps: " << step_ticks.size()
            << " answered, SysTick ticks per step median " << ticks.median << " p99 " << ticks.p99
            << " max " << ticks.max << '\n';
  if (link.failed()) {
    std::cerr << "acs-agent: " << link.error() << '\n';
    return tools::exit_code::kStalled;
  }
  return o.serve.runs > 0 && r.runs_aborted > 0 ? tools::exit_code::kStalled
                                                : tools::exit_code::kOk;
}

// The target configured with the defaults first (the link proven before the agent joins the
// bus), then served until the runs are done, a stop signal or the link fails.
template <class Vehicle>
int serve(const Options& options, link::Vehicle kind) {
  tools::SerialLink link;
  if (const std::string e = link.open(options.link); !e.empty()) {
    std::cerr << "acs-agent: " << e << '\n';
    return tools::exit_code::kNoPeer;
  }
  TargetComponent<Vehicle> component(link, kind);
  const Status configured = component.configure(options.serve.defaults);
  if (link.failed()) {
    std::cerr << "acs-agent: " << link.error() << '\n';
    return tools::exit_code::kNoPeer;
  }
  if (configured != Status::Ok) {
    std::cerr << "acs-agent: the target refused the controller configuration\n";
    return tools::exit_code::kUsage;
  }
  bus::Participant participant(tools::busOptions(options.bus, "acs-agent (cortex-m7)"));
  bus::FswNodeOf<Vehicle, bus::RemoteComponent<Vehicle>> node(participant, component);
  if (!participant.ok() || !node.ok()) {
    std::cerr << "acs-agent: " << (participant.ok() ? node.error() : participant.error()) << '\n';
    return tools::exit_code::kFailure;
  }
  const bus::FswNodeReport served = node.serve(options.serve, &g_stop);
  return report(options, served, link, component.stepTicks());
}

}  // namespace

int main(int argc, char** argv) {
  try {
    Options options;
    if (const auto rc = parse(argc, argv, options)) {
      return *rc;
    }
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    return options.controller.vehicle == tools::VehicleChoice::Csm
               ? serve<CsmVehicle>(options, link::Vehicle::Csm)
               : serve<IdealVehicle>(options, link::Vehicle::Ideal);
  } catch (const std::exception& e) {  // the bus or the allocator: said, not a terminate
    std::cerr << "acs-agent: " << e.what() << '\n';
  } catch (...) {
    std::cerr << "acs-agent: an unknown exception\n";
  }
  return tools::exit_code::kFailure;
}
