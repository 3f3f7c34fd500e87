// mat3 and mat4: layout, products, transpose, determinant, inverses, the rotation check,
// and the two repairs of matrix creep (lecture 08-4 to 08-11).

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <orient/convert.hpp>
#include <orient/mat3.hpp>
#include <orient/mat4.hpp>

#include "support/approx.hpp"
#include "support/euler_cases.hpp"
#include "support/random.hpp"

namespace {

using namespace orient;
using orient_test::near_mat;
using orient_test::ulps;

template <class T>
class Mat : public ::testing::Test {};
TYPED_TEST_SUITE(Mat, orient_test::float_types, );

template <class T>
mat3<T> random_mat3(orient_test::rng<T>& r) {
  return mat3<T>(r.vec3(T(2)), r.vec3(T(2)), r.vec3(T(2)));
}
template <class T>
mat4<T> random_mat4(orient_test::rng<T>& r) {
  const auto v = [&] {
    return vec4<T>(r.uniform(T(-2), T(2)), r.uniform(T(-2), T(2)), r.uniform(T(-2), T(2)),
                   r.uniform(T(-2), T(2)));
  };
  return mat4<T>(v(), v(), v(), v());
}
template <class T>
T frobenius(const mat3<T>& m) {
  T s = 0;
  for (const auto& c : m.c) s += length_sq(c);
  return std::sqrt(s);
}

TYPED_TEST(Mat, ColumnStorageAndRowColIndexing) {
  using T = TypeParam;
  const mat3<T> m = mat3<T>::from_rows({1, 2, 3}, {4, 5, 6}, {7, 8, 9});
  EXPECT_EQ(m(0, 1), T(2));
  EXPECT_EQ(m(1, 0), T(4));
  EXPECT_EQ(m.col(1), (vec3<T>{2, 5, 8}));  // columns are stored
  EXPECT_EQ(m.c[2].x, T(3));
  EXPECT_EQ(m.row(2), (vec3<T>{7, 8, 9}));
  EXPECT_EQ(m * vec3<T>(1, 0, 0), m.col(0));  // column vectors: M e_j is column j
  EXPECT_EQ(mat3<T>(), mat3<T>::identity());
  EXPECT_EQ(transpose(m), mat3<T>::from_rows({1, 4, 7}, {2, 5, 8}, {3, 6, 9}));
  const mat4<T> n =
      mat4<T>::from_rows({1, 2, 3, 4}, {5, 6, 7, 8}, {9, 10, 11, 12}, {13, 14, 15, 16});
  EXPECT_EQ(n(0, 3), T(4));
  EXPECT_EQ(n.col(3), (vec4<T>{4, 8, 12, 16}));
  EXPECT_EQ(transpose(n)(3, 0), T(4));
  EXPECT_EQ(mat4<T>(), mat4<T>::identity());
}

TYPED_TEST(Mat, ProductsComposeRightToLeft) {
  using T = TypeParam;
  orient_test::rng<T> r(1);
  for (int n = 0; n < 200; ++n) {
    const mat3<T> a = random_mat3(r), b = random_mat3(r);
    const vec3<T> v = r.vec3(T(1));
    // (A B) v = A (B v): B applies first.
    EXPECT_TRUE(orient_test::near((a * b) * v, a * (b * v), ulps<T>(32)));
    // Entry (i, j) of A B is row i of A dot column j of B.
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t j = 0; j < 3; ++j)
        EXPECT_TRUE(orient_test::near((a * b)(i, j), dot(a.row(i), b.col(j)), ulps<T>(16)));
    EXPECT_TRUE(near_mat(transpose(a * b), transpose(b) * transpose(a), ulps<T>(16)));
    const mat4<T> c = random_mat4(r), d = random_mat4(r);
    const vec4<T> w(r.uniform(T(-1), T(1)), r.uniform(T(-1), T(1)), r.uniform(T(-1), T(1)), T(1));
    EXPECT_TRUE(orient_test::near((c * d) * w, c * (d * w), ulps<T>(64)));
  }
}

TYPED_TEST(Mat, Determinant) {
  using T = TypeParam;
  EXPECT_EQ(determinant(mat3<T>::diagonal({2, 3, 4})), T(24));
  EXPECT_EQ(determinant(mat3<T>::diagonal({1, 1, -1})), T(-1));
  EXPECT_EQ(determinant(mat4<T>(mat3<T>::diagonal({2, 3, 4}), vec3<T>{5, 6, 7})), T(24));
  orient_test::rng<T> r(2);
  for (int n = 0; n < 200; ++n) {
    const mat3<T> a = random_mat3(r), b = random_mat3(r);
    EXPECT_TRUE(
        orient_test::near(determinant(a * b), determinant(a) * determinant(b), ulps<T>(256)));
    EXPECT_TRUE(orient_test::near(determinant(to_mat3(r.unit_quat())), T(1), ulps<T>(8)));
    const mat4<T> c = random_mat4(r), d = random_mat4(r);
    EXPECT_TRUE(
        orient_test::near(determinant(c * d), determinant(c) * determinant(d), ulps<T>(4096)));
    EXPECT_TRUE(orient_test::near(determinant(transpose(c)), determinant(c), ulps<T>(256)));
  }
}

TYPED_TEST(Mat, GeneralInverse) {
  using T = TypeParam;
  orient_test::rng<T> r(3);
  for (int n = 0; n < 500; ++n) {
    const mat3<T> a = random_mat3(r);
    const auto inv = try_inverse(a);
    ASSERT_TRUE(inv.has_value());
    // The residual is bounded by the condition number; random matrices are well
    // conditioned except rarely, so scale the tolerance by |a| |a⁻¹|.
    const T cond = frobenius(a) * frobenius(*inv);
    EXPECT_TRUE(near_mat(a * *inv, mat3<T>(), ulps<T>(8) * cond));
    const mat4<T> b = random_mat4(r);
    const auto inv4 = try_inverse(b);
    ASSERT_TRUE(inv4.has_value());
    EXPECT_LE(orient_test::max_diff(b * *inv4, mat4<T>()),
              1e3L * ulps<T>(1) * (1 + std::fabs(1 / determinant(b))));
  }
  // Tiny and huge, but perfectly conditioned: the determinant alone would underflow or
  // overflow (1e-15³ and 1e15³ in float).
  for (T s : {T(1e-15), T(1e15)}) {
    const mat3<T> a = to_mat3(r.unit_quat()) * s;
    const auto inv = try_inverse(a);
    ASSERT_TRUE(inv.has_value()) << static_cast<double>(s);
    EXPECT_TRUE(near_mat(a * *inv, mat3<T>(), ulps<T>(16)));
    const mat4<T> b = mat4<T>(to_mat3(r.unit_quat())) * s;
    const auto inv4 = try_inverse(b);
    ASSERT_TRUE(inv4.has_value());
    EXPECT_TRUE(near_mat(b * *inv4, mat4<T>(), ulps<T>(16)));
  }
}

TYPED_TEST(Mat, SingularAndNonFiniteInverse) {
  using T = TypeParam;
  const mat3<T> singular = mat3<T>::from_rows({1, 2, 3}, {2, 4, 6}, {0, 1, 1});
  EXPECT_FALSE(try_inverse(singular).has_value());
  // Scaled exactly (every product stays exact), it stays singular, also when its
  // determinant is too small or too large for T and the inverse rescales it first.
  for (const T s : {T(3), T(1) / T(64), std::ldexp(T(1), -100), std::ldexp(T(1), 100)}) {
    EXPECT_FALSE(try_inverse(singular * s).has_value()) << static_cast<double>(s);
    mat4<T> s4(singular * s);
    s4(3, 3) = s;
    EXPECT_FALSE(try_inverse(s4).has_value()) << static_cast<double>(s);
  }
  // The inverse of a matrix of subnormal entries does not fit in T: nullopt, not NaN.
  EXPECT_FALSE(
      try_inverse(mat3<T>::diagonal(vec3<T>{1, 2, 4} * std::numeric_limits<T>::denorm_min()))
          .has_value());
  EXPECT_FALSE(try_inverse(mat3<T>::diagonal({0, 0, 0})).has_value());
  int& count = orient_test::assert_count();
  count = 0;
  EXPECT_EQ(inverse(singular), mat3<T>::identity());
  EXPECT_EQ(count, 1);
  mat4<T> s4;
  s4(2, 2) = 0;
  s4(2, 3) = 0;
  s4(3, 2) = 0;
  s4(3, 3) = 0;
  EXPECT_FALSE(try_inverse(s4).has_value());
  count = 0;
  EXPECT_EQ(inverse(s4), mat4<T>::identity());
  EXPECT_EQ(count, 1);
  mat3<T> nan_m;
  nan_m(1, 2) = std::numeric_limits<T>::quiet_NaN();
  const auto r = try_inverse(nan_m);
  ASSERT_TRUE(r.has_value());
  EXPECT_TRUE(std::isnan((*r)(0, 0)));
  mat4<T> inf_m;
  inf_m(0, 0) = std::numeric_limits<T>::infinity();
  EXPECT_TRUE(std::isnan(inverse(inf_m)(1, 1)));
}

TYPED_TEST(Mat, CheapInverses) {
  using T = TypeParam;
  orient_test::rng<T> r(4);
  for (int n = 0; n < 200; ++n) {
    const quat<T> q = r.unit_quat();
    const mat3<T> m = to_mat3(q);
    // 08-4: the inverse of a rotation is its transpose.
    EXPECT_EQ(inverse_rotation(m), transpose(m));
    EXPECT_TRUE(near_mat(inverse_rotation(m), inverse(m), ulps<T>(8)));
    EXPECT_TRUE(near_mat(inverse_rotation(m) * m, mat3<T>(), ulps<T>(8)));
    const mat4<T> a = rigid(q, r.vec3(T(10)));
    EXPECT_TRUE(near_mat(inverse_rigid(a), inverse(a), ulps<T>(64)));
    EXPECT_TRUE(near_mat(inverse_rigid(a) * a, mat4<T>(), ulps<T>(64)));
  }
}

TYPED_TEST(Mat, TransformPointAndVector) {
  using T = TypeParam;
  const mat4<T> a = rigid(angle_axis(half_pi_v<T>, vec3<T>{0, 0, 1}), vec3<T>{10, 20, 30});
  EXPECT_TRUE(
      orient_test::near(transform_point(a, vec3<T>{1, 0, 0}), vec3<T>{10, 21, 30}, ulps<T>(64)));
  EXPECT_TRUE(
      orient_test::near(transform_vector(a, vec3<T>{1, 0, 0}), vec3<T>{0, 1, 0}, ulps<T>(4)));
  const vec4<T> h = a * vec4<T>(vec3<T>{1, 0, 0}, T(1));
  EXPECT_TRUE(orient_test::near(vec3<T>{h.x, h.y, h.z}, transform_point(a, vec3<T>{1, 0, 0}), 0));
  EXPECT_EQ(translation_part(mat4<T>::translation({1, 2, 3})), (vec3<T>{1, 2, 3}));
  EXPECT_EQ(linear_part(mat4<T>(mat3<T>::diagonal({1, 2, 3}), {4, 5, 6})),
            mat3<T>::diagonal({1, 2, 3}));
}

TYPED_TEST(Mat, CheckRotationSaysWhy) {
  using T = TypeParam;
  orient_test::rng<T> r(5);
  const mat3<T> rot = to_mat3(r.unit_quat());
  EXPECT_EQ(check_rotation(rot), matrix_defect::none);
  EXPECT_TRUE(is_rotation(rot));
  EXPECT_EQ(check_rotation(rot * T(1.01)), matrix_defect::scaled);
  EXPECT_EQ(check_rotation(rot * mat3<T>::diagonal({1, 2, 1})), matrix_defect::scaled);
  EXPECT_EQ(check_rotation(rot * mat3<T>::from_rows({1, T(0.1), 0}, {0, 1, 0}, {0, 0, 1})),
            matrix_defect::not_orthogonal);
  EXPECT_EQ(check_rotation(rot * mat3<T>::diagonal({1, 1, -1})), matrix_defect::reflection);
  EXPECT_EQ(check_rotation(mat3<T>::diagonal({0, 1, 1})), matrix_defect::scaled);
  mat3<T> bad = rot;
  bad(2, 1) = std::numeric_limits<T>::infinity();
  EXPECT_EQ(check_rotation(bad), matrix_defect::non_finite);
  bad(2, 1) = std::numeric_limits<T>::quiet_NaN();
  EXPECT_EQ(check_rotation(bad), matrix_defect::non_finite);
  EXPECT_FALSE(is_rotation(bad));
  // The tolerance: creep well inside passes, well outside fails.
  const T tol = tolerance<T>::rotation;
  EXPECT_TRUE(is_rotation(rot * (T(1) + tol / 8)));
  EXPECT_FALSE(is_rotation(rot * (T(1) + tol * 4)));
  EXPECT_TRUE(is_rotation(rot * T(1.01), T(0.05)));
  // At every scale the shear is found first (the products overflowed or underflowed, and a
  // sheared matrix times 1e20 or 1e-20 in float read as merely scaled), and the scale.
  const mat3<T> shear = rot * mat3<T>::from_rows({1, T(0.1), 0}, {0, 1, 0}, {0, 0, 1});
  const T big = std::sqrt(std::numeric_limits<T>::max()) * T(16);
  const T small = std::sqrt(std::numeric_limits<T>::min()) / T(16);
  for (T k : {big, small, T(1e-3), T(1e3)}) {
    EXPECT_EQ(check_rotation(shear * k), matrix_defect::not_orthogonal) << k;
    EXPECT_EQ(check_rotation(rot * k), matrix_defect::scaled) << k;
  }
  // A NaN or negative tolerance accepts nothing.
  EXPECT_EQ(check_rotation(rot, std::numeric_limits<T>::quiet_NaN()), matrix_defect::non_finite);
  EXPECT_EQ(check_rotation(rot, T(-1)), matrix_defect::non_finite);
  EXPECT_FALSE(try_to_quat(rot, std::numeric_limits<T>::quiet_NaN()).has_value());
}

template <class T>
mat3<T> creep(orient_test::rng<T>& r, const mat3<T>& m, T amount) {
  return m + mat3<T>(r.vec3(amount), r.vec3(amount), r.vec3(amount));
}

TYPED_TEST(Mat, OrthonormalizeIsGramSchmidtKeepingX) {
  using T = TypeParam;
  orient_test::rng<T> r(6);
  for (int n = 0; n < 500; ++n) {
    const mat3<T> rot = to_mat3(r.unit_quat());
    const mat3<T> m = creep(r, rot, T(0.05));
    const mat3<T> o = orthonormalize(m);
    EXPECT_TRUE(is_rotation(o, ulps<T>(16)));
    // x keeps its direction; y stays in the plane of the first two columns.
    EXPECT_TRUE(orient_test::near(o.col(0), normalize(m.col(0)), ulps<T>(4)));
    EXPECT_TRUE(
        orient_test::near(dot(cross(m.col(0), m.col(1)), o.col(2)) > 0 ? T(1) : T(-1), T(1), 0));
    EXPECT_TRUE(orient_test::near(dot(o.col(1), cross(m.col(0), m.col(1))), T(0), ulps<T>(64)));
    // A rotation is left as it is.
    EXPECT_TRUE(near_mat(orthonormalize(rot), rot, ulps<T>(8)));
  }
  // Degenerate input.
  const mat3<T> dependent = mat3<T>::from_columns({1, 0, 0}, {2, 0, 0}, {3, 0, 0});
  EXPECT_TRUE(is_rotation(orthonormalize(dependent), ulps<T>(8)));
  int& count = orient_test::assert_count();
  count = 0;
  EXPECT_EQ(orthonormalize(mat3<T>::from_columns({0, 0, 0}, {0, 1, 0}, {0, 0, 1})),
            mat3<T>::identity());
  EXPECT_EQ(count, 1);
  mat3<T> nan_m;
  nan_m(0, 0) = std::numeric_limits<T>::quiet_NaN();
  EXPECT_TRUE(std::isnan(orthonormalize(nan_m)(1, 1)));
}

TYPED_TEST(Mat, NearestRotationIsTheClosest) {
  using T = TypeParam;
  orient_test::rng<T> r(7);
  long double worst_identity = 0;
  for (int n = 0; n < 300; ++n) {
    const mat3<T> rot = to_mat3(r.unit_quat());
    // A rotation comes back as itself.
    const long double e = orient_test::max_diff(nearest_rotation(rot), rot);
    worst_identity = std::fmax(worst_identity, e);
    ASSERT_LE(e, ulps<T>(16));
    // A positive scale does not change the nearest rotation.
    EXPECT_TRUE(near_mat(nearest_rotation(rot * T(3.5)), rot, ulps<T>(16)));
    // With creep it is a rotation, and no farther (Frobenius) than Gram-Schmidt's answer or
    // a few nearby rotations.
    const mat3<T> m = creep(r, rot, T(0.1));
    const mat3<T> p = nearest_rotation(m);
    ASSERT_TRUE(is_rotation(p, ulps<T>(16)));
    const T d = frobenius(p - m);
    EXPECT_LE(d, frobenius(orthonormalize(m) - m) + ulps<T>(16));
    const quat<T> qp = to_quat(p);
    for (int k = 0; k < 8; ++k) {
      const mat3<T> other = to_mat3(r.quat_near(qp, T(0.01)));
      EXPECT_LE(d, frobenius(other - m) + ulps<T>(64));
    }
    // A reflection, a singular and a random matrix still give a rotation.
    EXPECT_TRUE(is_rotation(nearest_rotation(rot * mat3<T>::diagonal({1, 1, -1})), ulps<T>(16)));
    EXPECT_TRUE(is_rotation(nearest_rotation(rot * mat3<T>::diagonal({1, 2, 0})), ulps<T>(16)));
    EXPECT_TRUE(is_rotation(nearest_rotation(random_mat3(r)), ulps<T>(16)));
  }
  // det < 0: M = D |M| with D = diag(1, 1, −1); the nearest rotation flips the sign of the
  // direction of the smallest singular value. diag(3, 2, −1): smallest is z, so the
  // identity (trace(Rᵀ M) = 4); diag(3, 2, −5): smallest is y, so diag(1, −1, −1) (trace 6).
  EXPECT_TRUE(near_mat(nearest_rotation(mat3<T>::diagonal({3, 2, -1})), mat3<T>(), ulps<T>(8)));
  EXPECT_TRUE(near_mat(nearest_rotation(mat3<T>::diagonal({3, 2, -5})),
                       mat3<T>::diagonal({1, -1, -1}), ulps<T>(8)));
  EXPECT_EQ(nearest_rotation(mat3<T>::diagonal({0, 0, 0})), mat3<T>());
  // Scale-free down to the subnormals and up to the largest finite entries: a scaled
  // rotation gives the rotation (1 / k overflowed for a subnormal largest entry k, so
  // diag(1e-39f) gave NaN).
  {
    const mat3<T> rot = to_mat3(r.unit_quat());
    for (T scale : {std::numeric_limits<T>::denorm_min() * T(4), std::numeric_limits<T>::min(),
                    std::numeric_limits<T>::min() / T(3), std::numeric_limits<T>::max() / T(2)}) {
      if (scale < std::numeric_limits<T>::min() && !orient_test::subnormals_work<T>()) {
        continue;  // flush-to-zero (-ffast-math): a subnormal scale is 0
      }
      const mat3<T> d = mat3<T>::diagonal({scale, scale, scale});
      EXPECT_TRUE(near_mat(nearest_rotation(d), mat3<T>(), ulps<T>(8))) << scale;
      // Subnormal entries lose precision themselves: only the largest ones are exact.
      if (scale >= std::numeric_limits<T>::min()) {
        EXPECT_TRUE(near_mat(nearest_rotation(rot * scale), rot, ulps<T>(16))) << scale;
      }
    }
  }
  mat3<T> nan_m;
  nan_m(2, 0) = std::numeric_limits<T>::quiet_NaN();
  EXPECT_TRUE(std::isnan(nearest_rotation(nan_m)(0, 0)));
  std::cout << "[measured] nearest_rotation(rotation) max entry error: "
            << static_cast<double>(worst_identity / std::numeric_limits<T>::epsilon()) << " eps\n";
}

}  // namespace
