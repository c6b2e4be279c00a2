#include "acs/sim/csm_plant.hpp"

#include <string>
#include <string_view>

#include "acs/sim/ideal_plant.hpp"
#include "acs/sim/trial_csv.hpp"

namespace acs::sim {

CsmPlant::CsmPlant(const Mat3& J_B, const RigidBodyState& initial, const Euler321& platform_321,
                   const rcs::JetTable& jets, const JetFailures& failures,
                   const JetResponses& responses)
    : body_(J_B, initial), imu_(platform_321), rcs_(jets, responses), failures_(failures) {}

void CsmPlant::actuate(const JetCommand& command, double /*h_s*/) {
  const JetPeriod period = rcs_.apply(command, body_, forcedAt(failures_, t_s_));
  if (!refused_ && period.bad_jet != kNoBadJet) {
    refused_ = true;
    refused_jet_ = period.bad_jet;
    refused_ticks_ = command.on_ticks[static_cast<std::size_t>(period.bad_jet)];
  }
  propellant_kg_ += period.propellant_kg;
  firings_ += period.starts;
}

bool CsmPlant::diverged() const {
  const RigidBodyState& s = body_.state();
  return refused_ ||
         !(s.q_NB.coeffs().allFinite() && s.omega_BN_B.norm() <= ComponentLimits::kMaxRate);
}

std::string CsmPlant::divergence() const {
  if (!refused_) {
    return runawayCause();
  }
  const int quad = refused_jet_ / rcs::kJetsPerQuad;
  const std::string jet =
      std::string(1, std::string_view(rcs::kQuadNames).at(static_cast<std::size_t>(quad))) +
      std::to_string(refused_jet_ % rcs::kJetsPerQuad + 1);
  return "the plant refused the FSW's jet command: jet " + jet + " on for " +
         std::to_string(refused_ticks_) + " ticks, not 0 or " + std::to_string(rcs::kMinOnTicks) +
         " to " + std::to_string(rcs::kTicksPerPeriod) + " (a flight-software defect)";
}

const char* CsmPlant::csvHeader() {
  return ",oga_cnt,iga_cnt,mga_cnt,imu_valid,on_A1,on_A2,on_A3,on_A4,on_B1,on_B2,on_B3,on_B4,"
         "on_C1,on_C2,on_C3,on_C4,on_D1,on_D2,on_D3,on_D4,propellant_kg";
}

std::string CsmPlant::csvColumns(const ImuSample& s, const JetCommand& command) const {
  std::string columns = ',' + std::to_string(s.oga_cnt) + ',' + std::to_string(s.iga_cnt) + ',' +
                        std::to_string(s.mga_cnt) + ',' + (s.valid ? '1' : '0');
  for (std::uint16_t ticks : command.on_ticks) {
    columns += ',' + exact(ticks * rcs::kTick_s);
  }
  return columns + ',' + exact(propellant_kg_);
}

CsmMetrics CsmPlant::metrics() const {
  CsmMetrics m;
  m.propellant_kg = propellant_kg_;
  m.firings = firings_;
  m.max_mga_deg = imu_.maxMga_rad() * kDegPerRad;
  m.imu_lost_s = imu_.lostAt_s();
  return m;
}

}  // namespace acs::sim
