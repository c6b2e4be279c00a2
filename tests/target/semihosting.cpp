#include "semihosting.hpp"

namespace acs::target {

namespace {
constexpr std::uint32_t kSysWrite0 = 0x04;
constexpr std::uint32_t kSysExitExtended = 0x20;
constexpr std::uint32_t kAdpStoppedApplicationExit = 0x20026;

std::uint32_t semihostCall(std::uint32_t operation, const void* argument) {
  register std::uint32_t r0 asm("r0") = operation;
  register const void* r1 asm("r1") = argument;
  asm volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}
}  // namespace

void semihostWrite0(const char* text) { semihostCall(kSysWrite0, text); }

void semihostExit(std::uint32_t status) {
  // The parameter block of SYS_EXIT_EXTENDED: reason, then the exit status (subcode).
  const std::uint32_t block[2] = {kAdpStoppedApplicationExit, status};
  semihostCall(kSysExitExtended, block);
  for (;;) {
    // Not reached under QEMU; on hardware without a debugger, stop here.
    asm volatile("wfi");
  }
}

}  // namespace acs::target
