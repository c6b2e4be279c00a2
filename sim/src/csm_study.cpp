#include "acs/sim/csm_study.hpp"

#include <algorithm>
#include <cmath>

#include "acs/sim/summary.hpp"
#include "acs/sim/trial_csv.hpp"

namespace acs::sim {

void RateErrorAccumulator::add(const Telemetry& t, const Vec3& omega_true_BN_B) {
  if (t.law_valid == 0) {  // the law did not run: its fields are zero, not this step's
    return;
  }
  const double error = (t.omega_est_B - omega_true_BN_B).norm();
  sum_sq_ += error * error;
  max_ = std::max(max_, error);
  ++steps_;
}

RateErrorFigures RateErrorAccumulator::result() const {
  RateErrorFigures f;
  f.steps = steps_;
  if (steps_ > 0) {
    f.rms_deg_s = std::sqrt(sum_sq_ / static_cast<double>(steps_)) * kDegPerRad;
    f.max_deg_s = max_ * kDegPerRad;
  }
  return f;
}

void writeRateErrorCsv(std::ostream& out, const std::vector<RateErrorRow>& rows) {
  out << "run,error,rate_error_rms_deg_s,rate_error_max_deg_s,steps\n";
  for (const RateErrorRow& r : rows) {
    out << r.run << ',' << name(r.error) << ',' << exact(r.figures.rms_deg_s) << ','
        << exact(r.figures.max_deg_s) << ',' << r.figures.steps << '\n';
  }
}

}  // namespace acs::sim
