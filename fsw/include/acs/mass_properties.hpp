// Apollo CSM mass properties (fsw/README.md, "Mass properties").
#pragma once

#include "acs/eigen.hpp"

namespace acs {

//! Full inertia tensor about the centre of mass, body axes [kg·m²]; the plant's.
inline Mat3 inertiaFull() {
  Mat3 j;
  j << 40823.16, -1537.81, 3179.30,  //
      -1537.81, 90593.60, -128.58,   //
      3179.30, -128.58, 98742.98;
  return j;
}

//! The full tensor with its cross terms dropped [kg·m²]; the controller's default model.
inline Mat3 inertiaSimplified() { return Vec3(40482.07, 90358.43, 98637.07).asDiagonal(); }

}  // namespace acs
