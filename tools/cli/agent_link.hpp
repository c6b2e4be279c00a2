// acs-agent's side of the serial link to the target image (fsw/README.md, "The serial link"):
// the UART (a QEMU socket or a serial device), one request at a time, each answered or sent
// again a bounded number of times; and a test mode that damages or drops frames on purpose.
#pragma once

#include <chrono>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "acs/link/frame.hpp"
#include "acs/link/payloads.hpp"

namespace acs::tools {

//! The test mode: each frame sent or received damaged (one bit flipped) or each frame sent
//! dropped with these probabilities, from a seeded generator.
struct LinkFaults {
  double corrupt_rate = 0.0;
  double drop_rate = 0.0;
  std::uint64_t seed = 1;
};

struct LinkOptions {
  std::string uart;        //!< unix:PATH, tcp:HOST:PORT or a serial device (/dev/ttyACM0)
  unsigned baud = 115200;  //!< a serial device's rate
  std::chrono::milliseconds reply_timeout{1000};  //!< per attempt
  unsigned retries = 5;                           //!< attempts after the first, per request
  std::chrono::milliseconds connect_timeout{10000};
  LinkFaults faults{};
};

struct LinkReport {
  std::uint64_t requests = 0;
  std::uint64_t resent = 0;    //!< requests sent again (after a Nak, a damaged answer or a timeout)
  std::uint64_t timeouts = 0;  //!< attempts with no answer in time
  std::uint64_t naks = 0;      //!< the target's word that a request arrived damaged
  std::uint64_t injected_corrupt = 0;  //!< the test mode's damaged frames (both ways)
  std::uint64_t injected_dropped = 0;  //!< the test mode's frames not sent
  std::uint64_t bytes_sent = 0;
  std::uint64_t bytes_received = 0;
  link::LinkCounters received{};       //!< damaged, repeated and out-of-order answers
  std::vector<double> round_trips_us;  //!< each answered request, first send to answer
  double seconds = 0.0;                //!< from the first request to the last answer
};

//! "12034 requests, 14 sent again (12 Naks, 2 damaged answers, 0 timeouts), round trip median
//! 812 us p99 2301 us, 4050 frames/s": the link's summary line.
std::string summaryOf(const LinkReport& report);

//! Why `uart` names no UART --uart takes (unix:PATH, tcp:HOST:PORT, a device path), or "".
std::string uartSpecError(const std::string& uart);

class SerialLink {
 public:
  SerialLink() = default;
  SerialLink(const SerialLink&) = delete;
  SerialLink& operator=(const SerialLink&) = delete;
  ~SerialLink();

  //! Connects (a socket waits up to the connect timeout for its listener); "" or why not.
  std::string open(const LinkOptions& options);

  //! Sends a request and waits for its answer of `answer_type`: true with `answer` holding
  //! it (valid until the next call), false with error() saying why (retries spent, the target
  //! reset, the link closed) — then the link is failed for good.
  bool call(link::MessageType type, const std::vector<std::uint8_t>& payload,
            link::MessageType answer_type, link::FrameView& answer);

  bool failed() const { return !error_.empty(); }
  const std::string& error() const { return error_; }
  const LinkReport& report() const { return report_; }

 private:
  enum class Got { Frame, Damaged, Timeout, Closed };
  Got receive(std::chrono::steady_clock::time_point deadline, link::FrameView& frame);
  const char* resendReason(Got verdict, const link::FrameView& frame);
  bool fill(std::chrono::steady_clock::time_point deadline);
  bool send(const std::vector<std::uint8_t>& frame);
  bool fail(const std::string& why);
  bool chance(double rate);
  void flipOneBit(std::vector<std::uint8_t>& frame);

  LinkOptions options_{};
  int fd_ = -1;
  bool socket_ = false;
  std::vector<std::uint8_t> received_ = std::vector<std::uint8_t>(link::kMaxEncoded);
  link::FrameReader reader_{received_.data(), received_.size()};
  std::vector<std::uint8_t> inbox_;  //!< bytes read, not yet taken
  std::size_t inbox_at_ = 0;
  std::vector<std::uint8_t> incoming_;  //!< the frame being received, up to its delimiter
  std::uint32_t seq_ = 0;
  bool answered_once_ = false;  //!< before the first answer a Hello is the boot, not a reset
  std::mt19937_64 rng_{1};
  std::chrono::steady_clock::time_point first_{};
  std::string error_;
  LinkReport report_{};
};

}  // namespace acs::tools
