// A hand-written recorded-input table in the format of pil_inputs.hpp: exercises the
// open-loop replay path of the PIL image until the host generates the real tables.
// Run 0: the 90° roll step of trial 3 from rest at the identity, manifold error;
// run 1: the same with the Euler error, including a missing state and a duplicate.
#pragma once

#include "pil_inputs.hpp"

namespace acs::pil::recorded {

// q_d of roll = 90°: [cos 45°, sin 45°, 0, 0].
inline constexpr TargetRecord kRollTargets[] = {
    {1, {0x1.6a09e667f3bcdp-1, 0x1.6a09e667f3bcdp-1, 0x0p+0, 0x0p+0}, {0, 0, 0}, {0, 0, 0}},
};

inline constexpr StepRecord kRollSteps[] = {
    {true, 1, 0, 0x0p+0, {0x1p+0, 0, 0, 0}, {0, 0, 0}, 0},
    {true, 1, 1, 0x1.47ae147ae147bp-6, {0x1p+0, 0x1p-20, 0, 0}, {0x1p-10, 0, 0}, -1},
    {false, 1, 2, 0x1.47ae147ae147bp-5, {0x1p+0, 0, 0, 0}, {0, 0, 0}, -1},
    {true, 1, 1, 0x1.47ae147ae147bp-6, {0x1p+0, 0x1p-20, 0, 0}, {0x1p-10, 0, 0}, -1},
    {true, 1, 3, 0x1.eb851eb851eb8p-5, {0x1p+0, 0x1p-18, 0x1p-30, 0}, {0x1p-9, 0, 0x1p-40}, -1},
};

inline constexpr Run kRuns[] = {
    {"example-roll90-manifold", RunConfig{}, kRollTargets, 1, kRollSteps, 2},
    {"example-roll90-euler", RunConfig{ErrorKind::Euler, true, DesignInertia::Simplified,
                                       GainShape::Scalar, 50000.0, 100000.0},
     kRollTargets, 1, kRollSteps, 5},
};

}  // namespace acs::pil::recorded
