#pragma once
/// Private: nlerp's weights, and float nlerp on SSE2's four float lanes (detail/platform.hpp,
/// exception 4): interpolate.hpp's nlerp_generic, operation for operation, so the same bits without
/// FMA contraction. The two sums of four products are one lane-wise product and two adds across
/// lanes, (x + z) + (y + w) (nlerp_generic sums in that order too), and the lerp and the division
/// are lane-wise: about a third fewer instructions than the compilers make of the scalar code
/// (float nlerp at g++ -O2: 4.3 -> 3.0 ns, 1.18 -> 0.85 of GLM's time).

#include <cmath>

#include "../quat.hpp"
#include "platform.hpp"

namespace orient::detail {

/// nlerp's weights 1 − t and ±t (−t when dot < 0, with no jump), both divided by |t| when
/// |t| > 1: the sum's direction is the same, and (1 − t) q0 + t q1 cannot overflow for any
/// finite t (t = FLT_MAX gave NaN).
template <class T>
struct weight_pair {
  T a, b;
};
template <class T>
ORIENT_DETAIL_ALWAYS_INLINE weight_pair<T> nlerp_weights(T t, T dot) noexcept {
  T a = T(1) - t, b = t * std::copysign(T(1), dot + T(0));
  if (std::fabs(t) > T(1)) {
    const T k = std::fabs(t);
    a = a / k;  // (1 − t)/|t|: for t = ±max, 1 − t is exact enough and the quotient is ∓1
    b = b / k;
  }
  return {a, b};
}

}  // namespace orient::detail

#if ORIENT_DETAIL_SSE2_LANES
#include <emmintrin.h>

namespace orient::detail {

/// The sum of the four lanes [x, y, z, w] as (x + z) + (y + w).
ORIENT_DETAIL_ALWAYS_INLINE float sum_lanes(__m128 v) noexcept {
  const __m128 s = _mm_add_ps(v, _mm_movehl_ps(v, v));  // [x + z, y + w]
  return _mm_cvtss_f32(_mm_add_ss(s, _mm_shuffle_ps(s, s, 0x55)));
}

ORIENT_DETAIL_ALWAYS_INLINE quat<float> nlerp_sse2(const quat<float>& q0, const quat<float>& q1,
                                                   float t) noexcept {
  static_assert(sizeof(quat<float>) == 4 * sizeof(float));
  const __m128 a0 = _mm_loadu_ps(&q0.x), a1 = _mm_loadu_ps(&q1.x);
  const float d = sum_lanes(_mm_mul_ps(a0, a1));
  const weight_pair<float> w = nlerp_weights(t, d);
  const __m128 m = _mm_add_ps(_mm_mul_ps(_mm_set1_ps(w.a), a0), _mm_mul_ps(_mm_set1_ps(w.b), a1));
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

}  // namespace orient::detail
#endif  // ORIENT_DETAIL_SSE2_LANES
