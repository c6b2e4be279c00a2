// Text output of the PIL image without stdio: one line at a time in a fixed buffer,
// written through semihosting. Doubles are printed exactly, in C99 hexadecimal
// floating-point notation ("%a" style, e.g. -0x1.921fb54442d18p+1), which any host reads
// back bit for bit (strtod, Python float.fromhex).
#pragma once

#include <cstddef>
#include <cstdint>

namespace acs::target {

//! Formats a double as C99 hex float into out (at least kHexDoubleChars bytes), returns
//! the length. Normal numbers print as [-]0x1.<hex>p<exp>, subnormals as [-]0x0.<hex>p-1022,
//! zeros as [-]0x0p+0, with trailing zero digits dropped; inf and nan as [-]inf, nan.
std::size_t formatHexDouble(double value, char* out);
constexpr std::size_t kHexDoubleChars = 24;

class Line {
 public:
  Line& text(const char* s);
  Line& dec(std::uint64_t value);
  Line& sdec(std::int64_t value);
  Line& hex32(std::uint32_t value);         //!< 0x%08x
  Line& hex64(std::uint64_t value);         //!< 0x%016x
  Line& hexDouble(double value);            //!< exact, see formatHexDouble
  Line& fixed(double value, int decimals);  //!< approximate decimal, for people reading logs
  //! Writes the line and a newline to the host console, then starts a new line.
  void emit();

 private:
  Line& hex(std::uint64_t value, int digits);  //!< 0x and the low `digits` hex digits
  void put(char c);
  static constexpr std::size_t kCapacity = 512;
  char buffer_[kCapacity + 2] = {};
  std::size_t length_ = 0;
  bool truncated_ = false;
};

}  // namespace acs::target
