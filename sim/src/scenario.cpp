#include "acs/sim/scenario.hpp"

#include <cmath>

namespace acs::sim {

std::vector<RunSpec> studyTrials() {
  const Euler321 targets[] = {
      {0.1, -0.1, 0.2},
      {0.0, 45.0 * kRadPerDeg, 0.0},
      {90.0 * kRadPerDeg, 0.0, 0.0},
      {0.0, 90.0 * kRadPerDeg, 0.0},
      {90.0 * kRadPerDeg, 180.0 * kRadPerDeg, 90.0 * kRadPerDeg},
      {90.0 * kRadPerDeg, 45.0 * kRadPerDeg, -60.0 * kRadPerDeg},
  };
  std::vector<RunSpec> runs;
  int index = 1;
  for (const Euler321& e : targets) {
    runs.push_back(RunSpec{"trial" + std::to_string(index++), e, fromEuler321(e), {}});
  }
  return runs;
}

RunSpec userTarget(int index, const Euler321& target) {
  return RunSpec{"target" + std::to_string(index), target, fromEuler321(target), {}};
}

TargetIn targetCommand(const RunSpec& run, std::uint32_t seq) {
  TargetIn t;
  t.seq = seq;
  t.q_ND = run.q_ND;
  return t;
}

std::uint64_t Timing::lastStep() const {
  return static_cast<std::uint64_t>(std::llround(duration_s * rate_hz));
}

}  // namespace acs::sim
