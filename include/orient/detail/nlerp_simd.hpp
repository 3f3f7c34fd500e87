#pragma once
/// nlerp for one float or double pair on SIMD lanes, used by interpolate.hpp on x86-64
/// (SSE2 is always there; double takes one AVX register where the build has AVX2 and FMA).
/// The same formula as the scalar code: b = ±t by the sign of dot(q0, q1) (+0 for −0), m =
/// (1 − t) q0 + b q1, m / |m|. The two sums of four products run as one lane-wise product
/// and two adds across lanes, (x + z) + (y + w), instead of a chain of three, and the
/// lerp and the scale are lane-wise: about a third fewer instructions than g++ makes of the
/// scalar code, which with the one square root and one division decides the time (measured
/// with the divider work removed: 2.9 of 4.0 ns per double pair).

#include <cmath>
#include <type_traits>

#include "../quat.hpp"
#include "attributes.hpp"

#if defined(__SSE2__) && (defined(__GNUC__) || defined(__clang__))
#define ORIENT_DETAIL_NLERP_SIMD 1
#include <immintrin.h>

namespace orient::detail {

/// The sum of the four lanes [x, y, z, w] as (x + z) + (y + w): of one float register, of
/// one AVX double register, and of the double pairs [x, y] + [z, w].
ORIENT_DETAIL_ALWAYS_INLINE float sum_lanes(__m128 v) noexcept {
  const __m128 s = _mm_add_ps(v, _mm_movehl_ps(v, v));  // [x + z, y + w]
  return _mm_cvtss_f32(_mm_add_ss(s, _mm_shuffle_ps(s, s, 0x55)));
}
ORIENT_DETAIL_ALWAYS_INLINE double sum_lanes(__m128d xy, __m128d zw) noexcept {
  const __m128d s = _mm_add_pd(xy, zw);  // [x + z, y + w]
  return _mm_cvtsd_f64(_mm_add_sd(s, _mm_unpackhi_pd(s, s)));
}
#if defined(__AVX2__) && defined(__FMA__)
ORIENT_DETAIL_ALWAYS_INLINE double sum_lanes(__m256d v) noexcept {
  return sum_lanes(_mm256_castpd256_pd128(v), _mm256_extractf128_pd(v, 1));
}
#endif

/// t with its sign flipped where d's sign bit is set: t · copysign(1, d), the same value for
/// every t and d, NaN included. clang++ gets one xor on the sign bit (measured in a
/// min-of-4,000 harness, n = 1,024, nlerp/GLM: -O2 double 1.07-1.10 -> 1.02-1.04, native
/// float 0.84 -> 0.78); g++ keeps the multiply, which it compiles better (the xor form:
/// -O2 float 0.86 -> 0.99).
template <class T>
ORIENT_DETAIL_ALWAYS_INLINE T flip_sign_if_negative(T t, T d) noexcept {
#if defined(__clang__)
  if constexpr (std::is_same_v<T, float>) {
    const __m128 sign = _mm_and_ps(_mm_set_ss(d), _mm_set_ss(-0.0f));
    return _mm_cvtss_f32(_mm_xor_ps(_mm_set_ss(t), sign));
  } else {
    const __m128d sign = _mm_and_pd(_mm_set_sd(d), _mm_set_sd(-0.0));
    return _mm_cvtsd_f64(_mm_xor_pd(_mm_set_sd(t), sign));
  }
#else
  return t * std::copysign(T(1), d);
#endif
}

ORIENT_DETAIL_ALWAYS_INLINE quat<float> nlerp_simd(const quat<float>& q0, const quat<float>& q1,
                                                   float t) noexcept {
  static_assert(sizeof(quat<float>) == 4 * sizeof(float));
  const __m128 a0 = _mm_loadu_ps(&q0.x), a1 = _mm_loadu_ps(&q1.x);
  const float d = sum_lanes(_mm_mul_ps(a0, a1));
  const float b = flip_sign_if_negative(t, d + 0.0f);
  const __m128 m =
      _mm_add_ps(_mm_mul_ps(_mm_set1_ps(1.0f - t), a0), _mm_mul_ps(_mm_set1_ps(b), a1));
  const float n2 = sum_lanes(_mm_mul_ps(m, m));
  if (is_normal_length_sq(n2)) {
    quat<float> r;
    _mm_storeu_ps(&r.x, _mm_div_ps(m, _mm_set1_ps(sqrt_positive(n2))));  // as divide_by_length
    return r;
  }
  quat<float> slow;  // not r: one local for both paths makes clang++ pass r through memory
  _mm_storeu_ps(&slow.x, m);
  return normalize_slow(slow);
}

ORIENT_DETAIL_ALWAYS_INLINE quat<double> nlerp_simd(const quat<double>& q0, const quat<double>& q1,
                                                    double t) noexcept {
  static_assert(sizeof(quat<double>) == 4 * sizeof(double));
  quat<double> slow;  // as in the float version
#if defined(__AVX2__) && defined(__FMA__)
  const __m256d a0 = _mm256_loadu_pd(&q0.x), a1 = _mm256_loadu_pd(&q1.x);
  const double d = sum_lanes(_mm256_mul_pd(a0, a1));
  const double b = flip_sign_if_negative(t, d + 0.0);
  const __m256d m =
      _mm256_fmadd_pd(_mm256_set1_pd(b), a1, _mm256_mul_pd(_mm256_set1_pd(1.0 - t), a0));
  const double n2 = sum_lanes(_mm256_mul_pd(m, m));
  if (is_normal_length_sq(n2)) {
    // The reciprocal and four products, as divide_by_length.
    quat<double> r;
    _mm256_storeu_pd(&r.x, _mm256_mul_pd(m, _mm256_set1_pd(1.0 / sqrt_positive(n2))));
    return r;
  }
  _mm256_storeu_pd(&slow.x, m);
#else
  // [x, y] and [z, w] in two registers.
  const __m128d x0 = _mm_loadu_pd(&q0.x), z0 = _mm_loadu_pd(&q0.z);
  const __m128d x1 = _mm_loadu_pd(&q1.x), z1 = _mm_loadu_pd(&q1.z);
  const double d = sum_lanes(_mm_mul_pd(x0, x1), _mm_mul_pd(z0, z1));
  const double b = flip_sign_if_negative(t, d + 0.0);
  const __m128d av = _mm_set1_pd(1.0 - t), bv = _mm_set1_pd(b);
  const __m128d mx = _mm_add_pd(_mm_mul_pd(av, x0), _mm_mul_pd(bv, x1));
  const __m128d mz = _mm_add_pd(_mm_mul_pd(av, z0), _mm_mul_pd(bv, z1));
  const double n2 = sum_lanes(_mm_mul_pd(mx, mx), _mm_mul_pd(mz, mz));
  if (is_normal_length_sq(n2)) {
    const __m128d k = _mm_set1_pd(1.0 / sqrt_positive(n2));
    quat<double> r;
    _mm_storeu_pd(&r.x, _mm_mul_pd(mx, k));
    _mm_storeu_pd(&r.z, _mm_mul_pd(mz, k));
    return r;
  }
  _mm_storeu_pd(&slow.x, mx);
  _mm_storeu_pd(&slow.z, mz);
#endif
  // Read back component by component: a 32-byte quat comes back in memory, and clang++
  // would otherwise pass the fast path's result through that memory too.
  const quat<double> n = normalize_slow(slow);
  return quat<double>::from_xyzw(n.x, n.y, n.z, n.w);
}

}  // namespace orient::detail
#endif
