// Polled driver of the CMSDK APB UART (Arm's CoreLink SDK UART, UART0 of the MPS2 boards and
// of QEMU's mps2-an500: its -serial). No interrupt is taken (PRIMASK set): the receive
// interrupt only wakes the core from WFI between bytes, so that an idle target sleeps (and
// QEMU's emulation thread hands the next bytes over at once instead of being polled).
#pragma once

#include <cstdint>

namespace acs::target {

class CmsdkUart {
 public:
  //! The UART at `base` (UART0 of mps2-an500: 0x40004000), `clock_hz / baud` as its divider.
  CmsdkUart(std::uint32_t base, std::uint32_t clock_hz, std::uint32_t baud);
  //! Masks interrupts, enables the transmitter, the receiver and its wake-up (`rx_irq`: the
  //! NVIC line of the UART's receive interrupt, 0 for UART0 of mps2-an500).
  void enable(std::uint32_t rx_irq);
  //! Sleeps (WFI) until a byte has arrived; returns at once when one is waiting.
  void sleepUntilReceived();
  //! Waits for room in the transmit register, then writes one byte.
  void write(std::uint8_t byte);
  //! Writes `size` bytes.
  void write(const std::uint8_t* data, std::uint32_t size);
  //! True and the byte when one is waiting; never blocks.
  bool read(std::uint8_t& byte);

 private:
  volatile std::uint32_t& reg(std::uint32_t offset) const;
  std::uint32_t base_;
  std::uint32_t divider_;
  std::uint32_t rx_irq_ = 0;
};

}  // namespace acs::target
