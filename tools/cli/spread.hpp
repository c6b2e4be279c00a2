// The timing figures the bus tools print: a run's round trips, latencies and jitters.
#pragma once

#include <vector>

namespace acs::tools {

//! Median, 99th percentile and maximum of a sample (zeros when empty).
struct Spread {
  double median = 0.0;
  double p99 = 0.0;
  double max = 0.0;
};
Spread spreadOf(std::vector<double> values);

}  // namespace acs::tools
