// How a SIL run is paced: the one vocabulary of every tool's --mode lockstep|realtime.
#pragma once

namespace acs::bus {

//! Lockstep: each state answered before the next (deterministic). Real time: on wall-clock
//! deadlines at the control rate.
enum class RunMode { Lockstep, RealTime };

}  // namespace acs::bus
