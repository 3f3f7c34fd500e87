// Quaternion interpolation (orient/interpolate.hpp; lecture 08-73 to 08-83): slerp,
// slerp_long, nlerp, slerp_fast, squad/intermediate and rotate_towards, by their
// definitions and properties, against long-double references.

#include <gtest/gtest.h>

#include <array>
#include <cerrno>
#include <cmath>
#include <iostream>
#include <limits>
#include <orient/interpolate.hpp>
#include <orient/rot2.hpp>

#include "support/approx.hpp"
#include "support/random.hpp"
#include "support/slerp_reference.hpp"

namespace {

using orient::quat;
using orient_test::pair_kind;

/// Tolerances per type (radians of rotation unless named otherwise).
template <class T>
struct tol {
  /// slerp against the long-double reference: measured worst 1.30e-7 (float), 7.0e-16
  /// (double) over 1,000,002 pairs (docs/interpolation.md); the margins allow for other
  /// compilers' contraction and libm.
  static constexpr long double slerp = sizeof(T) == sizeof(float)    ? 1.6e-7L
                                       : sizeof(T) == sizeof(double) ? 9e-16L
                                                                     : 4e-18L;
  /// |‖result‖ − 1| for slerp and nlerp.
  static constexpr long double unit = 16 * std::numeric_limits<T>::epsilon();
  /// slerp_fast: measured 3.5e-7 (float, 1,000,002 pairs; mostly float rounding) and
  /// 1.7e-10 (double, 300,000 pairs: the polynomials' own error). The target is < 1e-6 (float;
  /// docs/performance.md).
  static constexpr long double fast = sizeof(T) == sizeof(float) ? 5e-7L : 2.5e-10L;
  /// Two routes to the same rotation through log/exp/pow or sin/cos of T: a few ulps of π.
  static constexpr long double route = 64 * std::numeric_limits<T>::epsilon();
};

template <class T>
class Interpolate : public ::testing::Test {};
TYPED_TEST_SUITE(Interpolate, orient_test::float_types);

template <class T>
bool all_nan(const quat<T>& q) {
  return std::isnan(q.x) && std::isnan(q.y) && std::isnan(q.z) && std::isnan(q.w);
}
template <class T>
bool all_finite(const quat<T>& q) {
  return std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z) && std::isfinite(q.w);
}
/// q, −q and both nudged by an ulp in w (dot = ±1 ± an ulp or so): the corners of slerp.
template <class T>
std::array<quat<T>, 6> same_rotation_corners(const quat<T>& q) {
  quat<T> up = q, down = q;
  up.w = std::nextafter(q.w, T(2));
  down.w = std::nextafter(q.w, T(-2));
  return {q, -q, up, down, -up, -down};
}
/// q1 with the sign slerp uses: negated when dot(q0, q1) < 0.
template <class T>
quat<T> shortest(const quat<T>& q0, const quat<T>& q1) {
  return orient::dot(q0, q1) < T(0) ? -q1 : q1;
}

constexpr pair_kind kinds[] = {pair_kind::random, pair_kind::nearly_equal,
                               pair_kind::nearly_opposite};

// ---------------------------------------------------------------- slerp

TYPED_TEST(Interpolate, SlerpAgreesWithLongDoubleReference) {
  using T = TypeParam;
  orient_test::rng<T> r(501);
  long double worst = 0, worst_norm = 0;
  for (const pair_kind kind : kinds) {
    for (int i = 0; i < 20000; ++i) {
      const auto p = orient_test::make_pair(r, kind);
      const T t = r.uniform(T(0), T(1));
      const quat<T> q = orient::slerp(p.a, p.b, t);
      worst =
          std::fmax(worst, orient_test::angle_error(q, orient_test::reference_slerp(p.a, p.b, t)));
      worst_norm = std::fmax(worst_norm, orient_test::norm_error(q));
    }
  }
  EXPECT_LE(worst, tol<T>::slerp);
  EXPECT_LE(worst_norm, tol<T>::unit);
}

TYPED_TEST(Interpolate, SlerpEndpointsAreExact) {
  using T = TypeParam;
  orient_test::rng<T> r(502);
  for (const pair_kind kind : kinds) {
    for (int i = 0; i < 3000; ++i) {
      const auto p = orient_test::make_pair(r, kind);
      ASSERT_EQ(orient::slerp(p.a, p.b, T(0)), p.a);
      ASSERT_EQ(orient::slerp(p.a, p.b, T(1)), shortest(p.a, p.b));
    }
  }
}

TYPED_TEST(Interpolate, SlerpIsTheLecturesPowerForm) {
  // 08-74: slerp(q1, q2, t) = q1 (q1⁻¹ q2)^t, with q2 taken on q1's side (shortest path).
  using T = TypeParam;
  orient_test::rng<T> r(503);
  for (int i = 0; i < 5000; ++i) {
    const auto p = orient_test::make_pair(r, pair_kind::random);
    const T t = r.uniform(T(-0.5), T(1.5));
    const quat<T> d = orient::inverse(p.a) * shortest(p.a, p.b);
    ASSERT_TRUE(orient_test::same_rotation(orient::slerp(p.a, p.b, t), p.a * orient::pow(d, t),
                                           tol<T>::route))
        << "t = " << t;
  }
}

TYPED_TEST(Interpolate, SlerpIsTheLecturesSinForm) {
  // 08-83: [sin((1−t)ω) q1 + sin(tω) q2] / sin ω, ω the angle between q1 and q2 (the slide
  // writes q1 in the second term, a slip). Evaluated in T with ω = acos(dot).
  using T = TypeParam;
  orient_test::rng<T> r(504);
  for (int i = 0; i < 5000; ++i) {
    const auto p = orient_test::make_pair(r, pair_kind::random);
    const quat<T> b = shortest(p.a, p.b);
    const T c = orient::dot(p.a, b);
    if (c > T(0.99)) continue;  // acos(dot) is ill-conditioned there; covered by the reference
    const T omega = std::acos(c), t = r.uniform(T(0), T(1));
    const quat<T> sin_form =
        (p.a * std::sin((T(1) - t) * omega) + b * std::sin(t * omega)) / std::sin(omega);
    ASSERT_TRUE(orient_test::same_rotation(orient::slerp(p.a, p.b, t), sin_form, tol<T>::route));
  }
}

TYPED_TEST(Interpolate, SlerpHasConstantAngularSpeedAlongTheShortestArc) {
  using T = TypeParam;
  orient_test::rng<T> r(505);
  for (int i = 0; i < 3000; ++i) {
    const auto p = orient_test::make_pair(r, pair_kind::random);
    const T total = orient::angle_between(p.a, p.b);  // ≤ π: the shortest arc
    const T t1 = r.uniform(T(0), T(1)), t2 = r.uniform(T(0), T(1));
    const T moved = orient::angle_between(orient::slerp(p.a, p.b, t1), orient::slerp(p.a, p.b, t2));
    ASSERT_TRUE(orient_test::near(moved, std::fabs(t2 - t1) * total, tol<T>::route))
        << "t1 = " << t1 << ", t2 = " << t2;
    ASSERT_TRUE(orient_test::near(orient::angle_between(p.a, orient::slerp(p.a, p.b, t1)),
                                  t1 * total, tol<T>::route));
  }
}

TYPED_TEST(Interpolate, SlerpIsSymmetric) {
  // slerp(q0, q1, t) = slerp(q1, q0, 1 − t) as rotations.
  using T = TypeParam;
  orient_test::rng<T> r(506);
  for (const pair_kind kind : kinds) {
    for (int i = 0; i < 3000; ++i) {
      const auto p = orient_test::make_pair(r, kind);
      const T t = r.uniform(T(0), T(1));
      ASSERT_TRUE(orient_test::same_rotation(orient::slerp(p.a, p.b, t),
                                             orient::slerp(p.b, p.a, T(1) - t), 4 * tol<T>::slerp));
    }
  }
}

TYPED_TEST(Interpolate, SlerpSignRuleIsStrict) {
  using T = TypeParam;
  const quat<T> id = quat<T>::identity();
  const quat<T> x_half = quat<T>::from_xyzw(T(1), T(0), T(0), T(0));  // dot(id, x_half) = +0
  EXPECT_EQ(orient::slerp(id, x_half, T(1)), x_half);                 // dot == 0: not negated
  EXPECT_EQ(orient::slerp(id, -x_half, T(1)), -x_half);
  // dot == −0 (every product is −0) is "dot == 0" too: q1 is kept.
  const quat<T> a = quat<T>::from_xyzw(T(-0.0), T(-0.0), T(-0.0), T(1));
  const quat<T> b = quat<T>::from_xyzw(T(1), T(0), T(0), T(-0.0));
  ASSERT_TRUE(std::signbit(orient::dot(a, b)));
  EXPECT_EQ(orient::slerp(a, b, T(1)).x, T(1));
  // dot < 0 by a little: negated.
  const quat<T> c = orient::normalize(quat<T>::from_xyzw(T(1), T(0), T(0), T(-1e-3)));
  EXPECT_EQ(orient::slerp(id, c, T(1)), -c);
}

TYPED_TEST(Interpolate, SlerpCornersAreNeverNaN) {
  using T = TypeParam;
  orient_test::rng<T> r(507);
  const T ts[] = {T(0), T(1e-7), T(0.25), T(0.5), T(1) - T(1e-7), T(1), T(-1), T(2.5)};
  for (int i = 0; i < 500; ++i) {
    const quat<T> q = r.unit_quat();
    for (const quat<T>& q1 : same_rotation_corners(q)) {
      for (const T t : ts) {
        const quat<T> s = orient::slerp(q, q1, t);
        ASSERT_TRUE(all_finite(s));
        ASSERT_LE(orient_test::norm_error(s), tol<T>::unit);
        ASSERT_TRUE(orient_test::same_rotation(s, q, 4 * tol<T>::slerp)) << "t = " << t;
      }
    }
    // q0 == −q1: q1' = q0, so the result is q0 for every t (to an ulp).
    ASSERT_TRUE(orient_test::near(orient::slerp(q, -q, T(0.3)), q, orient_test::ulps(T(2))));
  }
}

TYPED_TEST(Interpolate, SlerpExtrapolatesAlongTheSameGreatCircle) {
  using T = TypeParam;
  orient_test::rng<T> r(508);
  for (int i = 0; i < 2000; ++i) {
    const auto p = orient_test::make_pair(r, pair_kind::random);
    const T t = r.uniform(T(1), T(3)) * (i % 2 ? T(1) : T(-1));
    const quat<T> d = orient::inverse(p.a) * shortest(p.a, p.b);
    const quat<T> s = orient::slerp(p.a, p.b, t);
    ASSERT_LE(orient_test::norm_error(s), 4 * tol<T>::unit);
    ASSERT_TRUE(orient_test::same_rotation(s, p.a * orient::pow(d, t), 4 * tol<T>::route)) << t;
  }
}

TYPED_TEST(Interpolate, SlerpInfiniteOrHugeTGivesNaNWithoutErrno) {
  using T = TypeParam;
  const T inf = std::numeric_limits<T>::infinity();
  const quat<T> a = orient::angle_axis(T(0.5), orient::vec3<T>{T(0), T(1), T(0)});
  const quat<T> b = orient::angle_axis(T(-1.2), orient::vec3<T>{T(1), T(0), T(0)});
  errno = 0;
  for (const T t : {inf, -inf}) {
    EXPECT_TRUE(all_nan(orient::slerp(a, b, t))) << t;
    EXPECT_TRUE(all_nan(orient::slerp(a, a, t))) << t;
  }
  if constexpr (!std::is_same_v<T, long double>) {
    // double: beyond max/4, tθ could overflow; the weights are NaN, no sine is called.
    if constexpr (std::is_same_v<T, double>) {
      EXPECT_TRUE(all_nan(orient::slerp(a, b, std::numeric_limits<T>::max())));
    }
    EXPECT_EQ(errno, 0);
    // Large finite t within range still extrapolates to a unit quaternion.
    const quat<T> s = orient::slerp(a, b, T(100));
    EXPECT_LE(orient_test::norm_error(s), 4 * tol<T>::unit);
  }
}

TYPED_TEST(Interpolate, SlerpNaNInNaNOut) {
  using T = TypeParam;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  const quat<T> q = orient::angle_axis(T(0.5), orient::vec3<T>{T(0), T(1), T(0)});
  quat<T> bad = q;
  bad.y = nan;
  orient_test::assert_count() = 0;
  EXPECT_TRUE(all_nan(orient::slerp(bad, q, T(0.5))));
  EXPECT_TRUE(all_nan(orient::slerp(q, bad, T(0.5))));
  EXPECT_TRUE(all_nan(orient::slerp(q, q * T(-1), nan)));
  EXPECT_TRUE(all_nan(orient::nlerp(bad, q, T(0.5))));
  EXPECT_TRUE(all_nan(orient::slerp_fast(bad, q, T(0.5))));
  EXPECT_TRUE(all_nan(orient::slerp_long(bad, q, T(0.5))));
  EXPECT_EQ(orient_test::assert_count(), 0) << "NaN is not a precondition violation";
}

TYPED_TEST(Interpolate, SlerpAssertsOnNonUnitInput) {
  using T = TypeParam;
  const quat<T> q = orient::angle_axis(T(0.5), orient::vec3<T>{T(0), T(1), T(0)});
  orient_test::assert_count() = 0;
  (void)orient::slerp(q * T(2), q, T(0.5));
  EXPECT_EQ(orient_test::assert_count(), 1);
  (void)orient::slerp(q, q * T(0.5), T(0.5));
  EXPECT_EQ(orient_test::assert_count(), 2);
  (void)orient::slerp(q, q, T(0.5));
  EXPECT_EQ(orient_test::assert_count(), 2);
}

// ---------------------------------------------------------------- slerp_long

TYPED_TEST(Interpolate, SlerpLongTakesTheOtherArc) {
  using T = TypeParam;
  orient_test::rng<T> r(509);
  for (int i = 0; i < 5000; ++i) {
    const auto p = orient_test::make_pair(r, pair_kind::random);
    const T alpha = orient::angle_between(p.a, p.b);
    if (alpha < T(1e-2)) continue;  // the long way's plane is ill-conditioned there
    const T t = r.uniform(T(0), T(1));
    const quat<T> s = orient::slerp_long(p.a, p.b, t);
    ASSERT_LE(orient_test::norm_error(s), tol<T>::unit);
    // The turn from q0, counted in [0, 2π], grows at the constant rate 2π − α.
    ASSERT_TRUE(orient_test::near(orient::angle(orient::conjugate(p.a) * s),
                                  t * (orient::two_pi_v<T> - alpha), 8 * tol<T>::route / alpha))
        << "t = " << t << " alpha = " << alpha;
  }
}

TYPED_TEST(Interpolate, SlerpLongEndpointsAndCorners) {
  using T = TypeParam;
  orient_test::rng<T> r(510);
  for (int i = 0; i < 1000; ++i) {
    const auto p = orient_test::make_pair(r, pair_kind::random);
    ASSERT_EQ(orient::slerp_long(p.a, p.b, T(0)), p.a);
    ASSERT_TRUE(orient_test::same_rotation(orient::slerp_long(p.a, p.b, T(1)), p.b, tol<T>::route));
    // q0 == ±q1: a full turn about the object's z axis, q0·[cos πt, sin πt ẑ].
    for (const T t : {T(0.25), T(0.5), T(0.9)}) {
      const quat<T> expect =
          p.a * quat<T>(std::cos(orient::pi_v<T> * t), {T(0), T(0), std::sin(orient::pi_v<T> * t)});
      ASSERT_TRUE(orient_test::near(orient::slerp_long(p.a, p.a, t), expect, tol<T>::route));
      ASSERT_TRUE(
          orient_test::same_rotation(orient::slerp_long(p.a, -p.a, t), expect, tol<T>::route));
    }
    // Nearly equal: no NaN, unit.
    const auto n = orient_test::make_pair(r, pair_kind::nearly_equal);
    const quat<T> s = orient::slerp_long(n.a, n.b, T(0.5));
    ASSERT_TRUE(all_finite(s));
    ASSERT_LE(orient_test::norm_error(s), tol<T>::unit);
  }
}

// ---------------------------------------------------------------- nlerp

TYPED_TEST(Interpolate, NlerpFollowsSlerpsPathAndIsUnit) {
  using T = TypeParam;
  orient_test::rng<T> r(511);
  for (const pair_kind kind : kinds) {
    for (int i = 0; i < 3000; ++i) {
      const auto p = orient_test::make_pair(r, kind);
      const T t = r.uniform(T(0), T(1));
      const quat<T> n = orient::nlerp(p.a, p.b, t);
      ASSERT_LE(orient_test::norm_error(n), tol<T>::unit);
      // On slerp's arc: at the slerp parameter that covers the same angle.
      const T total = orient::angle_between(p.a, p.b);
      if (total < T(1e-3)) continue;
      const T ts = orient::angle_between(p.a, n) / total;
      ASSERT_TRUE(
          orient_test::same_rotation(n, orient::slerp(p.a, p.b, ts), tol<T>::route / total));
    }
  }
}

TYPED_TEST(Interpolate, NlerpEndpointsSignAndCorners) {
  using T = TypeParam;
  orient_test::rng<T> r(512);
  const long double e = orient_test::ulps(T(2));
  for (int i = 0; i < 1000; ++i) {
    const auto p = orient_test::make_pair(r, pair_kind::random);
    ASSERT_TRUE(orient_test::near(orient::nlerp(p.a, p.b, T(0)), p.a, e));
    ASSERT_TRUE(orient_test::near(orient::nlerp(p.a, p.b, T(1)), shortest(p.a, p.b), e));
    ASSERT_TRUE(orient_test::near(orient::nlerp(p.a, -p.a, T(0.5)), p.a, e));
    // Not unit inputs: normalized anyway.
    ASSERT_LE(orient_test::norm_error(orient::nlerp(p.a * T(3), p.b * T(0.25), T(0.5))),
              tol<T>::unit);
    // Extrapolation never hits zero.
    ASSERT_TRUE(all_finite(orient::nlerp(p.a, -p.a, T(2))));
    // Never NaN for t in any range: up to the largest finite t, where (1 − t) q0 + t q1
    // overflowed (nlerp(a, b, FLT_MAX) was NaN); far out the result is the direction of
    // q1' − q0.
    for (T t : {T(1e6), -T(1e6), std::numeric_limits<T>::max(), std::numeric_limits<T>::lowest()}) {
      const quat<T> n = orient::nlerp(p.a, p.b, t);
      ASSERT_TRUE(all_finite(n)) << static_cast<double>(t);
      ASSERT_LE(orient_test::norm_error(n), tol<T>::unit);
    }
    const quat<T> far = orient::nlerp(p.a, p.b, std::numeric_limits<T>::max());
    const quat<T> dir = orient::normalize(shortest(p.a, p.b) - p.a);
    if (orient::norm(shortest(p.a, p.b) - p.a) > T(0.01)) {
      ASSERT_TRUE(orient_test::near(far, dir, orient_test::ulps(T(64))));
    }
  }
}

// The public nlerp (float on SSE2 lanes on x86-64) against the scalar code, which other
// targets and ORIENT_NO_INTRINSICS use: the same bits without FMA contraction (both sum the
// products as (x + z) + (y + w)); with it, within 2 ulps per component. The same side at
// dot = ±0, the careful path for tiny, huge and zero inputs, NaN in NaN out.
TYPED_TEST(Interpolate, NlerpMatchesTheScalarCode) {
  using T = TypeParam;
  orient_test::rng<T> r(513);
  const long double e = orient_test::ulps(T(2));
  const auto agree = [&](const quat<T>& a, const quat<T>& b, T t) {
    const quat<T> n = orient::nlerp(a, b, t), g = orient::detail::nlerp_generic(a, b, t);
#if !defined(__FMA__)
    if (!orient_test::same_value(n, g)) return false;
#endif
    return std::fabs(static_cast<long double>(n.x) - g.x) <= e &&
           std::fabs(static_cast<long double>(n.y) - g.y) <= e &&
           std::fabs(static_cast<long double>(n.z) - g.z) <= e &&
           std::fabs(static_cast<long double>(n.w) - g.w) <= e;
  };
  for (const pair_kind kind : kinds) {
    for (int i = 0; i < 3000; ++i) {
      const auto p = orient_test::make_pair(r, kind);
      const T t = r.uniform(T(-1), T(2));
      ASSERT_TRUE(agree(p.a, p.b, t)) << i;
      // Inputs of different lengths only for t in [0, 1]: beyond, the sum can cancel, and
      // then the order of the roundings decides more than 2 ulps.
      const T u = r.uniform(T(0), T(1));
      ASSERT_TRUE(agree(p.a * T(3), p.b * T(0.25), u)) << i;
      // The careful path: |m|² below the normal range, so the products in dot(q0, q1) are
      // subnormal, and its sign is firm only away from 0.
      const T tiny = std::ldexp(T(1), std::numeric_limits<T>::min_exponent / 2 - 2);
      if (std::fabs(dot(p.a, p.b)) > T(1e-3)) {
        ASSERT_TRUE(agree(p.a * tiny, p.b * tiny, t)) << i;
      }
    }
  }
  // dot = −0 (every product −0) is not negative: q1 is not negated.
  const T h = std::sqrt(T(0.5));
  const quat<T> a = quat<T>::from_xyzw(h, T(0), h, T(0));
  const quat<T> b = quat<T>::from_xyzw(T(-0.0), -h, T(-0.0), -h);
  ASSERT_TRUE(std::signbit(dot(a, b)) && dot(a, b) == T(0));
  EXPECT_TRUE(agree(a, b, T(0.25)));
  EXPECT_GT(orient::nlerp(a, b, T(0.25)).x, T(0));
  EXPECT_LT(orient::nlerp(a, b, T(0.75)).y, T(0));
  EXPECT_TRUE(agree(quat<T>::from_xyzw(0, 0, 0, 0), quat<T>::from_xyzw(0, 0, 0, 0), T(0.5)));
  EXPECT_EQ(orient::nlerp(quat<T>::from_xyzw(0, 0, 0, 0), quat<T>::from_xyzw(0, 0, 0, 0), T(0.5)),
            quat<T>::identity());
  const T nan = std::numeric_limits<T>::quiet_NaN();
  EXPECT_TRUE(all_nan(orient::nlerp(a, quat<T>::from_xyzw(nan, 0, 0, 1), T(0.5))));
  EXPECT_TRUE(all_nan(orient::nlerp(a, b, nan)));
}

// ---------------------------------------------------------------- slerp_fast

TYPED_TEST(Interpolate, SlerpFastWorstErrorOverAMillionPairs) {
  // The documented figure: float over 1,000,000 pairs (a third each random, nearly equal,
  // nearly opposite), double over 300,000 (its error is the polynomial's, the same).
  using T = TypeParam;
  if constexpr (sizeof(T) > sizeof(double)) {
    GTEST_SKIP() << "float and double carry the documented figure";
  } else {
    const int per_kind = sizeof(T) == sizeof(float) ? 333334 : 100000;
    orient_test::fast_pairs<T> g(513);
    long double worst = 0, worst_norm = 0;
    int n = 0;
    for (const pair_kind kind : kinds) {
      for (int i = 0; i < per_kind; ++i, ++n) {
        const auto p = g.next(kind);
        const T t = static_cast<T>(g.uniform());
        const quat<T> q = orient::slerp_fast(p.a, p.b, t);
        worst = std::fmax(worst, orient_test::slerp_error(q, p.a, p.b, t));
        worst_norm = std::fmax(worst_norm, orient_test::norm_error(q));
      }
    }
    if (sizeof(T) == sizeof(float)) {
      ASSERT_GE(n, 1000000);
    }
    EXPECT_LE(worst, tol<T>::fast);
    EXPECT_LE(worst_norm, tol<T>::unit);
    std::cout << "slerp_fast worst error " << orient_test::show(worst) << " rad over " << n
              << " pairs\n";
  }
}

TYPED_TEST(Interpolate, SlerpFastEndpointsSignAndCorners) {
  using T = TypeParam;
  orient_test::rng<T> r(514);
  const long double e = orient_test::ulps(T(4));
  for (int i = 0; i < 1000; ++i) {
    const auto p = orient_test::make_pair(r, pair_kind::random);
    ASSERT_TRUE(orient_test::near(orient::slerp_fast(p.a, p.b, T(0)), p.a, e));
    ASSERT_TRUE(orient_test::near(orient::slerp_fast(p.a, p.b, T(1)), shortest(p.a, p.b), e));
    for (const T t : {T(0), T(0.5), T(1)}) {
      ASSERT_TRUE(orient_test::near(orient::slerp_fast(p.a, p.a, t), p.a, e));
      ASSERT_TRUE(orient_test::near(orient::slerp_fast(p.a, -p.a, t), p.a, e));
    }
  }
}

/// The three polynomials of slerp_fast against their functions in long double, over their
/// whole intervals, with the coefficients as stored in T (detail::slerp_fast_table documents
/// these relative errors).
TYPED_TEST(Interpolate, SlerpFastPolynomialsMeetTheirBounds) {
  using T = TypeParam;
  using L = long double;
  using K = orient::detail::slerp_fast_table<T>;
  const K& k = orient::detail::slerp_fast_coeffs<T>;
  const bool low = sizeof(T) == sizeof(float);
  L cg[10], cs[10], cr[10];
  for (int i = 0; i < 10; ++i) cg[i] = cs[i] = cr[i] = 0;
  for (int i = 0; i < K::ng; ++i) cg[i] = k.g[i];
  for (int i = 0; i < K::ns; ++i) cs[i] = k.s[i];
  for (int i = 0; i < K::nr; ++i) cr[i] = k.r[i];
  auto horner = [](const L* c, int n, L x) {
    L p = 0;
    for (int i = n - 1; i >= 0; --i) p = p * x + c[i];
    return p;
  };
  const L quarter_pi2 = 2.4674011002723396547L;  // (π/2)²
  L eg = 0, es = 0, er = 0;
  const int n = 20000;
  for (int i = 0; i <= n; ++i) {
    const L y = L(i) / n, v = quarter_pi2 * L(i) / n;
    const L acos_y = std::acos(L(1) - y), x = std::sqrt(v);
    const L g = i == 0 ? L(2) : acos_y * acos_y / y;
    const L s = i == 0 ? L(1) : std::sin(x) / x;
    eg = std::fmax(eg, std::fabs(horner(cg, K::ng, y) / g - 1));
    es = std::fmax(es, std::fabs(horner(cs, K::ns, v) / s - 1));
    er = std::fmax(er, std::fabs(horner(cr, K::nr, v) * s - 1));
    // Estrin's form is the same polynomial (to rounding).
    const T yt = static_cast<T>(y);
    ASSERT_LE(
        std::fabs(static_cast<L>(orient::detail::estrin<K::ng>(k.g, yt)) - horner(cg, K::ng, yt)),
        8 * std::numeric_limits<T>::epsilon());
  }
  EXPECT_LE(eg, low ? 4.0e-7L : 1.1e-9L);
  EXPECT_LE(es, low ? 4.0e-8L : 8.0e-14L);
  EXPECT_LE(er, low ? 1.1e-4L : 2.9e-9L);
  EXPECT_GT(eg * es * er, 0.0L);  // not exact: the check can fail
}

TYPED_TEST(Interpolate, SlerpFastSignRuleAndOrthogonalPairs) {
  using T = TypeParam;
  // Exact to rounding at the ends; in between, long double carries the double polynomials.
  const long double e = orient_test::ulps(T(4));
  const long double e_mid = std::fmax(e, sizeof(T) > sizeof(double) ? tol<T>::fast : 0.0L);
  const quat<T> id = quat<T>::identity();
  const quat<T> x_half = quat<T>::from_xyzw(T(1), T(0), T(0), T(0));  // dot(id, x_half) = +0
  const T h = std::sqrt(T(0.5));
  // dot == 0 keeps q1: the midpoint is the quarter turn towards +x, or towards −x.
  EXPECT_TRUE(orient_test::near(orient::slerp_fast(id, x_half, T(0.5)),
                                quat<T>::from_xyzw(h, T(0), T(0), h), e_mid));
  EXPECT_TRUE(orient_test::near(orient::slerp_fast(id, -x_half, T(0.5)),
                                quat<T>::from_xyzw(-h, T(0), T(0), h), e_mid));
  EXPECT_TRUE(orient_test::near(orient::slerp_fast(id, x_half, T(1)), x_half, e));
  // dot < 0 by a little: negated.
  const quat<T> c = orient::normalize(quat<T>::from_xyzw(T(1), T(0), T(0), T(-1e-3)));
  EXPECT_TRUE(orient_test::near(orient::slerp_fast(id, c, T(1)), -c, e));
  // The path of slerp: the quarter points of a half turn about y (θ = π/2 on S³, the
  // widest the polynomials see) and of a small turn.
  for (const T angle : {T(3.1415), T(1e-3), T(1e-6)}) {  // below π in every type
    const orient::vec3<T> ay{T(0), T(1), T(0)};
    const quat<T> b = orient::angle_axis(angle, ay);
    for (const T t : {T(0.25), T(0.5), T(0.75)}) {
      EXPECT_LE(orient_test::rotation_angle_error(orient::slerp_fast(id, b, t),
                                                  orient::angle_axis(t * angle, ay)),
                tol<T>::fast)
          << angle << " " << t;
    }
  }
}

TYPED_TEST(Interpolate, SlerpFastCornersAndExtrapolation) {
  using T = TypeParam;
  orient_test::rng<T> r(516);
  const T ts[] = {T(0), T(1e-7), T(0.5), T(1) - T(1e-7), T(1)};
  for (int i = 0; i < 500; ++i) {
    const quat<T> q = r.unit_quat();
    for (const quat<T>& q1 : same_rotation_corners(q)) {
      for (const T t : ts) {
        const quat<T> s = orient::slerp_fast(q, q1, t);
        ASSERT_TRUE(all_finite(s));
        ASSERT_LE(orient_test::norm_error(s), tol<T>::unit);
        ASSERT_TRUE(orient_test::same_rotation(s, q, 4 * tol<T>::slerp + tol<T>::fast));
      }
    }
    // Outside [0, 1]: finite and on the great circle through q0 and q1' (the component
    // off the plane of q0 and q1' is rounding), though not at slerp's parameter.
    const auto p = orient_test::make_pair(r, pair_kind::random);
    const quat<T> b = shortest(p.a, p.b);
    for (const T t : {T(-0.5), T(1.5)}) {
      const quat<T> s = orient::slerp_fast(p.a, p.b, t);
      ASSERT_TRUE(all_finite(s));
      // s − (s·a)a − (s·b⊥)b⊥ with b⊥ the unit part of b perpendicular to a
      const quat<T> bp = orient::normalize(b - p.a * orient::dot(p.a, b));
      const quat<T> off = s - p.a * orient::dot(s, p.a) - bp * orient::dot(s, bp);
      ASSERT_LE(static_cast<long double>(orient::norm(off)), 64 * tol<T>::unit) << t;
    }
  }
}

// ---------------------------------------------------------------- squad / intermediate

TYPED_TEST(Interpolate, SquadHitsItsKeys) {
  using T = TypeParam;
  orient_test::rng<T> r(515);
  for (int i = 0; i < 1000; ++i) {
    const quat<T> q1 = r.unit_quat(), s1 = r.quat_near(q1, T(0.5));
    const quat<T> q2 = shortest(q1, r.quat_near(q1, T(2))), s2 = r.quat_near(q2, T(0.5));
    ASSERT_EQ(orient::squad(q1, q2, s1, s2, T(0)), q1);
    ASSERT_TRUE(
        orient_test::near(orient::squad(q1, q2, s1, s2, T(1)), q2, orient_test::ulps(T(4))));
    ASSERT_LE(orient_test::norm_error(orient::squad(q1, q2, s1, s2, r.uniform(T(0), T(1)))),
              4 * tol<T>::unit);
  }
}

TYPED_TEST(Interpolate, SquadOnAUniformTurnIsSlerp) {
  // Keys at a constant rate about one axis: log(next·curr⁻¹) = −log(prev·curr⁻¹), so each
  // tangent is its key and squad reduces to slerp.
  using T = TypeParam;
  const orient::vec3<T> axis = orient::normalize(orient::vec3<T>{T(1), T(2), T(-0.5)});
  quat<T> q[5];
  for (int i = 0; i < 5; ++i) q[i] = orient::angle_axis(T(0.4) * T(i), axis);
  for (int i = 1; i < 3; ++i) {
    const quat<T> s1 = orient::intermediate(q[i - 1], q[i], q[i + 1]);
    const quat<T> s2 = orient::intermediate(q[i], q[i + 1], q[i + 2]);
    ASSERT_TRUE(orient_test::same_rotation(s1, q[i], tol<T>::route));
    for (const T h : {T(0.1), T(0.5), T(0.8)}) {
      ASSERT_TRUE(orient_test::same_rotation(orient::squad(q[i], q[i + 1], s1, s2, h),
                                             orient::slerp(q[i], q[i + 1], h), tol<T>::route));
    }
  }
}

TYPED_TEST(Interpolate, SquadWithIntermediateIsSmoothAtTheKeys) {
  // Shoemake's tangents make the curve C¹: the angular velocity leaving key i on segment i
  // equals the one arriving on segment i − 1. One-sided differences in long double inputs.
  using T = TypeParam;
  if constexpr (sizeof(T) == sizeof(float)) {
    GTEST_SKIP() << "finite differences need more than float's precision";
  } else {
    orient_test::rng<T> r(516);
    for (int trial = 0; trial < 50; ++trial) {
      quat<T> q[4];
      q[0] = r.unit_quat();
      for (int i = 1; i < 4; ++i) q[i] = shortest(q[i - 1], r.quat_near(q[i - 1], T(1)));
      const quat<T> s1 = orient::intermediate(q[0], q[1], q[2]);
      const quat<T> s2 = orient::intermediate(q[1], q[2], q[3]);
      const quat<T> s0 = orient::intermediate(q[0], q[0], q[1]);
      const T h = T(1e-5);
      // Rotation vectors of the small turns just before and just after key q[1].
      const quat<T> before = orient::squad(q[0], q[1], s0, s1, T(1) - h);
      const quat<T> after = orient::squad(q[1], q[2], s1, s2, h);
      const orient::vec3<T> w_in = orient::to_rotation_vector(q[1] * orient::conjugate(before)) / h;
      const orient::vec3<T> w_out = orient::to_rotation_vector(after * orient::conjugate(q[1])) / h;
      ASSERT_LE(orient::length(w_in - w_out), T(1e-3) * (T(1) + orient::length(w_out)))
          << "trial " << trial;
    }
  }
}

// ---------------------------------------------------------------- rotate_towards

TYPED_TEST(Interpolate, RotateTowardsTurnsByExactlyTheStepOnTheShortestArc) {
  using T = TypeParam;
  orient_test::rng<T> r(517);
  for (int i = 0; i < 3000; ++i) {
    const auto p = orient_test::make_pair(r, pair_kind::random);
    const T remaining = orient::angle_between(p.a, p.b);
    const T step = r.uniform(T(0), T(1)) * remaining;
    const quat<T> q = orient::rotate_towards(p.a, p.b, step);
    ASSERT_LE(orient_test::norm_error(q), tol<T>::unit);
    ASSERT_TRUE(orient_test::near(orient::angle_between(p.a, q), step, tol<T>::route));
    ASSERT_TRUE(orient_test::near(orient::angle_between(q, p.b), remaining - step, tol<T>::route));
    ASSERT_TRUE(
        orient_test::same_rotation(q, orient::slerp(p.a, p.b, step / remaining), tol<T>::route));
  }
}

TYPED_TEST(Interpolate, RotateTowardsArrivesExactlyAndNeverOvershoots) {
  using T = TypeParam;
  orient_test::rng<T> r(518);
  for (int i = 0; i < 200; ++i) {
    const auto p = orient_test::make_pair(r, pair_kind::random);
    const T step = T(0.05);
    quat<T> q = p.a;
    T left = orient::angle_between(q, p.b);
    const int needed = static_cast<int>(std::ceil(left / step));
    int n = 0;
    while (q != p.b && n < needed + 2) {
      q = orient::rotate_towards(q, p.b, step);
      const T now = orient::angle_between(q, p.b);
      ASSERT_LE(now, left + T(tol<T>::route));
      left = now;
      ++n;
    }
    ASSERT_EQ(q, p.b) << "arrives bit for bit";
    ASSERT_LE(n, needed + 1);
    ASSERT_EQ(orient::rotate_towards(q, p.b, step), p.b) << "stays";
  }
  const quat<T> a = r.unit_quat();
  EXPECT_EQ(orient::rotate_towards(a, -a, T(0.1)), -a);  // the same rotation: no turn left
  EXPECT_EQ(orient::rotate_towards(a, r.unit_quat(), T(0)), a);
  EXPECT_EQ(orient::rotate_towards(a, r.unit_quat(), T(-1)), a);
  EXPECT_TRUE(
      all_nan(orient::rotate_towards(a, r.unit_quat(), std::numeric_limits<T>::quiet_NaN())));
  quat<T> bad = a;
  bad.x = std::numeric_limits<T>::quiet_NaN();
  EXPECT_TRUE(all_nan(orient::rotate_towards(bad, a, T(0.1))));
  EXPECT_TRUE(all_nan(orient::rotate_towards(a, bad, T(0.1))));
}

}  // namespace

TYPED_TEST(Interpolate, ScalarArgumentsTakeTheTypeOfTheQuaternion) {
  // slerp(q0, q1, 0.5) with a double literal and float quaternions converts the literal.
  using namespace orient;
  using T = TypeParam;
  const quat<T> a = angle_axis(T(0.2), vec3<T>{1, 0, 0});
  const quat<T> b = angle_axis(T(1.1), vec3<T>{0, 1, 0});
  EXPECT_EQ(slerp(a, b, 0.25), slerp(a, b, T(0.25)));
  EXPECT_EQ(slerp_long(a, b, 0.25), slerp_long(a, b, T(0.25)));
  EXPECT_EQ(nlerp(a, b, 0.25), nlerp(a, b, T(0.25)));
  EXPECT_EQ(slerp_fast(a, b, 0.25), slerp_fast(a, b, T(0.25)));
  EXPECT_EQ(squad(a, b, a, b, 0.25), squad(a, b, a, b, T(0.25)));
  EXPECT_EQ(rotate_towards(a, b, 0.125), rotate_towards(a, b, T(0.125)));
  const rot2<T> r0 = rot2<T>::from_angle(T(0.1)), r1 = rot2<T>::from_angle(T(1.3));
  EXPECT_EQ(slerp(r0, r1, 0.25).re, slerp(r0, r1, T(0.25)).re);
  EXPECT_EQ(nlerp(r0, r1, 0.25).im, nlerp(r0, r1, T(0.25)).im);
}
