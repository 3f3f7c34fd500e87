#pragma once
/// Euler angles to a quaternion for one float or double triple on SIMD lanes, used by
/// euler.hpp when the build targets AVX2 and FMA (-march=x86-64-v3, haswell or later,
/// native on a recent x86-64). The three half angles sit in one register of doubles (float
/// input too), are reduced by π/2 and go through the sin and cos polynomials of their type
/// together, and the two quaternion products are lane-wise: about 85 instructions for the
/// whole double conversion, loads and range check included (g++ -O3 -march=x86-64-v3),
/// where the scalar code runs the reduction and both polynomials once per angle. Angles
/// beyond the reduction's range (|a/2| > 1e5), infinity and NaN take the scalar code (one
/// predictable branch for the three). float results are computed in double and rounded
/// once per component.

#include <iterator>

#include "../quat.hpp"
#include "attributes.hpp"
#include "trig.hpp"

#if defined(__AVX2__) && defined(__FMA__) && (defined(__GNUC__) || defined(__clang__))
#define ORIENT_DETAIL_EULER_SIMD 1
#include <immintrin.h>

namespace orient::detail {

/// c[0] u^(n−1) + ... + c[n−1] on four double lanes (eval_poly with multiply-adds; float
/// coefficients are exact in double).
/// With m < n, the first m coefficients only.
template <std::size_t m = 0, class C, std::size_t n>
ORIENT_DETAIL_ALWAYS_INLINE __m256d eval_poly_lanes(const C (&c)[n], __m256d u) noexcept {
  constexpr std::size_t used = m == 0 ? n : m;
  static_assert(used <= n);
  __m256d r = _mm256_set1_pd(static_cast<double>(c[0]));
  for (std::size_t i = 1; i < used; ++i)
    r = _mm256_fmadd_pd(r, u, _mm256_set1_pd(static_cast<double>(c[i])));
  return r;
}

/// Sines and cosines on four lanes.
struct euler_lanes {
  __m256d s, c;
};

/// sin and cos of the half angles x (every lane within ±reduce_limit of double):
/// sincos_reduced of double on four lanes, with the polynomials of T (float's are short
/// and far more accurate than a float result needs).
template <class T>
ORIENT_DETAIL_ALWAYS_INLINE euler_lanes sincos_lanes(__m256d x) noexcept {
  using P = trig_poly<double>;
  const __m256d magic = _mm256_set1_pd(P::round_magic);
  const __m256d shifted =
      _mm256_fmadd_pd(x, _mm256_set1_pd(0.636619772367581343075535053490057448), magic);
  const __m256d k = _mm256_sub_pd(shifted, magic);
  __m256d r = _mm256_fnmadd_pd(k, _mm256_set1_pd(P::pio2_1), x);  // exact
  r = _mm256_fnmadd_pd(k, _mm256_set1_pd(P::pio2_2), r);          // exact
  r = _mm256_fnmadd_pd(k, _mm256_set1_pd(P::pio2_3), r);          // in [−π/4, π/4] + tiny
  const __m256d u = _mm256_mul_pd(r, r);
  // sin r = r + r u Q(u), the last coefficient being 1 in double: one rounding at the end
  // (r · (1 + u Q(u)) rounds twice, up to 1 ε instead of 0.5).
  constexpr std::size_t ns = std::size(trig_poly<T>::sin_c);
  static_assert(static_cast<double>(trig_poly<T>::sin_c[ns - 1]) == 1.0);
  // r's sign bit put back: −0 + (+0) would give sin(−0) = +0 (sincos_quadrant does the same).
  const __m256d sr = _mm256_or_pd(
      _mm256_fmadd_pd(_mm256_mul_pd(r, u), eval_poly_lanes<ns - 1>(trig_poly<T>::sin_c, u), r),
      _mm256_and_pd(r, _mm256_set1_pd(-0.0)));
  __m256d cr;
  if constexpr (std::is_same_v<T, double>) {
    // cos r = (1 − u/2) + u e + u² R(u) (the coefficient of u is −1/2 + e, e =
    // cos_u_excess), with 1 − r²/2 carried exactly: its rounding error and that of r² go
    // into the small terms, so the last add is the one rounding that counts, and e is
    // kept unrounded (Horner's 1 + u (c + ...), with c = −1/2 − 1.1e-16 as stored,
    // reaches 1.13 ulp on [0.7, 1]; this, 0.6).
    constexpr std::size_t nc = std::size(trig_poly<double>::cos_c);
    static_assert(trig_poly<double>::cos_c[nc - 1] == 1.0);
    const __m256d one = _mm256_set1_pd(1.0), half = _mm256_set1_pd(0.5);
    const __m256d u_low = _mm256_fmsub_pd(r, r, u);  // r² = u + u_low exactly
    const __m256d hu = _mm256_mul_pd(half, u);
    const __m256d w = _mm256_sub_pd(one, hu);
    const __m256d w_error = _mm256_sub_pd(_mm256_sub_pd(one, w), hu);  // exact
    const __m256d low = _mm256_fmadd_pd(_mm256_set1_pd(trig_poly<double>::cos_u_excess), u,
                                        _mm256_fnmadd_pd(half, u_low, w_error));
    const __m256d small = _mm256_fmadd_pd(
        _mm256_mul_pd(u, u), eval_poly_lanes<nc - 2>(trig_poly<double>::cos_c, u), low);
    cr = _mm256_add_pd(w, small);
  } else {
    cr = eval_poly_lanes(trig_poly<T>::cos_c, u);
  }
  // The quadrant k mod 4 is in the low bits of `shifted`: bit 0 swaps sin and cos (blendv
  // reads the sign bit), bit 1 negates sin, bit 1 of k + 1 negates cos.
  const __m256i q = _mm256_castpd_si256(shifted);
  const __m256d odd = _mm256_castsi256_pd(_mm256_slli_epi64(q, 63));
  const __m256d sign = _mm256_set1_pd(-0.0);
  const __m256d s_neg = _mm256_and_pd(_mm256_castsi256_pd(_mm256_slli_epi64(q, 62)), sign);
  const __m256d c_neg = _mm256_and_pd(
      _mm256_castsi256_pd(_mm256_slli_epi64(_mm256_add_epi64(q, _mm256_set1_epi64x(1)), 62)), sign);
  return {_mm256_xor_pd(_mm256_blendv_pd(sr, cr, odd), s_neg),
          _mm256_xor_pd(_mm256_blendv_pd(cr, sr, odd), c_neg)};
}

/// _mm256_permute4x64_pd's immediate that puts source lane l[i] into lane i.
constexpr int lanes_imm(int l0, int l1, int l2, int l3) noexcept {
  return l0 | (l1 << 2) | (l2 << 4) | (l3 << 6);
}

/// −0.0 in the lanes whose bit is set in mask, else +0.0 (for xor).
ORIENT_DETAIL_ALWAYS_INLINE __m256d sign_lanes(int mask) noexcept {
  return _mm256_setr_pd((mask & 1) != 0 ? -0.0 : 0.0, (mask & 2) != 0 ? -0.0 : 0.0,
                        (mask & 4) != 0 ? -0.0 : 0.0, (mask & 8) != 0 ? -0.0 : 0.0);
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

/// q_K(a3) · q_J(a2) · q_I(a1) (extrinsic_to_quat) as [x, y, z, w] on lanes, or false when
/// an angle is out of the reduction's range (or infinite, or NaN): the caller then takes
/// the scalar code. `half` holds the half angles as [a1, a3, a2, 0] / 2, so that one unpack
/// gives [c1, s1, c2, s2] and lane 1 holds the third angle.
template <int I, int J, int K, class T>
ORIENT_DETAIL_ALWAYS_INLINE bool extrinsic_to_quat_lanes(__m256d half, __m256d& out) noexcept {
  const __m256d magnitude = _mm256_andnot_pd(_mm256_set1_pd(-0.0), half);
  const __m256d in_range =
      _mm256_cmp_pd(magnitude, _mm256_set1_pd(trig_poly<double>::reduce_limit), _CMP_LE_OQ);
  if (__builtin_expect(_mm256_movemask_pd(in_range) != 0xF, 0)) return false;
  const euler_lanes h = sincos_lanes<T>(half);
  using L = euler_product_lanes<I, J, K>;
  // cs = [c1, s1, c2, s2]; p = q_J(a2) q_I(a1) = a ⊙ b with a sign, on [x, y, z, w].
  const __m256d cs = _mm256_unpacklo_pd(h.c, h.s);
  const __m256d a = _mm256_permute4x64_pd(cs, L::a);
  const __m256d b = _mm256_permute4x64_pd(cs, L::b);
  const __m256d p = _mm256_xor_pd(_mm256_mul_pd(a, b), sign_lanes(L::p_sign));
  // q = [c3, s3 e_K] p = c3 p + (±s3) ⊙ (p on permuted lanes).
  const __m256d c3 = _mm256_permute4x64_pd(h.c, lanes_imm(1, 1, 1, 1));
  const __m256d s3 =
      _mm256_xor_pd(_mm256_permute4x64_pd(h.s, lanes_imm(1, 1, 1, 1)), sign_lanes(L::s3_sign));
  const __m256d turned = _mm256_permute4x64_pd(p, L::turned);
  out = _mm256_fmadd_pd(c3, p, _mm256_mul_pd(s3, turned));
  return true;
}

/// [a, b, c, 0] in double lanes, and four double lanes stored as quat<T>'s x, y, z, w.
ORIENT_DETAIL_ALWAYS_INLINE __m256d to_lanes(double a, double b, double c) noexcept {
  return _mm256_setr_pd(a, b, c, 0.0);
}
ORIENT_DETAIL_ALWAYS_INLINE __m256d to_lanes(float a, float b, float c) noexcept {
  return _mm256_cvtps_pd(_mm_setr_ps(a, b, c, 0.0f));
}
ORIENT_DETAIL_ALWAYS_INLINE void store_lanes(__m256d v, quat<double>& q) noexcept {
  static_assert(sizeof(quat<double>) == 4 * sizeof(double));
  _mm256_storeu_pd(&q.x, v);
}
ORIENT_DETAIL_ALWAYS_INLINE void store_lanes(__m256d v, quat<float>& q) noexcept {
  static_assert(sizeof(quat<float>) == 4 * sizeof(float));
  _mm_storeu_ps(&q.x, _mm256_cvtpd_ps(v));
}

/// extrinsic_to_quat<I, J, K>(a1, a2, a3) for float and double into q, or false (q
/// untouched) when an angle is beyond |a/2| ≤ 1e5, infinite or NaN.
template <int I, int J, int K, class T>
ORIENT_DETAIL_ALWAYS_INLINE bool extrinsic_to_quat_simd(T a1, T a2, T a3, quat<T>& q) noexcept {
  __m256d r;
  if (!extrinsic_to_quat_lanes<I, J, K, T>(_mm256_mul_pd(to_lanes(a1, a3, a2), _mm256_set1_pd(0.5)),
                                           r))
    return false;
  store_lanes(r, q);
  return true;
}

}  // namespace orient::detail
#endif
