#pragma once
/// to_quat(mat3) for one float or double matrix on SIMD lanes, used by convert.hpp when
/// the build targets AVX2 and FMA (-march=x86-64-v3, haswell or later, native on a recent
/// x86-64). Shepperd's method with the operations of to_quat_generic in the same order, so
/// the result is the same to the bit for every finite matrix. The four candidates
/// 4c² − 1 sit in one register, two max steps find the largest, and one permute, picked
/// by its index from a four-row table, places the components. No branch: g++ 12 turns the
/// generic version's selects into jumps, which random matrices mispredict. What is left
/// is bound by the one square root and one division per matrix (the divider runs beside
/// the other instructions; replacing them by an estimate and Newton steps was slower).

#include "../mat3.hpp"
#include "../quat.hpp"
#include "attributes.hpp"

#if defined(__AVX2__) && defined(__FMA__) && (defined(__GNUC__) || defined(__clang__))
#define ORIENT_DETAIL_TO_QUAT_SIMD 1
#include <immintrin.h>

#include <climits>

namespace orient::detail {

// Per largest component (w, x, y, z), the lanes of v = [4c², wz, xz, xy, –, wx, wy, yz]
// that become the stored x, y, z, w.
alignas(16) inline constexpr int to_quat_simd_order[4][4] = {
    {5, 6, 1, 0},  // w largest: [wx, wy, wz, 4w²]
    {0, 3, 2, 5},  // x largest: [4x², xy, xz, wx]
    {3, 0, 7, 6},  // y largest: [xy, 4y², yz, wy]
    {2, 7, 0, 1},  // z largest: [xz, yz, 4z², wz]
};
// The same for double, whose v is two registers (lanes 0–3, 4–7): each lane j of a
// register as the float pair 2j, 2j + 1, with the sign bit set where it comes from the
// second register (the blend reads it; the permute reads only the low 3 bits).
alignas(32) inline constexpr int to_quat_simd_pairs[4][8] = {
    {2, INT_MIN | 3, 4, INT_MIN | 5, 2, 3, 0, 1},
    {0, 1, 6, 7, 4, 5, 2, INT_MIN | 3},
    {6, 7, 0, 1, 6, INT_MIN | 7, 4, INT_MIN | 5},
    {4, 5, 6, INT_MIN | 7, 0, 1, 2, 3},
};
// The first lane of [tw, tx, ty, tz] that holds the largest (ties go to the earlier of w,
// x, y, z, as in the generic tournament); z if none does (NaN, as there).
ORIENT_DETAIL_ALWAYS_INLINE unsigned to_quat_simd_largest(int equal_to_max) noexcept {
  return static_cast<unsigned>(__builtin_ctz(static_cast<unsigned>(equal_to_max) | 8u));
}

ORIENT_DETAIL_ALWAYS_INLINE quat<float> to_quat_simd(const mat3<float>& m) noexcept {
  static_assert(sizeof(mat3<float>) == 9 * sizeof(float) &&
                sizeof(quat<float>) == 4 * sizeof(float));
  // The columns are stored one after another: m00 m10 m20 m01 m11 m21 m02 m12 m22.
  const float* e = &m.c[0].x;
  // [tw, tx, ty, tz] = (±m00 ± m11) ± m22, the generic sums exactly: a product by ±1 is
  // exact, so each multiply-add rounds only its sum.
  const __m128 t = _mm_fmadd_ps(
      _mm_broadcast_ss(e + 8), _mm_setr_ps(1.0f, -1.0f, -1.0f, 1.0f),
      _mm_fmadd_ps(_mm_broadcast_ss(e + 4), _mm_setr_ps(1.0f, -1.0f, 1.0f, -1.0f),
                   _mm_xor_ps(_mm_broadcast_ss(e), _mm_setr_ps(0.0f, 0.0f, -0.0f, -0.0f))));
  const __m128 t2 = _mm_max_ps(t, _mm_permute_ps(t, 0xB1));
  const __m128 tm = _mm_max_ps(t2, _mm_permute_ps(t2, 0x4E));  // the largest, every lane
  const unsigned k = to_quat_simd_largest(_mm_movemask_ps(_mm_cmpeq_ps(t, tm)));
  const __m128 big = _mm_add_ps(tm, _mm_set1_ps(1.0f));  // 4 · largest²
  const __m128 s = _mm_div_ps(_mm_set1_ps(0.5f), _mm_sqrt_ps(big));
  // a = the first eight entries, b = each one's partner across the diagonal: a − b is
  // [wz, wx, wy] in lanes 1, 5, 6, a + b is [xz, xy, yz] in lanes 2, 3, 7, lane 0 is 4c².
  const __m256 a = _mm256_loadu_ps(e);
  const __m256 b = _mm256_permutevar8x32_ps(a, _mm256_setr_epi32(0, 3, 6, 1, 4, 7, 2, 5));
  const __m256 v =
      _mm256_blend_ps(_mm256_blend_ps(_mm256_castps128_ps256(big), _mm256_sub_ps(a, b), 0x62),
                      _mm256_add_ps(a, b), 0x8C);
  const __m256i order = _mm256_castsi128_si256(
      _mm_load_si128(reinterpret_cast<const __m128i*>(to_quat_simd_order[k])));
  quat<float> r;
  _mm_storeu_ps(&r.x, _mm_mul_ps(_mm256_castps256_ps128(_mm256_permutevar8x32_ps(v, order)), s));
  return r;
}

ORIENT_DETAIL_ALWAYS_INLINE quat<double> to_quat_simd(const mat3<double>& m) noexcept {
  static_assert(sizeof(mat3<double>) == 9 * sizeof(double) &&
                sizeof(quat<double>) == 4 * sizeof(double));
  const double* e = &m.c[0].x;
  const __m256d t = _mm256_fmadd_pd(
      _mm256_broadcast_sd(e + 8), _mm256_setr_pd(1.0, -1.0, -1.0, 1.0),
      _mm256_fmadd_pd(_mm256_broadcast_sd(e + 4), _mm256_setr_pd(1.0, -1.0, 1.0, -1.0),
                      _mm256_xor_pd(_mm256_broadcast_sd(e), _mm256_setr_pd(0.0, 0.0, -0.0, -0.0))));
  const __m256d t2 = _mm256_max_pd(t, _mm256_permute_pd(t, 0x5));
  const __m256d tm = _mm256_max_pd(t2, _mm256_permute4x64_pd(t2, 0x4E));
  const unsigned k = to_quat_simd_largest(_mm256_movemask_pd(_mm256_cmp_pd(t, tm, _CMP_EQ_OQ)));
  const __m256d big = _mm256_add_pd(tm, _mm256_set1_pd(1.0));
  const __m256d s = _mm256_div_pd(_mm256_set1_pd(0.5), _mm256_sqrt_pd(big));
  // The float version's a and b as two registers each: lo = entries 0–3, hi = 4–7, and
  // their partners [lo0, lo3, hi2, lo1], [hi0, hi3, lo2, hi1].
  const __m256d lo = _mm256_loadu_pd(e), hi = _mm256_loadu_pd(e + 4);
  const __m256d blo =
      _mm256_blend_pd(_mm256_permute4x64_pd(lo, 0x4C), _mm256_permute4x64_pd(hi, 0x20), 0x4);
  const __m256d bhi =
      _mm256_blend_pd(_mm256_permute4x64_pd(hi, 0x4C), _mm256_permute4x64_pd(lo, 0x20), 0x4);
  const __m256d vlo = _mm256_blend_pd(_mm256_blend_pd(big, _mm256_sub_pd(lo, blo), 0x2),
                                      _mm256_add_pd(lo, blo), 0xC);
  const __m256d vhi = _mm256_blend_pd(_mm256_sub_pd(hi, bhi), _mm256_add_pd(hi, bhi), 0x8);
  const __m256i pairs = _mm256_load_si256(reinterpret_cast<const __m256i*>(to_quat_simd_pairs[k]));
  const __m256d from_lo = _mm256_castps_pd(_mm256_permutevar8x32_ps(_mm256_castpd_ps(vlo), pairs));
  const __m256d from_hi = _mm256_castps_pd(_mm256_permutevar8x32_ps(_mm256_castpd_ps(vhi), pairs));
  quat<double> r;
  _mm256_storeu_pd(
      &r.x, _mm256_mul_pd(_mm256_blendv_pd(from_lo, from_hi, _mm256_castsi256_pd(pairs)), s));
  return r;
}

}  // namespace orient::detail
#endif
