// See pl110.hpp. Register layout: ARM PrimeCell PL110 TRM (Versatile variant:
// control at 0x18, interrupt mask at 0x1C).
#include "pl110.hpp"

namespace fw::versatilepb {
namespace {
inline volatile uint32_t& reg(uint32_t a) { return *reinterpret_cast<volatile uint32_t*>(a); }
constexpr uint32_t kClcd = 0x10120000;
constexpr uint32_t kTiming0 = 0x00, kTiming1 = 0x04, kTiming2 = 0x08, kTiming3 = 0x0C;
constexpr uint32_t kUpBase = 0x10, kControl = 0x18, kImsc = 0x1C;
constexpr uint32_t kCtrlEnable = 1u << 0, kCtrlBpp16 = 4u << 1, kCtrlTft = 1u << 5,
                   kCtrlBgr = 1u << 8, kCtrlPower = 1u << 11;
}  // namespace

void pl110_init(const uint16_t* frame) {
  reg(kClcd + kControl) = 0;
  // Pixels per line: Timing0 PPL field = width/16 - 1 (bits 7..2); lines per
  // panel: Timing1 LPP = height - 1. Porches and clocks do not matter in QEMU.
  reg(kClcd + kTiming0) = static_cast<uint32_t>(kLcdWidth / 16 - 1) << 2;
  reg(kClcd + kTiming1) = static_cast<uint32_t>(kLcdHeight - 1);
  reg(kClcd + kTiming2) = 0;
  reg(kClcd + kTiming3) = 0;
  reg(kClcd + kUpBase) = reinterpret_cast<uint32_t>(frame);
  reg(kClcd + kImsc) = 0;
  reg(kClcd + kControl) = kCtrlEnable | kCtrlBpp16 | kCtrlTft | kCtrlBgr | kCtrlPower;
}

}  // namespace fw::versatilepb
