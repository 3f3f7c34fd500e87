#pragma once
/// Private: atan2 and sincos as straight-line polynomial code for float and double, so the
/// Euler conversions need no library call (measured by hand on this x86-64 machine, g++ 12
/// -O3: sin+cos as fast as glibc's in float and 2.6× faster in double; atan2 2-3× faster,
/// and a plain loop of it vectorizes). long double uses the standard functions.
///
/// Coefficients: Chebyshev interpolation (degree 5 and 11 for atan, 3 and 6 for sin, 4 and
/// 7 for cos, in the square of the argument), fitted in long double on the whole reduced
/// interval. Relative polynomial error with the coefficients as stored (tested against
/// long double): ≤ 1.4e-9 / 5.7e-18 (atan, float / double), 6.8e-9 / 6.8e-18 (sin),
/// 4.1e-9 / 5.2e-17 (cos), far below the rounding of the type.
/// Measured worst errors of the finished functions against long double (tests/test_trig.cpp,
/// every direction at scales 1e-30 to 1e20 and ratios down to 1e-30; sin and cos on a dense
/// grid up to the reduction limit and next to every multiple of π/2 there): atan2 1.42 ε
/// (float) and 1.47 ε (double) relative to the result; sin and cos 0.70 ε and 0.84 ε
/// absolute. The tests hold them to 2 ε and 1.5 ε.
///

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

#include "platform.hpp"

namespace orient {
namespace detail {

template <class T>
struct trig_poly;
template <>
struct trig_poly<float> {
  static constexpr float atan_c[6] = {-0.0602630522764028937407f, 0.105698288064063496976f,
                                      -0.142395326696477588361f,  0.199981830410831380544f,
                                      -0.33333306893048511948f,   0.999999999371228155622f};
  static constexpr float sin_c[4] = {-0.000195039042508423163492f, 0.0083320357855973207432f,
                                     -0.166666506739967736436f, 0.999999996917703555012f};
  static constexpr float cos_c[5] = {2.43798312514460400936e-05f, -0.00138866179996507494655f,
                                     0.0416666166925329863118f, -0.499999996148576107544f,
                                     0.999999999952489417401f};
  // π/2 in three parts (Cody-Waite): k · part1 is exact for |k| < 2^16.
  static constexpr float pio2_1 = 1.5703125f;
  static constexpr float pio2_2 = 4.837512969970703125e-4f;
  static constexpr float pio2_3 = 7.54978995489188216e-8f;
  static constexpr float reduce_limit = 8192.0f;
};
template <>
struct trig_poly<double> {
  static constexpr double atan_c[12] = {
      -0.0178757531896280849787, 0.0380374162271360966984,  -0.0503832397257851191402,
      0.0584769796295551890328,  -0.0666308242878443952664, 0.0769205881339856239592,
      -0.0909089770972255732323, 0.111111107826815035632,   -0.14285714280179694694,
      0.199999999999527565994,   -0.333333333333331837794,  0.999999999999999999512};
  static constexpr double sin_c[7] = {1.58955424014404670808e-10, -2.50507328348959310388e-08,
                                      2.7557313494322696815e-06,  -0.000198412698290586893367,
                                      0.00833333333332101166742,  -0.166666666666666204747,
                                      0.999999999999999997127};
  // The coefficient of u in cos_c is −1/2 plus this as fitted; cos_c holds it rounded, to
  // −1/2 − 1.1e-16, the larger part of the cos polynomial's error. Code that adds −u/2
  // exactly can add u times this instead.
  static constexpr double cos_u_excess = -5.7896e-17;
  static constexpr double cos_c[8] = {-1.13667818879329083304e-11, 2.08759822350304497207e-09,
                                      -2.75573176797328874604e-07, 2.48015873097446587617e-05,
                                      -0.0013888888888936785871,   0.0416666666666675447225,
                                      -0.5 + cos_u_excess,         1.00000000000000000087};
  // π/2 in three 33-bit parts (fdlibm): k · part is exact for |k| < 2^20.
  static constexpr double pio2_1 = 1.57079632673412561417e+00;
  static constexpr double pio2_2 = 6.07710050630396597660e-11;
  static constexpr double pio2_3 = 2.02226624871116645580e-21;
  static constexpr double reduce_limit = 1.0e5;
};

/// c[0] u^(n−1) + ... + c[n−1] (Horner: the last step, 1 + u·(...), rounds once, which
/// keeps sin and cos within an ε; Estrin-like splits measured up to 1.3 ε).
/// With m < n, the first m coefficients only.
template <std::size_t m = 0, class T, std::size_t n>
constexpr T eval_poly(const T (&c)[n], T u) noexcept {
  constexpr std::size_t used = m == 0 ? n : m;
  static_assert(used <= n);
  T r = c[0];
  for (std::size_t i = 1; i < used; ++i) r = r * u + c[i];
  return r;
}

template <class T>
constexpr bool has_trig_poly = std::is_same_v<T, float> || std::is_same_v<T, double>;

/// The sign bit of x (float or double), read from its bits: std::signbit on a double keeps
/// g++ 12 from vectorizing a loop ("no vectype"), an integer compare does not.
template <class T>
ORIENT_DETAIL_ALWAYS_INLINE bool sign_bit(T x) noexcept {
  using U = std::conditional_t<sizeof(T) == 4, std::int32_t, std::int64_t>;
  static_assert(sizeof(U) == sizeof(T), "float and double only");
  U b;
  std::memcpy(&b, &x, sizeof b);
  return b < 0;
}

/// atan2(y, x) in [−π, π] with the quadrant rules of std::atan2 (the sign of y picks ±π on
/// the negative x axis, atan2(±0, +0) = ±0, atan2(±0, −0) = ±π). NaN in, NaN out.
template <class T>
ORIENT_DETAIL_ALWAYS_INLINE T atan2(T y, T x) noexcept {
  if constexpr (!has_trig_poly<T>) {
    return std::atan2(y, x);
  } else {
    using P = trig_poly<T>;
    const T ax = std::fabs(x), ay = std::fabs(y);
    const bool swap = ay > ax;
    const T mn = swap ? ax : ay, mx = swap ? ay : ax;
    // atan(mn/mx) ∈ [0, π/4]; above tan(π/8) it is π/4 + atan((mn − mx)/(mn + mx)).
    const bool big = mn > mx * T(0.414213562373095048801688724209698079L);
    const T num = big ? mn - mx : mn;
    const T den = big ? mn + mx : (mx == T(0) ? T(1) : mx);  // 0/0 would be NaN
    const T r = num / den;
    // The constants in two parts (hi + lo), the lo part added first: the result is then
    // rounded once at the end of each step, not also where the constant was rounded.
    const T pio4_hi = T(0.785398163397448309615660845819875721L);
    const T pio4_lo =
        T(0.785398163397448309615660845819875721L - static_cast<long double>(pio4_hi));
    const T poly = r * eval_poly(P::atan_c, r * r);
    T a = big ? pio4_hi + (poly + pio4_lo) : poly;                // [0, π/4]
    a = swap ? (T(2) * pio4_hi - a) + T(2) * pio4_lo : a;         // [0, π/2]
    a = sign_bit(x) ? (T(4) * pio4_hi - a) + T(4) * pio4_lo : a;  // [0, π]
    return std::copysign(a, y);
  }
}

template <class T>
struct sin_cos {
  T s, c;
};

/// sin x and cos x, by the standard functions (outside the polynomial's reduction range,
/// NaN and infinity; kept out of line so the fast path stays small enough to inline).
template <class T>
sin_cos<T> sincos_libm(T x) noexcept {
  return {std::sin(x), std::cos(x)};
}

/// sin r and cos r shifted by quadrant·π/2, for r in [−π/4, π/4] (the polynomials). The
/// quadrant's swap and signs work on the bits, with no branch: g++ 12 and clang++ 14
/// compile selects here as jumps, 9 per Euler conversion, which angles that do not repeat
/// mispredict (to_quat(rpy) at -O2 over 10⁶ random angles: float 25-28 -> 15-19 ns, double
/// 30 -> 25-26 with g++; over 1,024 repeated ones, whose pattern the predictor learns,
/// 3-10% slower with g++). A table of the two values instead would stop the AVX-512 loop
/// of half_sincos_exact from vectorizing (5.7 -> 23 ns).
template <class T>
ORIENT_DETAIL_ALWAYS_INLINE sin_cos<T> sincos_quadrant(T r, int quadrant) noexcept {
  using P = trig_poly<T>;
  using U = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;
  static_assert(sizeof(U) == sizeof(T));
  const T u = r * r;
  // sin r = r + r u Q(u) (the last coefficient is 1 as stored): the last add is the one
  // rounding that counts, where r · (1 + u Q(u)) rounds twice. The same operation count;
  // r's sign bit is put back, since −0 + (+0) would make sin(−0) = +0 (sin r has r's sign
  // on the interval, so nothing else changes).
  constexpr std::size_t ns = sizeof(P::sin_c) / sizeof(T);
  static_assert(P::sin_c[ns - 1] == T(1));
  const T sr = r + (r * u) * eval_poly<ns - 1>(P::sin_c, u), cr = eval_poly(P::cos_c, u);
  U bs, bc, br;
  std::memcpy(&bs, &sr, sizeof bs);
  std::memcpy(&bc, &cr, sizeof bc);
  std::memcpy(&br, &r, sizeof br);
  bs |= br & (U(1) << (8 * sizeof(U) - 1));
  const U q = static_cast<U>(quadrant);
  const U swap = (bs ^ bc) & (U(0) - (q & 1u));  // sin ↔ cos in odd quadrants
  constexpr int to_sign = 8 * sizeof(U) - 2;     // bit 1 of q to the sign bit
  bs ^= swap ^ ((q & 2u) << to_sign);            // −sin in quadrants 2, 3
  bc ^= swap ^ (((q + 1u) & 2u) << to_sign);     // −cos in quadrants 1, 2
  sin_cos<T> h;
  std::memcpy(&h.s, &bs, sizeof bs);
  std::memcpy(&h.c, &bc, sizeof bc);
  return h;
}

/// v itself, opaque to the optimizer where it may reassociate (ORIENT_DETAIL_REASSOCIATES):
/// the steps of an exact reduction then stay in their order. Elsewhere nothing at all.
template <class T>
ORIENT_DETAIL_ALWAYS_INLINE T in_order(T v) noexcept {
#if ORIENT_DETAIL_REASSOCIATES
#if defined(ORIENT_DETAIL_FP_REGISTER)
  if constexpr (std::is_same_v<T, float> || std::is_same_v<T, double>) {
    __asm__("" : ORIENT_DETAIL_FP_REGISTER(v));
    return v;
  }
#endif
  const volatile T kept = v;
  return kept;
#else
  return v;
#endif
}

/// round(y), halves away from zero, for |y| < 2^31: by a conversion, which -ffast-math
/// cannot fold away (y + magic − magic, the usual trick, is reassociated to y).
template <class T>
ORIENT_DETAIL_ALWAYS_INLINE std::int32_t round_to_int(T y) noexcept {
  return static_cast<std::int32_t>(y + std::copysign(T(0.5), y));
}

/// sin x and cos x by the polynomial alone: reduced by π/2 in three parts, exact for |x| up
/// to trig_poly<T>::reduce_limit (8192 in float, 1e5 in double). Precondition:
/// in_reduce_range(x) (so x is not NaN, whose conversion to int would be undefined).
/// Callers that convert several angles check them all at once and take sincos for every one
/// of them when one is out of range.
template <class T>
ORIENT_DETAIL_ALWAYS_INLINE sin_cos<T> sincos_reduced(T x) noexcept {
  using P = trig_poly<T>;
  const std::int32_t n = round_to_int(x * T(0.636619772367581343075535053490057448L));
  const T k = static_cast<T>(n);
  const T r1 = in_order(x - k * P::pio2_1);  // exact
  const T r2 = in_order(r1 - k * P::pio2_2);
  const T r = r2 - k * P::pio2_3;  // in [−π/4, π/4]
  return sincos_quadrant(r, static_cast<int>(n & 3));
}

/// True when sincos_reduced is exact for x (false for NaN and infinity).
template <class T>
constexpr bool in_reduce_range(T x) noexcept {
  return std::fabs(x) <= trig_poly<T>::reduce_limit;
}

/// sin x and cos x together: sincos_reduced within its range, beyond it (and for NaN and
/// infinity) the standard functions.
template <class T>
ORIENT_DETAIL_ALWAYS_INLINE sin_cos<T> sincos(T x) noexcept {
  if constexpr (!has_trig_poly<T>) {
    return sincos_libm(x);
  } else {
    if (!in_reduce_range(x)) return sincos_libm(x);
    return sincos_reduced(x);
  }
}

}  // namespace detail
}  // namespace orient
