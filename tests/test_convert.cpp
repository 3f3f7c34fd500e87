// Quaternion <-> matrix conversions (lecture 08-100/101), robust for every rotation,
// and the checked conversion that says why a matrix is not a rotation.

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <orient/convert.hpp>
#include <vector>

#include "support/approx.hpp"
#include "support/euler_cases.hpp"
#include "support/random.hpp"

namespace {

using namespace orient;
using orient_test::near_mat;
using orient_test::rotation_angle_error;
using orient_test::same_rotation;
using orient_test::ulps;

template <class T>
class Convert : public ::testing::Test {};
TYPED_TEST_SUITE(Convert, orient_test::float_types, );

// Tolerances in radians of rotation.
template <class T>
long double quat_mat_quat_tol() {
  return ulps<T>(6);
}

template <class T>
const char* type_name() {
  return sizeof(T) == 4 ? "float" : sizeof(T) == 8 ? "double" : "long double";
}

/// The hard inputs of matrix -> quaternion: 180° turns about random axes (trace −1),
/// turns near 180° (trace near −1), near the identity, and about each basis axis.
template <class T>
std::vector<quat<T>> corner_quats(orient_test::rng<T>& r) {
  std::vector<quat<T>> out;
  for (int n = 0; n < 300; ++n) {
    const vec3<T> axis = r.unit_vec3();
    out.push_back(quat<T>(T(0), axis));                                   // exactly 180°
    out.push_back(angle_axis(pi_v<T> - r.uniform(T(0), T(1e-3)), axis));  // near 180°
    out.push_back(angle_axis(pi_v<T> - T(std::pow(10.0L, -r.uniform(T(3), T(9)))), axis));
    out.push_back(angle_axis(r.uniform(T(-1e-4), T(1e-4)), axis));  // near identity
  }
  for (int i = 0; i < 3; ++i) {
    vec3<T> e{};
    e[static_cast<std::size_t>(i)] = T(1);
    out.push_back(quat<T>(T(0), e));
    out.push_back(quat<T>(T(0), -e));
    out.push_back(angle_axis(half_pi_v<T>, e));
  }
  out.push_back(quat<T>::identity());
  return out;
}

TYPED_TEST(Convert, ToMat3RotatesLikeTheQuaternion) {
  using T = TypeParam;
  orient_test::rng<T> r(31);
  for (int n = 0; n < 1000; ++n) {
    const quat<T> q = r.unit_quat();
    const mat3<T> m = to_mat3(q);
    const vec3<T> v = r.vec3(T(1));
    ASSERT_TRUE(orient_test::near(m * v, q * v, ulps<T>(8)));
    // 08-101: the columns are the rotated basis vectors.
    ASSERT_TRUE(orient_test::near(m.col(0), q * vec3<T>{1, 0, 0}, ulps<T>(4)));
    ASSERT_TRUE(orient_test::near(m.col(2), q * vec3<T>{0, 0, 1}, ulps<T>(4)));
    ASSERT_TRUE(is_rotation(m, ulps<T>(16)));
    // Products match: to_mat3(a b) = to_mat3(a) to_mat3(b).
    const quat<T> p = r.unit_quat();
    ASSERT_TRUE(near_mat(to_mat3(p * q), to_mat3(p) * m, ulps<T>(16)));
    ASSERT_TRUE(near_mat(to_mat4(q), mat4<T>(m), 0));
  }
}

TYPED_TEST(Convert, QuatMatQuatIsPlusMinusQ) {
  using T = TypeParam;
  orient_test::rng<T> r(32);
  long double worst_random = 0, worst_corner = 0, worst_norm = 0;
  for (int n = 0; n < 10000; ++n) {
    const quat<T> q = r.unit_quat();
    const quat<T> p = to_quat(to_mat3(q));
    const long double e = rotation_angle_error(p, q);
    worst_random = std::fmax(worst_random, e);
    ASSERT_LE(e, quat_mat_quat_tol<T>());
    // ±q, component by component (the sign is the one that makes the largest positive).
    const quat<T> s = dot(p, q) < 0 ? -q : q;
    ASSERT_TRUE(orient_test::near(p, s, ulps<T>(4)));
    worst_norm = std::fmax(worst_norm, std::fabs(static_cast<long double>(norm(p)) - 1));
  }
  for (const quat<T>& q : corner_quats(r)) {
    const quat<T> p = to_quat(to_mat3(q));
    const long double e = rotation_angle_error(p, q);
    worst_corner = std::fmax(worst_corner, e);
    ASSERT_LE(e, quat_mat_quat_tol<T>()) << orient_test::show(q);
    worst_norm = std::fmax(worst_norm, std::fabs(static_cast<long double>(norm(p)) - 1));
  }
  ASSERT_LE(worst_norm, ulps<T>(4));
  std::cout << "[measured] quat -> mat3 -> quat <" << type_name<T>() << ">: random "
            << static_cast<double>(worst_random / std::numeric_limits<T>::epsilon())
            << " eps, corners "
            << static_cast<double>(worst_corner / std::numeric_limits<T>::epsilon())
            << " eps, |norm - 1| "
            << static_cast<double>(worst_norm / std::numeric_limits<T>::epsilon()) << " eps\n";
}

TYPED_TEST(Convert, MatQuatMatIsTheSameMatrix) {
  using T = TypeParam;
  orient_test::rng<T> r(33);
  long double worst = 0;
  for (int n = 0; n < 5000; ++n) {
    const mat3<T> m = to_mat3(r.unit_quat());
    const long double e = orient_test::max_diff(to_mat3(to_quat(m)), m);
    worst = std::fmax(worst, e);
    ASSERT_LE(e, ulps<T>(8));
    ASSERT_TRUE(same_rotation(to_quat(mat4<T>(m, r.vec3(T(5)))), to_quat(m), 0));
  }
  std::cout << "[measured] mat3 -> quat -> mat3 <" << type_name<T>() << ">: max entry error "
            << static_cast<double>(worst / std::numeric_limits<T>::epsilon()) << " eps\n";
}

TYPED_TEST(Convert, RigidIsRotateThenTranslate) {
  using T = TypeParam;
  orient_test::rng<T> r(34);
  for (int n = 0; n < 500; ++n) {
    const quat<T> q = r.unit_quat();
    const vec3<T> t = r.vec3(T(10)), p = r.vec3(T(3));
    const mat4<T> m = rigid(q, t);
    ASSERT_TRUE(orient_test::near(transform_point(m, p), q * p + t, ulps<T>(64)));
    ASSERT_TRUE(orient_test::near(transform_vector(m, p), q * p, ulps<T>(16)));
    ASSERT_TRUE(near_mat(m, mat4<T>::translation(t) * to_mat4(q), ulps<T>(16)));
    ASSERT_EQ(m.row(3), (vec4<T>{0, 0, 0, 1}));
  }
}

TYPED_TEST(Convert, TryToQuatSaysWhy) {
  using T = TypeParam;
  orient_test::rng<T> r(35);
  for (int n = 0; n < 200; ++n) {
    const quat<T> q = r.unit_quat();
    const mat3<T> m = to_mat3(q);
    const auto ok = try_to_quat(m);
    ASSERT_TRUE(ok.has_value());
    ASSERT_TRUE(same_rotation(*ok, q, quat_mat_quat_tol<T>()));
    // Scaled, uniformly or along one axis.
    EXPECT_EQ(try_to_quat(m * T(2)).defect, matrix_defect::scaled);
    EXPECT_EQ(try_to_quat(m * T(0.9)).defect, matrix_defect::scaled);
    EXPECT_EQ(try_to_quat(m * mat3<T>::diagonal({1, 1, T(1.5)})).defect, matrix_defect::scaled);
    // Sheared.
    const auto sheared = try_to_quat(m * mat3<T>::from_rows({1, 0, T(0.2)}, {0, 1, 0}, {0, 0, 1}));
    EXPECT_FALSE(sheared);
    EXPECT_EQ(sheared.defect, matrix_defect::not_orthogonal);
    // Reflected.
    EXPECT_EQ(try_to_quat(m * mat3<T>::diagonal({-1, 1, 1})).defect, matrix_defect::reflection);
    EXPECT_EQ(try_to_quat(m * T(-1)).defect, matrix_defect::reflection);
    // The plain to_quat would silently return a wrong rotation for these; the checked
    // one returns the identity with the defect.
    EXPECT_EQ(*try_to_quat(m * T(2)), quat<T>::identity());
    // Within the tolerance (matrix creep) it passes and is unit.
    const mat3<T> crept =
        m + mat3<T>(r.vec3(tolerance<T>::rotation / 16), r.vec3(tolerance<T>::rotation / 16),
                    r.vec3(tolerance<T>::rotation / 16));
    const auto c = try_to_quat(crept);
    ASSERT_TRUE(c.has_value());
    EXPECT_TRUE(orient_test::near(norm(*c), T(1), ulps<T>(4)));
    EXPECT_TRUE(same_rotation(*c, q, tolerance<T>::rotation));
  }
  mat3<T> bad;
  bad(1, 1) = std::numeric_limits<T>::quiet_NaN();
  EXPECT_EQ(try_to_quat(bad).defect, matrix_defect::non_finite);
  bad(1, 1) = -std::numeric_limits<T>::infinity();
  EXPECT_EQ(try_to_quat(bad).defect, matrix_defect::non_finite);
  EXPECT_EQ(try_to_quat(mat3<T>::diagonal({0, 0, 0})).defect, matrix_defect::scaled);
  EXPECT_EQ(try_to_quat(mat4<T>(mat3<T>(), vec3<T>{1, 2, 3})).defect, matrix_defect::none);
  EXPECT_EQ(try_to_quat(mat3<T>() * T(2)).value_or(quat<T>::from_wxyz(0, 1, 0, 0)),
            quat<T>::from_wxyz(0, 1, 0, 0));
}

// to_quat(mat3) has a SIMD-lane version in builds that target AVX-512VL; it must give the
// plain scalar version's result to the bit for every finite matrix: rotations, their
// corners (ties between the candidates), and matrices that are not rotations at all,
// tiny, huge, with ±0 entries. In other builds to_quat is the scalar version itself.
TYPED_TEST(Convert, ToQuatIsTheScalarVersionToTheBit) {
  using T = TypeParam;
  orient_test::rng<T> r(35);
  std::vector<mat3<T>> ms;
  for (int n = 0; n < 20000; ++n) ms.push_back(to_mat3(r.unit_quat()));
  for (const quat<T>& q : corner_quats(r)) ms.push_back(to_mat3(q));
  const T scales[] = {T(1),
                      T(2),
                      T(1e-30),
                      T(1e30),
                      std::numeric_limits<T>::max() / 2,
                      std::numeric_limits<T>::denorm_min()};
  for (const T scale : scales) {
    for (int n = 0; n < 2000; ++n)
      ms.push_back(mat3<T>(r.vec3(scale), r.vec3(scale), r.vec3(scale)));
  }
  // Entries from a small set, so that candidates tie and entries are ±0.
  const T few[] = {T(0), -T(0), T(1), T(-1), T(0.5), T(-0.5)};
  for (int n = 0; n < 4000; ++n) {
    mat3<T> m;
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t j = 0; j < 3; ++j)
        m(i, j) = few[static_cast<std::size_t>(r.uniform(T(0), T(6))) % 6];
    ms.push_back(m);
  }
  ms.push_back(mat3<T>());
  ms.push_back(mat3<T>(vec3<T>{}, vec3<T>{}, vec3<T>{}));
  for (const mat3<T>& m : ms) {
    const quat<T> a = to_quat(m), b = detail::to_quat_generic(m);
    ASSERT_TRUE(orient_test::same_value(a, b))
        << orient_test::show(a) << " vs " << orient_test::show(b);
  }
}

TYPED_TEST(Convert, NanInNanOut) {
  using T = TypeParam;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      mat3<T> m = to_mat3(angle_axis(T(2.5), vec3<T>{1, 2, 3}));
      m(i, j) = nan;
      const quat<T> q = to_quat(m);
      EXPECT_TRUE(std::isnan(q.w) || std::isnan(q.x) || std::isnan(q.y) || std::isnan(q.z))
          << i << j;
    }
  }
  EXPECT_TRUE(std::isnan(to_mat3(quat<T>::from_wxyz(nan, 0, 0, 0))(0, 1) +
                         to_mat3(quat<T>::from_wxyz(nan, 0, 0, 0))(1, 1)));
}

}  // namespace
