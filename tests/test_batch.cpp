// Batch kernels (orient/batch.hpp): every path (scalar, AVX2 where the CPU has it,
// automatic) and both layouts (array of structs, structure of arrays) give the scalar
// functions' results within the stated tolerances, at counts that cover the SIMD tails
// (0, 1, 7, 8, 9, 1000), on random and edge inputs (equal, opposite, nearly equal,
// nearly opposite and orthogonal pairs; t = 0, t = 1, extrapolation), in place, and
// without writing past n.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <iostream>
#include <iterator>
#include <limits>
#include <orient/batch.hpp>
#include <orient/convert.hpp>
#include <orient/euler.hpp>
#include <orient/interpolate.hpp>
#include <orient/quat.hpp>
#include <type_traits>
#include <vector>

#include "support/approx.hpp"
#include "support/euler_cases.hpp"
#include "support/random.hpp"

namespace {

using orient::batch_path;
using orient::quat;
using orient::vec3;

template <class T>
struct tol;
// rotate: the batch paths differ from q * v only by rounding (FMA contraction; the
// many-by-one lanes turn by to_mat3(q), the same linear map); componentwise, relative to |v|.
// slerp: batch vs orient::slerp, and batch vs a long-double reference, as the angle of
// the rotation between the results (radians). Measured worst cases over these inputs and
// over 10⁶ pairs in bench/accuracy.cpp (AVX2 and AVX-512 paths): float 3.5e-7, double
// 6.0e-16.
// slerp_fast: batch vs the long-double reference (slerp_fast's bound: float 3.7e-7 rad,
// double 1.7e-10, its polynomials; measured for the lanes over 10⁶ pairs: 3.3e-7 and
// 1.7e-10), vs orient::slerp_fast (the lanes differ from it by rounding only: 3.9e-7 and
// 6.9e-16 measured) and vs orient::slerp (both errors).
template <>
struct tol<float> {
  static constexpr long double rotate = 8 * 1.1920929e-7L;
  static constexpr long double slerp_ref = 4.0e-7L;
  static constexpr long double slerp_vs_scalar = 4.5e-7L;
  static constexpr long double fast_ref = 4.5e-7L;
  static constexpr long double fast_vs_scalar = 4.5e-7L;
};
template <>
struct tol<double> {
  static constexpr long double rotate = 8 * 2.220446049250313e-16L;
  static constexpr long double slerp_ref = 8.0e-16L;
  static constexpr long double slerp_vs_scalar = 1.0e-15L;
  static constexpr long double fast_ref = 2.5e-10L;
  static constexpr long double fast_vs_scalar = 1.5e-15L;
};
template <>
struct tol<long double> {
  static constexpr long double rotate = 8 * std::numeric_limits<long double>::epsilon();
  static constexpr long double slerp_ref = 64 * std::numeric_limits<long double>::epsilon();
  static constexpr long double slerp_vs_scalar = 64 * std::numeric_limits<long double>::epsilon();
  static constexpr long double fast_ref = 2.5e-10L;
  static constexpr long double fast_vs_scalar = 0;  // scalar path only: bit for bit
};

const std::size_t counts[] = {0, 1, 7, 8, 9, 1000};
const batch_path paths[] = {batch_path::scalar, batch_path::avx2, batch_path::avx512,
                            batch_path::automatic};

/// Shortest-arc slerp in long double, by the textbook formula with θ from atan2 (accurate
/// at both ends); the θ → 0 limit is the linear blend.
template <class T>
quat<long double> ref_slerp(const quat<T>& a, const quat<T>& b, T t) {
  using L = long double;
  const quat<L> p = quat<L>::from_xyzw(a.x, a.y, a.z, a.w);
  quat<L> q = quat<L>::from_xyzw(b.x, b.y, b.z, b.w);
  if (orient::dot(p, q) < 0) q = -q;
  const L theta = 2 * std::atan2(orient::norm(p - q), orient::norm(p + q));
  const L tt = t;
  if (theta == 0) return p * (1 - tt) + q * tt;
  const L s = std::sin(theta);
  return p * (std::sin((1 - tt) * theta) / s) + q * (std::sin(tt * theta) / s);
}

/// Unit pairs with the hard cases mixed into the random ones, so that they land in SIMD
/// lanes and in the tails.
template <class T>
struct pairs {
  std::vector<quat<T>> a, b;
  std::vector<T> t;
  std::vector<bool> orthogonal;  // dot(a, b) == 0 exactly: both arcs are shortest
  explicit pairs(std::size_t n, std::uint64_t seed) {
    orient_test::rng<T> r(seed);
    for (std::size_t i = 0; i < n; ++i) {
      const quat<T> p = r.unit_quat();
      quat<T> q;
      switch (i % 9) {
        case 0:
          q = p;
          break;  // equal
        case 1:
          q = -p;
          break;  // opposite
        case 2:
          q = r.quat_near(p, T(1e-3));
          break;  // nearly equal
        case 3:
          q = -r.quat_near(p, T(2) * std::numeric_limits<T>::epsilon());
          break;
        case 4:
          q = quat<T>::from_xyzw(-p.y, p.x, -p.w, p.z);
          break;  // dot exactly 0
        default:
          q = r.unit_quat();
          break;
      }
      a.push_back(p);
      b.push_back(q);
      orthogonal.push_back(i % 9 == 4);
      switch (i % 7) {
        case 0:
          t.push_back(T(0));
          break;
        case 1:
          t.push_back(T(1));
          break;
        default:
          t.push_back(r.uniform(T(0), T(1)));
          break;
      }
    }
  }
};

struct batch_error {
  long double ref, scalar;  // rotation angle to the long-double reference and to slerp
  bool same_sign;           // the same representative as slerp (dot with it ≥ 0)
};

/// The errors of a batch result for pair i at t. For an exactly orthogonal pair both arcs
/// are shortest and a contracted (FMA) dot product, in the batch kernel or in slerp, may
/// round to either sign: there the result must match the reference of one of the two
/// arcs, and it is not compared with slerp's choice.
template <class T>
quat<T> rounded_ref(const quat<T>& a, const quat<T>& b, T t) {
  const quat<long double> r = ref_slerp(a, b, t);
  return quat<T>::from_xyzw(T(r.x), T(r.y), T(r.z), T(r.w));
}
/// scalar_fn: the function the batch result is compared with (orient::slerp by default).
template <class T>
quat<T> scalar_slerp(const quat<T>& a, const quat<T>& b, T t) {
  return orient::slerp(a, b, t);
}
template <class T>
quat<T> scalar_slerp_fast(const quat<T>& a, const quat<T>& b, T t) {
  return orient::slerp_fast(a, b, t);
}
template <class T>
batch_error errors(const pairs<T>& P, std::size_t i, T t, const quat<T>& got,
                   quat<T> (*scalar_fn)(const quat<T>&, const quat<T>&, T) = scalar_slerp<T>) {
  const quat<T>& a = P.a[i];
  const quat<T>& b = P.b[i];
  if (P.orthogonal[i]) {
    const long double e = std::fmin(orient_test::rotation_angle_error(got, rounded_ref(a, b, t)),
                                    orient_test::rotation_angle_error(got, rounded_ref(a, -b, t)));
    return batch_error{e, 0, true};
  }
  const quat<T> scalar = scalar_fn(a, b, t);
  return batch_error{orient_test::rotation_angle_error(got, rounded_ref(a, b, t)),
                     orient_test::rotation_angle_error(got, scalar),
                     orient::dot(got, scalar) >= T(0)};
}

template <class T>
class Batch : public ::testing::Test {};
TYPED_TEST_SUITE(Batch, orient_test::float_types);

TYPED_TEST(Batch, ActivePathIsReported) {
  const batch_path p = orient::active_batch_path();
  // The CPU's answer, whatever this translation unit's -march: avx2 exactly when the CPU has
  // AVX2 and FMA and the build has the kernels (x86-64, g++ or clang++, intrinsics allowed).
#if ORIENT_DETAIL_BATCH_SIMD
  __builtin_cpu_init();
  const bool avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  EXPECT_EQ(p, avx2 ? batch_path::avx2 : batch_path::scalar);
#else
  EXPECT_EQ(p, batch_path::scalar);
#endif
  EXPECT_STREQ(orient::batch_path_name(batch_path::avx512), "avx512");
  EXPECT_STREQ(orient::batch_path_name(batch_path::scalar), "scalar");
  EXPECT_STREQ(orient::batch_path_name(batch_path::avx2), "avx2");
  EXPECT_STREQ(orient::batch_path_name(batch_path::automatic), "automatic");
}

TYPED_TEST(Batch, RotateManyByOneMatchesScalar) {
  using T = TypeParam;
  orient_test::rng<T> r(11);
  std::vector<vec3<T>> in;
  for (int i = 0; i < 1001; ++i) in.push_back(r.vec3(T(10)));
  const vec3<T> sentinel{T(7), T(-7), T(7)};
  for (batch_path path : paths) {
    for (std::size_t n : counts) {
      const quat<T> q = r.unit_quat();
      std::vector<vec3<T>> out(n + 1, sentinel);
      orient::rotate(q, in.data(), out.data(), n, path);
      orient::vec3_soa<T> soa_in(in.data(), n), soa_out(n);
      orient::rotate(q, soa_in, soa_out, path);
      for (std::size_t i = 0; i < n; ++i) {
        const vec3<T> expect = q * in[i];
        const long double tl = tol<T>::rotate * std::fmax(1.0L, orient::length(in[i]));
        ASSERT_TRUE(orient_test::near(out[i], expect, tl)) << "aos n=" << n << " i=" << i;
        ASSERT_TRUE(orient_test::near(soa_out.get(i), expect, tl)) << "soa n=" << n << " i=" << i;
      }
      EXPECT_EQ(out[n], sentinel) << "wrote past n=" << n;
    }
  }
}

// The many-by-one lanes of AVX-512 work on the interleaved scalars (a vector's three
// scalars can sit in two registers): a non-finite vector, at register and block seams
// too, gives a non-finite result and leaves every other vector's result alone.
TYPED_TEST(Batch, RotateManyByOneKeepsEachVectorToItself) {
  using T = TypeParam;
  const T inf = std::numeric_limits<T>::infinity(), nan = std::numeric_limits<T>::quiet_NaN();
  orient_test::rng<T> r(27);
  for (batch_path path : paths) {
    for (std::size_t n : {std::size_t(40), std::size_t(47)}) {
      std::vector<vec3<T>> in;
      for (std::size_t i = 0; i < n; ++i) in.push_back(r.vec3(T(10)));
      const std::size_t bad[] = {2, 5, 10, 21, 26, n - 1};
      in[2].y = nan, in[5].x = inf, in[10].z = nan, in[21].y = -inf, in[26].x = nan;
      in[n - 1].z = inf;
      const quat<T> q = r.unit_quat();
      std::vector<vec3<T>> out(n);
      orient::rotate(q, in.data(), out.data(), n, path);
      orient::vec3_soa<T> soa_in(in.data(), n), soa_out(n);
      orient::rotate(q, soa_in, soa_out, path);
      for (std::size_t i = 0; i < n; ++i) {
        const vec3<T> got[2] = {out[i], soa_out.get(i)};
        for (const vec3<T>& g : got) {
          if (std::find(std::begin(bad), std::end(bad), i) != std::end(bad)) {
            EXPECT_FALSE(std::isfinite(g.x) || std::isfinite(g.y) || std::isfinite(g.z))
                << "n=" << n << " i=" << i;
          } else {
            EXPECT_TRUE(orient_test::near(g, q * in[i], tol<T>::rotate * orient::length(in[i])))
                << "n=" << n << " i=" << i;
          }
        }
      }
    }
  }
}

// Euler angles to quaternions, every path, all 12 sequences and both frames, and the rpy
// entry point, against std::sin/cos in long double, as the angle of the rotation between
// result and reference. Any path: the scalar function's bounds (4 ε); the SIMD lanes:
// those of euler.hpp's own lanes (float 2 ε, double 3 ε; measured here below 1.3 ε).
// Angles: random in [−7, 7], ±0, multiples of π/2, tiny, up to the lanes' limit (|a/2| ≤
// 1e5); past it in the next test.
template <class T>
long double euler_angle_error(const quat<T>& q, const orient::euler<T>& e, orient::axes ax,
                              orient::frame f) {
  const quat<long double> ref =
      orient::to_quat(orient::euler<long double>(e.first, e.second, e.third), ax, f);
  const quat<long double> ql = quat<long double>::from_xyzw(q.x, q.y, q.z, q.w);
  return 2 * std::fmin(orient::norm(ql - ref), orient::norm(ql + ref));
}
template <class T>
bool runs_lanes(batch_path path) {
  return !std::is_same_v<T, long double> && path != batch_path::scalar &&
         orient::active_batch_path() != batch_path::scalar;
}
/// n triples: random in [−7, 7] and, every 7th angle, a special value; with `beyond`, also
/// angles past the lanes' limit (their blocks take the scalar function and its bound).
template <class T>
std::vector<orient::euler<T>> euler_inputs(std::size_t n, bool beyond) {
  orient_test::rng<T> r(28);
  const T special[] = {
      T(0),     -T(0),     orient::pi_v<T> / 2, -orient::pi_v<T>, 3 * orient::pi_v<T>,
      T(1e-30), T(-1.9e5), T(1.99e5),           T(2.0002e5),      T(-1e30)};
  const std::size_t specials = beyond ? std::size(special) : std::size(special) - 2;
  std::vector<orient::euler<T>> e(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto pick = [&](std::size_t k) {
      return (i + k) % 7 == 0 ? special[(i / 7 + k) % specials] : r.uniform(-7, 7);
    };
    e[i] = {pick(0), pick(1), pick(2)};
  }
  return e;
}

TYPED_TEST(Batch, EulerToQuatMatchesLongDouble) {
  using T = TypeParam;
  const long double e = std::numeric_limits<T>::epsilon();
  const long double any_tol = std::is_same_v<T, long double> ? 64 * e : 4 * e;
  const long double lanes_tol = std::is_same_v<T, float> ? 2 * e : 3 * e;
  const std::vector<orient::euler<T>> in = euler_inputs<T>(1017, false);
  long double worst = 0;
  for (batch_path path : paths) {
    const long double tl =
        (runs_lanes<T>(path) ? lanes_tol : any_tol) * orient_test::fast_math_slack;
    for (std::size_t n : {std::size_t(0), std::size_t(1), std::size_t(7), std::size_t(9),
                          std::size_t(17), std::size_t(1017)}) {
      for (orient::axes ax : orient_test::all_axes) {
        for (orient::frame f : {orient::frame::world, orient::frame::object}) {
          const quat<T> sentinel = quat<T>::from_xyzw(T(7), T(7), T(7), T(7));
          std::vector<quat<T>> out(n + 1, sentinel);
          orient::to_quat(in.data(), out.data(), n, ax, f, path);
          for (std::size_t i = 0; i < n; ++i) {
            const long double err = euler_angle_error(out[i], in[i], ax, f);
            if (runs_lanes<T>(path)) worst = std::fmax(worst, err);
            ASSERT_LE(err, tl) << "n=" << n << " i=" << i << " axes=" << static_cast<int>(ax)
                               << " object=" << (f == orient::frame::object);
          }
          EXPECT_EQ(out[n], sentinel) << "wrote past n=" << n;
        }
      }
      // rpy: euler with axes::zxy
      std::vector<orient::rpy<T>> r(n);
      for (std::size_t i = 0; i < n; ++i) r[i] = orient::to_rpy(in[i]);
      for (orient::frame f : {orient::frame::world, orient::frame::object}) {
        std::vector<quat<T>> out(n);
        orient::to_quat(r.data(), out.data(), n, f, path);
        for (std::size_t i = 0; i < n; ++i)
          ASSERT_LE(euler_angle_error(out[i], in[i], orient::axes::zxy, f), tl) << "rpy i=" << i;
      }
    }
  }
  if (worst > 0)
    std::cout << "[measured] batch euler -> quat lanes: " << static_cast<double>(worst / e)
              << " eps\n";
}

// A block of conversions with infinity, NaN or an angle past the lanes' limit goes through
// the scalar function: NaN out for NaN and infinity, the other conversions within the
// scalar function's bound.
TYPED_TEST(Batch, EulerToQuatNonFiniteGivesNaNInItsPlace) {
  using T = TypeParam;
  const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
  std::vector<orient::euler<T>> in = euler_inputs<T>(45, true);
  in[3].second = nan, in[20].first = inf, in[44].third = -inf;
  const long double e = std::numeric_limits<T>::epsilon();
  const long double tl = std::is_same_v<T, long double> ? 64 * e : 4 * e;
  for (batch_path path : paths) {
    std::vector<quat<T>> out(in.size());
    orient::to_quat(in.data(), out.data(), in.size(), orient::axes::yzx, orient::frame::object,
                    path);
    for (std::size_t i = 0; i < in.size(); ++i) {
      if (i == 3 || i == 20 || i == 44) {
        EXPECT_TRUE(std::isnan(out[i].x) && std::isnan(out[i].y) && std::isnan(out[i].z) &&
                    std::isnan(out[i].w))
            << "i=" << i;
      } else {
        EXPECT_LE(euler_angle_error(out[i], in[i], orient::axes::yzx, orient::frame::object), tl)
            << "i=" << i;
      }
    }
  }
}

// Rotation matrices to quaternions: the lanes perform to_quat's operations in the same
// order, so every path gives the scalar function's result to the bit, for random
// rotations, the corner ones (half turns, ties between the diagonal candidates) and any
// finite matrix, and NaN where it gives NaN. Counts cover the tails.
TYPED_TEST(Batch, ToQuatOfMatricesIsTheScalarFunctionToTheBit) {
  using T = TypeParam;
  using orient::mat3;
  orient_test::rng<T> r(29);
  std::vector<mat3<T>> in;
  for (int i = 0; i < 400; ++i) in.push_back(orient::to_mat3(r.unit_quat()));
  const T h = T(0.5), vals[] = {T(0), T(1), T(-1), h, -h, -T(0)};
  for (int i = 0; i < 400; ++i) {  // ±0, ±1, ±1/2 entries: ties among the candidates
    mat3<T> m;
    for (std::size_t c = 0; c < 3; ++c)
      for (std::size_t k = 0; k < 3; ++k) m(k, c) = vals[r.engine()() % std::size(vals)];
    in.push_back(m);
  }
  for (const quat<T>& q : {quat<T>::from_xyzw(1, 0, 0, 0), quat<T>::from_xyzw(0, 1, 0, 0),
                           quat<T>::from_xyzw(0, 0, 1, 0), quat<T>::identity()})
    in.push_back(orient::to_mat3(q));  // half turns about x, y, z, and no turn
  for (int i = 0; i < 200; ++i) {      // not rotations
    mat3<T> m;
    for (std::size_t c = 0; c < 3; ++c)
      for (std::size_t k = 0; k < 3; ++k) m(k, c) = r.uniform(-3, 3);
    in.push_back(m);
  }
  in[17](1, 2) = std::numeric_limits<T>::quiet_NaN();
  const quat<T> sentinel = quat<T>::from_xyzw(T(7), T(7), T(7), T(7));
  for (batch_path path : paths) {
    for (std::size_t n : {std::size_t(0), std::size_t(1), std::size_t(7), std::size_t(9),
                          std::size_t(17), in.size()}) {
      std::vector<quat<T>> out(n + 1, sentinel);
      orient::to_quat(in.data(), out.data(), n, path);
      for (std::size_t i = 0; i < n; ++i) {
        const quat<T> expect = orient::to_quat(in[i]);
        ASSERT_TRUE(orient_test::same_value(out[i], expect))
            << "n=" << n << " i=" << i << " got " << out[i].x << " " << out[i].y << " " << out[i].z
            << " " << out[i].w;
      }
      EXPECT_EQ(out[n], sentinel) << "wrote past n=" << n;
    }
  }
}

TYPED_TEST(Batch, RotatePairsMatchesScalar) {
  using T = TypeParam;
  orient_test::rng<T> r(12);
  std::vector<quat<T>> qs;
  std::vector<vec3<T>> in;
  for (int i = 0; i < 1001; ++i) qs.push_back(r.unit_quat()), in.push_back(r.vec3(T(10)));
  qs[3] = quat<T>::identity();
  qs[4] = quat<T>::from_xyzw(T(1), T(0), T(0), T(0));  // half turn
  const vec3<T> sentinel{T(7), T(-7), T(7)};
  for (batch_path path : paths) {
    for (std::size_t n : counts) {
      std::vector<vec3<T>> out(n + 1, sentinel);
      orient::rotate(qs.data(), in.data(), out.data(), n, path);
      orient::quat_soa<T> soa_q(qs.data(), n);
      orient::vec3_soa<T> soa_in(in.data(), n), soa_out(n);
      orient::rotate(soa_q, soa_in, soa_out, path);
      for (std::size_t i = 0; i < n; ++i) {
        const vec3<T> expect = qs[i] * in[i];
        const long double tl = tol<T>::rotate * std::fmax(1.0L, orient::length(in[i]));
        ASSERT_TRUE(orient_test::near(out[i], expect, tl)) << "aos n=" << n << " i=" << i;
        ASSERT_TRUE(orient_test::near(soa_out.get(i), expect, tl)) << "soa n=" << n << " i=" << i;
      }
      EXPECT_EQ(out[n], sentinel) << "wrote past n=" << n;
    }
  }
}

TYPED_TEST(Batch, RotateInPlace) {
  using T = TypeParam;
  orient_test::rng<T> r(13);
  for (batch_path path : paths) {
    std::vector<vec3<T>> v;
    for (int i = 0; i < 19; ++i) v.push_back(r.vec3(T(3)));
    const std::vector<vec3<T>> before = v;
    const quat<T> q = r.unit_quat();
    orient::rotate(q, v.data(), v.data(), v.size(), path);
    orient::vec3_soa<T> s(before.data(), before.size());
    orient::rotate(q, s, s, path);
    for (std::size_t i = 0; i < v.size(); ++i) {
      EXPECT_TRUE(orient_test::near(v[i], q * before[i], tol<T>::rotate * 3));
      EXPECT_TRUE(orient_test::near(s.get(i), q * before[i], tol<T>::rotate * 3));
    }
  }
}

TYPED_TEST(Batch, SlerpMatchesScalarAndReference) {
  using T = TypeParam;
  const pairs<T> P(1001, 21);
  const quat<T> sentinel = quat<T>::from_xyzw(T(5), T(5), T(5), T(5));
  long double worst_ref = 0, worst_scalar = 0;
  for (batch_path path : paths) {
    for (std::size_t n : counts) {
      std::vector<quat<T>> out(n + 1, sentinel), out1(n + 1, sentinel);
      orient::slerp(P.a.data(), P.b.data(), P.t.data(), out.data(), n, path);
      const T t1 = T(0.3);
      orient::slerp(P.a.data(), P.b.data(), t1, out1.data(), n, path);
      orient::quat_soa<T> sa(P.a.data(), n), sb(P.b.data(), n), so(n), so1(n);
      const std::vector<T> ts(P.t.begin(), P.t.begin() + static_cast<std::ptrdiff_t>(n));
      orient::slerp(sa, sb, ts, so, path);
      orient::slerp(sa, sb, t1, so1, path);
      for (std::size_t i = 0; i < n; ++i) {
        for (const quat<T>& got : {out[i], so.get(i)}) {
          const batch_error e = errors(P, i, P.t[i], got);
          worst_ref = std::fmax(worst_ref, e.ref);
          worst_scalar = std::fmax(worst_scalar, e.scalar);
          ASSERT_TRUE(e.same_sign) << "i=" << i << ": not slerp's representative";
          ASSERT_TRUE(orient_test::near(static_cast<long double>(orient::norm(got)), 1.0L,
                                        4 * tol<T>::rotate));
        }
        for (const quat<T>& got : {out1[i], so1.get(i)}) {
          const batch_error e = errors(P, i, t1, got);
          ASSERT_LE(e.scalar, tol<T>::slerp_vs_scalar) << "i=" << i;
          ASSERT_LE(e.ref, tol<T>::slerp_ref) << "i=" << i;
        }
      }
      EXPECT_EQ(out[n], sentinel) << "wrote past n=" << n;
      EXPECT_EQ(out1[n], sentinel) << "wrote past n=" << n;
    }
  }
  EXPECT_LE(worst_ref, tol<T>::slerp_ref);
  EXPECT_LE(worst_scalar, tol<T>::slerp_vs_scalar);
}

TYPED_TEST(Batch, ScalarPathIsTheScalarFunctionBitForBit) {
  using T = TypeParam;
  const pairs<T> P(45, 27);
  orient_test::rng<T> r(28);
  std::vector<vec3<T>> v;
  for (std::size_t i = 0; i < P.a.size(); ++i) v.push_back(r.vec3(T(5)));
  const std::size_t n = P.a.size();
  std::vector<quat<T>> o(n);
  std::vector<vec3<T>> ov(n), ov1(n);
  orient::slerp(P.a.data(), P.b.data(), P.t.data(), o.data(), n, batch_path::scalar);
  orient::rotate(P.a.data(), v.data(), ov.data(), n, batch_path::scalar);
  orient::rotate(P.a[0], v.data(), ov1.data(), n, batch_path::scalar);
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_EQ(o[i], orient::slerp(P.a[i], P.b[i], P.t[i])) << "i=" << i;
#if defined(__FMA__)
    // With FMA in the build g++ may contract q * v's sums differently in two inlined copies
    // (the batch loop vectorizes, this one does not): -O2 -march=x86-64-v3 differs in the
    // last bit. Bit for bit only where nothing can be contracted.
    const long double tl = 2 * std::numeric_limits<T>::epsilon() * orient::length(v[i]);
    EXPECT_TRUE(orient_test::near(ov[i], P.a[i] * v[i], tl)) << "i=" << i;
    EXPECT_TRUE(orient_test::near(ov1[i], P.a[0] * v[i], tl)) << "i=" << i;
#else
    EXPECT_EQ(ov[i], P.a[i] * v[i]) << "i=" << i;
    EXPECT_EQ(ov1[i], P.a[0] * v[i]) << "i=" << i;
#endif
  }
}

TYPED_TEST(Batch, SlerpEndpointsAreExact) {
  using T = TypeParam;
  const pairs<T> P(37, 22);
  const std::size_t n = P.a.size();
  for (batch_path path : paths) {
    std::vector<quat<T>> o0(n), o1(n);
    orient::slerp(P.a.data(), P.b.data(), T(0), o0.data(), n, path);
    orient::slerp(P.a.data(), P.b.data(), T(1), o1.data(), n, path);
    for (std::size_t i = 0; i < n; ++i) {
      const quat<T> b = orient::dot(P.a[i], P.b[i]) < T(0) ? -P.b[i] : P.b[i];
      EXPECT_EQ(o0[i], P.a[i]) << "i=" << i;
      if (P.orthogonal[i]) {  // either arc is shortest (see errors())
        EXPECT_TRUE(o1[i] == b || o1[i] == -b) << "i=" << i;
      } else {
        EXPECT_EQ(o1[i], b) << "i=" << i;
      }
    }
  }
}

// The kernels run in blocks of registers in two passes, in pairs of registers, one
// register at a time and on a padded copy for the tail: each must give a pair the same bits.
TYPED_TEST(Batch, SlerpGivesAPairTheSameBitsAtEveryPosition) {
  using T = TypeParam;
  const pairs<T> P(37, 24);  // 37: coprime with every block and register size
  const std::size_t k = P.a.size(), n = k * 41;
  std::vector<quat<T>> a(n), b(n);
  std::vector<T> t(n);
  for (std::size_t i = 0; i < n; ++i) a[i] = P.a[i % k], b[i] = P.b[i % k], t[i] = P.t[i % k];
  using orient_test::same_value;
  for (batch_path path : paths) {
    std::vector<quat<T>> out(n), out1(n), fast(n);
    orient::slerp(a.data(), b.data(), t.data(), out.data(), n, path);
    orient::slerp(a.data(), b.data(), T(0.3), out1.data(), n, path);
    orient::slerp_fast(a.data(), b.data(), t.data(), fast.data(), n, path);
    orient::quat_soa<T> sa(a.data(), n), sb(b.data(), n), so(n);
    orient::slerp(sa, sb, t, so, path);
    for (std::size_t i = k; i < n; ++i) {
      ASSERT_TRUE(same_value(out[i], out[i % k])) << batch_path_name(path) << " i=" << i;
      ASSERT_TRUE(same_value(out1[i], out1[i % k])) << batch_path_name(path) << " i=" << i;
      ASSERT_TRUE(same_value(fast[i], fast[i % k])) << batch_path_name(path) << " i=" << i;
      ASSERT_TRUE(same_value(so.get(i), so.get(i % k))) << batch_path_name(path) << " i=" << i;
    }
  }
}

TYPED_TEST(Batch, SlerpEqualAndOppositeGiveTheInput) {
  using T = TypeParam;
  orient_test::rng<T> r(23);
  for (batch_path path : paths) {
    std::vector<quat<T>> a, b;
    std::vector<T> t;
    for (int i = 0; i < 17; ++i) {
      const quat<T> q = r.unit_quat();
      a.push_back(q), b.push_back(i % 2 ? q : -q), t.push_back(r.uniform(T(0), T(1)));
    }
    std::vector<quat<T>> out(a.size());
    orient::slerp(a.data(), b.data(), t.data(), out.data(), a.size(), path);
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_TRUE(orient_test::near(out[i], a[i], 2 * tol<T>::rotate)) << "i=" << i;
    }
  }
}

TYPED_TEST(Batch, SlerpExtrapolatesLikeScalar) {
  using T = TypeParam;
  pairs<T> P(40, 24);
  for (std::size_t i = 0; i < P.t.size(); ++i)
    P.t[i] = (i % 3 == 0) ? T(-0.5) : (i % 3 == 1 ? T(1.5) : T(0.5));
  for (batch_path path : paths) {
    std::vector<quat<T>> out(P.a.size());
    orient::slerp(P.a.data(), P.b.data(), P.t.data(), out.data(), P.a.size(), path);
    for (std::size_t i = 0; i < P.a.size(); ++i) {
      EXPECT_LE(errors(P, i, P.t[i], out[i]).ref, 4 * tol<T>::slerp_ref) << "i=" << i;
    }
  }
}

// One t outside [0, 1] in a single register (383: the last register of a block for every
// lane type, 256: the first of one, 999: the tail) sends that register through the scalar
// function and leaves the kernels to the rest: every pair still within the bounds.
TYPED_TEST(Batch, SlerpOutsideUnitIntervalInOneRegister) {
  using T = TypeParam;
  const std::size_t n = 1000;
  for (std::size_t at :
       {std::size_t{256}, std::size_t{300}, std::size_t{383}, std::size_t{927}, std::size_t{999}}) {
    pairs<T> P(n, 25);
    for (std::size_t i = 0; i < n; ++i) P.t[i] = std::fmin(std::fmax(P.t[i], T(0)), T(1));
    P.t[at] = T(1.5);
    for (batch_path path : paths) {
      std::vector<quat<T>> out(n);
      orient::slerp(P.a.data(), P.b.data(), P.t.data(), out.data(), n, path);
      orient::quat_soa<T> sa(P.a.data(), n), sb(P.b.data(), n), so(n);
      orient::slerp(sa, sb, P.t, so, path);
      for (std::size_t i = 0; i < n; ++i) {
        for (const quat<T>& got : {out[i], so.get(i)}) {
          const batch_error e = errors(P, i, P.t[i], got);
          ASSERT_LE(e.ref, (i == at ? 4 : 1) * tol<T>::slerp_ref)
              << batch_path_name(path) << " at=" << at << " i=" << i;
          ASSERT_LE(e.scalar, tol<T>::slerp_vs_scalar)
              << batch_path_name(path) << " at=" << at << " i=" << i;
        }
      }
      EXPECT_EQ(out[at], orient::slerp(P.a[at], P.b[at], P.t[at])) << batch_path_name(path);
    }
  }
}

TYPED_TEST(Batch, NanInNanOut) {
  using T = TypeParam;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  orient_test::rng<T> r(25);
  for (batch_path path : paths) {
    std::vector<quat<T>> a(9), b(9);
    std::vector<vec3<T>> v(9);
    for (std::size_t i = 0; i < 9; ++i) a[i] = r.unit_quat(), b[i] = r.unit_quat(), v[i] = r.vec3();
    a[2].x = nan;
    b[5].w = nan;
    v[8].y = nan;
    std::vector<T> t(9, T(0.25));
    t[6] = nan;
    std::vector<quat<T>> o(9);
    std::vector<vec3<T>> ov(9);
    orient::slerp(a.data(), b.data(), t.data(), o.data(), 9, path);
    orient::rotate(a.data(), v.data(), ov.data(), 9, path);
    for (std::size_t i : {std::size_t(2), std::size_t(5), std::size_t(6)}) {
      EXPECT_TRUE(std::isnan(o[i].x) && std::isnan(o[i].w)) << "slerp i=" << i;
    }
    EXPECT_FALSE(std::isnan(o[0].x));
    EXPECT_TRUE(std::isnan(ov[2].x)) << "rotate with NaN q";
    EXPECT_TRUE(std::isnan(ov[8].x)) << "rotate with NaN v";
    EXPECT_FALSE(std::isnan(ov[0].x));
  }
}

TYPED_TEST(Batch, ShortSoaOutputIsNotOverrun) {
  using T = TypeParam;
  orient_test::rng<T> r(26);
  std::vector<vec3<T>> in;
  for (int i = 0; i < 10; ++i) in.push_back(r.vec3());
  const orient::vec3_soa<T> s(in.data(), in.size());
  orient::vec3_soa<T> out(4);
  orient_test::assert_count() = 0;
  orient::rotate(quat<T>::identity(), s, out);
  EXPECT_GT(orient_test::assert_count(), 0);
  ASSERT_EQ(out.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i)
    EXPECT_TRUE(orient_test::near(out.get(i), in[i], tol<T>::rotate));
}

// ---- slerp_fast ----

TYPED_TEST(Batch, SlerpFastMatchesScalarFastAndSlerp) {
  using T = TypeParam;
  const pairs<T> P(1001, 31);
  const quat<T> sentinel = quat<T>::from_xyzw(T(5), T(5), T(5), T(5));
  long double worst_ref = 0, worst_scalar = 0, worst_slerp = 0;
  for (batch_path path : paths) {
    for (std::size_t n : counts) {
      const T t1 = T(0.7);
      std::vector<quat<T>> out(n + 1, sentinel), out1(n + 1, sentinel);
      orient::slerp_fast(P.a.data(), P.b.data(), P.t.data(), out.data(), n, path);
      orient::slerp_fast(P.a.data(), P.b.data(), t1, out1.data(), n, path);
      orient::quat_soa<T> sa(P.a.data(), n), sb(P.b.data(), n), so(n), so1(n);
      const std::vector<T> ts(P.t.begin(), P.t.begin() + static_cast<std::ptrdiff_t>(n));
      orient::slerp_fast(sa, sb, ts, so, path);
      orient::slerp_fast(sa, sb, t1, so1, path);
      for (std::size_t i = 0; i < n; ++i) {
        const quat<T> got[4] = {out[i], so.get(i), out1[i], so1.get(i)};
        for (int k = 0; k < 4; ++k) {
          const T t = k < 2 ? P.t[i] : t1;
          const batch_error e = errors(P, i, t, got[k], scalar_slerp_fast<T>);
          const batch_error es = errors(P, i, t, got[k]);
          worst_ref = std::fmax(worst_ref, e.ref);
          worst_scalar = std::fmax(worst_scalar, e.scalar);
          worst_slerp = std::fmax(worst_slerp, es.scalar);
          ASSERT_TRUE(e.same_sign && es.same_sign) << "i=" << i << ": not slerp's representative";
          ASSERT_LE(e.ref, tol<T>::fast_ref) << "n=" << n << " i=" << i << " k=" << k;
          ASSERT_LE(e.scalar, tol<T>::fast_vs_scalar) << "n=" << n << " i=" << i << " k=" << k;
          ASSERT_LE(es.scalar, tol<T>::fast_ref + tol<T>::slerp_ref) << "n=" << n << " i=" << i;
          ASSERT_TRUE(orient_test::near(static_cast<long double>(orient::norm(got[k])), 1.0L,
                                        4 * tol<T>::rotate));
        }
      }
      EXPECT_EQ(out[n], sentinel) << "wrote past n=" << n;
      EXPECT_EQ(out1[n], sentinel) << "wrote past n=" << n;
    }
  }
  EXPECT_LE(worst_ref, tol<T>::fast_ref);
  EXPECT_LE(worst_scalar, tol<T>::fast_vs_scalar);
  EXPECT_LE(worst_slerp, tol<T>::fast_ref + tol<T>::slerp_ref);
  // The comparisons can fail: the kernels are not exact (long double: the scalar path
  // only, bit for bit, so its error to slerp_fast is 0).
  EXPECT_GT(worst_ref, 0.0L);
}

/// slerp_fast lanes on many random pairs (both layouts, per-pair t over [0, 1]): the
/// documented bound against the long-double reference.
TYPED_TEST(Batch, SlerpFastBoundOnManyPairs) {
  using T = TypeParam;
  orient_test::rng<T> r(32);
  const std::size_t n = 20000;
  std::vector<quat<T>> a(n), b(n), out(n);
  std::vector<T> t(n);
  for (std::size_t i = 0; i < n; ++i) {
    a[i] = r.unit_quat();
    b[i] = i % 2 ? r.unit_quat() : r.quat_near(a[i], T(0.1));
    if (i % 4 == 3) b[i] = -b[i];
    t[i] = r.uniform(T(0), T(1));
  }
  orient::slerp_fast(a.data(), b.data(), t.data(), out.data(), n);
  long double worst = 0, worst_scalar = 0;
  for (std::size_t i = 0; i < n; ++i) {
    worst =
        std::fmax(worst, orient_test::rotation_angle_error(out[i], rounded_ref(a[i], b[i], t[i])));
    worst_scalar = std::fmax(worst_scalar, orient_test::rotation_angle_error(
                                               out[i], orient::slerp_fast(a[i], b[i], t[i])));
  }
  EXPECT_LE(worst, tol<T>::fast_ref);
  EXPECT_LE(worst_scalar, tol<T>::fast_vs_scalar);
}

TYPED_TEST(Batch, SlerpFastScalarPathIsSlerpFastBitForBit) {
  using T = TypeParam;
  const pairs<T> P(45, 33);
  const std::size_t n = P.a.size();
  std::vector<quat<T>> o(n), o1(n);
  orient::slerp_fast(P.a.data(), P.b.data(), P.t.data(), o.data(), n, batch_path::scalar);
  orient::slerp_fast(P.a.data(), P.b.data(), T(0.4), o1.data(), n, batch_path::scalar);
  orient::quat_soa<T> sa(P.a.data(), n), sb(P.b.data(), n), so(n);
  orient::slerp_fast(sa, sb, P.t, so, batch_path::scalar);
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_EQ(o[i], orient::slerp_fast(P.a[i], P.b[i], P.t[i])) << "i=" << i;
    EXPECT_EQ(so.get(i), o[i]) << "i=" << i;
    EXPECT_EQ(o1[i], orient::slerp_fast(P.a[i], P.b[i], T(0.4))) << "i=" << i;
  }
}

TYPED_TEST(Batch, SlerpFastEndpointsEqualAndOpposite) {
  using T = TypeParam;
  const pairs<T> P(37, 34);
  const std::size_t n = P.a.size();
  const long double ulp = 2 * std::numeric_limits<T>::epsilon();
  for (batch_path path : paths) {
    std::vector<quat<T>> o0(n), o1(n);
    orient::slerp_fast(P.a.data(), P.b.data(), T(0), o0.data(), n, path);
    orient::slerp_fast(P.a.data(), P.b.data(), T(1), o1.data(), n, path);
    for (std::size_t i = 0; i < n; ++i) {
      const quat<T> b = orient::dot(P.a[i], P.b[i]) < T(0) ? -P.b[i] : P.b[i];
      EXPECT_TRUE(orient_test::near(o0[i], P.a[i], ulp)) << "i=" << i;
      if (P.orthogonal[i]) {  // either arc is shortest (see errors())
        EXPECT_TRUE(orient_test::near(o1[i], b, ulp) || orient_test::near(o1[i], -b, ulp));
      } else {
        EXPECT_TRUE(orient_test::near(o1[i], b, ulp)) << "i=" << i;
      }
    }
    // a == b and a == −b give a for every t
    orient_test::rng<T> r(35);
    std::vector<quat<T>> a, bb;
    std::vector<T> t;
    for (int i = 0; i < 17; ++i) {
      const quat<T> q = r.unit_quat();
      a.push_back(q), bb.push_back(i % 2 ? q : -q), t.push_back(r.uniform(T(0), T(1)));
    }
    std::vector<quat<T>> out(a.size());
    orient::slerp_fast(a.data(), bb.data(), t.data(), out.data(), a.size(), path);
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_TRUE(orient_test::near(out[i], a[i], 2 * tol<T>::rotate)) << "i=" << i;
    }
  }
}

TYPED_TEST(Batch, SlerpInPlace) {
  using T = TypeParam;
  // 19: every loop but the blocks; 333: the blocks too (up to 128 pairs each), then the rest
  for (std::size_t n : {std::size_t{19}, std::size_t{333}}) {
    const pairs<T> P(n, 36);
    for (batch_path path : paths) {
      std::vector<quat<T>> fa = P.a, sa = P.a, fb = P.b, sb1 = P.b;
      orient::slerp_fast(fa.data(), P.b.data(), P.t.data(), fa.data(), n, path);  // out == a
      orient::slerp_fast(P.a.data(), fb.data(), T(0.25), fb.data(), n, path);     // out == b
      orient::slerp(sa.data(), P.b.data(), P.t.data(), sa.data(), n, path);
      orient::slerp(P.a.data(), sb1.data(), T(0.25), sb1.data(), n, path);
      orient::quat_soa<T> s(P.a.data(), n), sb(P.b.data(), n);
      orient::slerp_fast(s, sb, P.t, s, path);
      orient::quat_soa<T> xa(P.a.data(), n), xb(P.b.data(), n), ya(P.a.data(), n),
          yb(P.b.data(), n);
      orient::slerp(xa, xb, P.t, xa, path);  // accurate, SoA, o == a
      orient::slerp(ya, yb, P.t, yb, path);  // o == b
      std::vector<quat<T>> ef(n), ef1(n), es(n), es1(n);
      orient::slerp_fast(P.a.data(), P.b.data(), P.t.data(), ef.data(), n, path);
      orient::slerp_fast(P.a.data(), P.b.data(), T(0.25), ef1.data(), n, path);
      orient::slerp(P.a.data(), P.b.data(), P.t.data(), es.data(), n, path);
      orient::slerp(P.a.data(), P.b.data(), T(0.25), es1.data(), n, path);
      for (std::size_t i = 0; i < n; ++i) {
        EXPECT_EQ(fa[i], ef[i]) << "n=" << n << " i=" << i;
        EXPECT_EQ(fb[i], ef1[i]) << "n=" << n << " i=" << i;
        EXPECT_EQ(sa[i], es[i]) << "n=" << n << " i=" << i;
        EXPECT_EQ(sb1[i], es1[i]) << "n=" << n << " i=" << i;
        EXPECT_EQ(s.get(i), ef[i]) << "n=" << n << " i=" << i;
        EXPECT_EQ(xa.get(i), es[i]) << "n=" << n << " i=" << i;
        EXPECT_EQ(yb.get(i), es[i]) << "n=" << n << " i=" << i;
      }
    }
  }
}

TYPED_TEST(Batch, SlerpFastNanInNanOut) {
  using T = TypeParam;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  orient_test::rng<T> r(37);
  for (batch_path path : paths) {
    std::vector<quat<T>> a(9), b(9);
    for (std::size_t i = 0; i < 9; ++i) a[i] = r.unit_quat(), b[i] = r.unit_quat();
    a[2].y = nan;
    b[5].z = nan;
    std::vector<T> t(9, T(0.6));
    t[8] = nan;
    std::vector<quat<T>> o(9);
    orient::slerp_fast(a.data(), b.data(), t.data(), o.data(), 9, path);
    orient::quat_soa<T> sa(a.data(), 9), sb(b.data(), 9), so(9);
    orient::slerp_fast(sa, sb, t, so, path);
    for (std::size_t i = 0; i < 9; ++i) {
      const bool expect_nan = i == 2 || i == 5 || i == 8;
      for (const quat<T>& q : {o[i], so.get(i)}) {
        EXPECT_EQ(std::isnan(q.x) && std::isnan(q.y) && std::isnan(q.z) && std::isnan(q.w),
                  expect_nan)
            << "i=" << i;
        if (!expect_nan) {
          EXPECT_FALSE(std::isnan(q.x) || std::isnan(q.w)) << "i=" << i;
        }
      }
    }
    std::vector<quat<T>> o1(9);
    orient::slerp_fast(a.data(), a.data(), nan, o1.data(), 9, path);  // one NaN t
    for (std::size_t i = 0; i < 9; ++i) EXPECT_TRUE(std::isnan(o1[i].w)) << "i=" << i;
  }
}

TEST(BatchLayout, SoaTypesRoundTrip) {
  const quat<float> q = quat<float>::from_wxyz(0.5f, 0.5f, -0.5f, 0.5f);
  orient::quat_soa<float> s(3);
  EXPECT_EQ(s.get(1), quat<float>::identity());
  s.set(1, q);
  EXPECT_EQ(s.get(1), q);
  s.resize(5);
  EXPECT_EQ(s.size(), 5u);
  EXPECT_EQ(s.get(4), quat<float>::identity());
  orient::vec3_soa<double> v(2);
  v.set(0, {1.0, 2.0, 3.0});
  EXPECT_EQ(v.get(0), (vec3<double>{1.0, 2.0, 3.0}));
  EXPECT_EQ(v.get(1), (vec3<double>{}));
}

/// The accurate slerp kernel's two polynomials (detail::batch::poly) against their
/// functions in long double over their whole domains, with the coefficients as stored in
/// T: atan(r)/r for r in [0, tan(π/8)] and sin(x)/x for x in [0, π/2], both in the square.
/// The bounds are the ones batch.hpp documents.
TYPED_TEST(Batch, SlerpPolynomialsMeetTheirBounds) {
  using T = TypeParam;
  if constexpr (sizeof(T) > sizeof(double)) {
    GTEST_SKIP() << "the lanes are float and double only";
  } else {
    using L = long double;
    using P = orient::detail::batch::poly<T>;
    const L tan_eighth_pi = 0.414213562373095048801688724209698L;
    const L half_pi = 1.57079632679489661923132169163975L;
    L worst_atan = 0, worst_sinc = 0;
    const int n = 50000;
    for (int i = 0; i <= n; ++i) {
      const L r = tan_eighth_pi * L(i) / n, x = half_pi * L(i) / n;
      const L atan_r = i == 0 ? L(1) : std::atan(r) / r, sinc_x = i == 0 ? L(1) : std::sin(x) / x;
      worst_atan = std::fmax(
          worst_atan, std::fabs(orient_test::horner_highest_first(P::atan_c, r * r) - atan_r));
      worst_sinc = std::fmax(
          worst_sinc, std::fabs(orient_test::horner_highest_first(P::sinc_c, x * x) - sinc_x));
    }
    const bool low = sizeof(T) == sizeof(float);
    EXPECT_LE(worst_atan, low ? 1.3e-9L : 4.2e-18L);
    EXPECT_LE(worst_sinc, low ? 9.0e-9L : 1.6e-17L);
    EXPECT_GT(worst_atan * worst_sinc, 0.0L);  // not exact: the check can fail
    std::cout << "[measured] slerp lane polynomials <" << (low ? "float" : "double")
              << ">: atan(r)/r " << static_cast<double>(worst_atan) << ", sinc "
              << static_cast<double>(worst_sinc) << "\n";
  }
}

}  // namespace
