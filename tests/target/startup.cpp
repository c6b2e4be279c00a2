// Start-up code of the PIL image for mps2-an500: vector table, reset handler, fault
// handler. No C library start-up files are linked (-nostartfiles) and no system-call
// stubs: the image owns everything from reset to exit.
#include <cstdint>

#include "pil_io.hpp"
#include "semihosting.hpp"

extern "C" {
// Linker-script symbols (mps2_an500.ld).
extern std::uint32_t __stack_top[];
extern std::uint32_t __data_load[];
extern std::uint32_t __data_start[];
extern std::uint32_t __data_end[];
extern std::uint32_t __bss_start[];
extern std::uint32_t __bss_end[];
using InitFunction = void (*)();
extern InitFunction __preinit_array_start[];
extern InitFunction __preinit_array_end[];
extern InitFunction __init_array_start[];
extern InitFunction __init_array_end[];

// The image's entry point (ISO C++ forbids calling main() itself, and -Wpedantic says so).
int acs_image_main();
[[noreturn]] void Reset_Handler();
[[noreturn]] void Fault_Handler();
[[noreturn]] void acs_start();
[[noreturn]] void acs_fault(const std::uint32_t* frame);
}

namespace {
using Handler = void (*)();

// The Armv7-M vector table: initial main stack pointer, then the system exceptions.
// Interrupts are never enabled by the image, so no IRQ entries are needed.
struct VectorTable {
  void* initial_sp;
  Handler system[15];
};

[[gnu::section(".vectors"), gnu::used]] const VectorTable kVectors = {
    __stack_top,
    {
        Reset_Handler,  // 1 reset
        Fault_Handler,  // 2 NMI
        Fault_Handler,  // 3 HardFault
        Fault_Handler,  // 4 MemManage
        Fault_Handler,  // 5 BusFault
        Fault_Handler,  // 6 UsageFault
        nullptr, nullptr, nullptr, nullptr,
        Fault_Handler,  // 11 SVCall
        Fault_Handler,  // 12 DebugMonitor
        nullptr,
        Fault_Handler,  // 14 PendSV
        Fault_Handler,  // 15 SysTick
    }};

volatile std::uint32_t& reg(std::uint32_t address) {
  return *reinterpret_cast<volatile std::uint32_t*>(address);
}
}  // namespace

// Enables the FPU before any code that might touch a floating-point register runs: this
// function is pure assembly, and everything it calls may use the FPU. CPACR (0xE000ED88)
// bits 20-23 give CP10 and CP11 (the FPU) full access.
extern "C" [[gnu::naked, noreturn]] void Reset_Handler() {
  asm volatile(
      "movw r0, #0xED88     \n"
      "movt r0, #0xE000     \n"
      "ldr  r1, [r0]        \n"
      "orr  r1, r1, #0xF00000\n"
      "str  r1, [r0]        \n"
      "dsb                  \n"
      "isb                  \n"
      "b    acs_start       \n");
}

// Copies .data from its load address, zeroes .bss, runs the static constructors, then the
// image's entry point; its return value is the exit status.
extern "C" void acs_start() {
  const std::uint32_t* src = __data_load;
  for (std::uint32_t* dst = __data_start; dst < __data_end;) {
    *dst++ = *src++;
  }
  for (std::uint32_t* dst = __bss_start; dst < __bss_end;) {
    *dst++ = 0;
  }
  for (InitFunction* f = __preinit_array_start; f < __preinit_array_end; ++f) {
    (*f)();
  }
  for (InitFunction* f = __init_array_start; f < __init_array_end; ++f) {
    (*f)();
  }
  acs::target::semihostExit(static_cast<std::uint32_t>(acs_image_main()));
}

// Every unexpected exception lands here with the exception frame on the main stack.
extern "C" [[gnu::naked, noreturn]] void Fault_Handler() {
  asm volatile(
      "mrs r0, msp  \n"
      "b   acs_fault\n");
}

extern "C" void acs_fault(const std::uint32_t* frame) {
  std::uint32_t ipsr = 0;
  asm volatile("mrs %0, ipsr" : "=r"(ipsr));
  acs::target::Line line;
  line.text("FAULT exception=").dec(ipsr & 0x1FFU);
  line.text(" pc=").hex32(frame[6]).text(" lr=").hex32(frame[5]);
  line.text(" cfsr=").hex32(reg(0xE000ED28)).text(" hfsr=").hex32(reg(0xE000ED2C));
  line.text(" bfar=").hex32(reg(0xE000ED38));
  line.emit();
  acs::target::semihostExit(3);
}
