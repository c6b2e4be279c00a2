// Names of the configuration choices, and the summary of a set of runs (CSV and table).
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "acs/controller.hpp"
#include "acs/sim/csm_plant.hpp"
#include "acs/sim/metrics.hpp"
#include "acs/sim/scenario.hpp"
#include "acs/so3.hpp"

namespace acs::sim {

const char* name(ErrorKind kind);         //!< euler, manifold, gimbal
const char* name(DesignInertia inertia);  //!< simplified, full
const char* name(GainShape gains);        //!< scalar, inertia
const char* onOff(bool on);

//! e.g. manifold-fl-on-simplified
std::string configurationName(const ControllerConfig& c);

//! The §6.1 columns: header, and one run's values (empty cells for absent values).
std::string metricsHeader();
std::string metricsCsv(const Metrics& m);

//! The CSM's own columns: header, and one run's values (an empty cell when the IMU kept the
//! platform).
std::string csmMetricsHeader();
std::string csmMetricsCsv(const CsmMetrics& m);

struct SummaryRow {
  std::string run;
  ControllerConfig controller;
  Euler321 target{};  //!< [rad] as commanded
  Metrics metrics;
  Timing timing;                  //!< control rate and duration of the run
  std::optional<CsmMetrics> csm;  //!< the CSM's own figures; empty for the ideal vehicle
};

//! The csm columns (propellant_kg, firings, max_mga_deg, imu_lost_s) follow the others when a
//! row has them; a summary of the ideal vehicle has none.
void writeSummaryCsv(std::ostream& out, const std::vector<SummaryRow>& rows);
void printSummaryTable(std::ostream& out, const std::vector<SummaryRow>& rows);

}  // namespace acs::sim
