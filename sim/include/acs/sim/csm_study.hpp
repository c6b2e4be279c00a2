// The CSM study (sim/README.md, "The CSM study"): the realigned platform, and the rate
// estimator's error of a direct run, which only the in-process loop can see beside the truth.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "acs/controller.hpp"
#include "acs/messages.hpp"
#include "acs/so3.hpp"
#include "acs/units.hpp"

namespace acs::sim {

//! The platform alignment q_NP that keeps |MGA| ≤ 40° along the six eigenaxis slews from the
//! identity (3-2-1 roll, pitch, yaw) [rad].
constexpr Euler321 kRealignedPlatform321{-40.0 * kRadPerDeg, 10.0 * kRadPerDeg, 26.0 * kRadPerDeg};

//! RMS and maximum of |ω̂ − ω| over the steps where the FSW's estimate was fresh.
struct RateErrorFigures {
  double rms_deg_s = 0.0;   //!< [°/s]
  double max_deg_s = 0.0;   //!< [°/s]
  std::uint64_t steps = 0;  //!< steps counted
};

//! Accumulates ω̂ (the telemetry's omega_est_B) against the true rate, step by step. A step
//! counts when the law ran on it (telemetry law_valid): otherwise omega_est_B is zero.
class RateErrorAccumulator {
 public:
  void add(const Telemetry& telemetry, const Vec3& omega_true_BN_B);
  RateErrorFigures result() const;
  void reset() { *this = RateErrorAccumulator{}; }

 private:
  double sum_sq_ = 0.0;  //!< [rad²/s²]
  double max_ = 0.0;     //!< [rad/s]
  std::uint64_t steps_ = 0;
};

//! One run's rate-estimator error, a row of rate_estimator.csv.
struct RateErrorRow {
  std::string run;
  ErrorKind error = ErrorKind::Manifold;
  RateErrorFigures figures;
};

//! run,error,rate_error_rms_deg_s,rate_error_max_deg_s,steps
void writeRateErrorCsv(std::ostream& out, const std::vector<RateErrorRow>& rows);

}  // namespace acs::sim
