#pragma once
/// Private: Euler angles to quaternions on the AVX2 lanes (euler.hpp's to_quat, many at
/// a time).

#include <cstddef>
#include <cstdint>
#include <cstring>

#include "../euler.hpp"
#include "../quat.hpp"
#include "batch_layout.hpp"
#include "lanes.hpp"
#include "platform.hpp"

#if ORIENT_DETAIL_BATCH_SIMD
namespace orient::detail::batch {

// Each lane holds one conversion: the half angles in double lanes (float input widened),
// reduced by π/2 and through the sin and cos polynomials of the input type (lanes.hpp's
// sincos_half), then
// euler.hpp's two products, lane-wise. A block with an angle beyond |a/2| ≤ 1e5, infinity
// or NaN goes through the scalar function.

/// Double lanes: all |a| ≤ limit (false for NaN).
ORIENT_DETAIL_TARGET_AVX2 inline bool all_within(f64x4 a, double limit) noexcept {
  const __m256d m = _mm256_andnot_pd(_mm256_castsi256_pd(_mm256_set1_epi64x(INT64_MIN)), a.v);
  return _mm256_movemask_pd(_mm256_cmp_pd(m, _mm256_set1_pd(limit), _CMP_LE_OQ)) == 0xf;
}
/// The double lanes that hold a float lane type's values, two registers per one.
template <class F>
struct lanes_of_double;
/// 8 floats to two double registers, and back.
ORIENT_DETAIL_TARGET_AVX2 inline void widen(f32x8 a, f64x4& lo, f64x4& hi) noexcept {
  lo.v = _mm256_cvtps_pd(_mm256_castps256_ps128(a.v));
  hi.v = _mm256_cvtps_pd(_mm256_extractf128_ps(a.v, 1));
}
ORIENT_DETAIL_TARGET_AVX2 inline f32x8 narrow(f64x4 lo, f64x4 hi) noexcept {
  return {_mm256_insertf128_ps(_mm256_castps128_ps256(_mm256_cvtpd_ps(lo.v)), _mm256_cvtpd_ps(hi.v),
                               1)};
}
/// 8 conversions in two double registers stored as float quaternions.
ORIENT_DETAIL_TARGET_AVX2 inline void store_narrowed(quat<float>* out, const v4<f64x4>& lo,
                                                     const v4<f64x4>& hi) noexcept {
  store_aos(out, v4<f32x8>{narrow(lo.x, hi.x), narrow(lo.y, hi.y), narrow(lo.z, hi.z),
                           narrow(lo.w, hi.w)});
}
template <>
struct lanes_of_double<f32x8> {
  using type = f64x4;
};

/// euler.hpp's extrinsic_to_quat<I, J, K> on lanes: q_K(a3) · q_J(a2) · q_I(a1) from the
/// half angles' sines and cosines, the same products in the same order.
template <int I, int J, int K, class D>
ORIENT_DETAIL_TARGET_AVX2 inline v4<D> extrinsic_lanes(const sc_lanes<D>& h1, const sc_lanes<D>& h2,
                                                       const sc_lanes<D>& h3) noexcept {
  constexpr int M = 3 - I - J;
  constexpr bool cyclic = J == (I + 1) % 3;
  constexpr int K1 = (K + 1) % 3, K2 = (K + 2) % 3;
  D p[4];  // x, y, z, w
  p[3] = h2.c * h1.c;
  p[I] = h2.c * h1.s;
  p[J] = h1.c * h2.s;
  p[M] = cyclic ? flip(h2.s * h1.s, D{_mm256_castsi256_pd(_mm256_set1_epi64x(INT64_MIN))})
                : h2.s * h1.s;
  const D c3 = h3.c, s3 = h3.s;
  D q[4];
  q[3] = fms(c3, p[3], s3 * p[K]);
  q[K] = fma(c3, p[K], s3 * p[3]);
  q[K1] = fms(c3, p[K1], s3 * p[K2]);
  q[K2] = fma(c3, p[K2], s3 * p[K1]);
  return {q[0], q[1], q[2], q[3]};
}

/// The half angles' conversion on double lanes a (first, second, third), into q; false when an
/// angle is out of the lanes' range. `object` swaps first and third (see euler.hpp's to_quat).
template <int I, int J, int K, class T, class D>
ORIENT_DETAIL_TARGET_AVX2 inline bool euler_lanes(const v3<D>& a, bool object, v4<D>& q) noexcept {
  const D half = splat(0.5, D{});
  const D a1 = (object ? a.z : a.x) * half, a2 = a.y * half, a3 = (object ? a.x : a.z) * half;
  constexpr double limit = trig_poly<double>::reduce_limit;
  if (!(all_within(a1, limit) && all_within(a2, limit) && all_within(a3, limit))) return false;
  q = extrinsic_lanes<I, J, K>(sincos_half<T>(a1), sincos_half<T>(a2), sincos_half<T>(a3));
  return true;
}

/// The scalar function for a block the lanes cannot take (kept out of line).
template <int I, int J, int K, class T>
ORIENT_DETAIL_NOINLINE void euler_to_quat_scalar(const void* in, quat<T>* out, std::size_t n,
                                                 bool object) noexcept {
  for (std::size_t i = 0; i < n; ++i) {
    T a[3];
    std::memcpy(a, scalars<T>(in, 3 * i), sizeof a);
    out[i] = object ? euler_to_quat<I, J, K>(a[2], a[1], a[0])
                    : euler_to_quat<I, J, K>(a[0], a[1], a[2]);
  }
}

/// V::n conversions: the angles of V::n packed triples at in to quaternions at out (always
/// inlined, as to_quat_step below).
template <int I, int J, int K, class V, class T>
ORIENT_DETAIL_TARGET_AVX2 ORIENT_DETAIL_ALWAYS_INLINE void euler_to_quat_step(
    const void* in, quat<T>* out, bool object) noexcept {
  const v3<V> a = load_aos(static_cast<const vec3<T>*>(in), V{});
  if constexpr (std::is_same_v<T, double>) {
    v4<V> q;
    if (euler_lanes<I, J, K, double>(a, object, q)) return store_aos(out, q);
  } else {
    using D = typename lanes_of_double<V>::type;
    v3<D> lo, hi;
    widen(a.x, lo.x, hi.x), widen(a.y, lo.y, hi.y), widen(a.z, lo.z, hi.z);
    v4<D> ql, qh;
    if (euler_lanes<I, J, K, float>(lo, object, ql) && euler_lanes<I, J, K, float>(hi, object, qh))
      return store_narrowed(out, ql, qh);
  }
  euler_to_quat_scalar<I, J, K>(in, out, V::n, object);
}

/// n triples (euler<T> or rpy<T>: three packed T) at in to quaternions, sequence I, J, K
/// of the world frame (object: with first and third swapped, the axes already reversed).
template <int I, int J, int K, class V, class T>
ORIENT_DETAIL_TARGET_AVX2 void euler_to_quat_simd(const void* in, quat<T>* out, std::size_t n,
                                                  bool object) noexcept {
  constexpr std::size_t L = V::n;
  std::size_t i = 0;
  for (; i + L <= n; i += L) euler_to_quat_step<I, J, K, V>(scalars<T>(in, 3 * i), out + i, object);
  if (i == n) return;
  T eb[3 * L] = {};
  quat<T> qb[L];
  const std::size_t m = n - i;
  std::memcpy(eb, scalars<T>(in, 3 * i), 3 * m * sizeof(T));
  euler_to_quat_step<I, J, K, V>(eb, qb, object);
  std::memcpy(static_cast<void*>(out + i), qb, m * sizeof(quat<T>));
}

}  // namespace orient::detail::batch
#endif  // ORIENT_DETAIL_BATCH_SIMD
