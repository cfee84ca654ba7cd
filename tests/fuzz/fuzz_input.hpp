// Reading structured values out of a fuzz input (a small stand-in for clang's
// FuzzedDataProvider, which the GCC replay build cannot include). Owns: FuzzInput.
// Past the end every read returns zero, so any byte string is a complete input.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>

namespace fixel::fuzz {

class FuzzInput {
 public:
  FuzzInput(const std::uint8_t* data, std::size_t size) : p_(data), n_(size) {}

  std::uint8_t u8() { return i_ < n_ ? p_[i_++] : 0; }
  // Little-endian; each byte read in its own statement (operand order is unspecified).
  std::uint16_t u16() {
    const std::uint32_t lo = u8();
    const std::uint32_t hi = u8();
    return static_cast<std::uint16_t>(lo | (hi << 8));
  }
  std::uint32_t u32() {
    const std::uint32_t lo = u16();
    const std::uint32_t hi = u16();
    return lo | (hi << 16);
  }
  bool flag() { return (u8() & 1) != 0; }
  // Uniform-ish in [lo, hi] (hi >= lo).
  std::uint32_t range(std::uint32_t lo, std::uint32_t hi) {
    const std::uint32_t span = hi - lo + 1;
    return lo + (span == 0 ? u32() : u32() % span);
  }

  // A double as a host program might pass one: mostly ordinary values near `scale`, but
  // also NaN, infinities, huge and tiny magnitudes, signed zeros and raw bit patterns.
  double number(double scale) {
    const std::uint8_t kind = u8();
    switch (kind & 7) {
      case 0: {  // any bit pattern
        const std::uint64_t lo = u32();
        const std::uint64_t hi = u32();
        const std::uint64_t b = lo | (hi << 32);
        double d;
        std::memcpy(&d, &b, sizeof d);
        return d;
      }
      case 1: {
        static const double special[] = {std::numeric_limits<double>::quiet_NaN(),
                                         std::numeric_limits<double>::infinity(),
                                         -std::numeric_limits<double>::infinity(),
                                         1e300, -1e300, 1e-300, -0.0, 0.0,
                                         32767.0, -32768.0, 8.0, -8.0, 65536.0, 2147483648.0,
                                         std::numeric_limits<double>::denorm_min(), 0.5};
        return special[u8() % (sizeof special / sizeof special[0])];
      }
      default:  // int16 steps of scale / 4096: ordinary geometry
        return static_cast<double>(static_cast<std::int16_t>(u16())) * scale / 4096.0;
    }
  }

  bool empty() const { return i_ >= n_; }

 private:
  const std::uint8_t* p_;
  std::size_t n_;
  std::size_t i_ = 0;
};

}  // namespace fixel::fuzz
