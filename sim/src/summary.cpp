#include "acs/sim/summary.hpp"

#include <algorithm>
#include <cstdio>

#include "acs/sim/trial_csv.hpp"

namespace acs::sim {

const char* name(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::Euler:
      return "euler";
    case ErrorKind::Gimbal:
      return "gimbal";
    case ErrorKind::Manifold:
      break;
  }
  return "manifold";
}
const char* name(DesignInertia inertia) {
  return inertia == DesignInertia::Full ? "full" : "simplified";
}
const char* name(GainShape gains) { return gains == GainShape::Inertia ? "inertia" : "scalar"; }
const char* onOff(bool on) { return on ? "on" : "off"; }

std::string configurationName(const ControllerConfig& c) {
  return std::string(name(c.error)) + "-fl-" + onOff(c.feedback_linearization) + "-" +
         name(c.design_inertia);
}

std::string metricsHeader() {
  return "initial_angle_deg,final_error_deg,settle_s,path_ratio,max_deviation_deg,"
         "peak_torque_Nm,effort";
}

std::string metricsCsv(const Metrics& m) {
  const auto optional = [](const std::optional<double>& v) { return v ? exact(*v) : ""; };
  return exact(m.initial_angle_deg) + ',' + exact(m.final_error_deg) + ',' + optional(m.settle_s) +
         ',' + optional(m.path_ratio) + ',' + exact(m.max_deviation_deg) + ',' +
         exact(m.peak_torque_Nm) + ',' + exact(m.effort);
}

std::string csmMetricsHeader() { return "propellant_kg,firings,max_mga_deg,imu_lost_s"; }

std::string csmMetricsCsv(const CsmMetrics& m) {
  return exact(m.propellant_kg) + ',' + std::to_string(m.firings) + ',' + exact(m.max_mga_deg) +
         ',' + (m.imu_lost_s ? exact(*m.imu_lost_s) : "");
}

namespace {
bool anyCsm(const std::vector<SummaryRow>& rows) {
  return std::any_of(rows.begin(), rows.end(),
                     [](const SummaryRow& r) { return r.csm.has_value(); });
}

std::string csmCsv(const std::optional<CsmMetrics>& m) {
  return m ? ',' + csmMetricsCsv(*m) : ",,,,";
}

std::string csmCell(const std::optional<CsmMetrics>& m) {
  char cell[64] = "";
  if (m) {
    char lost[16] = "never";
    if (m->imu_lost_s) {
      std::snprintf(lost, sizeof lost, "%.1f", *m->imu_lost_s);
    }
    std::snprintf(cell, sizeof cell, " %8.3f %8llu %8.2f %9s", m->propellant_kg,
                  static_cast<unsigned long long>(m->firings), m->max_mga_deg, lost);
  }
  return cell;
}
}  // namespace

void writeSummaryCsv(std::ostream& out, const std::vector<SummaryRow>& rows) {
  const bool csm = anyCsm(rows);
  out << "run,error,fl,design_inertia,gains,target_roll_deg,target_pitch_deg,target_yaw_deg,"
      << metricsHeader() << ",k_q,k_w,rate_hz,duration_s" << (csm ? ',' + csmMetricsHeader() : "")
      << '\n';
  for (const SummaryRow& r : rows) {
    const ControllerConfig& c = r.controller;
    out << r.run << ',' << name(c.error) << ',' << onOff(c.feedback_linearization) << ','
        << name(c.design_inertia) << ',' << name(c.gains) << ','
        << exact(r.target.roll * kDegPerRad) << ',' << exact(r.target.pitch * kDegPerRad) << ','
        << exact(r.target.yaw * kDegPerRad) << ',' << metricsCsv(r.metrics) << ',' << exact(c.k_q)
        << ',' << exact(c.k_w) << ',' << exact(r.timing.rate_hz) << ','
        << exact(r.timing.duration_s) << (csm ? csmCsv(r.csm) : "") << '\n';
  }
}

void printSummaryTable(std::ostream& out, const std::vector<SummaryRow>& rows) {
  char line[256];
  std::snprintf(line, sizeof line, "%-9s %-8s %-3s %-10s %-7s %-22s %8s %10s %8s %6s %8s %10s %10s",
                "run", "error", "fl", "inertia", "gains", "target_rpy_deg", "angle_deg",
                "final_deg", "settle_s", "path", "maxdev_deg", "peak_Nm", "effort");
  out << line;
  if (anyCsm(rows)) {
    std::snprintf(line, sizeof line, " %8s %8s %8s %9s", "prop_kg", "firings", "mga_deg",
                  "imu_lost");
    out << line;
  }
  out << '\n';
  for (const SummaryRow& r : rows) {
    const ControllerConfig& c = r.controller;
    const Metrics& m = r.metrics;
    char target[64];
    std::snprintf(target, sizeof target, "%.1f,%.1f,%.1f", r.target.roll * kDegPerRad,
                  r.target.pitch * kDegPerRad, r.target.yaw * kDegPerRad);
    char settle[16] = "never";
    if (m.settle_s) {
      std::snprintf(settle, sizeof settle, "%.2f", *m.settle_s);
    }
    char path[16] = "-";
    if (m.path_ratio) {
      std::snprintf(path, sizeof path, "%.3f", *m.path_ratio);
    }
    std::snprintf(line, sizeof line,
                  "%-9s %-8s %-3s %-10s %-7s %-22s %8.2f %10.3g %8s %6s %8.2f %10.4g %10.4g",
                  r.run.c_str(), name(c.error), onOff(c.feedback_linearization),
                  name(c.design_inertia), name(c.gains), target, m.initial_angle_deg,
                  m.final_error_deg, settle, path, m.max_deviation_deg, m.peak_torque_Nm, m.effort);
    out << line << csmCell(r.csm) << '\n';
  }
}

}  // namespace acs::sim
