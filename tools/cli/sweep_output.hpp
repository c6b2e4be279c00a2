// What acs-sweep writes and prints (tools/README.md, "acs-sweep"): sweep.csv one row per
// sample and error kind, the convergence summary, and the progress line; all built record by
// record, so nothing grows with the number of samples.
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <ostream>
#include <vector>

#include "acs/component.hpp"
#include "sweep_sample.hpp"

namespace acs::tools {

//! Settled, and the final error below 0.1°.
bool converged(const sim::Metrics& m);

//! sweep.csv: the header at construction, then a record's rows (one per error kind). For the
//! csm, each row ends with duration_s and the csm's own columns (propellant_kg, firings,
//! max_mga_deg, imu_lost_s); when the plan draws more than targets, with the sample's drawn
//! plant: q0w…q0z, w0x…w0z [rad/s], Jxx, Jyy, Jzz, Jxy, Jxz, Jyz [kg·m²] and inertia_redraws;
//! when the plan fails jets, with fail_off_jet, fail_off_s, fail_on_jet, fail_on_s (a jet's
//! name A1 … D4 and the time [s] from which it failed; both empty for none); when the plan
//! disperses the jets, with com_x_m, com_y_m, com_z_m, then per jet A1 … D4 thrust_scale_*,
//! misalignment_deg_*, valve_delay_ms_* and on_error_ms_*.
class SweepCsv {
 public:
  SweepCsv(std::ostream& out, const SweepPlan& plan);
  void rows(const SampleRecord& record);

 private:
  std::ostream& out_;
  const std::vector<ComponentConfig>& configs_;
  bool csm_;
  bool drawn_;
  bool failures_;
  bool platform_auto_;
  bool jets_;
};

//! The convergence fraction per error kind over all samples, per initial-angle bin and near
//! gimbal lock, and the inertia redraws.
class SweepSummary {
 public:
  explicit SweepSummary(std::size_t kinds);
  void add(const SampleRecord& record);
  void print(std::FILE* out, const std::vector<ComponentConfig>& configs, bool inertia) const;
  std::uint64_t samples() const { return bins_.front().count; }

 private:
  struct Bin {
    std::uint64_t count = 0;
    std::array<std::uint64_t, kMaxKinds> hits{};
  };
  std::size_t kinds_;
  std::vector<Bin> bins_;  //!< all, the angle bins, the pitch bins
  std::uint64_t redraws_ = 0;
  std::uint64_t redrawn_samples_ = 0;
  std::uint32_t most_redraws_ = 0;
};

//! A bar with rate and ETA redrawn in place on a terminal; a plain line every few seconds
//! otherwise, so logs stay readable.
class Progress {
 public:
  explicit Progress(std::uint64_t total_trials);
  void show(std::uint64_t done_trials);
  void finish();

 private:
  using Clock = std::chrono::steady_clock;
  std::uint64_t total_;
  bool tty_;
  Clock::time_point start_;
  Clock::time_point last_;
};

}  // namespace acs::tools
