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
/// For loops that g++ vectorizes (g++ with AVX-512: ORIENT_DETAIL_CALL_FREE) two more
/// kernels with no branch and no library call: half_sincos_exact, sin and cos of x/2 in
/// double for every float x (a table Payne-Hanek reduction, exact for every finite float;
/// 0.88 ε of double, absolute), and sqrt_call_free (0.5 ε float, 0.75 ε double, relative).
/// The tests hold them to 1 ε of double and 0.501 ε / 1 ε. Where the loop would not
/// vectorize they are slower than the plain code, so the plain code is used there.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

#include "attributes.hpp"
#include "sqrt.hpp"

// g++ targeting AVX-512: where a loop of the call-free kernels below vectorizes.
#if defined(__GNUC__) && !defined(__clang__) && defined(__AVX512F__)
#define ORIENT_DETAIL_CALL_FREE 1
#else
#define ORIENT_DETAIL_CALL_FREE 0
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
  static constexpr double round_magic = 6755399441055744.0;  // 1.5 · 2^52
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
/// is g++ targeting AVX-512 (ORIENT_DETAIL_CALL_FREE); g++ 12 -O3 -march=x86-64-v3
/// still finds "control flow" in such a loop, and in scalar code the iteration is slower
/// than the sqrt instruction (to_rpy at g++ -O2: 1.1 -> 1.6 of GLM's time in double).
/// clang++: the instruction (sqrt.hpp), which its loops vectorize where std::sqrt's errno
/// call stops them (a loop of double to_rpy, -O3 -march=native: 52 -> 5.6 ns per element;
/// -O2: 53 -> 36). Elsewhere (g++ gains nothing from the instruction alone), with
/// -fno-math-errno, and for long double: std::sqrt.
template <class T>
ORIENT_DETAIL_ALWAYS_INLINE T sqrt_nonneg(T x) noexcept {
#if defined(__NO_MATH_ERRNO__)
  constexpr bool call_free = false;  // std::sqrt is then the instruction alone
#else
  constexpr bool call_free = ORIENT_DETAIL_CALL_FREE != 0;
#endif
  if constexpr (has_trig_poly<T> && call_free) {
    return sqrt_call_free(x);
  } else {
#if defined(__clang__)
    return sqrt_instruction(x);
#else
    return std::sqrt(x);
#endif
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
  return sincos_quadrant(r, static_cast<int>(k) & 3);
}

/// (2^e / π) mod 4 for the float exponents, split for half_sincos_exact: entry b (the
/// biased exponent; e = b − 150, and −149 for b = 0, the subnormals) is p0 + p1 + (p2 + p3) ·
/// 2^−100, where p0 holds the bits of weight 2 to 2^−22, p1 those of weight 2^−23 to 2^−46
/// (so that m · p0 and m · p1 are exact in double for a 24-bit integer m, and so are the
/// sums below), p2 the next 24 bits and p3 the 24 after them, rounded (scaled by 2^100 so
/// that they stay normal floats). Entry 255 (infinity, NaN) is NaN. Four float arrays, not
/// one of doubles: g++ 12 vectorizes a float loop only with gathers of floats. Generated
/// with mpmath at 600 bits.
struct half_turn_table {
  static constexpr float nan = std::numeric_limits<float>::quiet_NaN();
  static constexpr float p0[256] = {0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0x1.0000000000000p-22f,
                                    0x1.0000000000000p-21f,
                                    0x1.4000000000000p-20f,
                                    0x1.4000000000000p-19f,
                                    0x1.4000000000000p-18f,
                                    0x1.4000000000000p-17f,
                                    0x1.4400000000000p-16f,
                                    0x1.4400000000000p-15f,
                                    0x1.4500000000000p-14f,
                                    0x1.4580000000000p-13f,
                                    0x1.45c0000000000p-12f,
                                    0x1.45e0000000000p-11f,
                                    0x1.45f0000000000p-10f,
                                    0x1.45f0000000000p-9f,
                                    0x1.45f0000000000p-8f,
                                    0x1.45f2000000000p-7f,
                                    0x1.45f3000000000p-6f,
                                    0x1.45f3000000000p-5f,
                                    0x1.45f3000000000p-4f,
                                    0x1.45f3000000000p-3f,
                                    0x1.45f3000000000p-2f,
                                    0x1.45f3000000000p-1f,
                                    0x1.45f3040000000p+0f,
                                    0x1.45f3060000000p+1f,
                                    0x1.17cc180000000p+0f,
                                    0x1.17cc1a0000000p+1f,
                                    0x1.7cc1b00000000p-2f,
                                    0x1.7cc1b00000000p-1f,
                                    0x1.7cc1b40000000p+0f,
                                    0x1.7cc1b60000000p+1f,
                                    0x1.f306dc0000000p+0f,
                                    0x1.f306dc0000000p+1f,
                                    0x1.e60db80000000p+1f,
                                    0x1.cc1b720000000p+1f,
                                    0x1.9836e40000000p+1f,
                                    0x1.306dc80000000p+1f,
                                    0x1.836e480000000p-1f,
                                    0x1.836e4c0000000p+0f,
                                    0x1.836e4e0000000p+1f,
                                    0x1.06dc9c0000000p+1f,
                                    0x1.b727000000000p-4f,
                                    0x1.b727200000000p-3f,
                                    0x1.b727200000000p-2f,
                                    0x1.b727200000000p-1f,
                                    0x1.b727200000000p+0f,
                                    0x1.b727220000000p+1f,
                                    0x1.6e4e440000000p+1f,
                                    0x1.b939100000000p+0f,
                                    0x1.b939100000000p+1f,
                                    0x1.7272200000000p+1f,
                                    0x1.c9c8800000000p+0f,
                                    0x1.c9c8820000000p+1f,
                                    0x1.9391040000000p+1f,
                                    0x1.27220a0000000p+1f,
                                    0x1.3910500000000p-1f,
                                    0x1.3910540000000p+0f,
                                    0x1.3910540000000p+1f,
                                    0x1.c882a00000000p-1f,
                                    0x1.c882a40000000p+0f,
                                    0x1.c882a40000000p+1f,
                                    0x1.91054a0000000p+1f,
                                    0x1.220a940000000p+1f,
                                    0x1.1054a00000000p-1f,
                                    0x1.1054a40000000p+0f,
                                    0x1.1054a60000000p+1f,
                                    0x1.054a700000000p-2f,
                                    0x1.054a780000000p-1f,
                                    0x1.054a7c0000000p+0f,
                                    0x1.054a7e0000000p+1f,
                                    0x1.529fc00000000p-4f,
                                    0x1.529fc00000000p-3f,
                                    0x1.529fc00000000p-2f,
                                    0x1.529fc00000000p-1f,
                                    0x1.529fc00000000p+0f,
                                    0x1.529fc20000000p+1f,
                                    0x1.4a7f080000000p+0f,
                                    0x1.4a7f080000000p+1f,
                                    0x1.29fc240000000p+0f,
                                    0x1.29fc260000000p+1f,
                                    0x1.4fe1380000000p-1f,
                                    0x1.4fe1380000000p+0f,
                                    0x1.4fe13a0000000p+1f,
                                    0x1.3f84e80000000p+0f,
                                    0x1.3f84ea0000000p+1f,
                                    0x1.fc27500000000p-1f,
                                    0x1.fc27540000000p+0f,
                                    0x1.fc27560000000p+1f,
                                    0x1.f84eae0000000p+1f,
                                    0x1.f09d5e0000000p+1f,
                                    0x1.e13abe0000000p+1f,
                                    0x1.c2757c0000000p+1f,
                                    0x1.84eafa0000000p+1f,
                                    0x1.09d5f40000000p+1f,
                                    0x1.3abe800000000p-3f,
                                    0x1.3abe800000000p-2f,
                                    0x1.3abe880000000p-1f,
                                    0x1.3abe8c0000000p+0f,
                                    0x1.3abe8e0000000p+1f,
                                    0x1.d5f4780000000p-1f,
                                    0x1.d5f47c0000000p+0f,
                                    0x1.d5f47c0000000p+1f,
                                    0x1.abe8fa0000000p+1f,
                                    0x1.57d1f40000000p+1f,
                                    0x1.5f47d40000000p+0f,
                                    0x1.5f47d40000000p+1f,
                                    0x1.7d1f500000000p+0f,
                                    0x1.7d1f520000000p+1f,
                                    0x1.f47d4c0000000p+0f,
                                    0x1.f47d4c0000000p+1f,
                                    0x1.e8fa9a0000000p+1f,
                                    0x1.d1f5340000000p+1f,
                                    0x1.a3ea680000000p+1f,
                                    0x1.47d4d20000000p+1f,
                                    0x1.1f534c0000000p+0f,
                                    0x1.1f534c0000000p+1f,
                                    0x1.f534d00000000p-2f,
                                    0x1.f534d80000000p-1f,
                                    0x1.f534dc0000000p+0f,
                                    0x1.f534dc0000000p+1f,
                                    0x1.ea69ba0000000p+1f,
                                    0x1.d4d3760000000p+1f,
                                    0x1.a9a6ee0000000p+1f,
                                    0x1.534ddc0000000p+1f,
                                    0x1.4d37700000000p+0f,
                                    0x1.4d37700000000p+1f,
                                    nan};
  static constexpr float p1[256] = {0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0.0f,
                                    0x1.0000000000000p-46f,
                                    0x1.0000000000000p-45f,
                                    0x1.4000000000000p-44f,
                                    0x1.4000000000000p-43f,
                                    0x1.4000000000000p-42f,
                                    0x1.4000000000000p-41f,
                                    0x1.4400000000000p-40f,
                                    0x1.4400000000000p-39f,
                                    0x1.4500000000000p-38f,
                                    0x1.4580000000000p-37f,
                                    0x1.45c0000000000p-36f,
                                    0x1.45e0000000000p-35f,
                                    0x1.45f0000000000p-34f,
                                    0x1.45f0000000000p-33f,
                                    0x1.45f0000000000p-32f,
                                    0x1.45f2000000000p-31f,
                                    0x1.45f3000000000p-30f,
                                    0x1.45f3000000000p-29f,
                                    0x1.45f3000000000p-28f,
                                    0x1.45f3000000000p-27f,
                                    0x1.45f3000000000p-26f,
                                    0x1.45f3000000000p-25f,
                                    0x1.45f3040000000p-24f,
                                    0x1.45f3060000000p-23f,
                                    0x1.17cc180000000p-24f,
                                    0x1.17cc1a0000000p-23f,
                                    0x1.7cc1b00000000p-26f,
                                    0x1.7cc1b00000000p-25f,
                                    0x1.7cc1b40000000p-24f,
                                    0x1.7cc1b60000000p-23f,
                                    0x1.f306dc0000000p-24f,
                                    0x1.f306dc0000000p-23f,
                                    0x1.e60db80000000p-23f,
                                    0x1.cc1b720000000p-23f,
                                    0x1.9836e40000000p-23f,
                                    0x1.306dc80000000p-23f,
                                    0x1.836e480000000p-25f,
                                    0x1.836e4c0000000p-24f,
                                    0x1.836e4e0000000p-23f,
                                    0x1.06dc9c0000000p-23f,
                                    0x1.b727000000000p-28f,
                                    0x1.b727200000000p-27f,
                                    0x1.b727200000000p-26f,
                                    0x1.b727200000000p-25f,
                                    0x1.b727200000000p-24f,
                                    0x1.b727220000000p-23f,
                                    0x1.6e4e440000000p-23f,
                                    0x1.b939100000000p-24f,
                                    0x1.b939100000000p-23f,
                                    0x1.7272200000000p-23f,
                                    0x1.c9c8800000000p-24f,
                                    0x1.c9c8820000000p-23f,
                                    0x1.9391040000000p-23f,
                                    0x1.27220a0000000p-23f,
                                    0x1.3910500000000p-25f,
                                    0x1.3910540000000p-24f,
                                    0x1.3910540000000p-23f,
                                    0x1.c882a00000000p-25f,
                                    0x1.c882a40000000p-24f,
                                    0x1.c882a40000000p-23f,
                                    0x1.91054a0000000p-23f,
                                    0x1.220a940000000p-23f,
                                    0x1.1054a00000000p-25f,
                                    0x1.1054a40000000p-24f,
                                    0x1.1054a60000000p-23f,
                                    0x1.054a700000000p-26f,
                                    0x1.054a780000000p-25f,
                                    0x1.054a7c0000000p-24f,
                                    0x1.054a7e0000000p-23f,
                                    0x1.529fc00000000p-28f,
                                    0x1.529fc00000000p-27f,
                                    0x1.529fc00000000p-26f,
                                    0x1.529fc00000000p-25f,
                                    0x1.529fc00000000p-24f,
                                    0x1.529fc20000000p-23f,
                                    0x1.4a7f080000000p-24f,
                                    0x1.4a7f080000000p-23f,
                                    0x1.29fc240000000p-24f,
                                    0x1.29fc260000000p-23f,
                                    0x1.4fe1380000000p-25f,
                                    0x1.4fe1380000000p-24f,
                                    0x1.4fe13a0000000p-23f,
                                    0x1.3f84e80000000p-24f,
                                    0x1.3f84ea0000000p-23f,
                                    0x1.fc27500000000p-25f,
                                    0x1.fc27540000000p-24f,
                                    0x1.fc27560000000p-23f,
                                    0x1.f84eae0000000p-23f,
                                    0x1.f09d5e0000000p-23f,
                                    0x1.e13abe0000000p-23f,
                                    0x1.c2757c0000000p-23f,
                                    0x1.84eafa0000000p-23f,
                                    0x1.09d5f40000000p-23f,
                                    0x1.3abe800000000p-27f,
                                    0x1.3abe800000000p-26f,
                                    0x1.3abe880000000p-25f,
                                    0x1.3abe8c0000000p-24f,
                                    0x1.3abe8e0000000p-23f,
                                    0x1.d5f4780000000p-25f,
                                    0x1.d5f47c0000000p-24f,
                                    0x1.d5f47c0000000p-23f,
                                    0x1.abe8fa0000000p-23f,
                                    0x1.57d1f40000000p-23f,
                                    0x1.5f47d40000000p-24f,
                                    0x1.5f47d40000000p-23f,
                                    0x1.7d1f500000000p-24f,
                                    0x1.7d1f520000000p-23f,
                                    0x1.f47d4c0000000p-24f,
                                    0x1.f47d4c0000000p-23f,
                                    0x1.e8fa9a0000000p-23f,
                                    0x1.d1f5340000000p-23f,
                                    0x1.a3ea680000000p-23f,
                                    0x1.47d4d20000000p-23f,
                                    0x1.1f534c0000000p-24f,
                                    0x1.1f534c0000000p-23f,
                                    0x1.f534d00000000p-26f,
                                    0x1.f534d80000000p-25f,
                                    0x1.f534dc0000000p-24f,
                                    0x1.f534dc0000000p-23f,
                                    0x1.ea69ba0000000p-23f,
                                    0x1.d4d3760000000p-23f,
                                    0x1.a9a6ee0000000p-23f,
                                    0x1.534ddc0000000p-23f,
                                    0x1.4d37700000000p-24f,
                                    0x1.4d37700000000p-23f,
                                    0x1.34ddc00000000p-24f,
                                    0x1.34ddc00000000p-23f,
                                    0x1.a6ee000000000p-25f,
                                    0x1.a6ee040000000p-24f,
                                    0x1.a6ee060000000p-23f,
                                    0x1.4ddc0c0000000p-23f,
                                    0x1.3770340000000p-24f,
                                    0x1.3770360000000p-23f,
                                    0x1.bb81b00000000p-25f,
                                    0x1.bb81b40000000p-24f,
                                    0x1.bb81b60000000p-23f,
                                    0x1.77036c0000000p-23f,
                                    0x1.dc0db40000000p-24f,
                                    0x1.dc0db60000000p-23f,
                                    0x1.b81b6c0000000p-23f,
                                    0x1.7036d80000000p-23f,
                                    0x1.c0db600000000p-24f,
                                    0x1.c0db620000000p-23f,
                                    0x1.81b6c40000000p-23f,
                                    0x1.036d8a0000000p-23f,
                                    0x1.b6c5000000000p-29f,
                                    0x1.b6c5000000000p-28f,
                                    0x1.b6c5200000000p-27f,
                                    0x1.b6c5200000000p-26f,
                                    nan};
  static constexpr float p2[256] = {0x1.45f3060000000p-51f, 0x1.45f3060000000p-51f,
                                    0x1.45f3060000000p-50f, 0x1.45f3060000000p-49f,
                                    0x1.45f3060000000p-48f, 0x1.45f3060000000p-47f,
                                    0x1.45f3060000000p-46f, 0x1.45f3060000000p-45f,
                                    0x1.45f3060000000p-44f, 0x1.45f3060000000p-43f,
                                    0x1.45f3060000000p-42f, 0x1.45f3060000000p-41f,
                                    0x1.45f3060000000p-40f, 0x1.45f3060000000p-39f,
                                    0x1.45f3060000000p-38f, 0x1.45f3060000000p-37f,
                                    0x1.45f3060000000p-36f, 0x1.45f3060000000p-35f,
                                    0x1.45f3060000000p-34f, 0x1.45f3060000000p-33f,
                                    0x1.45f3060000000p-32f, 0x1.45f3060000000p-31f,
                                    0x1.45f3060000000p-30f, 0x1.45f3060000000p-29f,
                                    0x1.45f3060000000p-28f, 0x1.45f3060000000p-27f,
                                    0x1.45f3060000000p-26f, 0x1.45f3060000000p-25f,
                                    0x1.45f3060000000p-24f, 0x1.45f3060000000p-23f,
                                    0x1.45f3060000000p-22f, 0x1.45f3060000000p-21f,
                                    0x1.45f3060000000p-20f, 0x1.45f3060000000p-19f,
                                    0x1.45f3060000000p-18f, 0x1.45f3060000000p-17f,
                                    0x1.45f3060000000p-16f, 0x1.45f3060000000p-15f,
                                    0x1.45f3060000000p-14f, 0x1.45f3060000000p-13f,
                                    0x1.45f3060000000p-12f, 0x1.45f3060000000p-11f,
                                    0x1.45f3060000000p-10f, 0x1.45f3060000000p-9f,
                                    0x1.45f3060000000p-8f,  0x1.45f3060000000p-7f,
                                    0x1.45f3060000000p-6f,  0x1.45f3060000000p-5f,
                                    0x1.45f3060000000p-4f,  0x1.45f3060000000p-3f,
                                    0x1.45f3060000000p-2f,  0x1.45f3060000000p-1f,
                                    0x1.45f3060000000p+0f,  0x1.45f3060000000p+1f,
                                    0x1.45f3060000000p+2f,  0x1.45f3060000000p+3f,
                                    0x1.45f3060000000p+4f,  0x1.45f3060000000p+5f,
                                    0x1.45f3060000000p+6f,  0x1.45f3060000000p+7f,
                                    0x1.45f3060000000p+8f,  0x1.45f3060000000p+9f,
                                    0x1.45f3060000000p+10f, 0x1.45f3060000000p+11f,
                                    0x1.45f3060000000p+12f, 0x1.45f3060000000p+13f,
                                    0x1.45f3060000000p+14f, 0x1.45f3060000000p+15f,
                                    0x1.45f3060000000p+16f, 0x1.45f3060000000p+17f,
                                    0x1.45f3060000000p+18f, 0x1.45f3060000000p+19f,
                                    0x1.45f3060000000p+20f, 0x1.45f3060000000p+21f,
                                    0x1.45f3060000000p+22f, 0x1.45f3060000000p+23f,
                                    0x1.45f3060000000p+24f, 0x1.45f3060000000p+25f,
                                    0x1.45f3060000000p+26f, 0x1.45f3060000000p+27f,
                                    0x1.45f3060000000p+28f, 0x1.45f3060000000p+29f,
                                    0x1.45f3060000000p+30f, 0x1.45f3060000000p+31f,
                                    0x1.45f3060000000p+32f, 0x1.45f3060000000p+33f,
                                    0x1.45f3060000000p+34f, 0x1.45f3060000000p+35f,
                                    0x1.45f3060000000p+36f, 0x1.45f3060000000p+37f,
                                    0x1.45f3060000000p+38f, 0x1.45f3060000000p+39f,
                                    0x1.45f3060000000p+40f, 0x1.45f3060000000p+41f,
                                    0x1.45f3060000000p+42f, 0x1.45f3060000000p+43f,
                                    0x1.45f3060000000p+44f, 0x1.45f3060000000p+45f,
                                    0x1.45f3060000000p+46f, 0x1.45f3060000000p+47f,
                                    0x1.45f3060000000p+48f, 0x1.45f3060000000p+49f,
                                    0x1.45f3060000000p+50f, 0x1.45f3060000000p+51f,
                                    0x1.45f3060000000p+52f, 0x1.45f3060000000p+53f,
                                    0x1.17cc1a0000000p+52f, 0x1.17cc1a0000000p+53f,
                                    0x1.7cc1b60000000p+50f, 0x1.7cc1b60000000p+51f,
                                    0x1.7cc1b60000000p+52f, 0x1.7cc1b60000000p+53f,
                                    0x1.f306dc0000000p+52f, 0x1.f306dc0000000p+53f,
                                    0x1.e60db80000000p+53f, 0x1.cc1b720000000p+53f,
                                    0x1.9836e40000000p+53f, 0x1.306dc80000000p+53f,
                                    0x1.836e4e0000000p+51f, 0x1.836e4e0000000p+52f,
                                    0x1.836e4e0000000p+53f, 0x1.06dc9c0000000p+53f,
                                    0x1.b727220000000p+48f, 0x1.b727220000000p+49f,
                                    0x1.b727220000000p+50f, 0x1.b727220000000p+51f,
                                    0x1.b727220000000p+52f, 0x1.b727220000000p+53f,
                                    0x1.6e4e440000000p+53f, 0x1.b939100000000p+52f,
                                    0x1.b939100000000p+53f, 0x1.7272200000000p+53f,
                                    0x1.c9c8820000000p+52f, 0x1.c9c8820000000p+53f,
                                    0x1.9391040000000p+53f, 0x1.27220a0000000p+53f,
                                    0x1.3910540000000p+51f, 0x1.3910540000000p+52f,
                                    0x1.3910540000000p+53f, 0x1.c882a40000000p+51f,
                                    0x1.c882a40000000p+52f, 0x1.c882a40000000p+53f,
                                    0x1.91054a0000000p+53f, 0x1.220a940000000p+53f,
                                    0x1.1054a60000000p+51f, 0x1.1054a60000000p+52f,
                                    0x1.1054a60000000p+53f, 0x1.054a7e0000000p+50f,
                                    0x1.054a7e0000000p+51f, 0x1.054a7e0000000p+52f,
                                    0x1.054a7e0000000p+53f, 0x1.529fc20000000p+48f,
                                    0x1.529fc20000000p+49f, 0x1.529fc20000000p+50f,
                                    0x1.529fc20000000p+51f, 0x1.529fc20000000p+52f,
                                    0x1.529fc20000000p+53f, 0x1.4a7f080000000p+52f,
                                    0x1.4a7f080000000p+53f, 0x1.29fc260000000p+52f,
                                    0x1.29fc260000000p+53f, 0x1.4fe13a0000000p+51f,
                                    0x1.4fe13a0000000p+52f, 0x1.4fe13a0000000p+53f,
                                    0x1.3f84ea0000000p+52f, 0x1.3f84ea0000000p+53f,
                                    0x1.fc27560000000p+51f, 0x1.fc27560000000p+52f,
                                    0x1.fc27560000000p+53f, 0x1.f84eae0000000p+53f,
                                    0x1.f09d5e0000000p+53f, 0x1.e13abe0000000p+53f,
                                    0x1.c2757c0000000p+53f, 0x1.84eafa0000000p+53f,
                                    0x1.09d5f40000000p+53f, 0x1.3abe8e0000000p+49f,
                                    0x1.3abe8e0000000p+50f, 0x1.3abe8e0000000p+51f,
                                    0x1.3abe8e0000000p+52f, 0x1.3abe8e0000000p+53f,
                                    0x1.d5f47c0000000p+51f, 0x1.d5f47c0000000p+52f,
                                    0x1.d5f47c0000000p+53f, 0x1.abe8fa0000000p+53f,
                                    0x1.57d1f40000000p+53f, 0x1.5f47d40000000p+52f,
                                    0x1.5f47d40000000p+53f, 0x1.7d1f520000000p+52f,
                                    0x1.7d1f520000000p+53f, 0x1.f47d4c0000000p+52f,
                                    0x1.f47d4c0000000p+53f, 0x1.e8fa9a0000000p+53f,
                                    0x1.d1f5340000000p+53f, 0x1.a3ea680000000p+53f,
                                    0x1.47d4d20000000p+53f, 0x1.1f534c0000000p+52f,
                                    0x1.1f534c0000000p+53f, 0x1.f534dc0000000p+50f,
                                    0x1.f534dc0000000p+51f, 0x1.f534dc0000000p+52f,
                                    0x1.f534dc0000000p+53f, 0x1.ea69ba0000000p+53f,
                                    0x1.d4d3760000000p+53f, 0x1.a9a6ee0000000p+53f,
                                    0x1.534ddc0000000p+53f, 0x1.4d37700000000p+52f,
                                    0x1.4d37700000000p+53f, 0x1.34ddc00000000p+52f,
                                    0x1.34ddc00000000p+53f, 0x1.a6ee060000000p+51f,
                                    0x1.a6ee060000000p+52f, 0x1.a6ee060000000p+53f,
                                    0x1.4ddc0c0000000p+53f, 0x1.3770360000000p+52f,
                                    0x1.3770360000000p+53f, 0x1.bb81b60000000p+51f,
                                    0x1.bb81b60000000p+52f, 0x1.bb81b60000000p+53f,
                                    0x1.77036c0000000p+53f, 0x1.dc0db60000000p+52f,
                                    0x1.dc0db60000000p+53f, 0x1.b81b6c0000000p+53f,
                                    0x1.7036d80000000p+53f, 0x1.c0db620000000p+52f,
                                    0x1.c0db620000000p+53f, 0x1.81b6c40000000p+53f,
                                    0x1.036d8a0000000p+53f, 0x1.b6c52a0000000p+47f,
                                    0x1.b6c52a0000000p+48f, 0x1.b6c52a0000000p+49f,
                                    0x1.b6c52a0000000p+50f, 0x1.b6c52a0000000p+51f,
                                    0x1.b6c52a0000000p+52f, 0x1.b6c52a0000000p+53f,
                                    0x1.6d8a560000000p+53f, 0x1.b629580000000p+52f,
                                    0x1.b629580000000p+53f, 0x1.6c52b20000000p+53f,
                                    0x1.b14acc0000000p+52f, 0x1.b14acc0000000p+53f,
                                    0x1.6295980000000p+53f, 0x1.8a56640000000p+52f,
                                    0x1.8a56640000000p+53f, 0x1.14acc80000000p+53f,
                                    0x1.4acc9e0000000p+50f, 0x1.4acc9e0000000p+51f,
                                    0x1.4acc9e0000000p+52f, 0x1.4acc9e0000000p+53f,
                                    0x1.2b32780000000p+52f, 0x1.2b32780000000p+53f,
                                    0x1.5993c40000000p+51f, 0x1.5993c40000000p+52f,
                                    0x1.5993c40000000p+53f, 0x1.664f100000000p+52f,
                                    0x1.664f100000000p+53f, nan};
  static constexpr float p3[256] = {0x1.b939100000000p-76f, 0x1.b939100000000p-76f,
                                    0x1.b939100000000p-75f, 0x1.b939100000000p-74f,
                                    0x1.b939100000000p-73f, 0x1.b939100000000p-72f,
                                    0x1.b939100000000p-71f, 0x1.b939100000000p-70f,
                                    0x1.b939100000000p-69f, 0x1.b939100000000p-68f,
                                    0x1.b939100000000p-67f, 0x1.b939100000000p-66f,
                                    0x1.b939100000000p-65f, 0x1.b939100000000p-64f,
                                    0x1.b939100000000p-63f, 0x1.b939100000000p-62f,
                                    0x1.b939100000000p-61f, 0x1.b939100000000p-60f,
                                    0x1.b939100000000p-59f, 0x1.b939100000000p-58f,
                                    0x1.b939100000000p-57f, 0x1.b939100000000p-56f,
                                    0x1.b939100000000p-55f, 0x1.b939100000000p-54f,
                                    0x1.b939100000000p-53f, 0x1.b939100000000p-52f,
                                    0x1.b939100000000p-51f, 0x1.b939100000000p-50f,
                                    0x1.b939100000000p-49f, 0x1.b939100000000p-48f,
                                    0x1.b939100000000p-47f, 0x1.b939100000000p-46f,
                                    0x1.b939100000000p-45f, 0x1.b939100000000p-44f,
                                    0x1.b939100000000p-43f, 0x1.b939100000000p-42f,
                                    0x1.b939100000000p-41f, 0x1.b939100000000p-40f,
                                    0x1.b939100000000p-39f, 0x1.b939100000000p-38f,
                                    0x1.b939100000000p-37f, 0x1.b939100000000p-36f,
                                    0x1.b939100000000p-35f, 0x1.b939100000000p-34f,
                                    0x1.b939100000000p-33f, 0x1.b939100000000p-32f,
                                    0x1.b939100000000p-31f, 0x1.b939100000000p-30f,
                                    0x1.b939100000000p-29f, 0x1.b939100000000p-28f,
                                    0x1.b939100000000p-27f, 0x1.b939100000000p-26f,
                                    0x1.b939100000000p-25f, 0x1.b939100000000p-24f,
                                    0x1.b939100000000p-23f, 0x1.b939100000000p-22f,
                                    0x1.b939100000000p-21f, 0x1.b939100000000p-20f,
                                    0x1.b939100000000p-19f, 0x1.b939100000000p-18f,
                                    0x1.b939100000000p-17f, 0x1.b939100000000p-16f,
                                    0x1.b939100000000p-15f, 0x1.b939100000000p-14f,
                                    0x1.b939100000000p-13f, 0x1.b939100000000p-12f,
                                    0x1.b939100000000p-11f, 0x1.b939100000000p-10f,
                                    0x1.b939100000000p-9f,  0x1.b939100000000p-8f,
                                    0x1.b939100000000p-7f,  0x1.b939100000000p-6f,
                                    0x1.b939100000000p-5f,  0x1.b939100000000p-4f,
                                    0x1.b939100000000p-3f,  0x1.b939100000000p-2f,
                                    0x1.b939100000000p-1f,  0x1.b939100000000p+0f,
                                    0x1.b939100000000p+1f,  0x1.b939100000000p+2f,
                                    0x1.b939100000000p+3f,  0x1.b939100000000p+4f,
                                    0x1.b939100000000p+5f,  0x1.b939100000000p+6f,
                                    0x1.b939100000000p+7f,  0x1.b939100000000p+8f,
                                    0x1.b939100000000p+9f,  0x1.b939100000000p+10f,
                                    0x1.b939100000000p+11f, 0x1.b939100000000p+12f,
                                    0x1.b939100000000p+13f, 0x1.b939100000000p+14f,
                                    0x1.b939100000000p+15f, 0x1.b939100000000p+16f,
                                    0x1.b939100000000p+17f, 0x1.b939100000000p+18f,
                                    0x1.b939100000000p+19f, 0x1.b939100000000p+20f,
                                    0x1.b939100000000p+21f, 0x1.b939100000000p+22f,
                                    0x1.b939100000000p+23f, 0x1.b939100000000p+24f,
                                    0x1.b939100000000p+25f, 0x1.b939100000000p+26f,
                                    0x1.b939100000000p+27f, 0x1.b939100000000p+28f,
                                    0x1.7272200000000p+28f, 0x1.7272200000000p+29f,
                                    0x1.27220a0000000p+26f, 0x1.27220a0000000p+27f,
                                    0x1.27220a0000000p+28f, 0x1.27220a0000000p+29f,
                                    0x1.3910540000000p+27f, 0x1.3910540000000p+28f,
                                    0x1.3910540000000p+29f, 0x1.c882a60000000p+27f,
                                    0x1.c882a60000000p+28f, 0x1.c882a60000000p+29f,
                                    0x1.1054a80000000p+25f, 0x1.1054a80000000p+26f,
                                    0x1.1054a80000000p+27f, 0x1.1054a80000000p+28f,
                                    0x1.529fc20000000p+19f, 0x1.529fc20000000p+20f,
                                    0x1.529fc20000000p+21f, 0x1.529fc20000000p+22f,
                                    0x1.529fc20000000p+23f, 0x1.529fc20000000p+24f,
                                    0x1.529fc20000000p+25f, 0x1.529fc20000000p+26f,
                                    0x1.529fc20000000p+27f, 0x1.529fc20000000p+28f,
                                    0x1.4a7f0a0000000p+27f, 0x1.4a7f0a0000000p+28f,
                                    0x1.4a7f0a0000000p+29f, 0x1.29fc280000000p+28f,
                                    0x1.4fe13a0000000p+26f, 0x1.4fe13a0000000p+27f,
                                    0x1.4fe13a0000000p+28f, 0x1.3f84ea0000000p+27f,
                                    0x1.3f84ea0000000p+28f, 0x1.3f84ea0000000p+29f,
                                    0x1.fc27580000000p+27f, 0x1.fc27580000000p+28f,
                                    0x1.f09d600000000p+27f, 0x1.f09d600000000p+28f,
                                    0x1.f09d600000000p+29f, 0x1.09d5f40000000p+26f,
                                    0x1.09d5f40000000p+27f, 0x1.09d5f40000000p+28f,
                                    0x1.09d5f40000000p+29f, 0x1.d5f47e0000000p+22f,
                                    0x1.d5f47e0000000p+23f, 0x1.d5f47e0000000p+24f,
                                    0x1.d5f47e0000000p+25f, 0x1.d5f47e0000000p+26f,
                                    0x1.d5f47e0000000p+27f, 0x1.d5f47e0000000p+28f,
                                    0x1.d5f47e0000000p+29f, 0x1.57d1f60000000p+28f,
                                    0x1.57d1f60000000p+29f, 0x1.7d1f540000000p+26f,
                                    0x1.7d1f540000000p+27f, 0x1.7d1f540000000p+28f,
                                    0x1.f47d4e0000000p+27f, 0x1.f47d4e0000000p+28f,
                                    0x1.d1f5340000000p+27f, 0x1.d1f5340000000p+28f,
                                    0x1.d1f5340000000p+29f, 0x1.a3ea6a0000000p+29f,
                                    0x1.47d4d40000000p+29f, 0x1.1f534e0000000p+28f,
                                    0x1.1f534e0000000p+29f, 0x1.f534de0000000p+26f,
                                    0x1.f534de0000000p+27f, 0x1.a9a6ee0000000p+25f,
                                    0x1.a9a6ee0000000p+26f, 0x1.a9a6ee0000000p+27f,
                                    0x1.a9a6ee0000000p+28f, 0x1.a9a6ee0000000p+29f,
                                    0x1.4d37700000000p+27f, 0x1.4d37700000000p+28f,
                                    0x1.4d37700000000p+29f, 0x1.34ddc00000000p+28f,
                                    0x1.34ddc00000000p+29f, 0x1.a6ee060000000p+27f,
                                    0x1.a6ee060000000p+28f, 0x1.4ddc0e0000000p+28f,
                                    0x1.4ddc0e0000000p+29f, 0x1.3770360000000p+28f,
                                    0x1.3770360000000p+29f, 0x1.bb81b60000000p+27f,
                                    0x1.bb81b60000000p+28f, 0x1.bb81b60000000p+29f,
                                    0x1.77036e0000000p+29f, 0x1.dc0db60000000p+28f,
                                    0x1.dc0db60000000p+29f, 0x1.c0db620000000p+26f,
                                    0x1.c0db620000000p+27f, 0x1.c0db620000000p+28f,
                                    0x1.c0db620000000p+29f, 0x1.81b6c60000000p+29f,
                                    0x1.036d8a0000000p+29f, 0x1.b6c52c0000000p+23f,
                                    0x1.b6c52c0000000p+24f, 0x1.b6c52c0000000p+25f,
                                    0x1.b6c52c0000000p+26f, 0x1.b6c52c0000000p+27f,
                                    0x1.b6c52c0000000p+28f, 0x1.b6295a0000000p+26f,
                                    0x1.b6295a0000000p+27f, 0x1.b6295a0000000p+28f,
                                    0x1.b6295a0000000p+29f, 0x1.b14acc0000000p+27f,
                                    0x1.b14acc0000000p+28f, 0x1.8a56640000000p+26f,
                                    0x1.8a56640000000p+27f, 0x1.8a56640000000p+28f,
                                    0x1.8a56640000000p+29f, 0x1.4acc9e0000000p+25f,
                                    0x1.4acc9e0000000p+26f, 0x1.4acc9e0000000p+27f,
                                    0x1.4acc9e0000000p+28f, 0x1.2b32780000000p+27f,
                                    0x1.2b32780000000p+28f, 0x1.2b32780000000p+29f,
                                    0x1.5993c40000000p+27f, 0x1.3278880000000p+23f,
                                    0x1.3278880000000p+24f, 0x1.3278880000000p+25f,
                                    0x1.3278880000000p+26f, 0x1.3278880000000p+27f,
                                    0x1.3278880000000p+28f, 0x1.3278880000000p+29f,
                                    0x1.93c43a0000000p+27f, 0x1.93c43a0000000p+28f,
                                    0x1.93c43a0000000p+29f, 0x1.2788720000000p+29f,
                                    0x1.3c43900000000p+27f, 0x1.3c43900000000p+28f,
                                    0x1.3c43900000000p+29f, 0x1.e21c820000000p+27f,
                                    0x1.e21c820000000p+28f, 0x1.e21c820000000p+29f,
                                    0x1.0e41080000000p+23f, 0x1.0e41080000000p+24f,
                                    0x1.0e41080000000p+25f, 0x1.0e41080000000p+26f,
                                    0x1.0e41080000000p+27f, 0x1.0e41080000000p+28f,
                                    0x1.c821000000000p+24f, 0x1.c821000000000p+25f,
                                    0x1.c821000000000p+26f, 0x1.c821000000000p+27f,
                                    0x1.c821000000000p+28f, nan};
};

/// sin(x/2) and cos(x/2) in double for every float x, with no branch and no library call
/// (so a loop of them vectorizes). x = m · 2^e exactly (m a 24-bit integer), and x/π mod 4
/// = m · ((2^e/π) mod 4) is summed from the parts in half_turn_table, each integer part
/// removed exactly (a Payne-Hanek reduction): the fraction f = x/π − k is within 2^−71 of
/// exact, and for a float x with k ≠ 0, |f| ≥ 2^−29.86 (an exhaustive search over all
/// floats; the worst is x = 16367173 · 2^73), so the reduced half angle f·π/2 has at worst a
/// relative error of 2^−41. Then the double polynomials. Measured against long double over
/// random bit patterns, every exponent and the neighbours of multiples of π: within 0.88 ε
/// of double (absolute; tests/test_trig.cpp). ±0 keeps its sign in sin; ±∞, NaN give NaN.
ORIENT_DETAIL_ALWAYS_INLINE sin_cos<double> half_sincos_exact(float x) noexcept {
  using tab = half_turn_table;
  std::uint32_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  const std::uint32_t b = (bits >> 23) & 0xffu;
  const std::uint32_t mantissa = (bits & 0x7fffffu) | (b != 0 ? 0x800000u : 0u);
  const double m = static_cast<double>(static_cast<std::int32_t>(mantissa));
  constexpr double magic = trig_poly<double>::round_magic;
  const double t0 = m * double(tab::p0[b]);  // < 2^26, exact
  const double r0 = t0 + magic;
  const double k0 = r0 - magic;
  const double t1 = (t0 - k0) + m * double(tab::p1[b]);  // exact: on the grid of 2^−46, < 5
  const double r1 = t1 + magic;
  const double k1 = r1 - magic;
  const double low = (m * double(tab::p2[b]) + m * double(tab::p3[b])) * 0x1p-100;
  const double f = (t1 - k1) + low;  // x/π − (k0 + k1), in [−1/2, 1/2]
  // k0 + k1 mod 4 from the low bits of the rounded sums (no conversion of a NaN to int).
  std::uint64_t b0, b1;
  std::memcpy(&b0, &r0, sizeof b0);
  std::memcpy(&b1, &r1, sizeof b1);
  const int quadrant = static_cast<int>((b0 + b1) & 3u);
  const sin_cos<double> h = sincos_quadrant(f * 1.57079632679489661923132169163975144, quadrant);
  return {(bits >> 31) != 0 ? -h.s : h.s, h.c};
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
