// The Service Module's reaction control system: 16 jets in four quads, their nominal
// geometry and the firing clock (fsw/README.md, "The CSM vehicle"). A flight constant: jet
// selection uses it, and the plant takes its truth geometry from the same table.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>

#include "acs/eigen.hpp"
#include "acs/units.hpp"

namespace acs::rcs {

constexpr int kQuads = 4;        //!< A, B, C, D
constexpr int kJetsPerQuad = 4;  //!< 1 +x, 2 -x, 3 +tangential, 4 -tangential
constexpr int kJets = kQuads * kJetsPerQuad;

constexpr double kThrust_N = 444.8;                                 //!< [N] 100 lbf per jet
constexpr double kIsp_s = 290.0;                                    //!< [s] specific impulse
constexpr double kG0_m_s2 = 9.80665;                                //!< [m/s²] standard gravity
constexpr double kMassFlow_kg_s = kThrust_N / (kIsp_s * kG0_m_s2);  //!< [kg/s] per jet on

constexpr double kPeriod_s = 0.1;               //!< [s] DAP period (10 Hz)
constexpr double kTick_s = 0.000625;            //!< [s] jet timer resolution
constexpr std::uint16_t kTicksPerPeriod = 160;  //!< a whole period on
constexpr std::uint16_t kMinOnTicks = 23;       //!< 14.375 ms, the shortest firing

//! Quad angle about +x from +y toward +z [deg]: each quad sits 7°15′ off a body axis.
constexpr double kQuadAngleDeg[kQuads] = {97.25, 7.25, 277.25, 187.25};
constexpr double kRadius_m = 2.05;      //!< [m] jets' distance from the x axis
constexpr double kPlumeTiltDeg = 10.0;  //!< thrust leans this far toward -e_r
constexpr const char* kQuadNames = "ABCD";

//! Index of jet n (1..4) of quad q (0..3, A..D).
constexpr int jetIndex(int quad, int n) { return quad * kJetsPerQuad + (n - 1); }

//! One jet: where it sits and which way it pushes the vehicle.
struct Jet {
  Vec3 r_B = Vec3::Zero();   //!< [m] position relative to the centre of mass, in B
  Vec3 d_B = Vec3::UnitX();  //!< unit direction of the force on the vehicle, in B
  Vec3 force_B() const { return kThrust_N * d_B; }        //!< [N] when on
  Vec3 torque_B() const { return r_B.cross(force_B()); }  //!< [N·m] when on
};

using JetTable = std::array<Jet, kJets>;

//! The nominal table; station_m is the quads' x position relative to the centre of mass.
//! (Out of line: one copy in the library, whoever uses it.)
JetTable nominalJets(double station_m = 0.0);

}  // namespace acs::rcs
