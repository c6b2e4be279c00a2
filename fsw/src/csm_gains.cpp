#include "acs/csm_gains.hpp"

#include <cmath>

#include "acs/jet_selection.hpp"
#include "acs/mass_properties.hpp"
#include "acs/rcs.hpp"

namespace acs::csm {

double naturalFrequency(const Vec3& L, const Mat3& J_m, double slew_rate, double slew_accel,
                        double zeta) {
  const double accel_left = (L.array() / J_m.diagonal().array()).minCoeff() - slew_accel;
  return accel_left / (4.0 * zeta * slew_rate);
}

Vec3 authority_B() {
  // The roll pair does not change the roll couple's size: either choice gives the same.
  return pureAxisAuthority(coupleTorques(jetTorques(rcs::nominalJets()), RollQuads::AC));
}

ControllerConfig controllerConfig(ErrorKind kind) {
  const Vec3 L = authority_B();
  const double omega_n = naturalFrequency(L, inertiaSimplified(), kSlewRate, kSlewAccel, kZeta);
  ControllerConfig c;
  c.error = kind;
  c.feedback_linearization = true;
  c.design_inertia = DesignInertia::Simplified;
  c.gains = GainShape::Inertia;
  c.k_q = omega_n * omega_n;
  c.k_w = 2.0 * kZeta * omega_n;
  c.torque_limited = true;
  c.torque_limit_B = L;
  return c;
}

ReferenceConfig referenceConfig() {
  ReferenceConfig r;
  r.kind = ReferenceKind::Slew;
  r.profile = SlewProfile::Trapezoid;
  r.slew_rate_max = kSlewRate;
  r.slew_accel_max = kSlewAccel;
  return r;
}

}  // namespace acs::csm
