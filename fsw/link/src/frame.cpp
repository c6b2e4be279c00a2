#include "acs/link/frame.hpp"

namespace acs::link {

// The codec's buffers are pointer and size pairs (C++17 has no span): every index below is
// checked against its buffer's size or capacity before use.
// NOLINTBEGIN(cppcoreguidelines-pro-bounds-pointer-arithmetic)

namespace {
constexpr std::uint32_t kPolynomial = 0xEDB88320U;  //!< IEEE 802.3, reflected

// The CRC of each nibble value shifted through four bits of the register.
constexpr std::array<std::uint32_t, 16> nibbleTable() {
  std::array<std::uint32_t, 16> table{};
  for (std::uint32_t n = 0; n < 16; ++n) {
    std::uint32_t crc = n;
    for (int bit = 0; bit < 4; ++bit) {
      crc = (crc & 1U) != 0 ? (crc >> 1) ^ kPolynomial : crc >> 1;
    }
    table[n] = crc;
  }
  return table;
}
constexpr std::array<std::uint32_t, 16> kNibble = nibbleTable();

void putLe(std::uint8_t* out, std::uint32_t value, std::size_t bytes) {
  for (std::size_t i = 0; i < bytes; ++i) {
    out[i] = static_cast<std::uint8_t>(value >> (8 * i));
  }
}

// COBS one byte at a time into `out`, so that a frame's parts go to the wire's buffer without
// a copy of the whole; the caller has checked the capacity against cobsBound.
class CobsEncoder {
 public:
  explicit CobsEncoder(std::uint8_t* out) : out_(out) {}
  void put(const std::uint8_t* in, std::size_t size) {
    for (std::size_t i = 0; i < size; ++i) {
      put(in[i]);
    }
  }
  //! Closes the last block; the encoded length.
  std::size_t finish() {
    out_[code_at_] = code_;
    return next_;
  }

 private:
  void put(std::uint8_t byte) {
    if (code_ == 0xFF) {  // a full block, and more bytes follow: a new block starts
      closeBlock();
    }
    if (byte == 0) {
      closeBlock();
    } else {
      out_[next_++] = byte;
      ++code_;
    }
  }
  void closeBlock() {
    out_[code_at_] = code_;
    code_at_ = next_++;
    code_ = 1;
  }
  std::uint8_t* out_;
  std::size_t code_at_ = 0;
  std::size_t next_ = 1;
  std::uint8_t code_ = 1;
};

std::uint32_t getLe(const std::uint8_t* in, std::size_t bytes) {
  std::uint32_t value = 0;
  for (std::size_t i = 0; i < bytes; ++i) {
    value |= static_cast<std::uint32_t>(in[i]) << (8 * i);
  }
  return value;
}
}  // namespace

std::uint32_t crc32(const std::uint8_t* data, std::size_t size, std::uint32_t crc) {
  crc = ~crc;
  for (std::size_t i = 0; i < size; ++i) {
    crc ^= data[i];
    crc = (crc >> 4) ^ kNibble[crc & 0xFU];
    crc = (crc >> 4) ^ kNibble[crc & 0xFU];
  }
  return ~crc;
}

std::size_t cobsEncode(const std::uint8_t* in, std::size_t size, std::uint8_t* out,
                       std::size_t capacity) {
  if (capacity < cobsBound(size)) {
    return 0;
  }
  CobsEncoder encoder(out);
  encoder.put(in, size);
  return encoder.finish();
}

long cobsDecode(const std::uint8_t* in, std::size_t size, std::uint8_t* out) {
  std::size_t i = 0;
  std::size_t o = 0;
  while (i < size) {
    const std::uint8_t code = in[i];
    if (code == 0 || i + code > size) {
      return -1;
    }
    ++i;
    for (std::uint8_t k = 1; k < code; ++k) {
      if (in[i] == 0) {
        return -1;
      }
      out[o++] = in[i++];
    }
    if (code != 0xFF && i < size) {
      out[o++] = 0;
    }
  }
  return static_cast<long>(o);
}

std::size_t encodeFrame(MessageType type, std::uint32_t seq, const std::uint8_t* payload,
                        std::size_t length, std::uint8_t* out, std::size_t capacity) {
  if (length > kMaxPayload || capacity < frameBound(length)) {
    return 0;
  }
  std::array<std::uint8_t, kHeaderBytes> header{};
  header[0] = static_cast<std::uint8_t>(type);
  putLe(&header[1], seq, 4);
  putLe(&header[5], static_cast<std::uint32_t>(length), 2);
  std::array<std::uint8_t, kCrcBytes> crc{};
  putLe(crc.data(), crc32(payload, length, crc32(header.data(), header.size())), kCrcBytes);
  CobsEncoder encoder(out);
  encoder.put(header.data(), header.size());
  encoder.put(payload, length);
  encoder.put(crc.data(), crc.size());
  const std::size_t encoded = encoder.finish();
  out[encoded] = 0;
  return encoded + 1;
}

FrameStatus FrameReader::push(std::uint8_t byte) {
  if (byte == 0) {
    return finish();
  }
  if (fill_ < capacity_) {
    buffer_[fill_++] = byte;
  } else {
    overflowed_ = true;
  }
  return FrameStatus::Pending;
}

FrameStatus FrameReader::finish() {
  const std::size_t fill = fill_;
  const bool overflowed = overflowed_;
  fill_ = 0;
  overflowed_ = false;
  FrameStatus status = FrameStatus::Frame;
  const long n = overflowed || fill == 0 ? 0 : cobsDecode(buffer_, fill, buffer_);
  if (overflowed) {
    status = FrameStatus::Overflow;
  } else if (fill == 0) {
    return FrameStatus::Empty;
  } else if (n < 0) {
    status = FrameStatus::BadCobs;
  } else if (static_cast<std::size_t>(n) < kHeaderBytes + kCrcBytes ||
             getLe(&buffer_[5], 2) != static_cast<std::size_t>(n) - kHeaderBytes - kCrcBytes) {
    status = FrameStatus::BadLength;
  } else {
    const std::size_t body = static_cast<std::size_t>(n) - kCrcBytes;
    if (crc32(buffer_, body) != getLe(&buffer_[body], kCrcBytes)) {
      status = FrameStatus::BadCrc;
    } else if (buffer_[0] < static_cast<std::uint8_t>(MessageType::Hello) ||
               buffer_[0] > static_cast<std::uint8_t>(MessageType::Nak)) {
      status = FrameStatus::BadType;
    } else {
      frame_.type = static_cast<MessageType>(buffer_[0]);
      frame_.seq = getLe(&buffer_[1], 4);
      frame_.payload = &buffer_[kHeaderBytes];
      frame_.length = body - kHeaderBytes;
    }
  }
  ++(status == FrameStatus::Frame ? counters_.frames : counters_.damaged);
  return status;
}

// NOLINTEND(cppcoreguidelines-pro-bounds-pointer-arithmetic)

SeqVerdict classify(std::uint32_t expected, std::uint32_t seq, LinkCounters& counters) {
  const std::uint32_t ahead = seq - expected;
  if (ahead == 0) {
    return SeqVerdict::Next;
  }
  if (ahead == 0xFFFFFFFFU) {
    ++counters.repeated;
    return SeqVerdict::Repeat;
  }
  if (ahead < 0x80000000U) {
    ++counters.dropped;
    return SeqVerdict::Ahead;
  }
  ++counters.reordered;
  return SeqVerdict::Behind;
}

}  // namespace acs::link
