#include "sweep_output.hpp"

#include <unistd.h>

#include <cmath>
#include <initializer_list>
#include <string>

#include "acs/rcs.hpp"
#include "acs/sim/summary.hpp"
#include "acs/sim/trial_csv.hpp"
#include "acs/so3.hpp"
#include "options.hpp"

namespace acs::tools {

namespace {

constexpr double kConvergedErrorDeg = 0.1;
constexpr double kAngleBinDeg = 30.0;
constexpr int kAngleBins = 6;
constexpr double kLockPitchDeg[] = {80.0, 85.0, 89.0};
constexpr std::size_t kBins = 1 + kAngleBins + sizeof kLockPitchDeg / sizeof kLockPitchDeg[0];

template <std::size_t N>
void writeAll(std::ostream& out, const double (&values)[N]) {
  for (double v : values) {
    out << ',' << sim::exact(v);
  }
}

void writeFailure(std::ostream& out, std::int32_t jet, double from_s) {
  if (jet == kNoJet) {
    out << ",,";
  } else {
    out << ',' << jetName(jet) << ',' << sim::exact(from_s);
  }
}

// JET_FAILED_ON's time and the jets it took out by name (A1|C2), or two empty fields.
void writeDetection(std::ostream& out, double detected_s, std::uint16_t disabled) {
  if (detected_s < 0.0) {
    out << ",,";
    return;
  }
  out << ',' << sim::exact(detected_s) << ',';
  const char* separator = "";
  for (int j = 0; j < rcs::kJets; ++j) {
    if (((disabled >> j) & 1U) != 0U) {
      out << separator << jetName(j);
      separator = "|";
    }
  }
}

}  // namespace

bool converged(const sim::Metrics& m) {
  return m.settle_s.has_value() && m.final_error_deg < kConvergedErrorDeg;
}

SweepCsv::SweepCsv(std::ostream& out, const SweepPlan& plan)
    : out_(out),
      configs_(plan.configs),
      csm_(plan.csm),
      drawn_(plan.design.dispersions.beyondTargets()),
      failures_(plan.failures.any()),
      platform_auto_(plan.platform_auto),
      jets_(plan.design.dispersions.jets.any()) {
  out_ << "sample,error,qdw,qdx,qdy,qdz,target_roll_deg,target_pitch_deg,target_yaw_deg,"
       << sim::metricsHeader() << ",converged";
  if (csm_) {
    out_ << ",duration_s," << sim::csmMetricsHeader();
  }
  if (drawn_) {
    out_ << ",q0w,q0x,q0y,q0z,w0x,w0y,w0z,Jxx,Jyy,Jzz,Jxy,Jxz,Jyz,inertia_redraws";
  }
  if (failures_) {
    out_ << ",fail_off_jet,fail_off_s,fail_on_jet,fail_on_s,fail_on_detected_s,fail_on_disabled";
  }
  if (platform_auto_) {
    out_ << ",platform_roll_deg,platform_pitch_deg,platform_yaw_deg,planned_max_mga_deg";
  }
  if (jets_) {
    out_ << ",com_x_m,com_y_m,com_z_m";
    for (const char* quantity :
         {"thrust_scale_", "misalignment_deg_", "valve_delay_ms_", "on_error_ms_"}) {
      for (int j = 0; j < rcs::kJets; ++j) {
        out_ << ',' << quantity << jetName(j);
      }
    }
  }
  out_ << '\n';
}

void SweepCsv::rows(const SampleRecord& r) {
  const Quat q = targetOf(r);
  const Euler321 e = toEuler321(q);
  for (std::size_t k = 0; k < configs_.size(); ++k) {
    const sim::Metrics& m = r.metrics[k];
    out_ << r.index + 1 << ',' << sim::name(configs_[k].controller.error) << ','
         << sim::exact(q.w()) << ',' << sim::exact(q.x()) << ',' << sim::exact(q.y()) << ','
         << sim::exact(q.z()) << ',' << sim::exact(e.roll * kDegPerRad) << ','
         << sim::exact(e.pitch * kDegPerRad) << ',' << sim::exact(e.yaw * kDegPerRad) << ','
         << sim::metricsCsv(m) << ',' << (converged(m) ? 1 : 0);
    if (csm_) {
      out_ << ',' << sim::exact(r.duration_s) << ',' << sim::csmMetricsCsv(r.csm[k]);
    }
    if (drawn_) {
      writeAll(out_, r.q_NB_0);
      writeAll(out_, r.omega_BN_B_0);
      writeAll(out_, r.J_B);
      out_ << ',' << r.inertia_redraws;
    }
    if (failures_) {
      writeFailure(out_, r.fail_off_jet, r.fail_off_s);
      writeFailure(out_, r.fail_on_jet, r.fail_on_s);
      writeDetection(out_, r.detected_s[k], r.disabled[k]);
    }
    if (platform_auto_) {
      for (const double angle : r.platform_321) {
        out_ << ',' << sim::exact(angle * kDegPerRad);
      }
      out_ << ',' << sim::exact(r.planned_mga_deg);
    }
    if (jets_) {
      writeAll(out_, r.com_offset_m);
      writeAll(out_, r.thrust_scale);
      writeAll(out_, r.misalignment_deg);
      writeAll(out_, r.valve_delay_ms);
      writeAll(out_, r.on_error_ms);
    }
    out_ << '\n';
  }
}

SweepSummary::SweepSummary(std::size_t kinds) : kinds_(kinds), bins_(kBins) {}

void SweepSummary::add(const SampleRecord& r) {
  const double angle_deg = r.metrics[0].initial_angle_deg;
  const double pitch_deg = std::fabs(toEuler321(targetOf(r)).pitch) * kDegPerRad;
  std::array<bool, kBins> in{};
  in[0] = true;
  for (int b = 0; b < kAngleBins; ++b) {
    const double low = b * kAngleBinDeg;
    const double high = low + kAngleBinDeg;
    // The last bin is closed so that a half turn (180°) is counted.
    in[1 + b] = angle_deg >= low && (angle_deg < high || b == kAngleBins - 1);
  }
  for (std::size_t p = 0; p < kBins - 1 - kAngleBins; ++p) {
    in[1 + kAngleBins + p] = pitch_deg >= kLockPitchDeg[p];
  }
  for (std::size_t b = 0; b < kBins; ++b) {
    if (!in[b]) {
      continue;
    }
    ++bins_[b].count;
    for (std::size_t k = 0; k < kinds_; ++k) {
      bins_[b].hits[k] += converged(r.metrics[k]) ? 1 : 0;
    }
  }
  redraws_ += r.inertia_redraws;
  redrawn_samples_ += r.inertia_redraws > 0 ? 1 : 0;
  most_redraws_ = std::max(most_redraws_, r.inertia_redraws);
}

void SweepSummary::print(std::FILE* out, const std::vector<ComponentConfig>& configs,
                         bool inertia) const {
  const ControllerConfig& c = configs.front().controller;
  std::fprintf(out,
               "convergence fraction (settled and final error < %.1f deg); fl %s, design "
               "inertia %s, gains %s\n",
               kConvergedErrorDeg, sim::onOff(c.feedback_linearization),
               sim::name(c.design_inertia), sim::name(c.gains));
  std::fprintf(out, "%-22s %8s", "bin", "targets");
  for (const ComponentConfig& k : configs) {
    std::fprintf(out, " %9s", sim::name(k.controller.error));
  }
  std::fprintf(out, "\n");
  for (std::size_t b = 0; b < kBins; ++b) {
    char label[32];
    if (b == 0) {
      std::snprintf(label, sizeof label, "all");
    } else if (b <= kAngleBins) {
      const double low = static_cast<double>(b - 1) * kAngleBinDeg;
      std::snprintf(label, sizeof label, "angle %.0f-%.0f deg", low, low + kAngleBinDeg);
    } else {
      std::snprintf(label, sizeof label, "|pitch| >= %.0f deg", kLockPitchDeg[b - 1 - kAngleBins]);
    }
    std::fprintf(out, "%-22s %8llu", label, static_cast<unsigned long long>(bins_[b].count));
    for (std::size_t k = 0; k < kinds_; ++k) {
      if (bins_[b].count == 0) {
        std::fprintf(out, " %9s", "-");
      } else {
        std::fprintf(out, " %9.4f",
                     static_cast<double>(bins_[b].hits[k]) / static_cast<double>(bins_[b].count));
      }
    }
    std::fprintf(out, "\n");
  }
  if (inertia) {
    std::fprintf(out,
                 "inertia draws: %llu unphysical tensors redrawn in %llu of %llu samples (at "
                 "most %u in one)\n",
                 static_cast<unsigned long long>(redraws_),
                 static_cast<unsigned long long>(redrawn_samples_),
                 static_cast<unsigned long long>(samples()), most_redraws_);
  }
}

Progress::Progress(std::uint64_t total_trials)
    : total_(total_trials), tty_(isatty(STDERR_FILENO) == 1), start_(Clock::now()), last_(start_) {}

void Progress::show(std::uint64_t done) {
  const Clock::time_point now = Clock::now();
  if (now - last_ < (tty_ ? std::chrono::milliseconds(200) : std::chrono::milliseconds(5000))) {
    return;
  }
  last_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double rate = elapsed > 0.0 ? static_cast<double>(done) / elapsed : 0.0;
  const double eta = rate > 0.0 ? static_cast<double>(total_ - done) / rate : 0.0;
  const double fraction = static_cast<double>(done) / static_cast<double>(total_);
  const auto d = static_cast<unsigned long long>(done);
  const auto t = static_cast<unsigned long long>(total_);
  if (tty_) {
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(fraction * kWidth);
    std::fprintf(stderr, "\r[%s%s] %3.0f%% %llu/%llu trials  %.0f trials/s  ETA %.0f s ",
                 std::string(static_cast<std::size_t>(filled), '#').c_str(),
                 std::string(static_cast<std::size_t>(kWidth - filled), '.').c_str(),
                 100.0 * fraction, d, t, rate, eta);
  } else {
    std::fprintf(stderr, "acs-sweep: %llu/%llu trials, %.0f trials/s, ETA %.0f s\n", d, t, rate,
                 eta);
  }
}

void Progress::finish() {
  if (tty_) {
    last_ = Clock::time_point{};
    show(total_);
    std::fputc('\n', stderr);
  }
}

}  // namespace acs::tools
