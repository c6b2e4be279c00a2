// The payloads of the link's frames: the component's plain messages and its configuration,
// little-endian field by field, doubles as their IEEE bits (values cross bit for bit), enums
// checked on the way in. Flight rules: no heap, no exceptions, bounded loops.
#pragma once

#include <cstddef>
#include <cstdint>

#include "acs/component.hpp"
#include "acs/events.hpp"
#include "acs/link/frame.hpp"
#include "acs/messages.hpp"

namespace acs::link {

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
  std::uint8_t u8() { return static_cast<std::uint8_t>(le(1)); }
  std::uint16_t u16() { return static_cast<std::uint16_t>(le(2)); }
  std::uint32_t u32() { return static_cast<std::uint32_t>(le(4)); }
  std::uint64_t u64() { return le(8); }
  std::int32_t i32() { return static_cast<std::int32_t>(u32()); }
  double f64();
  Vec3 vec3();
  Quat quat();
  bool flag();  //!< 0 or 1
  //! An enumerator of at most `last`.
  template <class Enum>
  Enum enumeration(Enum last) {
    const std::uint8_t v = u8();
    if (v > static_cast<std::uint8_t>(last)) {
      ok_ = false;
    }
    return ok_ ? static_cast<Enum>(v) : Enum{};
  }
  void fail() { ok_ = false; }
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

void put(Writer& w, const StateIn& m);
void put(Writer& w, const ImuSample& m);
void put(Writer& w, const TargetIn& m);
void put(Writer& w, const TorqueOut& m);
void put(Writer& w, const JetCommand& m);
void put(Writer& w, const CommandIn& m);
void put(Writer& w, const CommandResponse& m);
void put(Writer& w, const EventRecord& m);
void put(Writer& w, const Telemetry& m);
void put(Writer& w, const ComponentConfig& m);

void get(Reader& r, StateIn& m);
void get(Reader& r, ImuSample& m);
void get(Reader& r, TargetIn& m);
void get(Reader& r, TorqueOut& m);
void get(Reader& r, JetCommand& m);
void get(Reader& r, CommandIn& m);
void get(Reader& r, CommandResponse& m);
void get(Reader& r, EventRecord& m);
void get(Reader& r, Telemetry& m);
void get(Reader& r, ComponentConfig& m);

//! The configuration the host's node applies: the vehicle to fly and configure()'s argument.
struct ConfigureRequest {
  Vehicle vehicle = Vehicle::Ideal;
  ComponentConfig config{};
};
void put(Writer& w, const ConfigureRequest& m);
void get(Reader& r, ConfigureRequest& m);

//! configure()'s answer on the target.
struct ConfigureAnswer {
  Status status = Status::Ok;
};
void put(Writer& w, const ConfigureAnswer& m);
void get(Reader& r, ConfigureAnswer& m);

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

//! The target's answer: step()'s output and the events drained after it.
template <class Command>
struct StepAnswer {
  StepOut<Command> out{};
  std::size_t event_count = 0;  //!< at most EventBatch's size
  EventBatch events{};
};

template <class Sample>
void put(Writer& w, const StepRequest<Sample>& m) {
  w.u8(m.has_sample ? 1 : 0);
  if (m.has_sample) {
    put(w, m.sample);
  }
  w.u8(m.has_target ? 1 : 0);
  if (m.has_target) {
    put(w, m.target);
  }
  w.u8(static_cast<std::uint8_t>(m.command_count));
  for (std::size_t i = 0; i < m.command_count && i < m.commands.size(); ++i) {
    put(w, m.commands[i]);
  }
}

template <class Sample>
void get(Reader& r, StepRequest<Sample>& m) {
  m.has_sample = r.flag();
  if (m.has_sample) {
    get(r, m.sample);
  }
  m.has_target = r.flag();
  if (m.has_target) {
    get(r, m.target);
  }
  m.command_count = r.u8();
  if (m.command_count > m.commands.size()) {
    r.fail();
    m.command_count = 0;
  }
  for (std::size_t i = 0; i < m.command_count; ++i) {
    get(r, m.commands[i]);
  }
}

template <class Command>
void put(Writer& w, const StepAnswer<Command>& m) {
  w.u8(m.out.answered ? 1 : 0);
  put(w, m.out.command);
  put(w, m.out.telemetry);
  w.u8(static_cast<std::uint8_t>(m.out.response_count));
  for (std::size_t i = 0; i < m.out.response_count && i < m.out.responses.size(); ++i) {
    put(w, m.out.responses[i]);
  }
  w.u8(static_cast<std::uint8_t>(m.event_count));
  for (std::size_t i = 0; i < m.event_count && i < m.events.size(); ++i) {
    put(w, m.events[i]);
  }
}

template <class Command>
void get(Reader& r, StepAnswer<Command>& m) {
  m.out.answered = r.flag();
  get(r, m.out.command);
  get(r, m.out.telemetry);
  m.out.response_count = r.u8();
  if (m.out.response_count > m.out.responses.size()) {
    r.fail();
    m.out.response_count = 0;
  }
  for (std::size_t i = 0; i < m.out.response_count; ++i) {
    get(r, m.out.responses[i]);
  }
  m.event_count = r.u8();
  if (m.event_count > m.events.size()) {
    r.fail();
    m.event_count = 0;
  }
  for (std::size_t i = 0; i < m.event_count; ++i) {
    get(r, m.events[i]);
  }
}

//! Encoded sizes [bytes] (fsw/README.md, "The serial link").
constexpr std::size_t kStateInBytes = 4 + 8 + 8 + 4 * 8 + 3 * 8;
constexpr std::size_t kImuSampleBytes = 4 + 8 + 8 + 3 * 4 + 1;
constexpr std::size_t kTargetInBytes = 4 + 4 * 8 + 2 * 3 * 8;
constexpr std::size_t kTorqueOutBytes = 4 + 8 + 3 * 8;
constexpr std::size_t kJetCommandBytes = 4 + 8 + 2 * rcs::kJets;
constexpr std::size_t kCommandInBytes = 4 + 2 + 8 * kCommandArgs;
constexpr std::size_t kResponseBytes = 4 + 8 + 4 + 2 + 1 + 1;
constexpr std::size_t kEventBytes = 4 + 8 + 2 + 1 + 8 * kEventValues;
constexpr std::size_t kTelemetryBytes = 4 + 8 + 1 + 4 + 3 * 24 + 8 + 3 * 4 + 24 + 2 + 3 * 4;
//! A step answer without responses or events: the steady state of a run.
constexpr std::size_t stepAnswerBytes(std::size_t command_bytes, std::size_t responses,
                                      std::size_t events) {
  return 1 + command_bytes + kTelemetryBytes + 1 + responses * kResponseBytes + 1 +
         events * kEventBytes;
}
static_assert(stepAnswerBytes(kJetCommandBytes, ComponentLimits::kCommandsPerStep,
                              std::tuple_size<EventBatch>::value) <= kMaxPayload,
              "the largest step answer fits a frame");

//! Encodes `message` as a frame into `out`; the frame's length, or 0 when it does not fit.
template <class Message>
std::size_t encodeMessage(MessageType type, std::uint32_t seq, const Message& message,
                          std::uint8_t* out, std::size_t capacity) {
  std::array<std::uint8_t, kMaxPayload> payload{};
  Writer w(payload.data(), payload.size());
  put(w, message);
  return w.ok() ? encodeFrame(type, seq, payload.data(), w.size(), out, capacity) : 0;
}

//! Decodes a frame's payload into `message`; false when it is short, long or out of range.
template <class Message>
bool decodeMessage(const FrameView& frame, Message& message) {
  Reader r(frame.payload, frame.length);
  get(r, message);
  return r.done();
}

}  // namespace acs::link
