// Angle wrap and angle interpolation (orient/angle.hpp; lecture 08-22 to 08-27).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <orient/angle.hpp>
#include <random>

#include "support/approx.hpp"
#include "support/random.hpp"

namespace {

using orient::delta_angle;
using orient::delta_angle_deg;
using orient::lerp_angle;
using orient::lerp_angle_deg;
using orient::move_towards_angle;
using orient::pi_v;
using orient::two_pi_v;
using orient::wrap_deg;
using orient::wrap_rad;

template <class T>
class Angle : public ::testing::Test {};
TYPED_TEST_SUITE(Angle, orient_test::float_types);

/// An independent exact reference for wrap_deg of a float or double x: the literal formula
/// x − 360⌊(x + 180)/360⌋ in long double where that is exact (|x| < 2^52: x + 180 and the
/// final difference fit in 64 bits, and the quotient cannot round across an integer), and
/// integer arithmetic modulo 360 for larger x, which are integers m·2^e.
long double wrap_deg_reference(long double x) {
  if (std::fabs(x) < 4503599627370496.0L) {  // 2^52
    return x - 360.0L * std::floor((x + 180.0L) / 360.0L);
  }
  int e = 0;
  const long double f = std::frexp(std::fabs(x), &e);      // |x| = f·2^e, f in [0.5, 1)
  auto m = static_cast<std::uint64_t>(std::ldexp(f, 64));  // exact: ≤ 53 bits
  e -= 64;                                                 // |x| = m·2^e
  while (e < 0) {  // |x| ≥ 2^52 is an integer: m has at least −e trailing zero bits
    m >>= 1;
    ++e;
  }
  std::uint64_t p = 1;  // 2^e mod 360
  for (int i = 0; i < e; ++i) p = (p * 2) % 360;
  long double r = static_cast<long double>((m % 360) * p % 360);  // |x| mod 360, exact
  if (x < 0 && r != 0) r = 360.0L - r;                            // x mod 360 in [0, 360)
  return r >= 180.0L ? r - 360.0L : r;
}

// ---- the lecture's cases (08-24 to 08-27) ----

TYPED_TEST(Angle, LectureFortyFiveToFourNinetyFiveMovesNinety) {
  using T = TypeParam;
  // The naive Θ1 − Θ0 is 450° (08-24); the wrapped turn is +90° (08-25 says 45°, a slip).
  EXPECT_EQ(delta_angle_deg(T(45), T(495)), T(90));
  for (const T t : {T(0), T(0.25), T(0.5), T(1)}) {
    EXPECT_EQ(lerp_angle_deg(T(45), T(495), t), T(45) + T(90) * t) << "t = " << t;
  }
}

TYPED_TEST(Angle, LectureOneSeventyToMinusOneSeventyMovesPlusTwenty) {
  using T = TypeParam;
  // The naive Θt = 170 − 340t (08-26) spins the long way; wrapped it is 170 + 20t (08-27).
  EXPECT_EQ(delta_angle_deg(T(170), T(-170)), T(20));
  EXPECT_EQ(delta_angle_deg(T(-170), T(170)), T(-20));
  EXPECT_EQ(lerp_angle_deg(T(170), T(-170), T(0.5)), T(180));
  EXPECT_EQ(lerp_angle_deg(T(170), T(-170), T(1)), T(190));  // not wrapped again
  const T tol = orient_test::ulps(T(16));
  EXPECT_TRUE(orient_test::near(delta_angle(orient::radians(T(170)), orient::radians(T(-170))),
                                orient::radians(T(20)), tol));
  EXPECT_TRUE(orient_test::near(lerp_angle(orient::radians(T(45)), orient::radians(T(495)), T(0.5)),
                                orient::radians(T(90)), tol * T(8)));
}

// ---- wrap_deg: exact ----

TYPED_TEST(Angle, WrapDegSpecialValues) {
  using T = TypeParam;
  EXPECT_EQ(wrap_deg(T(180)), T(-180));
  EXPECT_EQ(wrap_deg(T(-180)), T(-180));
  EXPECT_EQ(wrap_deg(T(540)), T(-180));
  EXPECT_EQ(wrap_deg(T(-540)), T(-180));
  EXPECT_EQ(wrap_deg(T(360)), T(0));
  EXPECT_EQ(wrap_deg(T(179.5)), T(179.5));
  EXPECT_EQ(wrap_deg(T(-179.5)), T(-179.5));
  EXPECT_EQ(wrap_deg(T(190)), T(-170));
  EXPECT_EQ(wrap_deg(T(0)), T(0));
  const T tiny = std::numeric_limits<T>::min();
  const T denorm = std::numeric_limits<T>::denorm_min();
  EXPECT_EQ(wrap_deg(tiny), tiny);
  EXPECT_EQ(wrap_deg(-tiny), -tiny);
  EXPECT_EQ(wrap_deg(denorm), denorm);
  EXPECT_EQ(wrap_deg(T(1e-30)), T(1e-30));
  if constexpr (sizeof(T) >= sizeof(double)) {
    EXPECT_EQ(wrap_deg(T(1e-300)), T(1e-300));
  }
  EXPECT_TRUE(std::isnan(wrap_deg(std::numeric_limits<T>::quiet_NaN())));
  EXPECT_TRUE(std::isnan(wrap_deg(std::numeric_limits<T>::infinity())));
  EXPECT_TRUE(std::isnan(wrap_deg(-std::numeric_limits<T>::infinity())));
}

TYPED_TEST(Angle, WrapDegIsExactForLargeInputs) {
  using T = TypeParam;
  if constexpr (sizeof(T) > sizeof(double)) {
    GTEST_SKIP() << "the independent reference handles float and double inputs";
  } else {
    for (const T x : {T(1e7), T(-1e7), T(1e7) + T(0.5), T(123456789), T(1e16), T(1e30), T(-1e30),
                      std::numeric_limits<T>::max(), -std::numeric_limits<T>::max(),
                      std::nextafter(T(180), T(0)), std::nextafter(T(-180), T(0)),
                      std::nextafter(T(-180), T(-200))}) {
      const long double ref = wrap_deg_reference(x);
      ASSERT_EQ(static_cast<long double>(static_cast<T>(ref)), ref) << "reference not exact";
      EXPECT_EQ(wrap_deg(x), static_cast<T>(ref)) << "x = " << orient_test::show(x);
    }
  }
}

TYPED_TEST(Angle, WrapDegMatchesExactReferenceAtEveryMagnitude) {
  using T = TypeParam;
  if constexpr (sizeof(T) > sizeof(double)) {
    GTEST_SKIP() << "the independent reference handles float and double inputs";
  } else {
    orient_test::rng<double> r(401);
    const int max_exp = std::numeric_limits<T>::max_exponent - 1;
    for (int i = 0; i < 20000; ++i) {
      const T x = static_cast<T>(
          std::ldexp(r.uniform(-1.0, 1.0), static_cast<int>(r.uniform(-30.0, double(max_exp)))));
      const T w = wrap_deg(x);
      ASSERT_EQ(w, static_cast<T>(wrap_deg_reference(x))) << "x = " << orient_test::show(x);
      ASSERT_GE(w, T(-180));
      ASSERT_LT(w, T(180));
      ASSERT_EQ(wrap_deg(w), w) << "idempotent";
    }
  }
}

// ---- wrap_rad ----

TYPED_TEST(Angle, WrapRadRangeAndEnds) {
  using T = TypeParam;
  EXPECT_EQ(wrap_rad(pi_v<T>), -pi_v<T>);
  EXPECT_EQ(wrap_rad(-pi_v<T>), -pi_v<T>);
  EXPECT_EQ(wrap_rad(T(1)), T(1));
  EXPECT_EQ(wrap_rad(T(-3)), T(-3));
  EXPECT_EQ(wrap_rad(std::numeric_limits<T>::denorm_min()), std::numeric_limits<T>::denorm_min());
  EXPECT_TRUE(std::isnan(wrap_rad(std::numeric_limits<T>::quiet_NaN())));
  EXPECT_TRUE(std::isnan(wrap_rad(std::numeric_limits<T>::infinity())));
  orient_test::rng<T> r(402);
  for (int i = 0; i < 20000; ++i) {
    const T x = std::ldexp(r.uniform(T(-1), T(1)), static_cast<int>(r.uniform(T(-20), T(60))));
    const T w = wrap_rad(x);
    ASSERT_GE(w, -pi_v<T>) << orient_test::show(x);
    ASSERT_LT(w, pi_v<T>) << orient_test::show(x);
    ASSERT_EQ(wrap_rad(w), w) << "idempotent";
  }
}

TYPED_TEST(Angle, WrapRadIsTheExactReductionByTwoPiV) {
  using T = TypeParam;
  if constexpr (sizeof(T) > sizeof(double)) {
    GTEST_SKIP() << "no wider type to check long double in";
  } else {
    // x − k·P in long double is exact here: float x up to 1e6 has k < 2^18, and k·P needs
    // 18 + 24 bits; double x up to 1e3 has k < 2^8, 8 + 53 bits; both fit in 64.
    const long double P = two_pi_v<T>;
    orient_test::rng<T> r(403);
    const T range = sizeof(T) == sizeof(float) ? T(1e6) : T(1e3);
    for (int i = 0; i < 20000; ++i) {
      const T x = r.uniform(-range, range);
      const long double k = std::floor((static_cast<long double>(x) + P / 2) / P);
      const long double ref = static_cast<long double>(x) - k * P;
      ASSERT_EQ(static_cast<long double>(static_cast<T>(ref)), ref) << "reference not exact";
      ASSERT_EQ(wrap_rad(x), static_cast<T>(ref)) << orient_test::show(x);
    }
  }
}

TYPED_TEST(Angle, WrapRadErrorAgainstTrueTwoPiIsAsDocumented) {
  using T = TypeParam;
  // Documented: |wrap_rad(x) − (x mod true 2π)| ≲ |x|·2.8e-8 (float), |x|·3.9e-17 (double).
  const long double per_unit = sizeof(T) == sizeof(float) ? 2.8e-8L : 3.9e-17L;
  if constexpr (sizeof(T) > sizeof(double)) {
    GTEST_SKIP() << "no wider reference type";
  } else {
    constexpr long double two_pi = 6.283185307179586476925286766559005768L;
    for (const T x : {T(1e3), T(-1e3), T(12345.678), T(1e5), T(7e5)}) {
      long double ref = std::fmod(static_cast<long double>(x), two_pi);
      if (ref >= two_pi / 2) ref -= two_pi;
      if (ref < -two_pi / 2) ref += two_pi;
      const long double e = std::fabs(static_cast<long double>(wrap_rad(x)) - ref);
      EXPECT_LE(e, std::fabs(static_cast<long double>(x)) * per_unit +
                       std::numeric_limits<T>::epsilon() * 4)
          << orient_test::show(x);
    }
  }
}

// ---- deltas and interpolation ----

TYPED_TEST(Angle, DeltaAngleIsTheShortWay) {
  using T = TypeParam;
  orient_test::rng<T> r(404);
  const T tol = orient_test::ulps(T(64));
  for (int i = 0; i < 10000; ++i) {
    const T a0 = r.uniform(T(-20), T(20)), a1 = r.uniform(T(-20), T(20));
    const T d = delta_angle(a0, a1);
    ASSERT_GE(d, -pi_v<T>);
    ASSERT_LT(d, pi_v<T>);
    // a0 + d is a1 up to a whole number of turns.
    const T turns = (a1 - (a0 + d)) / two_pi_v<T>;
    ASSERT_TRUE(orient_test::near(turns, std::round(turns), tol * T(8))) << a0 << " -> " << a1;
    // Degrees: the same rule with period 360.
    const T dd = delta_angle_deg(a0 * T(20), a1 * T(20));
    ASSERT_GE(dd, T(-180));
    ASSERT_LT(dd, T(180));
  }
  EXPECT_EQ(delta_angle_deg(T(0), T(180)), T(-180));  // a half turn goes the negative way
  // Finite angles whose difference overflows: still the turn between them, in range, not
  // NaN (delta_angle(-3e38f, 3e38f) was NaN, and move_towards_angle with it).
  const T big = std::numeric_limits<T>::max();
  for (T a0 : {-big, big * T(-0.9), -big / T(3)}) {
    for (T a1 : {big, big * T(0.9)}) {
      const T d = delta_angle(a0, a1);
      ASSERT_TRUE(d >= -pi_v<T> && d < pi_v<T>) << static_cast<double>(a0);
      EXPECT_EQ(d, wrap_rad(wrap_rad(a1) - wrap_rad(a0)));
      const T dd = delta_angle_deg(a0, a1);
      ASSERT_TRUE(dd >= T(-180) && dd < T(180)) << static_cast<double>(a0);
      EXPECT_FALSE(std::isnan(move_towards_angle(a0, a1, T(1))));
    }
  }
}

TYPED_TEST(Angle, LerpAngleEndpointsAndNoRewrap) {
  using T = TypeParam;
  EXPECT_EQ(lerp_angle(T(3), T(-3), T(0)), T(3));
  // From 3 to −3 the short way is +(2π − 6): t = 1 lands at 3 + (2π − 6), beyond π.
  EXPECT_TRUE(orient_test::near(lerp_angle(T(3), T(-3), T(1)), T(-3) + two_pi_v<T>,
                                orient_test::ulps(T(32))));
  EXPECT_GT(lerp_angle(T(3), T(-3), T(1)), pi_v<T>);     // not wrapped again (DESIGN.md)
  EXPECT_EQ(lerp_angle_deg(T(10), T(50), T(2)), T(90));  // extrapolates
}

// ---- move_towards_angle ----

TYPED_TEST(Angle, MoveTowardsAngleReachesTheTargetExactlyWithoutOvershoot) {
  using T = TypeParam;
  const T target = orient::radians(T(-170));
  T a = orient::radians(T(170));
  const T step = orient::radians(T(3));
  T remaining = std::fabs(delta_angle(a, target));
  int n = 0;
  while (a != target && n < 100) {
    const T next = move_towards_angle(a, target, step);
    if (next != target) {
      // Each step turns by exactly `step`, positively (the short way from 170° to −170°).
      EXPECT_TRUE(orient_test::near(next - a, step, orient_test::ulps(T(16))));
      const T rem = std::fabs(delta_angle(next, target));
      EXPECT_LT(rem, remaining);
      remaining = rem;
    }
    a = next;
    ++n;
  }
  EXPECT_EQ(a, target);
  EXPECT_EQ(n, 7);  // 20° in steps of 3°: six full steps, then the target itself
  EXPECT_EQ(move_towards_angle(a, target, step), target);  // stays
}

TYPED_TEST(Angle, MoveTowardsAngleEdgeCases) {
  using T = TypeParam;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  EXPECT_EQ(move_towards_angle(T(1), T(2), T(0)), T(1));
  EXPECT_EQ(move_towards_angle(T(1), T(2), T(-1)), T(1));
  EXPECT_EQ(move_towards_angle(T(1), T(1) + two_pi_v<T>, T(0.1)), T(1) + two_pi_v<T>);
  EXPECT_EQ(move_towards_angle(T(0), T(5), std::numeric_limits<T>::infinity()), T(5));
  EXPECT_TRUE(std::isnan(move_towards_angle(nan, T(1), T(0.1))));
  EXPECT_TRUE(std::isnan(move_towards_angle(T(1), nan, T(0.1))));
  EXPECT_TRUE(std::isnan(move_towards_angle(T(1), nan, T(0))));
  EXPECT_TRUE(std::isnan(move_towards_angle(T(1), T(2), nan)));
}

}  // namespace
