// Writing binary fuzz seeds: the inverse of FuzzInput (../fuzz_input.hpp), call for call,
// so a seed generator reads like the target it scripts. Owns: SeedWriter.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

namespace fixel::fuzz {

class SeedWriter {
 public:
  void u8(unsigned v) { b_.push_back(static_cast<std::uint8_t>(v & 0xFFu)); }
  void u16(unsigned v) {  // little-endian, as FuzzInput::u16
    u8(v);
    u8(v >> 8);
  }
  void u32(std::uint32_t v) {
    u16(v & 0xFFFFu);
    u16(v >> 16);
  }
  void flag(bool v) { u8(v ? 1 : 0); }
  // FuzzInput::range(lo, hi) reads lo + u32 % (hi - lo + 1): write v - lo for v in [lo, hi].
  void range(std::uint32_t lo, std::uint32_t /*hi*/, std::uint32_t v) { u32(v - lo); }
  // FuzzInput::number's "ordinary" kind: kind byte 2, then int16 = value * 4096 / scale
  // rounded to nearest (ties to even).
  void num(double value, double scale) {
    u8(2);
    const long q = std::lrint(value * 4096.0 / scale);
    u16(static_cast<unsigned>(q) & 0xFFFFu);
  }
  // FuzzInput::number kind 1: entry `index` of its table of special values.
  void special(unsigned index) {
    u8(1);
    u8(index);
  }
  void num3(const double (&v)[3], double scale) {
    for (double c : v) num(c, scale);
  }
  void bytes(const std::vector<std::uint8_t>& v) { b_.insert(b_.end(), v.begin(), v.end()); }

  const std::vector<std::uint8_t>& data() const { return b_; }

 private:
  std::vector<std::uint8_t> b_;
};

}  // namespace fixel::fuzz
