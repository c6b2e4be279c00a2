#include "stack_meter.hpp"

// Pattern 0xDEADBEEF; r0 = bytes, r1 = caller's sp, r2 = cursor, r3 = pattern.
extern "C" [[gnu::naked]] void acs_stack_paint(std::uint32_t /*bytes*/) {
  asm volatile(
      "mov  r1, sp          \n"
      "sub  r2, r1, r0      \n"
      "movw r3, #0xBEEF     \n"
      "movt r3, #0xDEAD     \n"
      "1:                   \n"
      "cmp  r2, r1          \n"
      "bhs  2f              \n"
      "str  r3, [r2], #4    \n"
      "b    1b              \n"
      "2:                   \n"
      "bx   lr              \n");
}

extern "C" [[gnu::naked]] std::uint32_t acs_stack_used(std::uint32_t /*bytes*/) {
  asm volatile(
      "mov  r1, sp          \n"
      "sub  r2, r1, r0      \n"
      "movw r3, #0xBEEF     \n"
      "movt r3, #0xDEAD     \n"
      "1:                   \n"
      "cmp  r2, r1          \n"
      "bhs  2f              \n"
      "ldr  r12, [r2]       \n"
      "cmp  r12, r3         \n"
      "bne  2f              \n"
      "add  r2, r2, #4      \n"
      "b    1b              \n"
      "2:                   \n"
      "sub  r0, r1, r2      \n"
      "bx   lr              \n");
}
