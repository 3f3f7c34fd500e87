#pragma once
/// Private: float Euler angles to a quaternion on SSE2's four float lanes (detail/platform.hpp,
/// exception 1). The three half angles go through trig.hpp's float reduction and
/// polynomials together, with sincos_reduced's operations in its order, and the two
/// products are lane-wise. Without FMA contraction the result is extrinsic_to_quat's to the
/// bit wherever each |a/2| ≤ 8192, the range in which the scalar code takes the polynomials
/// too. The scalar code runs the reduction and both polynomials once per angle: a loop of
/// float to_quat(rpy) at -O2 took 15.4 ns per conversion with g++ and 16.2 with clang++, on
/// these lanes 9.5 and 8.7 (GLM's sinf/cosf loop 11.1 and 14.2). double stays scalar.

#include <cstddef>

#include "../quat.hpp"
#include "platform.hpp"
#include "sse2_bits.hpp"
#include "trig.hpp"

#if ORIENT_DETAIL_SSE2_LANES
#include <emmintrin.h>

namespace orient::detail {

/// _mm_shuffle_ps's immediate that puts source lane l[i] into lane i.
constexpr int lanes_imm(int l0, int l1, int l2, int l3) noexcept {
  return l0 | (l1 << 2) | (l2 << 4) | (l3 << 6);
}

/// The lane moves of the two products in extrinsic_to_quat, for lanes [x, y, z, w] (axis
/// 0, 1, 2, and 3 for w). p = q_J(a2) q_I(a1): w = c2 c1, I: c2 s1, J: c1 s2, M: ±s2 s1,
/// as a ⊙ b with a and b picked from cs = [c1, s1, c2, s2]. q = [c3, s3 e_K] p: w = c3 pw −
/// s3 pK, K: c3 pK + s3 pw, K1: c3 pK1 − s3 pK2, K2: c3 pK2 + s3 pK1 (K1 = K + 1, K2 = K + 2
/// mod 3), so `turned` moves pK to w, pw to K, pK2 to K1 and pK1 to K2.
template <int I, int J, int K>
struct euler_product_lanes {
  static constexpr int M = 3 - I - J;  // the axis not in {I, J}
  static constexpr int K1 = (K + 1) % 3, K2 = (K + 2) % 3;
  static constexpr int c1 = 0, s1 = 1, c2 = 2, s2 = 3;
  static constexpr int pick_a(int lane) {
    return lane == 3 || lane == I ? c2 : lane == J ? c1 : s2;
  }
  static constexpr int pick_b(int lane) { return lane == 3 ? c1 : lane == J ? s2 : s1; }
  static constexpr int source(int lane) {
    return lane == 3 ? K : lane == K ? 3 : lane == K1 ? K2 : K1;
  }
  static constexpr int a = lanes_imm(pick_a(0), pick_a(1), pick_a(2), pick_a(3));
  static constexpr int b = lanes_imm(pick_b(0), pick_b(1), pick_b(2), pick_b(3));
  static constexpr int turned = lanes_imm(source(0), source(1), source(2), source(3));
  static constexpr int p_sign = J == (I + 1) % 3 ? 1 << M : 0;  // (I, J, M) even: −s2 s1
  static constexpr int s3_sign = (1 << K1) | 8;
};

/// c[0] u^(m−1) + ... + c[m−1] lane-wise, eval_poly's Horner steps (m = 0: all of c).
template <std::size_t m = 0, std::size_t n>
ORIENT_DETAIL_ALWAYS_INLINE __m128 sse_poly(const float (&c)[n], __m128 u) noexcept {
  constexpr std::size_t used = m == 0 ? n : m;
  __m128 r = _mm_set1_ps(c[0]);
  for (std::size_t i = 1; i < used; ++i) r = _mm_add_ps(_mm_mul_ps(r, u), _mm_set1_ps(c[i]));
  return r;
}

/// extrinsic_to_quat<I, J, K>(a1, a2, a3) for float into q, or false (q untouched) when
/// an angle is beyond |a/2| ≤ 8192 (float's reduction limit), infinite or NaN.
template <int I, int J, int K>
ORIENT_DETAIL_ALWAYS_INLINE bool extrinsic_to_quat_sse2(float a1, float a2, float a3,
                                                        quat<float>& q) noexcept {
  using P = trig_poly<float>;
  const __m128 x = _mm_mul_ps(_mm_setr_ps(a1, a2, a3, 0.0f), _mm_set1_ps(0.5f));
  const __m128 sign = sse_sign_bits();
  const __m128 in_range = _mm_cmple_ps(_mm_andnot_ps(sign, x), _mm_set1_ps(P::reduce_limit));
  if (ORIENT_DETAIL_UNLIKELY(_mm_movemask_ps(in_range) != 0xF)) return false;
  // sincos_reduced: k = round(2x/π) by the magic constant, whose low bits then hold k
  // mod 4; r = x − k π/2 in three parts.
  const __m128 magic = _mm_set1_ps(P::round_magic);
  const __m128 shifted = sse_in_order(_mm_add_ps(
      _mm_mul_ps(x, _mm_set1_ps(static_cast<float>(0.636619772367581343075535053490057448L))),
      magic));
  const __m128 k = _mm_sub_ps(shifted, magic);
  __m128 r = sse_in_order(_mm_sub_ps(x, _mm_mul_ps(k, _mm_set1_ps(P::pio2_1))));
  r = sse_in_order(_mm_sub_ps(r, _mm_mul_ps(k, _mm_set1_ps(P::pio2_2))));
  r = _mm_sub_ps(r, _mm_mul_ps(k, _mm_set1_ps(P::pio2_3)));
  // sincos_quadrant: sin r = r + r u Q(u) with r's sign bit put back, cos r = C(u).
  const __m128 u = _mm_mul_ps(r, r);
  constexpr std::size_t ns = sizeof(P::sin_c) / sizeof(float);
  static_assert(P::sin_c[ns - 1] == 1.0f);
  __m128 s = _mm_add_ps(r, _mm_mul_ps(_mm_mul_ps(r, u), sse_poly<ns - 1>(P::sin_c, u)));
  s = _mm_or_ps(s, _mm_and_ps(r, sign));
  __m128 c = sse_poly(P::cos_c, u);
  // Odd quadrants swap sin and cos; bit 1 of k negates sin, bit 1 of k + 1 cos.
  const __m128i kq = _mm_castps_si128(shifted);
  const __m128 odd = _mm_castsi128_ps(_mm_srai_epi32(_mm_slli_epi32(kq, 31), 31));
  const __m128 swap = _mm_and_ps(_mm_xor_ps(s, c), odd);
  const __m128 s_neg = _mm_and_ps(_mm_castsi128_ps(_mm_slli_epi32(kq, 30)), sign);
  const __m128 c_neg =
      _mm_and_ps(_mm_castsi128_ps(_mm_slli_epi32(_mm_add_epi32(kq, _mm_set1_epi32(1)), 30)), sign);
  s = _mm_xor_ps(_mm_xor_ps(s, swap), s_neg);
  c = _mm_xor_ps(_mm_xor_ps(c, swap), c_neg);
  // cs = [c1, s1, c2, s2]; p = q_J(a2) q_I(a1) = a ⊙ b with a sign; q = c3 p + (±s3) ⊙
  // (p on permuted lanes), each lane the scalar code's products and sum.
  using L = euler_product_lanes<I, J, K>;
  constexpr int third = lanes_imm(2, 2, 2, 2);  // c3 or s3 in every lane
  const __m128 cs = _mm_unpacklo_ps(c, s);
  const __m128 p =
      _mm_xor_ps(_mm_mul_ps(_mm_shuffle_ps(cs, cs, L::a), _mm_shuffle_ps(cs, cs, L::b)),
                 sse_sign_lanes(L::p_sign));
  const __m128 c3 = _mm_shuffle_ps(c, c, third);
  const __m128 s3 = _mm_xor_ps(_mm_shuffle_ps(s, s, third), sse_sign_lanes(L::s3_sign));
  const __m128 turned = _mm_shuffle_ps(p, p, L::turned);
  static_assert(sizeof(quat<float>) == 4 * sizeof(float));
  _mm_storeu_ps(&q.x, _mm_add_ps(_mm_mul_ps(c3, p), _mm_mul_ps(s3, turned)));
  return true;
}

}  // namespace orient::detail
#endif  // ORIENT_DETAIL_SSE2_LANES
