// Compile-time cost probe for tools/target-report: each array's size in the symbol table
// (`nm -S`) is the sizeof of a type as the target compiler lays it out. Never linked.
#include "acs/component.hpp"

extern "C" {
extern const unsigned char
    acs_sizeof_AttitudeControlComponent[sizeof(acs::AttitudeControlComponent)];
const unsigned char acs_sizeof_AttitudeControlComponent[sizeof(acs::AttitudeControlComponent)] = {
    1};
extern const unsigned char acs_sizeof_StepOut[sizeof(acs::AttitudeControlComponent::Out)];
const unsigned char acs_sizeof_StepOut[sizeof(acs::AttitudeControlComponent::Out)] = {1};
extern const unsigned char
    acs_alignof_AttitudeControlComponent[alignof(acs::AttitudeControlComponent)];
const unsigned char acs_alignof_AttitudeControlComponent[alignof(acs::AttitudeControlComponent)] = {
    1};
}
