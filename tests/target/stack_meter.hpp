// Measures the stack a call really uses on the target: paint the free stack below the
// caller's stack pointer, make the call, then find the lowest word that changed. Both
// functions are pure assembly and leave the stack pointer alone, so "below the caller's
// stack pointer" is the same region for both and for a call made between them from the
// same function.
#pragma once

#include <cstdint>

extern "C" {
//! Fills the `bytes` (multiple of 4) below the caller's stack pointer with a pattern.
void acs_stack_paint(std::uint32_t bytes);
//! Bytes below the caller's stack pointer overwritten since acs_stack_paint(bytes).
std::uint32_t acs_stack_used(std::uint32_t bytes);
}
