// 2D rotations as unit complex numbers (orient/rot2.hpp; lecture 08-33 to 08-42).

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <limits>
#include <orient/rot2.hpp>

#include "support/approx.hpp"
#include "support/random.hpp"

namespace {

using orient::rot2;
using orient::vec2;

template <class T>
class Rot2 : public ::testing::Test {};
TYPED_TEST_SUITE(Rot2, orient_test::float_types);

/// A few ulps of the type, for results of one or two roundings per component.
template <class T>
constexpr long double few_ulps = 4 * std::numeric_limits<T>::epsilon();
/// Angles through atan2/cos/sin and a product or two: a few ulps of π.
template <class T>
constexpr long double angle_tol = 16 * std::numeric_limits<T>::epsilon();

/// a and b are the same angle modulo 2π, to within tol.
::testing::AssertionResult same_angle(long double a, long double b, long double tol) {
  const long double e = std::fabs(std::remainder(a - b, 6.283185307179586476925286766559005768L));
  if (e <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << a << " vs " << b << " (mod 2π): error " << e << " > " << tol;
}

// ---- the lecture's complex arithmetic, with std::complex ----

TYPED_TEST(Rot2, LectureWorkedDivision) {
  // 08-39: (4 + 3i)/(3 − 2i) = (4 + 3i)(3 + 2i)/13 = (12 + 8i + 9i − 6)/13 = 6/13 + 17/13 i
  // (the slide's 12/13 drops the 8i).
  using T = TypeParam;
  const std::complex<T> q = std::complex<T>(4, 3) / std::complex<T>(3, -2);
  EXPECT_TRUE(orient_test::near(q.real(), T(6) / T(13), few_ulps<T>));
  EXPECT_TRUE(orient_test::near(q.imag(), T(17) / T(13), few_ulps<T>));
  // 08-40's general rule: (ac + bd)/(c² + d²) + (bc − ad)/(c² + d²) i.
  const T a = 4, b = 3, c = 3, d = -2;
  EXPECT_TRUE(orient_test::near(q.real(), (a * c + b * d) / (c * c + d * d), few_ulps<T>));
  EXPECT_TRUE(orient_test::near(q.imag(), (b * c - a * d) / (c * c + d * d), few_ulps<T>));
}

TYPED_TEST(Rot2, ConjugateProductIsTheSquaredMagnitude) {
  // 08-37/38: p p* = a² + b², real; |p| = √(p p*).
  using T = TypeParam;
  orient_test::rng<T> r(601);
  for (int i = 0; i < 1000; ++i) {
    const rot2<T> p(r.uniform(T(-10), T(10)), r.uniform(T(-10), T(10)));
    const std::complex<T> pp = orient::to_complex(p) * std::conj(orient::to_complex(p));
    const T n2 = orient::norm_sq(p);
    ASSERT_TRUE(orient_test::near(pp.real(), n2, few_ulps<T> * n2));
    ASSERT_EQ(pp.imag(), T(0));
    ASSERT_TRUE(
        orient_test::near(orient::norm(p), std::sqrt(pp.real()), few_ulps<T> * std::sqrt(n2)));
    const rot2<T> pc = p * orient::conjugate(p);
    ASSERT_TRUE(orient_test::near(pc.re, n2, few_ulps<T> * n2));
  }
}

TYPED_TEST(Rot2, MultiplyingByRThetaTurnsCounterClockwise) {
  // 08-41/42: p·r_θ = (a cos θ − b sin θ) + (a sin θ + b cos θ) i: a counter-clockwise turn.
  using T = TypeParam;
  const rot2<T> quarter = rot2<T>::from_angle(orient::half_pi_v<T>);
  EXPECT_TRUE(orient_test::near(quarter * vec2<T>{T(1), T(0)}, vec2<T>{T(0), T(1)}, few_ulps<T>));
  EXPECT_TRUE(orient_test::near(quarter * vec2<T>{T(0), T(1)}, vec2<T>{T(-1), T(0)}, few_ulps<T>));
  orient_test::rng<T> r(602);
  for (int i = 0; i < 2000; ++i) {
    const T theta = r.angle();
    const vec2<T> v{r.uniform(T(-5), T(5)), r.uniform(T(-5), T(5))};
    const rot2<T> rt = rot2<T>::from_angle(theta);
    const vec2<T> w = rt * v;
    // The lecture's component formula.
    const vec2<T> lecture{v.x * std::cos(theta) - v.y * std::sin(theta),
                          v.x * std::sin(theta) + v.y * std::cos(theta)};
    ASSERT_TRUE(orient_test::near(w, lecture, 4 * few_ulps<T> * T(5)));
    // The same as the std::complex product (in either order: complex numbers commute).
    const std::complex<T> c = std::complex<T>(v.x, v.y) * orient::to_complex(rt);
    ASSERT_TRUE(orient_test::near(w, vec2<T>{c.real(), c.imag()}, 4 * few_ulps<T> * T(5)));
    // Counter-clockwise by θ: the signed angle from v to w is θ, the length is kept.
    const T turned = std::atan2(orient::cross(v, w), orient::dot(v, w));
    ASSERT_TRUE(orient_test::near(turned, theta, 8 * angle_tol<T>)) << "theta = " << theta;
    ASSERT_TRUE(orient_test::near(orient::length(w), orient::length(v), 4 * few_ulps<T> * T(8)));
    ASSERT_EQ(orient::rotate(rt, v), w);
  }
}

// ---- rot2 ----

TYPED_TEST(Rot2, IdentityFromAngleAndAngle) {
  using T = TypeParam;
  EXPECT_EQ(rot2<T>::identity(), rot2<T>(T(1), T(0)));
  EXPECT_EQ(rot2<T>(), rot2<T>::identity());
  EXPECT_EQ(orient::angle(rot2<T>::identity()), T(0));
  // The range is (−π, π]: a half turn is +π, also when im is −0.
  EXPECT_EQ(orient::angle(rot2<T>(T(-1), T(0))), orient::pi_v<T>);
  EXPECT_EQ(orient::angle(rot2<T>(T(-1), T(-0.0))), orient::pi_v<T>);
  orient_test::rng<T> r(603);
  for (int i = 0; i < 2000; ++i) {
    const T a = r.angle();
    const rot2<T> q = rot2<T>::from_angle(a);
    ASSERT_TRUE(orient_test::near(orient::angle(q), a, angle_tol<T>)) << a;
    ASSERT_TRUE(orient_test::near(orient::norm(q), T(1), few_ulps<T>));
    const T b = orient::angle(q);
    ASSERT_GT(b, -orient::pi_v<T>);
    ASSERT_LE(b, orient::pi_v<T>);
  }
}

TYPED_TEST(Rot2, CompositionAddsAnglesAndInverseUndoes) {
  using T = TypeParam;
  orient_test::rng<T> r(604);
  for (int i = 0; i < 2000; ++i) {
    const T a = r.angle(), b = r.angle();
    const rot2<T> ra = rot2<T>::from_angle(a), rb = rot2<T>::from_angle(b);
    const rot2<T> rab = rb * ra;  // ra first, then rb
    ASSERT_TRUE(same_angle(orient::angle(rab), a + b, angle_tol<T>));
    const vec2<T> v{r.uniform(T(-1), T(1)), r.uniform(T(-1), T(1))};
    ASSERT_TRUE(orient_test::near(rab * v, rb * (ra * v), 4 * few_ulps<T>));
    ASSERT_TRUE(orient_test::near(orient::inverse(ra) * (ra * v), v, 4 * few_ulps<T>));
    const rot2<T> id = orient::inverse(ra) * ra;
    ASSERT_TRUE(orient_test::near(id.re, T(1), few_ulps<T>));
    ASSERT_TRUE(orient_test::near(id.im, T(0), few_ulps<T>));
    rot2<T> acc = ra;
    acc *= rb;
    ASSERT_EQ(acc, ra * rb);
  }
}

TYPED_TEST(Rot2, ComplexRoundTrip) {
  using T = TypeParam;
  const std::complex<T> c(T(0.6), T(-0.8));
  const rot2<T> r(c);
  EXPECT_EQ(r.re, T(0.6));
  EXPECT_EQ(r.im, T(-0.8));
  EXPECT_EQ(orient::to_complex(r), c);
  static_assert(!std::is_convertible_v<std::complex<T>, rot2<T>>, "the constructor is explicit");
  // The rot2 product is the complex product.
  const rot2<T> s = rot2<T>::from_angle(T(0.3));
  const std::complex<T> prod = orient::to_complex(s) * c;
  EXPECT_TRUE(orient_test::near((s * r).re, prod.real(), few_ulps<T>));
  EXPECT_TRUE(orient_test::near((s * r).im, prod.imag(), few_ulps<T>));
}

TYPED_TEST(Rot2, NormalizeAndTryNormalize) {
  using T = TypeParam;
  const rot2<T> r(T(3), T(4));
  const rot2<T> n = orient::normalize(r);
  EXPECT_TRUE(orient_test::near(n.re, T(3) / T(5), few_ulps<T>));
  EXPECT_TRUE(orient_test::near(n.im, T(4) / T(5), few_ulps<T>));
  const T tiny = std::numeric_limits<T>::denorm_min() * T(3);
  EXPECT_TRUE(orient_test::near(orient::normalize(rot2<T>(tiny, T(0))).re, T(1), few_ulps<T>));
  const T huge = std::numeric_limits<T>::max() / T(2);
  EXPECT_TRUE(
      orient_test::near(orient::normalize(rot2<T>(huge, huge)).re, std::sqrt(T(0.5)), few_ulps<T>));
  EXPECT_FALSE(orient::try_normalize(rot2<T>(T(0), T(0))).has_value());
  orient_test::assert_count() = 0;
  EXPECT_EQ(orient::normalize(rot2<T>(T(0), T(0))), rot2<T>::identity());
  EXPECT_EQ(orient_test::assert_count(), 1);
  const T nan = std::numeric_limits<T>::quiet_NaN();
  EXPECT_TRUE(std::isnan(orient::normalize(rot2<T>(nan, T(1))).re));
}

// slerp and nlerp never give NaN for finite inputs and any finite t: t θ and (1 − t) r0 + t r1
// overflowed for t near the largest value (slerp(.., FLT_MAX) was NaN).
TYPED_TEST(Rot2, HugeTGivesARotation) {
  using T = TypeParam;
  orient_test::rng<T> r(606);
  for (int i = 0; i < 500; ++i) {
    const rot2<T> a = rot2<T>::from_angle(r.uniform(-orient::pi_v<T>, orient::pi_v<T>));
    const rot2<T> b = rot2<T>::from_angle(r.uniform(-orient::pi_v<T>, orient::pi_v<T>));
    for (T t :
         {std::numeric_limits<T>::max(), std::numeric_limits<T>::lowest(), T(1e30), T(-1e7)}) {
      const rot2<T> s = orient::slerp(a, b, t), n = orient::nlerp(a, b, t);
      ASSERT_TRUE(std::isfinite(s.re) && std::isfinite(s.im)) << static_cast<double>(t);
      ASSERT_TRUE(std::isfinite(n.re) && std::isfinite(n.im)) << static_cast<double>(t);
      ASSERT_LE(std::fabs(static_cast<long double>(s.re * s.re + s.im * s.im) - 1),
                orient_test::ulps(T(8)));
      ASSERT_LE(std::fabs(static_cast<long double>(n.re * n.re + n.im * n.im) - 1),
                orient_test::ulps(T(8)));
    }
  }
}

TYPED_TEST(Rot2, SlerpIsConstantSpeedTheShortWay) {
  using T = TypeParam;
  orient_test::rng<T> r(605);
  for (int i = 0; i < 2000; ++i) {
    const rot2<T> r0 = rot2<T>::from_angle(r.angle()), r1 = rot2<T>::from_angle(r.angle());
    const T total = orient::angle_between(r0, r1);  // in (−π, π]
    ASSERT_EQ(orient::slerp(r0, r1, T(0)), r0);
    ASSERT_EQ(orient::slerp(r0, r1, T(1)), r1);
    for (const T t : {T(0.25), T(0.5), T(0.9), T(-0.5), T(1.5)}) {
      const rot2<T> s = orient::slerp(r0, r1, t);
      ASSERT_TRUE(orient_test::near(orient::norm(s), T(1), few_ulps<T>));
      ASSERT_TRUE(same_angle(orient::angle_between(r0, s), t * total, 4 * angle_tol<T>))
          << "t = " << t;
    }
  }
  // A half turn goes counter-clockwise.
  const rot2<T> half = orient::slerp(rot2<T>::identity(), rot2<T>(T(-1), T(0)), T(0.5));
  EXPECT_TRUE(orient_test::near(half.re, T(0), few_ulps<T>));
  EXPECT_TRUE(orient_test::near(half.im, T(1), few_ulps<T>));
  EXPECT_TRUE(std::isnan(orient::slerp(rot2<T>(), half, std::numeric_limits<T>::quiet_NaN()).re));
}

TYPED_TEST(Rot2, NlerpFollowsTheShortArc) {
  using T = TypeParam;
  orient_test::rng<T> r(606);
  for (int i = 0; i < 2000; ++i) {
    const rot2<T> r0 = rot2<T>::from_angle(r.angle()), r1 = rot2<T>::from_angle(r.angle());
    const T t = r.uniform(T(0), T(1));
    const rot2<T> n = orient::nlerp(r0, r1, t);
    ASSERT_TRUE(orient_test::near(orient::norm(n), T(1), few_ulps<T>));
    // Between r0 and r1 on the short arc: the two partial turns add up to the whole.
    const T whole = orient::angle_between(r0, r1);
    if (std::fabs(whole) > orient::pi_v<T> - T(1e-2)) continue;  // nearly opposite: chord ≈ 0
    ASSERT_TRUE(orient_test::near(orient::angle_between(r0, n) + orient::angle_between(n, r1),
                                  whole, 8 * angle_tol<T>));
  }
  // Opposite at t = 1/2: the chord passes through 0; the result is slerp's midpoint.
  const rot2<T> mid = orient::nlerp(rot2<T>::identity(), rot2<T>(T(-1), T(0)), T(0.5));
  EXPECT_EQ(mid, rot2<T>(T(0), T(1)));
}

}  // namespace
