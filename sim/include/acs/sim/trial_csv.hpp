// The trial CSV (sim/README.md, "Trial CSV"): one row per step, numbers that round-trip exactly.
#pragma once

#include <ostream>
#include <string>

#include "acs/messages.hpp"

namespace acs::sim {

//! A double with 17 significant digits, so that parsing it gives back the same bits.
std::string exact(double value);

class TrialCsvWriter {
 public:
  //! Writes the header (the 23 columns of every vehicle, then a vehicle's extra ones, each
  //! with its leading comma); q_ND is the commanded target of every row.
  TrialCsvWriter(std::ostream& out, const Quat& q_ND, const char* extra_header = "");

  //! Row k: the true state at t_k, the torque commanded from it, the vehicle's extra columns.
  void row(const StateIn& state, const Vec3& torque_B, const std::string& extra = {});

 private:
  std::ostream& out_;
  Quat q_ND_;
  std::string q_d_columns_;      //!< the same on every row
  std::string euler_d_columns_;  //!< the same on every row
};

}  // namespace acs::sim
