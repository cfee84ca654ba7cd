#include "ft232h/mpsse.hpp"

namespace fixel::boards::mpsse {

uint16_t divisor_for(uint32_t hz) {
  if (hz == 0) return 0xFFFF;
  const uint32_t half = 30000000u;  // 60 MHz / 2
  uint32_t d = (half + hz - 1) / hz;  // ceil: (1 + divisor) >= 30 MHz / hz
  d = d == 0 ? 0 : d - 1;
  return static_cast<uint16_t>(d > 0xFFFF ? 0xFFFF : d);
}

uint32_t sck_hz(uint16_t divisor) { return 30000000u / (1u + divisor); }

}  // namespace fixel::boards::mpsse
