// A run's clock: the control rate and the duration, steps k = 0 … N.
#pragma once

#include <cstdint>

namespace acs::sim {

struct Timing {
  double rate_hz = 50.0;
  double duration_s = 20.0;
  double h() const { return 1.0 / rate_hz; }  //!< [s] control period
  //! Steps k = 0 … N with N = duration · rate rounded to the nearest integer.
  std::uint64_t lastStep() const;
  double time(std::uint64_t k) const { return static_cast<double>(k) * h(); }
};

}  // namespace acs::sim
