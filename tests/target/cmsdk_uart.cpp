#include "cmsdk_uart.hpp"

namespace acs::target {

namespace {
// Register offsets and bits of the CMSDK APB UART.
constexpr std::uint32_t kData = 0x000;
constexpr std::uint32_t kState = 0x004;
constexpr std::uint32_t kCtrl = 0x008;
constexpr std::uint32_t kIntStatus = 0x00C;  //!< write 1 to clear
constexpr std::uint32_t kBaudDiv = 0x010;
constexpr std::uint32_t kRxInterrupt = 1U << 1;
constexpr std::uint32_t kRxInterruptEnable = 1U << 3;
constexpr std::uint32_t kNvicSetEnable = 0xE000E100U;
constexpr std::uint32_t kNvicClearPending = 0xE000E280U;
constexpr std::uint32_t kTxFull = 1U << 0;
constexpr std::uint32_t kRxFull = 1U << 1;
constexpr std::uint32_t kTxEnable = 1U << 0;
constexpr std::uint32_t kRxEnable = 1U << 1;
constexpr std::uint32_t kMinDivider = 16;  //!< the UART's smallest divider

volatile std::uint32_t& word(std::uint32_t address) {
  return *reinterpret_cast<volatile std::uint32_t*>(address);
}
}  // namespace

CmsdkUart::CmsdkUart(std::uint32_t base, std::uint32_t clock_hz, std::uint32_t baud)
    : base_(base), divider_(clock_hz / baud < kMinDivider ? kMinDivider : clock_hz / baud) {}

volatile std::uint32_t& CmsdkUart::reg(std::uint32_t offset) const {
  return *reinterpret_cast<volatile std::uint32_t*>(base_ + offset);
}

void CmsdkUart::enable(std::uint32_t rx_irq) {
  asm volatile("cpsid i" ::: "memory");  // pending interrupts wake WFI, none is taken
  rx_irq_ = rx_irq;
  reg(kBaudDiv) = divider_;
  reg(kCtrl) = kTxEnable | kRxEnable | kRxInterruptEnable;
  word(kNvicSetEnable + 4 * (rx_irq / 32)) = 1U << (rx_irq % 32);
}

// The UART's flag first (its line falls), then the NVIC's pending bit: a byte arriving after
// both raises them again and WFI returns at once.
void CmsdkUart::sleepUntilReceived() {
  reg(kIntStatus) = kRxInterrupt;
  word(kNvicClearPending + 4 * (rx_irq_ / 32)) = 1U << (rx_irq_ % 32);
  if ((reg(kState) & kRxFull) == 0) {
    asm volatile("dsb\n wfi" ::: "memory");
  }
}

void CmsdkUart::write(std::uint8_t byte) {
  while ((reg(kState) & kTxFull) != 0) {
  }
  reg(kData) = byte;
}

void CmsdkUart::write(const std::uint8_t* data, std::uint32_t size) {
  for (std::uint32_t i = 0; i < size; ++i) {
    write(data[i]);
  }
}

bool CmsdkUart::read(std::uint8_t& byte) {
  if ((reg(kState) & kRxFull) == 0) {
    return false;
  }
  byte = static_cast<std::uint8_t>(reg(kData));
  return true;
}

}  // namespace acs::target
