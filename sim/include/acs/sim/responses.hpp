// The FSW's answers to a run's scripted commands (sim/README.md, "Responses"): one line each in
// the run's output and one row each in responses.csv, written by acs-trials (direct) and
// acs-plant (over the bus) through this one code.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "acs/controller.hpp"
#include "acs/messages.hpp"

namespace acs::sim {

struct ResponseRow {
  std::string run;  //!< the run's name (trial1, target1, …)
  ErrorKind error = ErrorKind::Manifold;
  CommandResponse response;
  bool queue_full = false;  //!< refused because four steps' worth of commands were waiting
};

//! responses.csv: run,error,step,seq,opcode,status,argument — names as in the dictionary, the
//! argument's name or empty.
void writeResponsesCsv(std::ostream& out, const std::vector<ResponseRow>& rows);

//! "trial1 manifold step 0: command 33 NOOP REFUSED (the command queue is full)".
std::string responseLine(const ResponseRow& row);

}  // namespace acs::sim
