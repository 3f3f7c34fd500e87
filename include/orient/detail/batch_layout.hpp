#pragma once
/// Private: moving batch.hpp's arrays to and from the AVX2 lanes: arrays of structs (vec3,
/// quat) transposed in registers, structure-of-arrays loaded directly. No alignment is
/// assumed; byte offsets from the array.

#include <cstddef>
#include <cstring>

#include "../quat.hpp"
#include "../vec.hpp"
#include "lanes.hpp"
#include "platform.hpp"

#if ORIENT_DETAIL_BATCH_SIMD
namespace orient::detail::batch {

static_assert(sizeof(vec3<float>) == 3 * sizeof(float) &&
                  sizeof(vec3<double>) == 3 * sizeof(double),
              "vec3 is three packed scalars");
static_assert(sizeof(quat<float>) == 4 * sizeof(float) &&
                  sizeof(quat<double>) == 4 * sizeof(double),
              "quat is four packed scalars, x, y, z, w");

template <class S>
inline const S* scalars(const void* p, std::size_t i) noexcept {
  return reinterpret_cast<const S*>(static_cast<const unsigned char*>(p) + i * sizeof(S));
}
template <class S>
inline S* scalars(void* p, std::size_t i) noexcept {
  return reinterpret_cast<S*>(static_cast<unsigned char*>(p) + i * sizeof(S));
}

/// 8 float vec3 (24 floats, three registers) to lanes: blends put each component at its own
/// lane, one cross-lane permute puts the lanes in order.
ORIENT_DETAIL_TARGET_AVX2 inline v3<f32x8> deinterleave3(__m256 a, __m256 b, __m256 c) noexcept {
  const __m256 qx = _mm256_blend_ps(_mm256_blend_ps(a, b, 0x92), c, 0x24);
  const __m256 qy = _mm256_blend_ps(_mm256_blend_ps(a, b, 0x24), c, 0x49);
  const __m256 qz = _mm256_blend_ps(_mm256_blend_ps(a, b, 0x49), c, 0x92);
  return {{_mm256_permutevar8x32_ps(qx, _mm256_setr_epi32(0, 3, 6, 1, 4, 7, 2, 5))},
          {_mm256_permutevar8x32_ps(qy, _mm256_setr_epi32(1, 4, 7, 2, 5, 0, 3, 6))},
          {_mm256_permutevar8x32_ps(qz, _mm256_setr_epi32(2, 5, 0, 3, 6, 1, 4, 7))}};
}
ORIENT_DETAIL_TARGET_AVX2 inline v3<f32x8> load_aos(const vec3<float>* p, f32x8) noexcept {
  return deinterleave3(_mm256_loadu_ps(scalars<float>(p, 0)), _mm256_loadu_ps(scalars<float>(p, 8)),
                       _mm256_loadu_ps(scalars<float>(p, 16)));
}
ORIENT_DETAIL_TARGET_AVX2 inline void store_aos(vec3<float>* p, const v3<f32x8>& v) noexcept {
  const __m256 qx = _mm256_permutevar8x32_ps(v.x.v, _mm256_setr_epi32(0, 3, 6, 1, 4, 7, 2, 5));
  const __m256 qy = _mm256_permutevar8x32_ps(v.y.v, _mm256_setr_epi32(5, 0, 3, 6, 1, 4, 7, 2));
  const __m256 qz = _mm256_permutevar8x32_ps(v.z.v, _mm256_setr_epi32(2, 5, 0, 3, 6, 1, 4, 7));
  _mm256_storeu_ps(scalars<float>(p, 0), _mm256_blend_ps(_mm256_blend_ps(qx, qy, 0x92), qz, 0x24));
  _mm256_storeu_ps(scalars<float>(p, 8), _mm256_blend_ps(_mm256_blend_ps(qx, qy, 0x24), qz, 0x49));
  _mm256_storeu_ps(scalars<float>(p, 16), _mm256_blend_ps(_mm256_blend_ps(qx, qy, 0x49), qz, 0x92));
}
/// 4 double vec3 (12 doubles, three registers) to lanes.
ORIENT_DETAIL_TARGET_AVX2 inline v3<f64x4> deinterleave3(__m256d a, __m256d b, __m256d c) noexcept {
  const __m256d qx = _mm256_blend_pd(_mm256_blend_pd(a, c, 0x2), b, 0x4);  // a0 c1 b2 a3
  const __m256d qy = _mm256_blend_pd(_mm256_blend_pd(b, a, 0x2), c, 0x4);  // b0 a1 c2 b3
  const __m256d qz = _mm256_blend_pd(_mm256_blend_pd(c, a, 0x4), b, 0x2);  // c0 b1 a2 c3
  return {{_mm256_permute4x64_pd(qx, _MM_SHUFFLE(1, 2, 3, 0))},
          {_mm256_permute4x64_pd(qy, _MM_SHUFFLE(2, 3, 0, 1))},
          {_mm256_permute4x64_pd(qz, _MM_SHUFFLE(3, 0, 1, 2))}};
}
ORIENT_DETAIL_TARGET_AVX2 inline v3<f64x4> load_aos(const vec3<double>* p, f64x4) noexcept {
  return deinterleave3(_mm256_loadu_pd(scalars<double>(p, 0)),
                       _mm256_loadu_pd(scalars<double>(p, 4)),
                       _mm256_loadu_pd(scalars<double>(p, 8)));
}
ORIENT_DETAIL_TARGET_AVX2 inline void store_aos(vec3<double>* p, const v3<f64x4>& v) noexcept {
  const __m256d qx = _mm256_permute4x64_pd(v.x.v, _MM_SHUFFLE(1, 2, 3, 0));
  const __m256d qy = _mm256_permute4x64_pd(v.y.v, _MM_SHUFFLE(2, 3, 0, 1));
  const __m256d qz = _mm256_permute4x64_pd(v.z.v, _MM_SHUFFLE(3, 0, 1, 2));
  _mm256_storeu_pd(scalars<double>(p, 0), _mm256_blend_pd(_mm256_blend_pd(qx, qy, 0x2), qz, 0x4));
  _mm256_storeu_pd(scalars<double>(p, 4), _mm256_blend_pd(_mm256_blend_pd(qy, qz, 0x2), qx, 0x4));
  _mm256_storeu_pd(scalars<double>(p, 8), _mm256_blend_pd(_mm256_blend_pd(qz, qx, 0x2), qy, 0x4));
}
/// 8 float quaternions to lanes: a 4 x 4 transpose in each 128-bit half.
ORIENT_DETAIL_TARGET_AVX2 inline v4<f32x8> load_aos(const quat<float>* p, f32x8) noexcept {
  const __m256 m0 = _mm256_loadu2_m128(scalars<float>(p, 16), scalars<float>(p, 0));
  const __m256 m1 = _mm256_loadu2_m128(scalars<float>(p, 20), scalars<float>(p, 4));
  const __m256 m2 = _mm256_loadu2_m128(scalars<float>(p, 24), scalars<float>(p, 8));
  const __m256 m3 = _mm256_loadu2_m128(scalars<float>(p, 28), scalars<float>(p, 12));
  const __m256 t0 = _mm256_unpacklo_ps(m0, m1), t1 = _mm256_unpackhi_ps(m0, m1);
  const __m256 t2 = _mm256_unpacklo_ps(m2, m3), t3 = _mm256_unpackhi_ps(m2, m3);
  return {{_mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(1, 0, 1, 0))},
          {_mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(3, 2, 3, 2))},
          {_mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(1, 0, 1, 0))},
          {_mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(3, 2, 3, 2))}};
}
ORIENT_DETAIL_TARGET_AVX2 inline void store_aos(quat<float>* p, const v4<f32x8>& q) noexcept {
  const __m256 t0 = _mm256_unpacklo_ps(q.x.v, q.y.v), t1 = _mm256_unpackhi_ps(q.x.v, q.y.v);
  const __m256 t2 = _mm256_unpacklo_ps(q.z.v, q.w.v), t3 = _mm256_unpackhi_ps(q.z.v, q.w.v);
  const __m256 m0 = _mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(1, 0, 1, 0));
  const __m256 m1 = _mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(3, 2, 3, 2));
  const __m256 m2 = _mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(1, 0, 1, 0));
  const __m256 m3 = _mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(3, 2, 3, 2));
  _mm256_storeu2_m128(scalars<float>(p, 16), scalars<float>(p, 0), m0);
  _mm256_storeu2_m128(scalars<float>(p, 20), scalars<float>(p, 4), m1);
  _mm256_storeu2_m128(scalars<float>(p, 24), scalars<float>(p, 8), m2);
  _mm256_storeu2_m128(scalars<float>(p, 28), scalars<float>(p, 12), m3);
}
/// 4 double quaternions to lanes: a 4 x 4 transpose.
ORIENT_DETAIL_TARGET_AVX2 inline v4<f64x4> load_aos(const quat<double>* p, f64x4) noexcept {
  const __m256d q0 = _mm256_loadu_pd(scalars<double>(p, 0)),
                q1 = _mm256_loadu_pd(scalars<double>(p, 4)),
                q2 = _mm256_loadu_pd(scalars<double>(p, 8)),
                q3 = _mm256_loadu_pd(scalars<double>(p, 12));
  const __m256d t0 = _mm256_unpacklo_pd(q0, q1),
                t1 = _mm256_unpackhi_pd(q0, q1);  // x0 x1 z0 z1 | y0 y1 w0 w1
  const __m256d t2 = _mm256_unpacklo_pd(q2, q3), t3 = _mm256_unpackhi_pd(q2, q3);
  return {{_mm256_permute2f128_pd(t0, t2, 0x20)},
          {_mm256_permute2f128_pd(t1, t3, 0x20)},
          {_mm256_permute2f128_pd(t0, t2, 0x31)},
          {_mm256_permute2f128_pd(t1, t3, 0x31)}};
}
ORIENT_DETAIL_TARGET_AVX2 inline void store_aos(quat<double>* p, const v4<f64x4>& q) noexcept {
  const __m256d t0 = _mm256_permute2f128_pd(q.x.v, q.z.v, 0x20),
                t2 = _mm256_permute2f128_pd(q.x.v, q.z.v, 0x31);
  const __m256d t1 = _mm256_permute2f128_pd(q.y.v, q.w.v, 0x20),
                t3 = _mm256_permute2f128_pd(q.y.v, q.w.v, 0x31);
  _mm256_storeu_pd(scalars<double>(p, 0), _mm256_unpacklo_pd(t0, t1));
  _mm256_storeu_pd(scalars<double>(p, 4), _mm256_unpackhi_pd(t0, t1));
  _mm256_storeu_pd(scalars<double>(p, 8), _mm256_unpacklo_pd(t2, t3));
  _mm256_storeu_pd(scalars<double>(p, 12), _mm256_unpackhi_pd(t2, t3));
}

/// Four SoA arrays (x, y, z, w) at element i to lanes, and back.
template <class V, class T>
ORIENT_DETAIL_TARGET_AVX2 inline v4<V> load_soa(const T* const p[4], std::size_t i, V) noexcept {
  return {load(p[0] + i, V{}), load(p[1] + i, V{}), load(p[2] + i, V{}), load(p[3] + i, V{})};
}
template <class V, class T>
ORIENT_DETAIL_TARGET_AVX2 inline void store_soa(T* const p[4], std::size_t i,
                                                const v4<V>& q) noexcept {
  store(p[0] + i, q.x), store(p[1] + i, q.y), store(p[2] + i, q.z), store(p[3] + i, q.w);
}

}  // namespace orient::detail::batch
#endif  // ORIENT_DETAIL_BATCH_SIMD
