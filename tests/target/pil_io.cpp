#include "pil_io.hpp"

#include <cstring>

#include "semihosting.hpp"

namespace acs::target {

namespace {
constexpr char kDigits[] = "0123456789abcdef";
}

std::size_t formatHexDouble(double value, char* out) {
  std::uint64_t bits = 0;
  static_assert(sizeof bits == sizeof value, "IEEE binary64 expected");
  std::memcpy(&bits, &value, sizeof bits);
  const bool negative = (bits >> 63) != 0;
  const auto exponent = static_cast<std::uint32_t>((bits >> 52) & 0x7FFU);
  std::uint64_t mantissa = bits & ((std::uint64_t{1} << 52) - 1);

  std::size_t n = 0;
  if (exponent == 0x7FFU && mantissa != 0) {
    out[n++] = 'n';
    out[n++] = 'a';
    out[n++] = 'n';
    out[n] = '\0';
    return n;
  }
  if (negative) {
    out[n++] = '-';
  }
  if (exponent == 0x7FFU) {
    out[n++] = 'i';
    out[n++] = 'n';
    out[n++] = 'f';
    out[n] = '\0';
    return n;
  }
  out[n++] = '0';
  out[n++] = 'x';
  out[n++] = exponent == 0 ? '0' : '1';
  if (mantissa != 0) {
    out[n++] = '.';
    int digits = 13;
    while ((mantissa & 0xFU) == 0) {  // drop trailing zero nibbles
      mantissa >>= 4;
      --digits;
    }
    for (int i = digits - 1; i >= 0; --i) {
      out[n++] = kDigits[(mantissa >> (4 * i)) & 0xFU];
    }
  }
  // Exponent of the leading digit: unbiased for normals, -1022 for subnormals, 0 for zero.
  std::int32_t e = 0;
  if (exponent != 0) {
    e = static_cast<std::int32_t>(exponent) - 1023;
  } else if ((bits & ((std::uint64_t{1} << 52) - 1)) != 0) {
    e = -1022;
  }
  out[n++] = 'p';
  out[n++] = e < 0 ? '-' : '+';
  const auto magnitude = static_cast<std::uint32_t>(e < 0 ? -e : e);
  char reversed[6];
  std::size_t r = 0;
  std::uint32_t m = magnitude;
  do {
    reversed[r++] = kDigits[m % 10U];
    m /= 10U;
  } while (m != 0);
  while (r != 0) {
    out[n++] = reversed[--r];
  }
  out[n] = '\0';
  return n;
}

void Line::put(char c) {
  if (length_ < kCapacity) {
    buffer_[length_++] = c;
  } else {
    truncated_ = true;
  }
}

Line& Line::text(const char* s) {
  while (*s != '\0') {
    put(*s++);
  }
  return *this;
}

Line& Line::dec(std::uint64_t value) {
  char reversed[20];
  std::size_t r = 0;
  do {
    reversed[r++] = kDigits[value % 10U];
    value /= 10U;
  } while (value != 0);
  while (r != 0) {
    put(reversed[--r]);
  }
  return *this;
}

Line& Line::sdec(std::int64_t value) {
  if (value < 0) {
    put('-');
    return dec(static_cast<std::uint64_t>(-(value + 1)) + 1U);
  }
  return dec(static_cast<std::uint64_t>(value));
}

Line& Line::hex(std::uint64_t value, int digits) {
  put('0');
  put('x');
  for (int i = digits - 1; i >= 0; --i) {
    put(kDigits[(value >> (4 * i)) & 0xFU]);
  }
  return *this;
}

Line& Line::hex32(std::uint32_t value) { return hex(value, 8); }

Line& Line::hex64(std::uint64_t value) { return hex(value, 16); }

Line& Line::hexDouble(double value) {
  char digits[kHexDoubleChars];
  formatHexDouble(value, digits);
  return text(digits);
}

Line& Line::fixed(double value, int decimals) {
  double scale = 1.0;
  for (int i = 0; i < decimals && i < 12; ++i) {
    scale *= 10.0;
  }
  const double magnitude = value < 0 ? -value : value;
  if (!(magnitude * scale < 1e18)) {
    return hexDouble(value);  // nan, inf or too large for this simple form: print it exactly
  }
  if (value < 0) {
    put('-');
    value = -value;
  }
  // Round half up at the last printed decimal; exact enough for log reading.
  auto scaled = static_cast<std::uint64_t>(value * scale + 0.5);
  const auto iscale = static_cast<std::uint64_t>(scale);
  dec(scaled / iscale);
  if (decimals > 0) {
    put('.');
    std::uint64_t fraction = scaled % iscale;
    for (std::uint64_t d = iscale / 10U; d != 0; d /= 10U) {
      put(kDigits[(fraction / d) % 10U]);
    }
  }
  return *this;
}

void Line::emit() {
  if (truncated_) {
    buffer_[kCapacity - 1] = '~';  // mark a truncated line
  }
  buffer_[length_] = '\n';
  buffer_[length_ + 1] = '\0';
  semihostWrite0(buffer_);
  length_ = 0;
  truncated_ = false;
}

}  // namespace acs::target
