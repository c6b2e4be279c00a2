#include "spread.hpp"

#include <algorithm>
#include <cstddef>

namespace acs::tools {

Spread spreadOf(std::vector<double> v) {
  Spread s;
  if (v.empty()) {
    return s;
  }
  std::sort(v.begin(), v.end());
  const auto at = [&](double f) {
    return v[static_cast<std::size_t>(f * static_cast<double>(v.size() - 1))];
  };
  s.median = at(0.5);
  s.p99 = at(0.99);
  s.max = v.back();
  return s;
}

}  // namespace acs::tools
