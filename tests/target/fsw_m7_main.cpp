// acs-fsw-m7: the flight component on the target, in lockstep with the host agent over UART0
// (fsw/README.md, "The serial link"). After reset it sends Hello, then answers each request
// frame: Configure (the vehicle, ideal or csm, and configure()'s argument, as the host's FSW
// node applies a run's configuration), Reset (a new run) and Step (one period: step(), then
// the events drained). A request repeated (its answer was lost) is answered again from the
// copy kept, never stepped twice; a damaged frame is answered with Nak so that the host sends
// again at once; a request out of sequence is counted and not answered. Each step answer says
// what the step took in SysTick ticks of the core clock. All storage static.
#include <cstdint>

#include "acs/component.hpp"
#include "acs/csm_vehicle.hpp"
#include "acs/link/frame.hpp"
#include "acs/link/payloads.hpp"
#include "cmsdk_uart.hpp"

namespace {

using namespace acs;
using namespace acs::link;

constexpr std::uint32_t kUart0 = 0x40004000U;
constexpr std::uint32_t kSystemClockHz = 25000000U;  //!< the MPS2's peripheral clock
constexpr std::uint32_t kBaud = 115200U;             //!< QEMU ignores it; a board keeps it
constexpr std::uint32_t kUart0RxIrq = 0;             //!< mps2-an500's UART0 receive line

//! SysTick free running on the core clock over its 24 bits, no interrupt: a step's duration.
class StepTimer {
 public:
  void start() {
    reg(kCsr) = 0;
    reg(kRvr) = kMask;
    reg(kCvr) = 0;
    reg(kCsr) = kEnable | kCoreClock;
  }
  std::uint32_t now() const { return reg(kCvr); }
  //! The ticks from `earlier` to `later` (the counter counts down, at most one wrap).
  static std::uint32_t between(std::uint32_t earlier, std::uint32_t later) {
    return (earlier - later) & kMask;
  }

 private:
  static constexpr std::uint32_t kCsr = 0xE000E010U;
  static constexpr std::uint32_t kRvr = 0xE000E014U;
  static constexpr std::uint32_t kCvr = 0xE000E018U;
  static constexpr std::uint32_t kMask = 0x00FFFFFFU;
  static constexpr std::uint32_t kEnable = 1U;
  static constexpr std::uint32_t kCoreClock = 4U;  //!< CLKSOURCE: the processor clock
  static volatile std::uint32_t& reg(std::uint32_t address) {
    return *reinterpret_cast<volatile std::uint32_t*>(address);
  }
};

// The link's buffers: one frame each way, the payload scratch and a Nak's frame (kept apart
// so that a Nak leaves the last answer for a repeat).
struct Link {
  target::CmsdkUart uart{kUart0, kSystemClockHz, kBaud};
  std::array<std::uint8_t, kMaxEncoded> received{};
  FrameReader reader{received.data(), received.size()};
  StepTimer timer;
  std::array<std::uint8_t, kMaxPayload> payload{};
  std::array<std::uint8_t, kMaxEncoded> answer{};  //!< the last answer, for a repeat
  std::size_t answer_length = 0;
  std::array<std::uint8_t, frameBound(0)> nak{};
  std::uint32_t last_seq = 0;
  bool in_session = false;  //!< a request was answered since reset
};

struct Flight {
  Component<IdealVehicle> ideal;
  CsmDapComponent csm;
  Vehicle vehicle = Vehicle::Ideal;
  StepRequest<StateIn> ideal_request;
  StepAnswer<TorqueOut> ideal_answer;
  StepRequest<ImuSample> csm_request;
  StepAnswer<JetCommand> csm_answer;
};

Link g_link;
Flight g_flight;

void send(std::size_t length) {
  g_link.answer_length = length;
  g_link.uart.write(g_link.answer.data(), static_cast<std::uint32_t>(length));
}

void sendNak() {
  const std::size_t n = encodeFrame(MessageType::Nak, g_link.last_seq, nullptr, 0,
                                    g_link.nak.data(), g_link.nak.size());
  g_link.uart.write(g_link.nak.data(), static_cast<std::uint32_t>(n));
}

template <class Dap, class Request, class Answer>
std::size_t step(Dap& dap, const FrameView& frame, Request& request, Answer& answer) {
  if (!decodeMessage(frame, request)) {
    return 0;
  }
  const std::uint32_t started = g_link.timer.now();
  answer.out = dap.step(request.has_sample ? &request.sample : nullptr,
                        request.has_target ? &request.target : nullptr, request.commands.data(),
                        request.command_count);
  answer.event_count = dap.drainEvents(answer.events).count;
  answer.step_ticks = StepTimer::between(started, g_link.timer.now());
  return encodeMessage(MessageType::StepAnswer, frame.seq, answer, g_link.payload.data(),
                       g_link.payload.size(), g_link.answer.data(), g_link.answer.size());
}

// The answer to a request taken, encoded into the kept copy; 0 when its payload was wrong.
std::size_t serve(const FrameView& frame) {
  Flight& f = g_flight;
  switch (frame.type) {
    case MessageType::Configure: {
      ConfigureRequest request;
      if (!decodeMessage(frame, request)) {
        return 0;
      }
      f.vehicle = request.vehicle;
      const ConfigureAnswer answer{f.vehicle == Vehicle::Csm ? f.csm.configure(request.config)
                                                             : f.ideal.configure(request.config)};
      return encodeMessage(MessageType::ConfigureAck, frame.seq, answer, g_link.payload.data(),
                           g_link.payload.size(), g_link.answer.data(), g_link.answer.size());
    }
    case MessageType::Reset:
      if (frame.length != 0) {
        return 0;
      }
      f.vehicle == Vehicle::Csm ? f.csm.reset() : f.ideal.reset();
      return encodeFrame(MessageType::ResetAck, frame.seq, nullptr, 0, g_link.answer.data(),
                         g_link.answer.size());
    case MessageType::Step:
      return f.vehicle == Vehicle::Csm ? step(f.csm, frame, f.csm_request, f.csm_answer)
                                       : step(f.ideal, frame, f.ideal_request, f.ideal_answer);
    default:
      return 0;  // an answer's type: no request
  }
}

// A frame taken from the link: in sequence it is served, repeated it is answered again, out of
// sequence it is counted and dropped (a Configure starts a new sequence: the host restarted).
void onFrame(const FrameView& frame) {
  Link& l = g_link;
  const SeqVerdict verdict =
      l.in_session ? classify(l.last_seq + 1, frame.seq, l.reader.counters()) : SeqVerdict::Next;
  if (verdict == SeqVerdict::Repeat) {
    l.uart.write(l.answer.data(), static_cast<std::uint32_t>(l.answer_length));
    return;
  }
  if (verdict != SeqVerdict::Next && frame.type != MessageType::Configure) {
    return;
  }
  const std::size_t n = serve(frame);
  if (n == 0) {
    sendNak();
    return;
  }
  l.last_seq = frame.seq;
  l.in_session = true;
  send(n);
}

}  // namespace

extern "C" int acs_image_main() {
  Link& l = g_link;
  l.uart.enable(kUart0RxIrq);
  l.timer.start();
  // A delimiter first: it ends whatever frame a reset cut short, so the Hello arrives whole.
  l.uart.write(std::uint8_t{0});
  send(encodeFrame(MessageType::Hello, 0, nullptr, 0, l.answer.data(), l.answer.size()));
  for (;;) {  // served until the host stops the target
    std::uint8_t byte = 0;
    if (!l.uart.read(byte)) {
      l.uart.sleepUntilReceived();
      continue;
    }
    const FrameStatus status = l.reader.push(byte);
    if (status == FrameStatus::Frame) {
      onFrame(l.reader.frame());
    } else if (status != FrameStatus::Pending && status != FrameStatus::Empty) {
      sendNak();
    }
  }
}
