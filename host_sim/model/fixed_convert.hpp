// model/fixed_convert.hpp: conversions between double and the core's Fixed formats (host only).
//
// Owns: to_fixed (range-checked, round to nearest, reports failure by return value, never
// throws), to_double, and the vector forms. Float exists only at the host API boundary, so the
// header lives in host_sim's scene model, not in the freestanding core.
#pragma once

#include "fixel/fixed.hpp"
#include "fixel/vec.hpp"

namespace fixel {

// Converts v to format T, rounding to nearest. Returns false (and stores the saturated value,
// or 0 for NaN) when v is NaN or outside T's range.
template <typename T>
inline bool to_fixed(double v, T& out) noexcept {
  using S = typename T::storage_type;
  if (!(v == v)) {  // NaN
    out = T::zero();
    return false;
  }
  const double scaled = v * static_cast<double>(uint64_t{1} << T::frac_bits);
  const double lo = static_cast<double>(std::numeric_limits<S>::min());
  const double hi = static_cast<double>(std::numeric_limits<S>::max());
  if (scaled < lo - 0.5 || scaled > hi + 0.5) {
    out = scaled < lo ? T::min() : T::max();
    return false;
  }
  // floor(x + 0.5) without libm: cast truncates toward zero.
  const double r = scaled + 0.5;
  int64_t i = static_cast<int64_t>(r);
  if (static_cast<double>(i) > r) --i;
  out = T::from_raw_sat(i);
  return true;
}

template <typename T>
inline T to_fixed_sat(double v) noexcept {
  T out{};
  (void)to_fixed(v, out);
  return out;
}

template <typename S, int F>
inline double to_double(Fixed<S, F> v) noexcept {
  return static_cast<double>(v.raw) / static_cast<double>(uint64_t{1} << F);
}

template <typename T>
inline bool to_fixed(double x, double y, double z, Vec3<T>& out) noexcept {
  const bool a = to_fixed(x, out.x), b = to_fixed(y, out.y), c = to_fixed(z, out.z);
  return a && b && c;
}

}  // namespace fixel
