// The serial link's frames (fsw/README.md, "The serial link"): a header (type, sequence
// number, payload length), the payload and a CRC-32, COBS-stuffed and ended by one 0x00.
// Flight rules: no heap, no exceptions, bounded loops, status codes.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace acs::link {

//! What a frame carries (the payloads: acs/link/payloads.hpp).
enum class MessageType : std::uint8_t {
  Hello = 1,         //!< target -> host, once after reset: no payload
  Configure = 2,     //!< host -> target: the vehicle and the component's configuration
  ConfigureAck = 3,  //!< target -> host: configure()'s status
  Reset = 4,         //!< host -> target: a new run, the component back to configured
  ResetAck = 5,      //!< target -> host: no payload
  Step = 6,          //!< host -> target: one period's sample, target and commands
  StepAnswer = 7,    //!< target -> host: the step's output and the events it raised
  Nak = 8,           //!< target -> host: a frame arrived damaged, send the request again
};

constexpr std::size_t kHeaderBytes = 7;  //!< type (1), sequence number (4), length (2)
constexpr std::size_t kCrcBytes = 4;
constexpr std::size_t kMaxPayload = 3456;  //!< a step answer with a full event batch fits
//! COBS adds one byte per 254 and one at the start.
constexpr std::size_t cobsBound(std::size_t n) { return n + n / 254 + 1; }
//! The bytes on the wire, delimiter included, of a frame with a payload of `length` bytes at
//! most: the capacity an encode into the caller's buffer needs.
constexpr std::size_t frameBound(std::size_t length) {
  return cobsBound(kHeaderBytes + length + kCrcBytes) + 1;
}
//! The largest frame on the wire: a buffer of this size holds any frame, each way.
constexpr std::size_t kMaxEncoded = frameBound(kMaxPayload);

//! CRC-32 (IEEE 802.3, reflected, as zlib computes it) of `size` bytes, continuing `crc` (0
//! to start); a 16-entry table, one nibble at a time.
std::uint32_t crc32(const std::uint8_t* data, std::size_t size, std::uint32_t crc = 0);

//! COBS-encodes `size` bytes into `out` (no delimiter written); the encoded length, or 0 when
//! `capacity` is below cobsBound(size).
std::size_t cobsEncode(const std::uint8_t* in, std::size_t size, std::uint8_t* out,
                       std::size_t capacity);

//! Decodes one COBS block (without its delimiter) into `out`, which may be `in` itself; the
//! decoded length, or -1 when the block is malformed (a zero inside, a code past its end).
long cobsDecode(const std::uint8_t* in, std::size_t size, std::uint8_t* out);

//! A whole frame into the caller's `out` (delimiter included), streamed: no copy of the frame
//! is held on the way; its length, or 0 when the payload is too long or `capacity` is below
//! frameBound(length).
std::size_t encodeFrame(MessageType type, std::uint32_t seq, const std::uint8_t* payload,
                        std::size_t length, std::uint8_t* out, std::size_t capacity);

//! A frame as decoded: valid until the reader's next push().
struct FrameView {
  MessageType type = MessageType::Hello;
  std::uint32_t seq = 0;
  const std::uint8_t* payload = nullptr;
  std::size_t length = 0;
};

enum class FrameStatus : std::uint8_t {
  Pending = 0,    //!< no delimiter yet
  Frame = 1,      //!< a valid frame: frame() holds it
  Empty = 2,      //!< two delimiters in a row (a resync): ignored, not counted
  BadCobs = 3,    //!< malformed stuffing
  BadLength = 4,  //!< shorter than a header and CRC, or the length field disagrees
  BadCrc = 5,     //!< the CRC does not match: a damaged frame
  Overflow = 6,   //!< longer than the reader's buffer before its delimiter
  BadType = 7,    //!< a type no frame has
};

//! What a reader and a sequence check counted.
struct LinkCounters {
  std::uint32_t frames = 0;     //!< valid frames
  std::uint32_t damaged = 0;    //!< bad stuffing, length, CRC or type, or too long
  std::uint32_t repeated = 0;   //!< the previous sequence number again
  std::uint32_t dropped = 0;    //!< a sequence number ahead of the expected: frames missing
  std::uint32_t reordered = 0;  //!< a sequence number older than the previous one
};

//! Collects bytes up to each delimiter into the caller's buffer and checks the frame they make
//! (decoded there in place); a buffer of kMaxEncoded bytes takes any frame, a smaller one
//! answers Overflow to the frames it cannot hold.
class FrameReader {
 public:
  FrameReader(std::uint8_t* buffer, std::size_t capacity) : buffer_(buffer), capacity_(capacity) {}
  FrameStatus push(std::uint8_t byte);
  const FrameView& frame() const { return frame_; }
  const LinkCounters& counters() const { return counters_; }
  LinkCounters& counters() { return counters_; }

 private:
  FrameStatus finish();

  std::uint8_t* buffer_;
  std::size_t capacity_;
  std::size_t fill_ = 0;
  bool overflowed_ = false;
  FrameView frame_{};
  LinkCounters counters_{};
};

enum class SeqVerdict : std::uint8_t { Next, Repeat, Ahead, Behind };

//! Where `seq` stands against the one expected next (modulo 2^32, half the range each way):
//! Next, Repeat (expected - 1), Ahead (frames dropped) or Behind (older, out of order); the
//! last three counted.
SeqVerdict classify(std::uint32_t expected, std::uint32_t seq, LinkCounters& counters);

}  // namespace acs::link
