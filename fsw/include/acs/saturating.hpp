// Counters that stop at their largest value: a count that wrapped to 0 would read as healthy.
#pragma once

#include <cstdint>
#include <limits>

namespace acs {

inline std::uint32_t saturatingSum(std::uint32_t a, std::uint32_t b) {
  return a > std::numeric_limits<std::uint32_t>::max() - b
             ? std::numeric_limits<std::uint32_t>::max()
             : a + b;
}

inline void saturatingIncrement(std::uint32_t& counter) { counter = saturatingSum(counter, 1); }

}  // namespace acs
