// The payloads of the link's frames: the component's plain messages and its configuration,
// little-endian field by field, doubles as their IEEE bits (values cross bit for bit), enums
// checked on the way in. Flight rules: no heap, no exceptions, bounded loops.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "acs/component.hpp"
#include "acs/events.hpp"
#include "acs/link/frame.hpp"
#include "acs/message_table.hpp"
#include "acs/messages.hpp"

namespace acs::link {

// Writer and Reader take the same calls, one per field, so that one fields() per message
// says its encoding for both directions.

//! Appends to a fixed buffer; past its end nothing is written and ok() turns false.
class Writer {
 public:
  Writer(std::uint8_t* buffer, std::size_t capacity) : buffer_(buffer), capacity_(capacity) {}
  void u8(std::uint8_t v) { le(v, 1); }
  void u16(std::uint16_t v) { le(v, 2); }
  void u32(std::uint32_t v) { le(v, 4); }
  void u64(std::uint64_t v) { le(v, 8); }
  void i32(std::int32_t v) { le(static_cast<std::uint32_t>(v), 4); }
  void f64(double v);
  void vec3(const Vec3& v);
  void quat(const Quat& q);  //!< w, x, y, z
  void flag(bool v) { u8(v ? 1 : 0); }
  template <class Enum>
  void enumeration(Enum v, Enum /*last*/) {
    u8(static_cast<std::uint8_t>(v));
  }
  //! A count of at most `max` (one byte).
  void count(std::size_t n, std::size_t /*max*/) { u8(static_cast<std::uint8_t>(n)); }
  bool ok() const { return ok_; }
  std::size_t size() const { return size_; }

 private:
  void le(std::uint64_t value, std::size_t bytes);
  std::uint8_t* buffer_;
  std::size_t capacity_;
  std::size_t size_ = 0;
  bool ok_ = true;
};

//! Reads from a buffer; past its end (or on a value out of range) ok() turns false and the
//! values read are zero.
class Reader {
 public:
  Reader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  void u8(std::uint8_t& v) { v = static_cast<std::uint8_t>(le(1)); }
  void u16(std::uint16_t& v) { v = static_cast<std::uint16_t>(le(2)); }
  void u32(std::uint32_t& v) { v = static_cast<std::uint32_t>(le(4)); }
  void u64(std::uint64_t& v) { v = le(8); }
  void i32(std::int32_t& v) { v = static_cast<std::int32_t>(static_cast<std::uint32_t>(le(4))); }
  void f64(double& v);
  void vec3(Vec3& v);
  void quat(Quat& q);
  void flag(bool& v);  //!< 0 or 1
  //! An enumerator of at most `last`.
  template <class Enum>
  void enumeration(Enum& v, Enum last) {
    const auto raw = static_cast<std::uint8_t>(le(1));
    ok_ = ok_ && raw <= static_cast<std::uint8_t>(last);
    v = ok_ ? static_cast<Enum>(raw) : Enum{};
  }
  //! A count of at most `max`.
  void count(std::size_t& n, std::size_t max);
  //! True when everything read was there and in range, and nothing is left over.
  bool done() const { return ok_ && read_ == size_; }
  bool ok() const { return ok_; }

 private:
  std::uint64_t le(std::size_t bytes);
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t read_ = 0;
  bool ok_ = true;
};

//! The vehicle a Configure frame names (as acs/run_config numbers it).
enum class Vehicle : std::uint8_t { Ideal = 0, Csm = 1 };

//! The configuration the host's node applies: the vehicle to fly and configure()'s argument.
struct ConfigureRequest {
  Vehicle vehicle = Vehicle::Ideal;
  ComponentConfig config{};
};

//! configure()'s answer on the target.
struct ConfigureAnswer {
  Status status = Status::Ok;
};

// The fields of each message in order, for a Writer or a Reader (payloads.cpp instantiates
// both).
template <class Io>
void fields(Io& io, StateIn& m);
template <class Io>
void fields(Io& io, ImuSample& m);
template <class Io>
void fields(Io& io, TargetIn& m);
template <class Io>
void fields(Io& io, TorqueOut& m);
template <class Io>
void fields(Io& io, JetCommand& m);
template <class Io>
void fields(Io& io, CommandIn& m);
template <class Io>
void fields(Io& io, CommandResponse& m);
template <class Io>
void fields(Io& io, EventRecord& m);
template <class Io>
void fields(Io& io, Telemetry& m);
template <class Io>
void fields(Io& io, ComponentConfig& m);
template <class Io>
void fields(Io& io, ConfigureRequest& m);
template <class Io>
void fields(Io& io, ConfigureAnswer& m);

//! One period for the target: what the executive hands step().
template <class Sample>
struct StepRequest {
  bool has_sample = false;
  Sample sample{};
  bool has_target = false;
  TargetIn target{};
  std::size_t command_count = 0;  //!< at most ComponentLimits::kCommandsPerStep
  std::array<CommandIn, ComponentLimits::kCommandsPerStep> commands{};
};

//! The target's answer: step()'s output, the events drained after it and what the two took.
template <class Command>
struct StepAnswer {
  StepOut<Command> out{};
  std::size_t event_count = 0;  //!< at most EventBatch's size
  EventBatch events{};
  //! SysTick ticks of the core clock the step and the drain took (mod 2^24): a board's cycles;
  //! on QEMU mps2-an500 with -icount shift=0, a fortieth of the instructions (40 ns a tick).
  std::uint32_t step_ticks = 0;
};

template <class Io, class Sample>
void fields(Io& io, StepRequest<Sample>& m) {
  io.flag(m.has_sample);
  if (m.has_sample) {
    fields(io, m.sample);
  }
  io.flag(m.has_target);
  if (m.has_target) {
    fields(io, m.target);
  }
  io.count(m.command_count, m.commands.size());
  for (std::size_t i = 0; i < std::min(m.command_count, m.commands.size()); ++i) {
    fields(io, m.commands[i]);
  }
}

template <class Io, class Command>
void fields(Io& io, StepAnswer<Command>& m) {
  io.flag(m.out.answered);
  fields(io, m.out.command);
  fields(io, m.out.telemetry);
  io.count(m.out.response_count, m.out.responses.size());
  for (std::size_t i = 0; i < std::min(m.out.response_count, m.out.responses.size()); ++i) {
    fields(io, m.out.responses[i]);
  }
  io.count(m.event_count, m.events.size());
  for (std::size_t i = 0; i < std::min(m.event_count, m.events.size()); ++i) {
    fields(io, m.events[i]);
  }
  io.u32(m.step_ticks);
}

//! Appends a message; the Writer only reads the fields (hence the cast).
template <class Message>
void put(Writer& w, const Message& m) {
  fields(w, const_cast<Message&>(m));
}

template <class Message>
void get(Reader& r, Message& m) {
  fields(r, m);
}

namespace detail {

template <class T>
struct IsArray : std::false_type {};
template <class T, std::size_t N>
struct IsArray<std::array<T, N>> : std::true_type {};

//! The encoded size [bytes] of a field of C++ type T, as fields() encodes it.
template <class T>
constexpr std::size_t encodedBytes() {
  if constexpr (IsArray<T>::value) {
    return std::tuple_size<T>::value * encodedBytes<typename T::value_type>();
  } else if constexpr (std::is_same_v<T, Vec3>) {
    return 3 * sizeof(double);
  } else if constexpr (std::is_same_v<T, Quat>) {
    return 4 * sizeof(double);
  } else if constexpr (std::is_enum_v<T> || std::is_same_v<T, bool>) {
    return 1;
  } else {
    return sizeof(T);
  }
}

template <class Message>
struct Tag {};

// Each message's encoded size, summed over its declared fields (acs/message_table.hpp).
#define ACS_LINK_BYTES(name, type, ...) +encodedBytes<type>()
#define ACS_LINK_MESSAGE_BYTES(fsw, idl, rows, about)    \
  constexpr std::size_t encodedBytesOf(Tag<fsw> /*m*/) { \
    return 0 rows(ACS_LINK_BYTES, ACS_DICTIONARY_SKIP);  \
  }
ACS_MESSAGES(ACS_LINK_MESSAGE_BYTES)
#undef ACS_LINK_MESSAGE_BYTES
#undef ACS_LINK_BYTES

}  // namespace detail

//! Encoded sizes [bytes] (fsw/README.md, "The serial link"), from the declared fields.
template <class Message>
constexpr std::size_t kBytes = detail::encodedBytesOf(detail::Tag<Message>{});
constexpr std::size_t kStateInBytes = kBytes<StateIn>;
constexpr std::size_t kImuSampleBytes = kBytes<ImuSample>;
constexpr std::size_t kTargetInBytes = kBytes<TargetIn>;
constexpr std::size_t kTorqueOutBytes = kBytes<TorqueOut>;
constexpr std::size_t kJetCommandBytes = kBytes<JetCommand>;
constexpr std::size_t kCommandInBytes = kBytes<CommandIn>;
constexpr std::size_t kResponseBytes = kBytes<CommandResponse>;
constexpr std::size_t kEventBytes = kBytes<EventRecord>;
constexpr std::size_t kTelemetryBytes = kBytes<Telemetry>;
//! A step answer without responses or events: the steady state of a run.
constexpr std::size_t stepAnswerBytes(std::size_t command_bytes, std::size_t responses,
                                      std::size_t events) {
  return 1 + command_bytes + kTelemetryBytes + 1 + responses * kResponseBytes + 1 +
         events * kEventBytes + sizeof(std::uint32_t);
}
static_assert(stepAnswerBytes(kJetCommandBytes, ComponentLimits::kCommandsPerStep,
                              std::tuple_size<EventBatch>::value) <= kMaxPayload,
              "the largest step answer fits a frame");

//! Encodes `message` as a frame into the caller's `out`, its payload written first into the
//! caller's `scratch` (kMaxPayload bytes hold any message); the frame's length, or 0 when the
//! payload overruns `scratch_capacity` or the frame `capacity`.
template <class Message>
std::size_t encodeMessage(MessageType type, std::uint32_t seq, const Message& message,
                          std::uint8_t* scratch, std::size_t scratch_capacity, std::uint8_t* out,
                          std::size_t capacity) {
  Writer w(scratch, scratch_capacity);
  put(w, message);
  return w.ok() ? encodeFrame(type, seq, scratch, w.size(), out, capacity) : 0;
}

//! Decodes a frame's payload into `message`; false when it is short, long or out of range.
template <class Message>
bool decodeMessage(const FrameView& frame, Message& message) {
  Reader r(frame.payload, frame.length);
  get(r, message);
  return r.done();
}

}  // namespace acs::link
