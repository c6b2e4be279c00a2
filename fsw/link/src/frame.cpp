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
  std::size_t code_at = 0;
  std::size_t o = 1;
  std::uint8_t code = 1;
  for (std::size_t i = 0; i < size; ++i) {
    if (code == 0xFF) {  // a full block, and more bytes follow: a new block starts
      out[code_at] = code;
      code_at = o++;
      code = 1;
    }
    if (in[i] == 0) {
      out[code_at] = code;
      code_at = o++;
      code = 1;
    } else {
      out[o++] = in[i];
      ++code;
    }
  }
  out[code_at] = code;
  return o;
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
  if (length > kMaxPayload) {
    return 0;
  }
  std::array<std::uint8_t, kMaxRaw> raw{};
  raw[0] = static_cast<std::uint8_t>(type);
  putLe(&raw[1], seq, 4);
  putLe(&raw[5], static_cast<std::uint32_t>(length), 2);
  for (std::size_t i = 0; i < length; ++i) {
    raw[kHeaderBytes + i] = payload[i];
  }
  const std::size_t body = kHeaderBytes + length;
  putLe(&raw[body], crc32(raw.data(), body), kCrcBytes);
  const std::size_t n = body + kCrcBytes;
  const std::size_t encoded = capacity > 0 ? cobsEncode(raw.data(), n, out, capacity - 1) : 0;
  if (encoded == 0) {
    return 0;
  }
  out[encoded] = 0;
  return encoded + 1;
}

// NOLINTEND(cppcoreguidelines-pro-bounds-pointer-arithmetic)

FrameStatus FrameReader::push(std::uint8_t byte) {
  if (byte == 0) {
    return finish();
  }
  if (fill_ < buffer_.size()) {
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
  const long n = overflowed || fill == 0 ? 0 : cobsDecode(buffer_.data(), fill, buffer_.data());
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
    if (crc32(buffer_.data(), body) != getLe(&buffer_[body], kCrcBytes)) {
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
