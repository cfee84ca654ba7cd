// fixel/vec.hpp: 3- and 4-component vectors of a Fixed format, with exact dot products.
//
// Owns: Vec3<T>, Vec4<T>, component-wise add/sub/scale, dot (exact sum of exact products, then
// one rounding into the requested format), cross, length2. Normalisation lives in rsqrt.hpp
// (it needs the reciprocal square root). All results saturate instead of wrapping.
#pragma once

#include "fixel/fixed.hpp"

namespace fixel {

template <typename T>
struct Vec3 {
  T x, y, z;
  friend constexpr bool operator==(Vec3 a, Vec3 b) noexcept {
    return a.x == b.x && a.y == b.y && a.z == b.z;
  }
  friend constexpr bool operator!=(Vec3 a, Vec3 b) noexcept { return !(a == b); }
};

template <typename T>
struct Vec4 {
  T x, y, z, w;
};

using Vec3q30 = Vec3<Q2_30>;  // unit vectors (normals, light and view directions)
using Vec3q16 = Vec3<Q16_16>; // eye-space positions

template <typename T>
constexpr Vec3<T> operator+(Vec3<T> a, Vec3<T> b) noexcept {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <typename T>
constexpr Vec3<T> operator-(Vec3<T> a, Vec3<T> b) noexcept {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <typename T>
constexpr Vec3<T> operator-(Vec3<T> a) noexcept {
  return {-a.x, -a.y, -a.z};
}

// Each component times s, into format R (rounded half up, saturated).
template <typename R, typename T, typename S>
constexpr Vec3<R> scale(Vec3<T> v, S s) noexcept {
  return {mul<R>(v.x, s), mul<R>(v.y, s), mul<R>(v.z, s)};
}

// Converts every component to format R (rounded, saturated).
template <typename R, typename T>
constexpr Vec3<R> convert(Vec3<T> v) noexcept {
  return {v.x.template to<R>(), v.y.template to<R>(), v.z.template to<R>()};
}

namespace detail {
// Saturating int64 add: three products of 32-bit values can exceed 2^63 only in corner cases.
constexpr int64_t add_sat64(int64_t a, int64_t b) noexcept {
  int64_t r = 0;
  if (add_overflows(a, b, &r)) {
    return a > 0 ? std::numeric_limits<int64_t>::max() : std::numeric_limits<int64_t>::min();
  }
  return r;
}
template <typename R, int FSUM>
constexpr R from_wide(int64_t v) noexcept {
  constexpr int s = FSUM - R::frac_bits;
  using RS = typename R::storage_type;
  if constexpr (s >= 0) {
    return R{saturate<RS>(shift_right_round64(v, s))};
  } else {
    return R{saturate<RS>(shift_left_sat64(v, -s))};
  }
}
}  // namespace detail

// Exact a.b (three exact products summed in 64 bits) as a raw integer with FA + FB fraction
// bits. For Q2_30 unit vectors that is Q4_60 with no rounding at all.
template <typename A, typename B>
constexpr int64_t dot_wide(Vec3<A> a, Vec3<B> b) noexcept {
  static_assert(std::is_same<typename A::storage_type, typename B::storage_type>::value,
                "dot of two vectors with the same storage type");
  using S = typename A::storage_type;
  int64_t s = Fixed<S, 0>::wide_product(a.x.raw, b.x.raw);
  s = detail::add_sat64(s, Fixed<S, 0>::wide_product(a.y.raw, b.y.raw));
  s = detail::add_sat64(s, Fixed<S, 0>::wide_product(a.z.raw, b.z.raw));
  return s;
}

// a.b rounded once (half up) into format R, saturated.
template <typename R, typename A, typename B>
constexpr R dot(Vec3<A> a, Vec3<B> b) noexcept {
  return detail::from_wide<R, A::frac_bits + B::frac_bits>(dot_wide(a, b));
}

// |a|^2 rounded into format R.
template <typename R, typename T>
constexpr R length2(Vec3<T> a) noexcept {
  return dot<R>(a, a);
}

// a x b, each component an exact difference of exact products, rounded once into R.
template <typename R, typename T>
constexpr Vec3<R> cross(Vec3<T> a, Vec3<T> b) noexcept {
  using S = typename T::storage_type;
  constexpr int f = 2 * T::frac_bits;
  auto p = [](T u, T v) { return Fixed<S, 0>::wide_product(u.raw, v.raw); };
  return {detail::from_wide<R, f>(detail::add_sat64(p(a.y, b.z), -p(a.z, b.y))),
          detail::from_wide<R, f>(detail::add_sat64(p(a.z, b.x), -p(a.x, b.z))),
          detail::from_wide<R, f>(detail::add_sat64(p(a.x, b.y), -p(a.y, b.x)))};
}

}  // namespace fixel
