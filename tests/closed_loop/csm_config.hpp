// The csm study's component configuration, for the closed-loop tests that fly it.
#pragma once

#include "acs/component.hpp"
#include "acs/csm_gains.hpp"
#include "acs/so3.hpp"

namespace acs::test {

//! The csm gain set, trapezoid slews at 0.5 °/s, the platform at the given alignment, the jet law.
inline ComponentConfig csmConfig(ErrorKind kind, const Euler321& platform,
                                 JetLaw law = JetLaw::Pd) {
  ComponentConfig c;
  c.controller = csm::controllerConfig(kind);
  c.reference = csm::referenceConfig();
  c.csm.q_NP = fromEuler321(platform);
  c.csm.jet_law = law;
  return c;
}

}  // namespace acs::test
