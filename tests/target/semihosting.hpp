// Arm semihosting for the PIL image: the debugger (here QEMU with
// -semihosting-config enable=on,target=native) services `bkpt 0xab` on M-profile cores.
#pragma once

#include <cstdint>

namespace acs::target {

//! Writes a NUL-terminated string to the host's console (SYS_WRITE0).
void semihostWrite0(const char* text);

//! Ends the emulation with `status` as the host process's exit code (SYS_EXIT_EXTENDED).
[[noreturn]] void semihostExit(std::uint32_t status);

}  // namespace acs::target
