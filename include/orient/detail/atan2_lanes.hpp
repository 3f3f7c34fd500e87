#pragma once
/// Private: trig.hpp's float atan2 on the four float lanes of SSE2 (every x86-64 CPU;
/// detail/platform.hpp, exception 1), for
/// to_euler and to_rpy: one conversion takes three atan2 (the middle angle and the two
/// complex arguments), which run here together, each lane with the scalar function's
/// operations in its order and its selects as bit masks. Without fused multiply-adds (SSE2
/// has none, and then neither has the scalar code) each lane is the scalar result to the
/// bit; with them, the scalar code's contractions may round differently, within its bound.

#include "platform.hpp"
#include "sse2_bits.hpp"
#include "trig.hpp"

#if ORIENT_DETAIL_SSE2_LANES
#include <emmintrin.h>

#include <cstddef>

namespace orient::detail {

/// mask ? a : b, lane-wise (mask lanes all ones or all zeros).
ORIENT_DETAIL_ALWAYS_INLINE __m128 select_lanes(__m128 mask, __m128 a, __m128 b) noexcept {
  return _mm_or_ps(_mm_and_ps(mask, a), _mm_andnot_ps(mask, b));
}

/// atan2(y, x) lane-wise, as detail::atan2<float>: in [−π, π] with std::atan2's quadrant
/// rules (atan2(±0, +0) = ±0, atan2(±0, −0) = ±π); NaN in, NaN out.
ORIENT_DETAIL_ALWAYS_INLINE __m128 atan2_lanes(__m128 y, __m128 x) noexcept {
  using P = trig_poly<float>;
  const __m128 sign = sse_sign_bits();
  const __m128 ax = _mm_andnot_ps(sign, x), ay = _mm_andnot_ps(sign, y);
  const __m128 swap = _mm_cmpgt_ps(ay, ax);
  const __m128 mn = select_lanes(swap, ax, ay), mx = select_lanes(swap, ay, ax);
  // atan(mn/mx) ∈ [0, π/4]; above tan(π/8) it is π/4 + atan((mn − mx)/(mn + mx)).
  const __m128 big = _mm_cmpgt_ps(
      mn, _mm_mul_ps(mx, _mm_set1_ps(static_cast<float>(0.414213562373095048801688724209698079L))));
  const __m128 num = select_lanes(big, _mm_sub_ps(mn, mx), mn);
  const __m128 one = _mm_set1_ps(1.0f);
  const __m128 den = select_lanes(big, _mm_add_ps(mn, mx),
                                  select_lanes(_mm_cmpeq_ps(mx, _mm_setzero_ps()), one, mx));
  const __m128 r = _mm_div_ps(num, den);
  const __m128 u = _mm_mul_ps(r, r);
  __m128 poly = _mm_set1_ps(P::atan_c[0]);
  for (std::size_t i = 1; i < sizeof(P::atan_c) / sizeof(float); ++i)
    poly = _mm_add_ps(_mm_mul_ps(poly, u), _mm_set1_ps(P::atan_c[i]));
  poly = _mm_mul_ps(r, poly);
  // π/4 as hi + lo, the lo part added first (as trig.hpp's atan2, and with its roundings
  // of the long double constants).
  constexpr float pio4_hi = static_cast<float>(0.785398163397448309615660845819875721L);
  constexpr float pio4_lo = static_cast<float>(0.785398163397448309615660845819875721L -
                                               static_cast<long double>(pio4_hi));
  __m128 a = select_lanes(
      big, _mm_add_ps(_mm_set1_ps(pio4_hi), _mm_add_ps(poly, _mm_set1_ps(pio4_lo))), poly);
  a = select_lanes(
      swap, _mm_add_ps(_mm_sub_ps(_mm_set1_ps(2 * pio4_hi), a), _mm_set1_ps(2 * pio4_lo)), a);
  const __m128 negative_x = _mm_castsi128_ps(_mm_srai_epi32(_mm_castps_si128(x), 31));
  a = select_lanes(
      negative_x, _mm_add_ps(_mm_sub_ps(_mm_set1_ps(4 * pio4_hi), a), _mm_set1_ps(4 * pio4_lo)), a);
  return _mm_or_ps(_mm_andnot_ps(sign, a), _mm_and_ps(sign, y));  // copysign(a, y)
}

}  // namespace orient::detail
#endif
