// fixel/mat.hpp: 3x3 and 4x4 matrices of a Fixed format, for transforms.
//
// Owns: Mat3<T>, Mat4<T> (row-major, m[row][col], column vectors: v' = M v), identity,
// transpose, matrix x vector and matrix x matrix. Every result element is an exact sum of exact
// products rounded once (half up) into the requested format and saturated.
// Typical formats: rotation parts in Q2_30, full model-view matrices in Q16_16.
#pragma once

#include "fixel/vec.hpp"

namespace fixel {

template <typename T>
struct Mat3 {
  T m[3][3];
  static constexpr Mat3 identity() noexcept {
    Mat3 r{};
    for (int i = 0; i < 3; ++i) r.m[i][i] = T::one();
    return r;
  }
};

template <typename T>
struct Mat4 {
  T m[4][4];
  static constexpr Mat4 identity() noexcept {
    Mat4 r{};
    for (int i = 0; i < 4; ++i) r.m[i][i] = T::one();
    return r;
  }
  // The upper-left 3x3 block (the linear part of an affine transform).
  constexpr Mat3<T> linear() const noexcept {
    Mat3<T> r{};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r.m[i][j] = m[i][j];
    return r;
  }
};

template <typename T>
constexpr Mat3<T> transpose(const Mat3<T>& a) noexcept {
  Mat3<T> r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.m[i][j] = a.m[j][i];
  return r;
}
template <typename T>
constexpr Mat4<T> transpose(const Mat4<T>& a) noexcept {
  Mat4<T> r{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) r.m[i][j] = a.m[j][i];
  return r;
}

namespace detail {
template <typename A, typename B>
constexpr int64_t wide_mul(A a, B b) noexcept {
  static_assert(std::is_same<typename A::storage_type, typename B::storage_type>::value,
                "matrix and vector share the storage type");
  return Fixed<typename A::storage_type, 0>::wide_product(a.raw, b.raw);
}
}  // namespace detail

// M v into format R.
template <typename R, typename M, typename V>
constexpr Vec3<R> mul(const Mat3<M>& a, Vec3<V> v) noexcept {
  constexpr int f = M::frac_bits + V::frac_bits;
  const V c[3] = {v.x, v.y, v.z};
  R out[3] = {};
  for (int i = 0; i < 3; ++i) {
    int64_t s = 0;
    for (int j = 0; j < 3; ++j) s = detail::add_sat64(s, detail::wide_mul(a.m[i][j], c[j]));
    out[i] = detail::from_wide<R, f>(s);
  }
  return {out[0], out[1], out[2]};
}

// M v for a 4-vector, into format R.
template <typename R, typename M, typename V>
constexpr Vec4<R> mul(const Mat4<M>& a, Vec4<V> v) noexcept {
  constexpr int f = M::frac_bits + V::frac_bits;
  const V c[4] = {v.x, v.y, v.z, v.w};
  R out[4] = {};
  for (int i = 0; i < 4; ++i) {
    int64_t s = 0;
    for (int j = 0; j < 4; ++j) s = detail::add_sat64(s, detail::wide_mul(a.m[i][j], c[j]));
    out[i] = detail::from_wide<R, f>(s);
  }
  return {out[0], out[1], out[2], out[3]};
}

// M (x, y, z, 1): an affine point transform, into format R. The translation column is in
// format M and is added exactly before the single rounding.
template <typename R, typename M, typename V>
constexpr Vec3<R> transform_point(const Mat4<M>& a, Vec3<V> p) noexcept {
  constexpr int f = M::frac_bits + V::frac_bits;
  const V c[3] = {p.x, p.y, p.z};
  R out[3] = {};
  for (int i = 0; i < 3; ++i) {
    int64_t s = shift_left_sat64(a.m[i][3].wide(), V::frac_bits);
    for (int j = 0; j < 3; ++j) s = detail::add_sat64(s, detail::wide_mul(a.m[i][j], c[j]));
    out[i] = detail::from_wide<R, f>(s);
  }
  return {out[0], out[1], out[2]};
}

// A B into format R.
template <typename R, typename T>
constexpr Mat3<R> mul(const Mat3<T>& a, const Mat3<T>& b) noexcept {
  Mat3<R> r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      int64_t s = 0;
      for (int k = 0; k < 3; ++k) s = detail::add_sat64(s, detail::wide_mul(a.m[i][k], b.m[k][j]));
      r.m[i][j] = detail::from_wide<R, 2 * T::frac_bits>(s);
    }
  return r;
}
template <typename R, typename T>
constexpr Mat4<R> mul(const Mat4<T>& a, const Mat4<T>& b) noexcept {
  Mat4<R> r{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      int64_t s = 0;
      for (int k = 0; k < 4; ++k) s = detail::add_sat64(s, detail::wide_mul(a.m[i][k], b.m[k][j]));
      r.m[i][j] = detail::from_wide<R, 2 * T::frac_bits>(s);
    }
  return r;
}

}  // namespace fixel
