#include "agent_link.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <termios.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <thread>

#include "spread.hpp"

namespace acs::tools {

using Clock = std::chrono::steady_clock;

namespace {

std::string sysError(const std::string& what) { return what + ": " + std::strerror(errno); }

// A socket connected to `address`, retried until the deadline (QEMU may not listen yet).
int connectSocket(int family, const sockaddr* address, socklen_t length, Clock::time_point deadline,
                  std::string& error) {
  for (;;) {
    const int fd = ::socket(family, SOCK_STREAM | SOCK_CLOEXEC, 0);
    if (fd < 0) {
      error = sysError("socket");
      return -1;
    }
    if (::connect(fd, address, length) == 0) {
      return fd;
    }
    error = sysError("connect");
    ::close(fd);
    if (Clock::now() >= deadline) {
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

speed_t speedOf(unsigned baud) {
  switch (baud) {
    case 9600:
      return B9600;
    case 57600:
      return B57600;
    case 115200:
      return B115200;
    case 230400:
      return B230400;
    case 460800:
      return B460800;
    case 921600:
      return B921600;
    default:
      return B0;
  }
}

}  // namespace

std::string summaryOf(const LinkReport& r) {
  const double frames = 2.0 * static_cast<double>(r.round_trips_us.size());
  const double per_s = r.seconds > 0.0 ? frames / r.seconds : 0.0;
  const Spread round_trip = spreadOf(r.round_trips_us);
  return std::to_string(r.requests) + " requests, " + std::to_string(r.resent) + " sent again (" +
         std::to_string(r.naks) + " Naks, " + std::to_string(r.received.damaged) +
         " damaged answers, " + std::to_string(r.timeouts) + " timeouts; " +
         std::to_string(r.received.repeated + r.received.reordered + r.received.dropped) +
         " answers out of sequence), " + std::to_string(r.injected_corrupt) +
         " frames damaged and " + std::to_string(r.injected_dropped) +
         " dropped by the test mode, round trip median " +
         std::to_string(std::lround(round_trip.median)) + " us p99 " +
         std::to_string(std::lround(round_trip.p99)) + " us, " +
         std::to_string(std::lround(per_s)) + " frames/s, " + std::to_string(r.bytes_sent) +
         " bytes sent, " + std::to_string(r.bytes_received) + " received";
}

std::string uartSpecError(const std::string& uart) {
  if (uart.rfind("unix:", 0) == 0) {
    const std::size_t length = uart.size() - 5;
    return length == 0 || length >= sizeof(sockaddr_un{}.sun_path)
               ? "--uart " + uart + ": a socket path of 1 to " +
                     std::to_string(sizeof(sockaddr_un{}.sun_path) - 1) + " characters"
               : "";
  }
  if (uart.rfind("tcp:", 0) == 0) {
    const std::size_t colon = uart.rfind(':');
    return colon <= 4 || colon + 1 == uart.size() ? "--uart " + uart + ": tcp:HOST:PORT" : "";
  }
  return uart.empty() ? "--uart: unix:PATH, tcp:HOST:PORT or a serial device's path" : "";
}

SerialLink::~SerialLink() {
  if (fd_ >= 0) {
    ::close(fd_);
  }
}

std::string SerialLink::open(const LinkOptions& options) {
  options_ = options;
  rng_.seed(options.faults.seed);
  const Clock::time_point deadline = Clock::now() + options.connect_timeout;
  std::string why;
  const std::string& uart = options.uart;
  if (uart.rfind("unix:", 0) == 0) {
    sockaddr_un address{};
    address.sun_family = AF_UNIX;
    const std::string path = uart.substr(5);
    std::memcpy(address.sun_path, path.c_str(), path.size() + 1);
    // NOLINTNEXTLINE(cppcoreguidelines-pro-type-reinterpret-cast): connect() takes any sockaddr
    fd_ = connectSocket(AF_UNIX, reinterpret_cast<const sockaddr*>(&address), sizeof address,
                        deadline, why);
    socket_ = true;
  } else if (uart.rfind("tcp:", 0) == 0) {
    const std::string rest = uart.substr(4);
    const std::size_t colon = rest.rfind(':');
    addrinfo hints{};
    hints.ai_family = AF_UNSPEC;
    hints.ai_socktype = SOCK_STREAM;
    addrinfo* found = nullptr;
    const std::string host = rest.substr(0, colon);
    const std::string port = rest.substr(colon + 1);
    if (const int rc = ::getaddrinfo(host.c_str(), port.c_str(), &hints, &found); rc != 0) {
      return "--uart " + uart + ": " + gai_strerror(rc);
    }
    fd_ = connectSocket(found->ai_family, found->ai_addr, found->ai_addrlen, deadline, why);
    ::freeaddrinfo(found);
    socket_ = true;
  } else {
    const speed_t speed = speedOf(options.baud);  // one of them: --baud checked it
    fd_ = ::open(uart.c_str(), O_RDWR | O_NOCTTY | O_CLOEXEC);
    if (fd_ < 0) {
      return sysError("--uart " + uart);
    }
    termios tty{};
    if (::tcgetattr(fd_, &tty) != 0) {
      return sysError("--uart " + uart + " (not a serial device?)");
    }
    ::cfmakeraw(&tty);
    ::cfsetispeed(&tty, speed);
    ::cfsetospeed(&tty, speed);
    tty.c_cflag |= CLOCAL | CREAD;
    if (::tcsetattr(fd_, TCSANOW, &tty) != 0) {
      return sysError("--uart " + uart + ": setting " + std::to_string(options.baud) + " baud");
    }
  }
  if (fd_ < 0) {
    return "--uart " + uart + ": " + why + " (for " +
           std::to_string(options.connect_timeout.count()) + " ms)";
  }
  seq_ = static_cast<std::uint32_t>(std::random_device{}());  // a new sequence for the target
  return "";
}

bool SerialLink::fail(const std::string& why) {
  if (error_.empty()) {
    error_ = why;
  }
  return false;
}

bool SerialLink::chance(double rate) {
  return rate > 0.0 && std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < rate;
}

// One bit of one byte before the delimiter: the frame stays one frame, damaged.
void SerialLink::flipOneBit(std::vector<std::uint8_t>& frame) {
  const std::size_t bits = 8 * (frame.size() - 1);
  const std::size_t bit = std::uniform_int_distribution<std::size_t>(0, bits - 1)(rng_);
  frame[bit / 8] ^= static_cast<std::uint8_t>(1U << (bit % 8));
  ++report_.injected_corrupt;
}

bool SerialLink::send(const std::vector<std::uint8_t>& frame) {
  if (chance(options_.faults.drop_rate)) {
    ++report_.injected_dropped;
    return true;
  }
  std::vector<std::uint8_t> bytes = frame;
  if (chance(options_.faults.corrupt_rate)) {
    flipOneBit(bytes);
  }
  std::size_t at = 0;
  while (at < bytes.size()) {
    const ssize_t n = socket_ ? ::send(fd_, &bytes[at], bytes.size() - at, MSG_NOSIGNAL)
                              : ::write(fd_, &bytes[at], bytes.size() - at);
    if (n < 0 && errno == EINTR) {
      continue;
    }
    if (n <= 0) {
      return fail(sysError("the target's link closed while sending"));
    }
    at += static_cast<std::size_t>(n);
  }
  report_.bytes_sent += bytes.size();
  return true;
}

// More bytes into the inbox, waiting up to the deadline; false on timeout or a closed link.
bool SerialLink::fill(Clock::time_point deadline) {
  for (;;) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (left < 0) {
      return false;
    }
    pollfd p{fd_, POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(left) + 1);
    if (ready < 0 && errno == EINTR) {
      continue;
    }
    if (ready <= 0) {
      return false;
    }
    std::array<std::uint8_t, 4096> buffer{};
    const ssize_t n = ::read(fd_, buffer.data(), buffer.size());
    if (n < 0 && errno == EINTR) {
      continue;
    }
    if (n <= 0) {
      fail("the target closed the link (QEMU or the board stopped)");
      return false;
    }
    report_.bytes_received += static_cast<std::uint64_t>(n);
    inbox_.erase(inbox_.begin(), inbox_.begin() + static_cast<std::ptrdiff_t>(inbox_at_));
    inbox_at_ = 0;
    inbox_.insert(inbox_.end(), buffer.begin(), buffer.begin() + n);
    return true;
  }
}

// Why the request goes again after what came back (counted), or nullptr for a frame to take.
const char* SerialLink::resendReason(Got verdict, const link::FrameView& frame) {
  switch (verdict) {
    case Got::Timeout:
      ++report_.timeouts;
      return "no answer in time";
    case Got::Damaged:
      return "a damaged answer";
    case Got::Closed:
      return nullptr;
    case Got::Frame:
      break;
  }
  if (frame.type == link::MessageType::Nak) {
    ++report_.naks;
    return "the target's Nak";
  }
  return nullptr;
}

// The next frame's verdict: its bytes to the delimiter collected (the test mode may damage
// them), then checked by the reader.
SerialLink::Got SerialLink::receive(Clock::time_point deadline, link::FrameView& frame) {
  for (;;) {
    while (inbox_at_ < inbox_.size()) {
      const std::uint8_t byte = inbox_[inbox_at_++];
      incoming_.push_back(byte);
      if (byte != 0) {
        continue;
      }
      if (incoming_.size() > 1 && chance(options_.faults.corrupt_rate)) {
        flipOneBit(incoming_);
      }
      link::FrameStatus status = link::FrameStatus::Pending;
      for (const std::uint8_t b : incoming_) {
        status = reader_.push(b);
      }
      incoming_.clear();
      if (status == link::FrameStatus::Frame) {
        frame = reader_.frame();
        return Got::Frame;
      }
      if (status != link::FrameStatus::Empty) {
        ++report_.received.damaged;
        return Got::Damaged;
      }
    }
    if (!fill(deadline)) {
      return failed() ? Got::Closed : Got::Timeout;
    }
  }
}

bool SerialLink::call(link::MessageType type, const std::vector<std::uint8_t>& payload,
                      link::MessageType answer_type, link::FrameView& answer) {
  if (failed()) {
    return false;
  }
  ++seq_;
  std::vector<std::uint8_t> frame(link::kMaxEncoded);
  frame.resize(
      link::encodeFrame(type, seq_, payload.data(), payload.size(), frame.data(), frame.size()));
  if (frame.empty()) {
    return fail("a request of " + std::to_string(payload.size()) + " bytes does not fit a frame");
  }
  const Clock::time_point start = Clock::now();
  if (report_.requests++ == 0) {
    first_ = start;
  }
  unsigned attempts = 0;
  // Sends again, unless the retries are spent.
  const auto again = [&](const char* why) {
    if (attempts++ >= options_.retries) {
      return fail("no valid answer to request " + std::to_string(seq_) + " after " +
                  std::to_string(attempts) + " attempts (the last: " + why + ")");
    }
    ++report_.resent;
    return send(frame);
  };
  if (!send(frame)) {
    return false;
  }
  for (;;) {
    link::FrameView got;
    const Got verdict = receive(Clock::now() + options_.reply_timeout, got);
    if (verdict == Got::Closed) {
      return false;
    }
    if (const char* why = resendReason(verdict, got)) {
      if (!again(why)) {
        return false;
      }
      continue;
    }
    if (got.type == link::MessageType::Hello) {
      if (answered_once_) {
        return fail("the target reset (it said Hello) during request " + std::to_string(seq_));
      }
      continue;  // its boot, before the first exchange
    }
    if (link::classify(seq_, got.seq, report_.received) != link::SeqVerdict::Next) {
      continue;  // an older answer sent again, counted
    }
    if (got.type != answer_type) {
      return fail("request " + std::to_string(seq_) + " was answered with a frame of type " +
                  std::to_string(static_cast<int>(got.type)));
    }
    answered_once_ = true;
    const Clock::time_point end = Clock::now();
    report_.round_trips_us.push_back(
        std::chrono::duration<double, std::micro>(end - start).count());
    report_.seconds = std::chrono::duration<double>(end - first_).count();
    answer = got;
    return true;
  }
}

}  // namespace acs::tools
