// The exit codes of every tool, named once. tools/lib/common.sh reads this file for the
// scripts; tools/README.md lists them.
#pragma once

namespace acs::tools::exit_code {

constexpr int kOk = 0;
constexpr int kFailure = 1;   //!< the work failed: a file not written, a participant not made
constexpr int kUsage = 2;     //!< a bad flag, value or input file, found before any work
constexpr int kNoPeer = 3;    //!< the other side of the bus was not found in time
constexpr int kStalled = 4;   //!< the other side stopped answering, or a run was aborted
constexpr int kDiverged = 5;  //!< the vehicle's state diverged, or the plant refused a command
constexpr int kDegraded = 6;  //!< real time: a run's late torques went over the stated budget
constexpr int kSkipped = 77;  //!< a test's prerequisite is missing (CTest's skip code)
//! Ended by signal N: exit kSignalBase + N (130 for SIGINT, 143 for SIGTERM).
constexpr int kSignalBase = 128;

}  // namespace acs::tools::exit_code
