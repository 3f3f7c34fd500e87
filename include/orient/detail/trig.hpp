#pragma once
/// Private: atan2 and sincos as straight-line polynomial code for float and double, so the
/// Euler conversions need no library call (measured by hand on this x86-64 machine, g++ 12
/// -O3: sin+cos as fast as glibc's in float and 2.6× faster in double; atan2 2-3× faster,
/// and a plain loop of it vectorizes). long double uses the standard functions.
///
/// Coefficients: Chebyshev interpolation (degree 5 and 11 for atan, 3 and 6 for sin, 4 and
/// 7 for cos, in the square of the argument), fitted in long double on the whole reduced
/// interval; relative polynomial error ≤ 6.3e-10 / 2.0e-18 (atan, float / double),
/// 3.4e-9 / 3.8e-18 (sin), 6.7e-11 / 8.7e-19 (cos), far below the rounding of the type.
/// Measured worst errors of the finished functions against long double (tests/test_trig.cpp,
/// every direction at scales 1e-30 to 1e20 and ratios down to 1e-30; sin and cos on a dense
/// grid up to the reduction limit and next to every multiple of π/2 there): atan2 1.42 ε
/// (float) and 1.47 ε (double) relative to the result; sin and cos 0.70 ε and 0.84 ε
/// absolute. The tests hold them to 2 ε and 1.5 ε.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

#if defined(__GNUC__) || defined(__clang__)
#define ORIENT_DETAIL_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define ORIENT_DETAIL_ALWAYS_INLINE inline
#endif

#if defined(__GNUC__) && !defined(__clang__) && defined(__AVX512F__) && !defined(__NO_MATH_ERRNO__)
#define ORIENT_DETAIL_CALL_FREE_SQRT 1
#else
#define ORIENT_DETAIL_CALL_FREE_SQRT 0
#endif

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
  static constexpr float round_magic = 12582912.0f;  // 1.5 · 2^23: x + m − m rounds to integer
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
  static constexpr double cos_c[8] = {-1.13667818879329083304e-11, 2.08759822350304497207e-09,
                                      -2.75573176797328874604e-07, 2.48015873097446587617e-05,
                                      -0.0013888888888936785871,   0.0416666666666675447225,
                                      -0.500000000000000057896,    1.00000000000000000087};
  // π/2 in three 33-bit parts (fdlibm): k · part is exact for |k| < 2^20.
  static constexpr double pio2_1 = 1.57079632673412561417e+00;
  static constexpr double pio2_2 = 6.07710050630396597660e-11;
  static constexpr double pio2_3 = 2.02226624871116645580e-21;
  static constexpr double reduce_limit = 1.0e5;
  static constexpr double round_magic = 6755399441055744.0;  // 1.5 · 2^52
};

/// c[0] u^(n−1) + ... + c[n−1] (Horner: the last step, 1 + u·(...), rounds once, which
/// keeps sin and cos within an ε; Estrin-like splits measured up to 1.3 ε).
template <class T, std::size_t n>
constexpr T eval_poly(const T (&c)[n], T u) noexcept {
  T r = c[0];
  for (std::size_t i = 1; i < n; ++i) r = r * u + c[i];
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

/// √x for x ≥ 0 with no library call, so a loop around it can vectorize: std::sqrt keeps a
/// call to sqrt for errno (unless -fno-math-errno, which a header cannot assume), and g++
/// vectorizes no loop with a call in it. Newton's iteration for 1/√x in double from the
/// usual bit-pattern guess (relative error ≤ 3.5%; 3 steps for float, 4 and a last
/// correction of √x for double), with subnormal x scaled by 2^200 first. float is computed
/// in double and rounded once, so it is std::sqrt's result except when √x lies within 1e-10
/// of a float's ulp from a rounding midpoint; double is within 1 ε (measured 0.75 ε;
/// tests/test_trig.cpp). √±0 = ±0, √+∞ = +∞, NaN gives NaN; negative x gives garbage.
template <class T>
ORIENT_DETAIL_ALWAYS_INLINE T sqrt_call_free(T x) noexcept {
  static_assert(has_trig_poly<T>, "float and double only");
  constexpr bool is_float = std::is_same_v<T, float>;
  const double xd = x;
  const bool tiny = xd < 0x1p-1000;  // subnormal in double: the guess would be wrong
  const bool huge = xd > std::numeric_limits<double>::max();
  // Selects whose arms are constants or values computed anyway: g++ if-converts no
  // floating-point operation that only one side of a condition performs (-ftrapping-math).
  double xs = xd * (tiny ? 0x1p200 : 1.0);
  xs = huge ? 1.0 : xs;
  std::uint64_t bits;
  std::memcpy(&bits, &xs, sizeof bits);
  bits = std::uint64_t{0x5fe6eb50c7b537a9} - (bits >> 1);
  double y;
  std::memcpy(&y, &bits, sizeof y);
  const double h = 0.5 * xs;
  for (int i = 0; i < (is_float ? 3 : 4); ++i) y = y * (1.5 - h * y * y);
  double s = xs * y;
  if constexpr (!is_float) s = s + (0.5 * y) * (xs - s * s);
  s = s * (tiny ? 0x1p-100 : 1.0);
  s = s * (huge ? std::numeric_limits<double>::infinity() : 1.0);
  return static_cast<T>(s);
}

/// √x for x ≥ 0 (or NaN): sqrt_call_free where that lets the caller's loop vectorize, which
/// is g++ targeting AVX-512 (ORIENT_DETAIL_CALL_FREE_SQRT); g++ 12 -O3 -march=x86-64-v3
/// still finds "control flow" in such a loop, and in scalar code the iteration is slower
/// than the sqrt instruction (to_rpy at g++ -O2: 1.1 -> 1.6 of GLM's time in double).
/// Elsewhere, with -fno-math-errno, and for long double: std::sqrt.
template <class T>
ORIENT_DETAIL_ALWAYS_INLINE T sqrt_nonneg(T x) noexcept {
  if constexpr (has_trig_poly<T> && ORIENT_DETAIL_CALL_FREE_SQRT) {
    return sqrt_call_free(x);
  } else {
    return std::sqrt(x);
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

/// sin x and cos x by the polynomial alone: reduced by π/2 in three parts, exact for |x| up
/// to trig_poly<T>::reduce_limit (8192 in float, 1e5 in double). Precondition:
/// in_reduce_range(x) (so x is not NaN, whose conversion to int would be undefined).
/// Callers that convert several angles check them all at once and take sincos for every one
/// of them when one is out of range.
template <class T>
ORIENT_DETAIL_ALWAYS_INLINE sin_cos<T> sincos_reduced(T x) noexcept {
  using P = trig_poly<T>;
  const T k = (x * T(0.636619772367581343075535053490057448L) + P::round_magic) - P::round_magic;
  const T r = ((x - k * P::pio2_1) - k * P::pio2_2) - k * P::pio2_3;  // in [−π/4, π/4]
  const T u = r * r;
  const T sr = r * eval_poly(P::sin_c, u), cr = eval_poly(P::cos_c, u);
  const int quadrant = static_cast<int>(k) & 3;
  const bool odd = (quadrant & 1) != 0;
  const T s0 = odd ? cr : sr, c0 = odd ? sr : cr;
  return {(quadrant & 2) != 0 ? -s0 : s0, ((quadrant + 1) & 2) != 0 ? -c0 : c0};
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
