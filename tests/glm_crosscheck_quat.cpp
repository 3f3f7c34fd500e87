// orient's quaternion core against GLM 0.9.9.8 (Debian libglm-dev), float and double,
// 10,000 fixed-seed random inputs per operation plus the corners. Conventions are mapped
// as in GLM-NOTES.md: glm::qua<T>(w, vec3) takes w first; both store x, y, z, w.

#define GLM_ENABLE_EXPERIMENTAL
#include <cmath>
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/quaternion.hpp>
#include <orient/quat.hpp>

#include "support/approx.hpp"
#include "support/random.hpp"

using namespace orient;
using orient_test::from_glm;
using orient_test::near;
using orient_test::same_rotation;
using orient_test::to_glm;
using orient_test::ulps;

namespace {
constexpr int kSamples = 10000;

template <class T>
class GlmQuat : public ::testing::Test {};
TYPED_TEST_SUITE(GlmQuat, orient_test::glm_float_types);

}  // namespace

TYPED_TEST(GlmQuat, StorageMatches) {
  using T = TypeParam;
  static_assert(sizeof(glm::qua<T>) == sizeof(quat<T>));
  const glm::qua<T> g(T(1), glm::vec<3, T>(T(2), T(3), T(4)));  // w first
  const quat<T> q = quat<T>::from_wxyz(T(1), T(2), T(3), T(4));
  EXPECT_EQ(g[0], q.x);  // GLM's operator[] is storage order: x, y, z, w
  EXPECT_EQ(g[3], q.w);
  EXPECT_EQ(from_glm(g), q);
}

TYPED_TEST(GlmQuat, ProductConjugateInverseNormalizeDotLength) {
  using T = TypeParam;
  orient_test::rng<T> r(101);
  const T tol = ulps(T(8));  // both round the same formulas; a few ulps of reassociation
  for (int n = 0; n < kSamples; ++n) {
    const quat<T> a = r.scaled_quat(T(0.5), T(2)), b = r.scaled_quat(T(0.5), T(2));
    ASSERT_TRUE(near(a * b, from_glm(to_glm(a) * to_glm(b)), tol * T(4)));
    ASSERT_TRUE(near(conjugate(a), from_glm(glm::conjugate(to_glm(a))), 0));
    ASSERT_TRUE(near(inverse(a), from_glm(glm::inverse(to_glm(a))), tol * T(2)));
    ASSERT_TRUE(near(normalize(a), from_glm(glm::normalize(to_glm(a))), tol));
    ASSERT_TRUE(near(dot(a, b), glm::dot(to_glm(a), to_glm(b)), tol * T(4)));
    ASSERT_TRUE(near(norm(a), glm::length(to_glm(a)), tol * T(2)));
    ASSERT_TRUE(near(a * T(3), from_glm(to_glm(a) * T(3)), 0));
    ASSERT_TRUE(near(a + b, from_glm(to_glm(a) + to_glm(b)), 0));
    ASSERT_TRUE(near(-a, from_glm(-to_glm(a)), 0));
  }
}

TYPED_TEST(GlmQuat, RotateVector) {
  using T = TypeParam;
  orient_test::rng<T> r(102);
  for (int n = 0; n < kSamples; ++n) {
    const quat<T> q = r.unit_quat();
    const vec3<T> v = r.vec3(T(10));
    // glm's q * v rotates by q; v * q would rotate by the inverse (GLM-NOTES.md).
    const long double tol = T(10) * ulps(T(8)) * orient_test::fast_math_slack;
    ASSERT_TRUE(near(q * v, from_glm(to_glm(q) * to_glm(v)), tol));
    ASSERT_TRUE(near(conjugate(q) * v, from_glm(to_glm(v) * to_glm(q)), tol));
    ASSERT_TRUE(near(rotate(q, v), from_glm(glm::rotate(to_glm(q), to_glm(v))), tol));
  }
}

TYPED_TEST(GlmQuat, AngleAxisAngleAxis) {
  using T = TypeParam;
  orient_test::rng<T> r(103);
  for (int n = 0; n < kSamples; ++n) {
    const T a = r.uniform(T(0), two_pi_v<T>);
    const vec3<T> ax = r.unit_vec3();
    const quat<T> q = angle_axis(a, ax);
    ASSERT_TRUE(near(q, from_glm(glm::angleAxis(a, to_glm(ax))), ulps(T(4))));
    // GLM's angle uses acos/asin: a few ulps, more near its branch switch. For
    // w < −cos(1/2) it returns 2π minus the angle (its asin branch ignores the sign of w),
    // so there we check against the true angle only.
    if (q.w >= -std::cos(T(0.5))) {
      ASSERT_TRUE(near(angle(q), glm::angle(to_glm(q)), ulps(T(64))));
    } else {
      ASSERT_TRUE(near(angle(q), a, ulps(T(16)) * (T(1) + a)));
    }
    // GLM's axis divides by sqrt(1 − w²), which loses accuracy as sin(a/2) shrinks.
    const T s = std::sin(a / 2);
    if (s > T(0.01)) {
      ASSERT_TRUE(near(axis(q), from_glm(glm::axis(to_glm(q))), ulps(T(16)) / (s * s)));
    }
  }
  // Both use 3π/2 for a 3π/2 turn (range [0, 2π]) and +z for the identity's axis.
  const quat<T> q = angle_axis(T(3) * half_pi_v<T>, vec3<T>{0, 1, 0});
  EXPECT_TRUE(near(angle(q), glm::angle(to_glm(q)), ulps(T(16))));
  EXPECT_EQ(axis(quat<T>::identity()), from_glm(glm::axis(glm::qua<T>(T(1), glm::vec<3, T>(0)))));
}

TYPED_TEST(GlmQuat, LogExpPow) {
  using T = TypeParam;
  orient_test::rng<T> r(104);
  for (int n = 0; n < kSamples; ++n) {
    const quat<T> q = r.scaled_quat(T(0.5), T(2));
    ASSERT_TRUE(near(log(q), from_glm(glm::log(to_glm(q))), ulps(T(16))));
    // GLM's exp ignores the scalar part (it assumes a pure quaternion): compare on [0, v].
    const quat<T> pure(T(0), r.vec3(T(3)));
    ASSERT_TRUE(near(exp(pure), from_glm(glm::exp(to_glm(pure))), ulps(T(16))));
    // GLM's pow recovers the angle with asin when |w| > cos(1/2), which is wrong for w < 0,
    // and returns a real number when |v|² < ε: compare where it is right.
    const quat<T> u = r.unit_quat();
    const quat<T> p = u.w < T(0) ? -u : u;
    if (length_sq(p.vec()) > T(0.01)) {
      const T t = r.uniform(T(-2), T(2));
      if (std::fabs(t) > T(1e-3)) {
        ASSERT_TRUE(near(pow(p, t), from_glm(glm::pow(to_glm(p), t)), ulps(T(128))));
      }
    }
  }
}

TYPED_TEST(GlmQuat, RotationBetweenVectors) {
  using T = TypeParam;
  orient_test::rng<T> r(105);
  for (int n = 0; n < kSamples; ++n) {
    const vec3<T> u = r.unit_vec3(), v = r.unit_vec3();
    const T d = dot(u, v);
    // GLM returns the identity within ε of parallel and loses accuracy near opposite
    // (it forms 1 + cos θ); compare away from both.
    if (d > T(1) - T(1e-3) || d < T(-1) + T(1e-2)) continue;
    ASSERT_TRUE(same_rotation(from_to(u, v), from_glm(glm::rotation(to_glm(u), to_glm(v))),
                              ulps(T(64)) / (T(1) + d)));
  }
  // Opposite vectors: any perpendicular axis is right; both map u to −u. (For opposite
  // vectors off the axes, GLM's dot can round to just above −1 + ε and it then returns a
  // near-identity: checked for orient alone below.)
  EXPECT_TRUE(near(from_to(normalize(vec3<T>{1, 2, 3}), -normalize(vec3<T>{1, 2, 3})) *
                       normalize(vec3<T>{1, 2, 3}),
                   -normalize(vec3<T>{1, 2, 3}), ulps(T(8))));
  for (const vec3<T>& u :
       {vec3<T>{1, 0, 0}, vec3<T>{0, 1, 0}, vec3<T>{0, 0, 1}, vec3<T>{0, -1, 0}}) {
    const quat<T> g = from_glm(glm::rotation(to_glm(u), to_glm(-u)));
    EXPECT_TRUE(near(g * u, -u, ulps(T(8))));
    EXPECT_TRUE(near(from_to(u, -u) * u, -u, ulps(T(8))));
    EXPECT_TRUE(near(angle(from_to(u, -u)), angle(g), ulps(T(8))));
  }
}

TYPED_TEST(GlmQuat, LookRotationIsQuatLookAtLH) {
  using T = TypeParam;
  orient_test::rng<T> r(106);
  for (int n = 0; n < kSamples; ++n) {
    const vec3<T> f = r.unit_vec3(), up = r.unit_vec3();
    const T s = length(cross(f, up));
    if (s < T(0.05)) continue;
    // quatLookAt (= RH) maps −z to f; our look_rotation maps +z to f, as quatLookAtLH.
    const quat<T> g = from_glm(glm::quatLookAtLH(to_glm(f), to_glm(up)));
    ASSERT_TRUE(same_rotation(look_rotation(f, up), g, ulps(T(64)) / s));
    ASSERT_TRUE(same_rotation(look_rotation(f * T(7), up * T(0.3)), g, ulps(T(64)) / s));
  }
}
