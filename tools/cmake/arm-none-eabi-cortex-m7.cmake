# CMake toolchain file: bare-metal Arm Cortex-M7 with the double-precision FPU (fpv5-d16),
# GNU Arm Embedded (arm-none-eabi) with newlib. Use it for a target build:
#
#   cmake -S <src> -B <build> -DCMAKE_TOOLCHAIN_FILE=<this file>
#
# The compilers are taken from ACS_ARM_TOOLCHAIN_DIR (cache or environment, a directory
# holding bin/arm-none-eabi-g++) when set, else from PATH.
#
# Only code-generation and flight-rule flags live here; linker scripts, start-up code and
# system-call stubs belong to the executable that is linked (a library build needs none).

set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

# No start-up code or linker script exists yet when CMake probes the compilers: probe
# with static libraries, which need no link step.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

if(NOT ACS_ARM_TOOLCHAIN_DIR AND DEFINED ENV{ACS_ARM_TOOLCHAIN_DIR})
  set(ACS_ARM_TOOLCHAIN_DIR "$ENV{ACS_ARM_TOOLCHAIN_DIR}")
endif()
set(_acs_arm_hints)
if(ACS_ARM_TOOLCHAIN_DIR)
  list(APPEND _acs_arm_hints "${ACS_ARM_TOOLCHAIN_DIR}/bin")
endif()
# try_compile re-reads this file in a fresh project: hand the directory on.
list(APPEND CMAKE_TRY_COMPILE_PLATFORM_VARIABLES ACS_ARM_TOOLCHAIN_DIR)

find_program(ACS_ARM_GXX arm-none-eabi-g++ HINTS ${_acs_arm_hints} REQUIRED)
find_program(ACS_ARM_GCC arm-none-eabi-gcc HINTS ${_acs_arm_hints} REQUIRED)
set(CMAKE_C_COMPILER "${ACS_ARM_GCC}")
set(CMAKE_CXX_COMPILER "${ACS_ARM_GXX}")
set(CMAKE_ASM_COMPILER "${ACS_ARM_GCC}")
unset(_acs_arm_hints)

# Cortex-M7 with FPv5 double-precision FPU, hard-float ABI, Thumb-2.
set(ACS_CORTEX_M7_ARCH_FLAGS "-mcpu=cortex-m7 -mfpu=fpv5-d16 -mfloat-abi=hard -mthumb")
# Dead-code elimination per function/object (with --gc-sections at link time), and no
# fused multiply-add contraction, so the target rounds exactly as the C++ source says.
set(_acs_common "${ACS_CORTEX_M7_ARCH_FLAGS} -ffunction-sections -fdata-sections -ffp-contract=off")

# Release at -O2, not CMake's -O3 (which it appends to any _INIT flags, so the cache is
# seeded instead): the flight library's .text is 3.4 KiB smaller (tools/target-report) and
# the PIL comparison with the host unchanged. A value given on the command line still wins.
set(CMAKE_C_FLAGS_RELEASE "-O2 -DNDEBUG" CACHE STRING "Flags of Release builds")
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG" CACHE STRING "Flags of Release builds")
set(CMAKE_C_FLAGS_INIT "${_acs_common}")
set(CMAKE_CXX_FLAGS_INIT "${_acs_common} -fno-exceptions -fno-rtti -fno-threadsafe-statics")
set(CMAKE_ASM_FLAGS_INIT "${ACS_CORTEX_M7_ARCH_FLAGS}")
set(CMAKE_EXE_LINKER_FLAGS_INIT "${ACS_CORTEX_M7_ARCH_FLAGS} -Wl,--gc-sections")
unset(_acs_common)

# Programs (emulators, code generators) run on the build host; libraries and headers are
# searched in the normal places (the target has no sysroot of its own: Eigen is header-only).
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
