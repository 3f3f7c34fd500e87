#pragma once
/// Private: rotation matrices to quaternions on the AVX2 lanes (convert.hpp's to_quat,
/// many at a time).

#include <cstddef>
#include <cstring>

#include "../convert.hpp"
#include "../mat3.hpp"
#include "../quat.hpp"
#include "batch_layout.hpp"
#include "lanes.hpp"
#include "platform.hpp"

#if ORIENT_DETAIL_BATCH_SIMD
namespace orient::detail::batch {

/// convert.hpp's to_quat_generic on lanes, the same operations in the same order (Shepperd's
/// method, the tournament's tie rule, one square root and one division), so every lane is
/// that function's result to the bit.
template <class V>
ORIENT_DETAIL_TARGET_AVX2 inline v4<V> to_quat_lanes(const v3<V> (&r)[3]) noexcept {
  const V m00 = r[0].x, m01 = r[0].y, m02 = r[0].z;
  const V m10 = r[1].x, m11 = r[1].y, m12 = r[1].z;
  const V m20 = r[2].x, m21 = r[2].y, m22 = r[2].z;
  const V tw = m00 + m11 + m22, tx = m00 - m11 - m22;
  const V ty = m11 - m00 - m22, tz = m22 - (m00 + m11);
  const V wx = m21 - m12, wy = m02 - m20, wz = m10 - m01;
  const V xy = m01 + m10, xz = m02 + m20, yz = m12 + m21;
  const V t01 = select_ge(tw, tx, tw, tx), t23 = select_ge(ty, tz, ty, tz);
  const V t = select_ge(t01, t23, t01, t23);
  using S = typename V::scalar;
  const V big = t + splat(S(1), V{});
  const V s = splat(S(0.5), V{}) / sqrt(big);
  // low (t01 >= t23) ? (w_over_x (tw >= tx) ? a : b) : (y_over_z (ty >= tz) ? c : d)
  return {select_ge(t01, t23, select_ge(tw, tx, wx, big), select_ge(ty, tz, xy, xz)) * s,
          select_ge(t01, t23, select_ge(tw, tx, wy, xy), select_ge(ty, tz, big, yz)) * s,
          select_ge(t01, t23, select_ge(tw, tx, wz, xz), select_ge(ty, tz, yz, big)) * s,
          select_ge(t01, t23, select_ge(tw, tx, big, wx), select_ge(ty, tz, wy, wz)) * s};
}

/// Rows of V::n matrices on lanes: r[k] = (m(k, 0), m(k, 1), m(k, 2)).
template <class V>
struct matrix_rows {
  v3<V> r[3];
};
/// V::n matrices at p to lanes: the vec3 de-interleave applied to their 3 V::n columns, then
/// to each component of those (component k of the columns in order is row k).
template <class V, class T>
ORIENT_DETAIL_TARGET_AVX2 ORIENT_DETAIL_ALWAYS_INLINE matrix_rows<V> load_matrices(const mat3<T>* p,
                                                                                   V) noexcept {
  constexpr std::size_t L = V::n;
  const auto at = [p](std::size_t k) { return scalars<T>(p, k * L); };
  const v3<V> c0 = deinterleave3(load(at(0), V{}).v, load(at(1), V{}).v, load(at(2), V{}).v),
              c1 = deinterleave3(load(at(3), V{}).v, load(at(4), V{}).v, load(at(5), V{}).v),
              c2 = deinterleave3(load(at(6), V{}).v, load(at(7), V{}).v, load(at(8), V{}).v);
  return {{deinterleave3(c0.x.v, c1.x.v, c2.x.v), deinterleave3(c0.y.v, c1.y.v, c2.y.v),
           deinterleave3(c0.z.v, c1.z.v, c2.z.v)}};
}
/// Entries j and j + 1 of 4 double matrices at e (9 doubles apart) on lanes: two 128-bit
/// loads joined per half (matrices 0 and 2, 1 and 3), then the lanes in order by unpacks.
ORIENT_DETAIL_TARGET_AVX2 ORIENT_DETAIL_ALWAYS_INLINE void entry_pair(const double* e,
                                                                      __m256d& first,
                                                                      __m256d& second) noexcept {
  const __m256d a =
      _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(e)), _mm_loadu_pd(e + 18), 1);
  const __m256d b =
      _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(e + 9)), _mm_loadu_pd(e + 27), 1);
  first = _mm256_unpacklo_pd(a, b);
  second = _mm256_unpackhi_pd(a, b);
}
/// 4 double matrices: the entries by pairs, (7, 8) last so that entry 7 comes twice: 20
/// shuffles where the two rounds of de-interleave take 54.
ORIENT_DETAIL_TARGET_AVX2 ORIENT_DETAIL_ALWAYS_INLINE matrix_rows<f64x4> load_matrices(
    const mat3<double>* p, f64x4) noexcept {
  const double* e = scalars<double>(p, 0);
  __m256d m00, m10, m20, m01, m11, m21, m02, m12, m22;
  entry_pair(e, m00, m10), entry_pair(e + 2, m20, m01), entry_pair(e + 4, m11, m21);
  entry_pair(e + 6, m02, m12), entry_pair(e + 7, m12, m22);
  return {{{{m00}, {m01}, {m02}}, {{m10}, {m11}, {m12}}, {{m20}, {m21}, {m22}}}};
}

/// L matrices at in to quaternions at out (always inlined: g++ -O2 otherwise calls it from
/// both the loop and the tail, 1.8x GLM's time in double instead of 0.9).
template <class V, class T>
ORIENT_DETAIL_TARGET_AVX2 ORIENT_DETAIL_ALWAYS_INLINE void to_quat_step(const mat3<T>* in,
                                                                        quat<T>* out) noexcept {
  store_aos(out, to_quat_lanes(load_matrices(in, V{}).r));
}

/// to_quat of n matrices.
template <class V, class T>
ORIENT_DETAIL_TARGET_AVX2 void matrices_to_quat_simd(const mat3<T>* in, quat<T>* out,
                                                     std::size_t n) noexcept {
  constexpr std::size_t L = V::n;
  std::size_t i = 0;
  for (; i + L <= n; i += L) to_quat_step<V>(in + i, out + i);
  if (i == n) return;
  mat3<T> mb[L];
  quat<T> qb[L];
  std::memcpy(static_cast<void*>(mb), in + i, (n - i) * sizeof(mat3<T>));
  for (std::size_t k = n - i; k < L; ++k) mb[k] = mat3<T>::identity();
  to_quat_step<V>(mb, qb);
  std::memcpy(static_cast<void*>(out + i), qb, (n - i) * sizeof(quat<T>));
}

}  // namespace orient::detail::batch
#endif  // ORIENT_DETAIL_BATCH_SIMD
