// The polynomial atan2 and sincos of orient/detail/trig.hpp (used by the Euler
// conversions): worst error over the whole domain against long double, in units of ε.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <iostream>
#include <limits>
#include <orient/detail/atan2_lanes.hpp>
#include <orient/detail/trig.hpp>
#include <type_traits>
#include <vector>

#include "support/approx.hpp"
#include "support/random.hpp"

namespace {

using orient_test::ulps;

template <class T>
class Trig : public ::testing::Test {};
TYPED_TEST_SUITE(Trig, orient_test::float_types, );

// Stated bounds: atan2 within 2 ε relative to the result (every result is an angle of size
// at least the reduced one), sin and cos within 1.5 ε absolute.
template <class T>
long double atan2_bound() {
  return 2.0L * orient_test::fast_math_slack;
}
template <class T>
long double sincos_bound() {
  return 1.5L;
}

TYPED_TEST(Trig, Atan2WholeDomain) {
  using T = TypeParam;
#if defined(ORIENT_TEST_FAST_MATH)
  // long double is std::atan2 itself, which -ffast-math replaces by the x87 instruction;
  // the relative errors near zero results are then not measurable here.
  if (std::is_same_v<T, long double>) GTEST_SKIP() << "std::atan2 under -ffast-math";
#endif
  using L = long double;
  orient_test::rng<T> r(81);
  L worst = 0;
  const auto check = [&](T y, T x) {
    const L ref = std::atan2(L(y), L(x));
    const L got = orient::detail::atan2(y, x);
    // Relative error in units of ε (the result's own ulp scale).
    const L e = ref == 0
                    ? std::fabs(got) / std::numeric_limits<T>::denorm_min()
                    : std::fabs(got - ref) / (std::fabs(ref) * std::numeric_limits<T>::epsilon());
    worst = std::fmax(worst, e);
    return e;
  };
  // Every direction, finely, at many scales.
  const int n = 40000;
  for (int i = 0; i <= n; ++i) {
    const L t =
        -3.141592653589793238462643383279502884L + 6.283185307179586476925286766559005768L * i / n;
    for (L scale : {1e-30L, 1e-3L, 1.0L, 7.5L, 1e20L}) {
      const T y = static_cast<T>(scale * std::sin(t)), x = static_cast<T>(scale * std::cos(t));
      ASSERT_LE(check(y, x), atan2_bound<T>())
          << static_cast<double>(y) << ", " << static_cast<double>(x);
    }
  }
  // Tiny ratios (results near 0 and near ±π/2, ±π).
  for (int i = 0; i < 20000; ++i) {
    const T big = r.uniform(T(0.5), T(2)), small = big * std::pow(T(10), -r.uniform(T(0), T(30)));
    for (T sy : {T(1), T(-1)})
      for (T sx : {T(1), T(-1)}) {
        ASSERT_LE(check(sy * small, sx * big), atan2_bound<T>());
        ASSERT_LE(check(sy * big, sx * small), atan2_bound<T>());
      }
  }
  // The special values of std::atan2.
  for (T y : {T(0), -T(0), T(1), T(-1)})
    for (T x : {T(0), -T(0), T(1), T(-1)}) {
      const T got = orient::detail::atan2(y, x), ref = std::atan2(y, x);
      EXPECT_TRUE(orient_test::near(got, ref, ulps<T>(1)))
          << static_cast<double>(y) << ", " << static_cast<double>(x);
      EXPECT_EQ(std::signbit(got), std::signbit(ref));
    }
  if (!ORIENT_DETAIL_FINITE_MATH) {  // -ffinite-math-only assumes there is no NaN
    EXPECT_TRUE(std::isnan(orient::detail::atan2(std::numeric_limits<T>::quiet_NaN(), T(1))));
    EXPECT_TRUE(std::isnan(orient::detail::atan2(T(1), std::numeric_limits<T>::quiet_NaN())));
  }
  std::cout << "[measured] atan2 worst error: " << static_cast<double>(worst)
            << " eps (relative)\n";
}

#if ORIENT_DETAIL_SSE2_LANES
// The SSE2 lanes of atan2 (to_euler's three at once): the scalar atan2's bits, signs of
// zeros and NaN included, in builds without fused multiply-adds; with them (where the
// scalar code's steps may be contracted), within the same 2 ε of long double. Every
// direction at many scales, tiny and huge ratios, and the special values with subnormals,
// the largest floats, infinities and NaN.
TEST(TrigLanes, Atan2IsTheScalarAtan2) {
  orient_test::rng<float> r(82);
  std::vector<float> ys, xs;
  for (int i = 0; i <= 40000; ++i) {
    const long double t = -3.141592653589793238462643383279502884L +
                          6.283185307179586476925286766559005768L * i / 40000;
    for (long double scale : {1e-30L, 1e-3L, 1.0L, 7.5L, 1e20L}) {
      ys.push_back(static_cast<float>(scale * std::sin(t)));
      xs.push_back(static_cast<float>(scale * std::cos(t)));
    }
  }
  for (int i = 0; i < 20000; ++i) {
    const float big = r.uniform(0.5f, 2.0f), small = big * std::pow(10.0f, -r.uniform(0.0f, 30.0f));
    ys.insert(ys.end(), {small, -small, big, -big});
    xs.insert(xs.end(), {-big, big, small, -small});
  }
  const float inf = std::numeric_limits<float>::infinity(),
              nan = std::numeric_limits<float>::quiet_NaN();
  const float sub = std::numeric_limits<float>::denorm_min(),
              half_min = std::numeric_limits<float>::min() / 2,
              max = std::numeric_limits<float>::max();
  const std::vector<float> special = {0.0f,      -0.0f, 1.0f, -1.0f, sub,  -sub, half_min,
                                      -half_min, max,   -max, inf,   -inf, nan};
  for (float y : special)
    for (float x : special) ys.push_back(y), xs.push_back(x);
  while (ys.size() % 4 != 0) ys.push_back(1.0f), xs.push_back(1.0f);
  long double worst = 0;
  for (std::size_t i = 0; i < ys.size(); i += 4) {
    alignas(16) float got[4];
    _mm_store_ps(got, orient::detail::atan2_lanes(_mm_loadu_ps(&ys[i]), _mm_loadu_ps(&xs[i])));
    for (std::size_t j = 0; j < 4; ++j) {
      const float y = ys[i + j], x = xs[i + j], scalar = orient::detail::atan2(y, x);
#if !defined(__FMA__)
      ASSERT_TRUE(orient_test::same_value(got[j], scalar)) << y << ", " << x;
#else
      ASSERT_EQ(std::isnan(got[j]), std::isnan(scalar)) << y << ", " << x;
#endif
      if (std::isnan(y) || std::isnan(x)) {
        ASSERT_TRUE(std::isnan(got[j])) << y << ", " << x;
      } else if (std::isfinite(y) && std::isfinite(x)) {
        const long double ref =
            std::atan2(static_cast<long double>(y), static_cast<long double>(x));
        // Relative in units of ε; for results below the normal range, in units of the
        // smallest subnormal (the same scale at the boundary).
        const long double e =
            std::fabs(got[j] - ref) /
            std::fmax(std::fabs(ref) * std::numeric_limits<float>::epsilon(),
                      static_cast<long double>(std::numeric_limits<float>::denorm_min()));
        worst = std::fmax(worst, e);
        ASSERT_LE(e, atan2_bound<float>()) << y << ", " << x;
        if (y == 0) {
          ASSERT_EQ(std::signbit(got[j]), std::signbit(y)) << y << ", " << x;
        }
      }
    }
  }
  std::cout << "[measured] atan2 lanes worst error: " << static_cast<double>(worst) << " eps\n";
}
#endif

TYPED_TEST(Trig, SinCosWholeDomain) {
  using T = TypeParam;
  using L = long double;
  L worst = 0;
  const auto check = [&](T x) {
    const auto [s, c] = orient::detail::sincos(x);
    const L es = std::fabs(L(s) - std::sin(L(x))), ec = std::fabs(L(c) - std::cos(L(x)));
    const L e = std::fmax(es, ec) / std::numeric_limits<T>::epsilon();
    worst = std::fmax(worst, e);
    return e;
  };
  const int n = 100000;
  for (int i = -n; i <= n; ++i) {
    ASSERT_LE(check(static_cast<T>(L(i) * 1e-5L * 3.14159265358979323846L)), sincos_bound<T>())
        << i;  // [−4π, 4π]
    ASSERT_LE(check(static_cast<T>(L(i) * 0.05L)), sincos_bound<T>())
        << i;  // up to the reduction limit
  }
  // Near the multiples of π/2, where the reduction cancels.
  for (int k = -2000; k <= 2000; ++k) {
    const T x = static_cast<T>(L(k) * 1.57079632679489661923132169163975144L);
    for (T d : {T(0), std::nextafter(x, T(1e9)) - x, std::nextafter(x, T(-1e9)) - x})
      ASSERT_LE(check(x + d), sincos_bound<T>()) << k;
  }
  // Beyond the reduction limit, NaN and infinity: the standard functions. (Under
  // -ffast-math the long double reference takes the x87 fsin, whose range ends at 2^63.)
  if (!ORIENT_DETAIL_FINITE_MATH) {
    for (T x : {T(1e6), T(-3e7), std::numeric_limits<T>::max()}) ASSERT_LE(check(x), 1.0L);
  }
  if (ORIENT_DETAIL_FINITE_MATH) return;  // -ffinite-math-only assumes there is no NaN
  const auto nan = orient::detail::sincos(std::numeric_limits<T>::quiet_NaN());
  EXPECT_TRUE(std::isnan(nan.s) && std::isnan(nan.c));
  const auto inf = orient::detail::sincos(std::numeric_limits<T>::infinity());
  EXPECT_TRUE(std::isnan(inf.s) && std::isnan(inf.c));
  const auto zero = orient::detail::sincos(-T(0));
  EXPECT_TRUE(std::signbit(zero.s));
  EXPECT_EQ(zero.c, T(1));
  std::cout << "[measured] sincos worst error: " << static_cast<double>(worst)
            << " eps (absolute)\n";
}

// sqrt_nonneg (the square-root instruction where platform.hpp allows it) is std::sqrt's
// value for every non-negative x, over random bit patterns covering every exponent
// (subnormals included), the powers of two and their neighbours, ±0, +∞ and NaN.
TYPED_TEST(Trig, SqrtNonnegIsStdSqrt) {
  using T = TypeParam;
  const auto same = [](T a, T b) { return a == b || (std::isnan(a) && std::isnan(b)); };
  if constexpr (std::is_same_v<T, float> || std::is_same_v<T, double>) {
    using U = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;
    const U finite_end = sizeof(T) == 4 ? U(0x7f800000u) : U(0x7ff0000000000000u);
    orient_test::rng<T> r(83);
    for (int i = 0; i < 400000; ++i) {
      const U bits = static_cast<U>(r.engine()()) % finite_end;  // every non-negative finite
      T x;
      std::memcpy(&x, &bits, sizeof x);
      ASSERT_TRUE(same(orient::detail::sqrt_nonneg(x), std::sqrt(x))) << static_cast<double>(x);
    }
  }
  // Counted by exponent: under -ffast-math "x < infinity" is folded to true, and the
  // subnormals are flushed to zero (so doubling denorm_min stays 0).
  constexpr int lowest = std::numeric_limits<T>::min_exponent - std::numeric_limits<T>::digits;
  for (int e = lowest; e < std::numeric_limits<T>::max_exponent; ++e) {
    const T x = std::ldexp(T(1), e);
    for (T y : {x, std::nextafter(x, T(0)), std::nextafter(x, T(1e30))}) {
      ASSERT_TRUE(same(orient::detail::sqrt_nonneg(y), std::sqrt(y))) << static_cast<double>(y);
    }
  }
  EXPECT_EQ(orient::detail::sqrt_nonneg(T(0)), T(0));
  EXPECT_TRUE(std::signbit(orient::detail::sqrt_nonneg(-T(0))));
  EXPECT_EQ(orient::detail::sqrt_nonneg(std::numeric_limits<T>::infinity()),
            std::numeric_limits<T>::infinity());
  if (!ORIENT_DETAIL_FINITE_MATH) {
    EXPECT_TRUE(std::isnan(orient::detail::sqrt_nonneg(std::numeric_limits<T>::quiet_NaN())));
  }
}

/// The polynomials themselves (detail::trig_poly, coefficients as stored in T) against
/// their functions in long double over the whole reduced intervals, as relative errors:
/// atan(r)/r for r in [0, tan(π/8)], sin(x)/x and cos x for x in [0, π/4], all in the
/// square. trig.hpp documents these bounds.
TYPED_TEST(Trig, PolynomialsMeetTheirBounds) {
  using T = TypeParam;
  if constexpr (!orient::detail::has_trig_poly<T>) {
    GTEST_SKIP() << "long double uses the standard functions";
  } else {
    using L = long double;
    using P = orient::detail::trig_poly<T>;
    const L tan_eighth_pi = 0.414213562373095048801688724209698L;
    const L quarter_pi = 0.785398163397448309615660845819875721L;
    L e_atan = 0, e_sin = 0, e_cos = 0;
    const int n = 50000;
    for (int i = 0; i <= n; ++i) {
      const L r = tan_eighth_pi * L(i) / n, x = quarter_pi * L(i) / n;
      const L atan_r = i == 0 ? L(1) : std::atan(r) / r, sinc_x = i == 0 ? L(1) : std::sin(x) / x;
      e_atan = std::fmax(
          e_atan, std::fabs(orient_test::horner_highest_first(P::atan_c, r * r) / atan_r - 1));
      e_sin = std::fmax(e_sin,
                        std::fabs(orient_test::horner_highest_first(P::sin_c, x * x) / sinc_x - 1));
      e_cos = std::fmax(
          e_cos, std::fabs(orient_test::horner_highest_first(P::cos_c, x * x) / std::cos(x) - 1));
    }
    const bool low = sizeof(T) == sizeof(float);
    EXPECT_LE(e_atan, low ? 1.4e-9L : 5.7e-18L);
    EXPECT_LE(e_sin, low ? 6.8e-9L : 6.8e-18L);
    EXPECT_LE(e_cos, low ? 4.1e-9L : 5.2e-17L);
    EXPECT_GT(e_atan * e_sin * e_cos, 0.0L);  // not exact: the check can fail
    std::cout << "[measured] trig polynomials <" << (low ? "float" : "double") << ">: atan "
              << static_cast<double>(e_atan) << ", sin " << static_cast<double>(e_sin) << ", cos "
              << static_cast<double>(e_cos) << " (relative)\n";
  }
}

}  // namespace
