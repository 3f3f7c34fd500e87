// Euler angles in all 24 conventions and roll/pitch/yaw: the defining equations, round
// trips off and at gimbal lock, canonical ranges, the continuity rule, and the lecture's
// examples (08-12 to 08-29, 08-88 to 08-99).

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <orient/euler.hpp>
#include <type_traits>
#include <vector>

#include "support/approx.hpp"
#include "support/euler_cases.hpp"
#include "support/random.hpp"

namespace {

using namespace orient;
using orient_test::all_axes;
using orient_test::both_frames;
using orient_test::convention_name;
using orient_test::rotation_angle_error;
using orient_test::same_rotation;
using orient_test::ulps;

template <class T>
class Euler : public ::testing::Test {};
TYPED_TEST_SUITE(Euler, orient_test::float_types, );

// Tolerances, in radians of rotation.
// Angles -> quaternion against the long double product of basis matrices.
template <class T>
long double to_quat_tol() {
  return ulps<T>(4);
}
// quaternion -> angles -> quaternion, off lock and at exact lock.
template <class T>
long double round_trip_tol() {
  return ulps<T>(8);
}

template <class T>
void report(const char* what, long double worst) {
  std::cout << "[measured] " << what << " <"
            << (sizeof(T) == 4   ? "float"
                : sizeof(T) == 8 ? "double"
                                 : "long double")
            << ">: " << static_cast<double>(worst)
            << " rad = " << static_cast<double>(worst / std::numeric_limits<T>::epsilon())
            << " eps\n";
}

template <class T>
bool in_canonical_range(const euler<T>& e, axes a) {
  const T lo = is_proper(a) ? T(0) : -half_pi_v<T>, hi = is_proper(a) ? pi_v<T> : half_pi_v<T>;
  return std::fabs(e.first) <= pi_v<T> && std::fabs(e.third) <= pi_v<T> && e.second >= lo &&
         e.second <= hi;
}

TYPED_TEST(Euler, ToQuatAndToMat3FollowTheDefiningEquation) {
  using T = TypeParam;
  orient_test::rng<T> r(11);
  long double worst = 0;
  for (axes a : all_axes) {
    for (frame f : both_frames) {
      for (int n = 0; n < 500; ++n) {
        const euler<T> e(r.uniform(T(-7), T(7)), r.uniform(T(-7), T(7)), r.uniform(T(-7), T(7)));
        const auto ref = orient_test::reference_matrix(e, a, f);
        const long double err_q = orient_test::rotation_angle_between(
            ref, orient_test::to_lmat(to_mat3(to_quat(e, a, f))));
        const long double err_m =
            orient_test::max_diff(ref, orient_test::to_lmat(to_mat3(e, a, f)));
        worst = std::fmax(worst, err_q);
        ASSERT_LE(err_q, to_quat_tol<T>()) << convention_name(a, f);
        ASSERT_LE(err_m, ulps<T>(8)) << convention_name(a, f);
        ASSERT_NEAR(static_cast<double>(norm(to_quat(e, a, f))), 1.0,
                    static_cast<double>(ulps<T>(4)));
      }
    }
  }
  report<T>("euler -> quat vs defining product", worst);
}

TYPED_TEST(Euler, NamedConventionsAsEquations) {
  using T = TypeParam;
  const vec3<T> x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1};
  const T a = T(0.3), b = T(-1.1), c = T(2.5);
  const long double tol = ulps<T>(8);
  // scipy from_euler('zxy', [a, b, c]) (extrinsic) and 'ZXY' (intrinsic).
  EXPECT_TRUE(same_rotation(to_quat(euler<T>(a, b, c), axes::zxy, frame::world),
                            angle_axis(c, y) * angle_axis(b, x) * angle_axis(a, z), tol));
  EXPECT_TRUE(same_rotation(to_quat(euler<T>(a, b, c), axes::zxy, frame::object),
                            angle_axis(a, z) * angle_axis(b, x) * angle_axis(c, y), tol));
  // rpy is zxy; world R = Ry(yaw) Rx(pitch) Rz(roll), object R = Rz(roll) Rx(pitch) Ry(yaw).
  const rpy<T> angles(a, b, c);
  EXPECT_TRUE(
      same_rotation(to_quat(angles), angle_axis(c, y) * angle_axis(b, x) * angle_axis(a, z), tol));
  EXPECT_TRUE(same_rotation(to_quat(angles, frame::object),
                            angle_axis(a, z) * angle_axis(b, x) * angle_axis(c, y), tol));
  // Positive angles turn counter-clockwise (right-hand rule): a quarter roll takes x to y.
  EXPECT_TRUE(orient_test::near(to_quat(rpy<T>(half_pi_v<T>, 0, 0)) * x, y, ulps<T>(4)));
}

TYPED_TEST(Euler, WorldSequenceIsReversedObjectSequence) {
  using T = TypeParam;
  orient_test::rng<T> r(12);
  for (int n = 0; n < 200; ++n) {
    const T a = r.angle(), b = r.angle(), c = r.angle();
    // Lecture 08-18: roll, pitch, yaw in world space is yaw, pitch, roll in object space.
    EXPECT_TRUE(same_rotation(to_quat(rpy<T>(a, b, c), frame::world),
                              to_quat(euler<T>(c, b, a), axes::yxz, frame::object), ulps<T>(4)));
    for (axes ax : all_axes) {
      EXPECT_TRUE(same_rotation(to_quat(euler<T>(a, b, c), ax, frame::world),
                                to_quat(euler<T>(c, b, a), reversed(ax), frame::object),
                                ulps<T>(4)));
    }
  }
}

TYPED_TEST(Euler, FurtherTurnsBuildRpyInEitherFrame) {
  using T = TypeParam;
  orient_test::rng<T> r(13);
  for (int n = 0; n < 200; ++n) {
    const rpy<T> a(r.angle(), r.angle(), r.angle());
    const quat<T> id = quat<T>::identity();
    // 08-17: turning about the world's axes in roll, pitch, yaw order.
    const quat<T> w =
        yaw(pitch(roll(id, a.roll, frame::world), a.pitch, frame::world), a.yaw, frame::world);
    // 08-16: turning about the object's own axes in the same order.
    const quat<T> o =
        yaw(pitch(roll(id, a.roll, frame::object), a.pitch, frame::object), a.yaw, frame::object);
    EXPECT_TRUE(same_rotation(w, to_quat(a, frame::world), ulps<T>(8)));
    EXPECT_TRUE(same_rotation(o, to_quat(a, frame::object), ulps<T>(8)));
  }
}

TYPED_TEST(Euler, RoundTripAllConventionsRandom) {
  using T = TypeParam;
  orient_test::rng<T> r(14);
  long double worst = 0;
  for (axes a : all_axes) {
    for (frame f : both_frames) {
      for (int n = 0; n < 2000; ++n) {
        const quat<T> q = r.unit_quat();
        const euler<T> e = to_euler(q, a, f);
        ASSERT_TRUE(in_canonical_range(e, a)) << convention_name(a, f);
        const long double err = rotation_angle_error(to_quat(e, a, f), q);
        worst = std::fmax(worst, err);
        ASSERT_LE(err, round_trip_tol<T>()) << convention_name(a, f);
        // angles -> quat -> angles -> quat
        const quat<T> q2 = to_quat(e, a, f);
        ASSERT_TRUE(same_rotation(to_quat(to_euler(q2, a, f), a, f), q2, round_trip_tol<T>()));
        // q and −q are one rotation: the same angles, exactly.
        ASSERT_EQ(to_euler(-q, a, f), e);
        // From the matrix: the same rotation.
        ASSERT_TRUE(
            same_rotation(to_quat(to_euler(to_mat3(q), a, f), a, f), q, round_trip_tol<T>()));
      }
    }
  }
  report<T>("quat -> euler -> quat, random rotations, 24 conventions", worst);
}

// q and −q on quaternions with zero components (the axes, half turns, quarter turns): as
// documented, the same angles except where a sum of components is exactly zero: then an
// angle can come out an ulp away (atan2(y, ±0)) or as π against −π. Equal modulo 2π to
// within 2 ulps of π, and the same rotation.
TYPED_TEST(Euler, NegatedQuaternionGivesTheSameAnglesModuloTwoPi) {
  using T = TypeParam;
  const T h = T(0.5), r = std::sqrt(T(0.5));
  std::vector<quat<T>> qs;
  for (int i = 0; i < 4; ++i) {
    T c[4] = {0, 0, 0, 0};
    c[i] = 1;
    qs.push_back(quat<T>::from_xyzw(c[0], c[1], c[2], c[3]));
    for (int j = i + 1; j < 4; ++j)
      for (const T sj : {r, -r}) {
        T d[4] = {0, 0, 0, 0};
        d[i] = r, d[j] = sj;
        qs.push_back(quat<T>::from_xyzw(d[0], d[1], d[2], d[3]));
      }
  }
  for (int m = 0; m < 16; ++m)
    qs.push_back(
        quat<T>::from_xyzw((m & 1) ? -h : h, (m & 2) ? -h : h, (m & 4) ? -h : h, (m & 8) ? -h : h));
  const long double tol = 2 * pi_v<long double> * std::numeric_limits<T>::epsilon();
  const auto same = [tol](T a, T b) {
    const long double d = std::fabs(static_cast<long double>(a) - b);
    return d <= tol || std::fabs(d - 2 * pi_v<long double>) <= tol;
  };
  for (const quat<T>& q : qs)
    for (axes a : all_axes)
      for (frame f : both_frames) {
        const euler<T> e = to_euler(q, a, f), n = to_euler(-q, a, f);
        ASSERT_TRUE(same(e.first, n.first) && same(e.second, n.second) && same(e.third, n.third))
            << convention_name(a, f) << ": " << e.first << " " << e.second << " " << e.third
            << " | " << n.first << " " << n.second << " " << n.third;
        ASSERT_TRUE(same_rotation(to_quat(n, a, f), q, round_trip_tol<T>()));
      }
}

TYPED_TEST(Euler, RoundTripNearAndAtGimbalLock) {
  using T = TypeParam;
  orient_test::rng<T> r(15);
  long double worst_off = 0, worst_locked = 0;
  const long double distances[] = {0,     1e-1L, 1e-2L, 1e-3L, 1e-4L,
                                   1e-5L, 1e-6L, 1e-7L, 1e-8L, 1e-9L};
  for (axes a : all_axes) {
    for (frame f : both_frames) {
      for (long double delta : distances) {
        for (int n = 0; n < 100; ++n) {
          const bool high = n % 2 == 0;
          const T middle = high ? static_cast<T>(orient_test::lock_high<long double>(a) - delta)
                                : static_cast<T>(orient_test::lock_low<long double>(a) + delta);
          const quat<T> q = to_quat(euler<T>(r.angle(), middle, r.angle()), a, f);
          const euler<T> e = to_euler(q, a, f);
          ASSERT_TRUE(in_canonical_range(e, a)) << convention_name(a, f);
          const long double d = orient_test::lock_distance(e.second, a);
          const bool locked = d <= tolerance<T>::gimbal;
          if (locked) {
            ASSERT_EQ(e.third, T(0)) << convention_name(a, f);  // 08-98
          }
          const long double err = rotation_angle_error(to_quat(e, a, f), q);
          // Locking drops the part of the turn that the distance from lock still carries:
          // at most twice that distance.
          const long double tol = round_trip_tol<T>() + (locked ? 2 * d : 0);
          ASSERT_LE(err, tol) << convention_name(a, f) << " delta " << static_cast<double>(delta);
          (locked && d > 0 ? worst_locked : worst_off) =
              std::fmax(locked && d > 0 ? worst_locked : worst_off, err);
        }
      }
    }
  }
  report<T>("quat -> euler -> quat, 1e-1..1e-9 from lock and at lock (excluding locked with d > 0)",
            worst_off);
  report<T>("quat -> euler -> quat, locked but not exactly at lock", worst_locked);
}

TYPED_TEST(Euler, ExactLockSetsThirdToZeroAndKeepsTheRotation) {
  using T = TypeParam;
  orient_test::rng<T> r(16);
  for (axes a : all_axes) {
    for (frame f : both_frames) {
      for (T middle : {orient_test::lock_low<T>(a), orient_test::lock_high<T>(a)}) {
        for (int n = 0; n < 50; ++n) {
          const quat<T> q = to_quat(euler<T>(r.angle(), middle, r.angle()), a, f);
          const euler<T> e = to_euler(q, a, f);
          EXPECT_EQ(e.third, T(0)) << convention_name(a, f);
          EXPECT_TRUE(same_rotation(
              to_quat(e, a, f), q, round_trip_tol<T>() + 2 * orient_test::lock_distance(middle, a)))
              << convention_name(a, f);
        }
      }
    }
  }
}

TYPED_TEST(Euler, CanonicalKeepsTheRotationAndLandsInRange) {
  using T = TypeParam;
  orient_test::rng<T> r(17);
  for (axes a : all_axes) {
    for (int n = 0; n < 500; ++n) {
      const euler<T> e(r.uniform(T(-20), T(20)), r.uniform(T(-20), T(20)),
                       r.uniform(T(-20), T(20)));
      const euler<T> c = canonical(e, a);
      ASSERT_TRUE(in_canonical_range(c, a)) << orient_test::axes_name(a);
      for (frame f : both_frames) {
        ASSERT_TRUE(same_rotation(to_quat(c, a, f), to_quat(e, a, f), ulps<T>(64)))
            << convention_name(a, f);
      }
      // Already canonical: unchanged.
      const euler<T> cc = canonical(c, a);
      EXPECT_TRUE(orient_test::near(cc.first, c.first, ulps<T>(8)) ||
                  std::fabs(std::fabs(c.first) - pi_v<T>) < ulps<T>(8));
      EXPECT_TRUE(orient_test::near(cc.second, c.second, ulps<T>(8)));
    }
  }
  const euler<T> n = canonical(euler<T>(std::numeric_limits<T>::quiet_NaN(), 0, 0), axes::xyz);
  EXPECT_TRUE(std::isnan(n.first));
}

TYPED_TEST(Euler, LectureAliasingExamples) {
  using T = TypeParam;
  const T deg = pi_v<T> / T(180);
  // 08-19: a roll of 20° is a roll of 380°.
  EXPECT_TRUE(same_rotation(to_quat(rpy<T>(20 * deg, 0, 0)), to_quat(rpy<T>(380 * deg, 0, 0)),
                            ulps<T>(16)));
  EXPECT_NEAR(static_cast<double>(to_rpy(to_quat(rpy<T>(380 * deg, 0, 0))).roll),
              static_cast<double>(20 * deg), static_cast<double>(ulps<T>(64)));
  EXPECT_NEAR(static_cast<double>(canonical(rpy<T>(380 * deg, 0, 0)).roll),
              static_cast<double>(20 * deg), static_cast<double>(ulps<T>(64)));
  // 08-20: roll 90°, pitch 90°, yaw 90° (world) is one single pitch of 90° with the
  // right-hand rule (the slide's "pitch −90°" is the same turn in its left-handed demo).
  const quat<T> q = to_quat(rpy<T>(90 * deg, 90 * deg, 90 * deg));
  EXPECT_TRUE(same_rotation(q, to_quat(rpy<T>(0, 90 * deg, 0)), ulps<T>(16)));
  // Read back, it is at gimbal lock: yaw 0, roll 0, pitch 90°.
  const rpy<T> back = to_rpy(q);
  EXPECT_EQ(back.yaw, T(0));
  EXPECT_NEAR(static_cast<double>(back.pitch), static_cast<double>(90 * deg),
              static_cast<double>(ulps<T>(8)));
  EXPECT_TRUE(same_rotation(to_quat(back), q, ulps<T>(16)));
  // And the mirrored triple (−90°, −90°, −90°) in object space is a pitch of −90°.
  EXPECT_TRUE(same_rotation(to_quat(rpy<T>(-90 * deg, -90 * deg, -90 * deg), frame::object),
                            to_quat(rpy<T>(0, -90 * deg, 0)), ulps<T>(16)));
}

TYPED_TEST(Euler, RpyIsZxy) {
  using T = TypeParam;
  orient_test::rng<T> r(18);
  for (int n = 0; n < 300; ++n) {
    const quat<T> q = r.unit_quat();
    for (frame f : both_frames) {
      const rpy<T> a = to_rpy(q, f);
      const euler<T> e = to_euler(q, axes::zxy, f);
      EXPECT_EQ(a.roll, e.first);
      EXPECT_EQ(a.pitch, e.second);
      EXPECT_EQ(a.yaw, e.third);
      EXPECT_TRUE(same_rotation(to_quat(a, f), to_quat(e, axes::zxy, f), 0));
      EXPECT_TRUE(orient_test::near_mat(to_mat3(a, f), to_mat3(e, axes::zxy, f), 0));
    }
    EXPECT_EQ(to_rpy(q), to_rpy(q, frame::world));  // world space by default (08-18)
#if defined(__FMA__)
    // With FMA contraction the two inlined copies may round differently (an ulp).
    const rpy<T> via_m = to_rpy(to_mat3(q)), via_q = to_rpy(to_quat(to_mat3(q)));
    EXPECT_LE(std::fabs(static_cast<long double>(wrap_rad(via_m.roll - via_q.roll))) +
                  std::fabs(static_cast<long double>(via_m.pitch - via_q.pitch)) +
                  std::fabs(static_cast<long double>(wrap_rad(via_m.yaw - via_q.yaw))),
              ulps<T>(16));
#else
    EXPECT_EQ(to_rpy(to_mat3(q)), to_rpy(to_quat(to_mat3(q))));
#endif
  }
}

// ---- continuity: to_euler(q, axes, frame, previous) ----

template <class T>
long double cost(const euler<T>& e, const euler<T>& p) {
  const long double a = e.first - p.first, b = e.second - p.second, c = e.third - p.third;
  return a * a + b * b + c * c;
}

TYPED_TEST(Euler, ContinuityKeepsTheSideOfPlusMinusPi) {
  using T = TypeParam;
  const T deg = pi_v<T> / T(180);
  for (axes a : all_axes) {
    for (frame f : both_frames) {
      const T mid = is_proper(a) ? T(1) : T(0.3);
      const euler<T> prev(179 * deg, mid, T(-0.2));
      const quat<T> q = to_quat(euler<T>(181 * deg, mid, T(-0.2)), a, f);
      const euler<T> e = to_euler(q, a, f, prev);
      EXPECT_NEAR(static_cast<double>(e.first), static_cast<double>(181 * deg), 1e-4)
          << convention_name(a, f);
      EXPECT_TRUE(same_rotation(to_quat(e, a, f), q, ulps<T>(32)));
      // Without previous: the canonical −179°.
      EXPECT_NEAR(static_cast<double>(to_euler(q, a, f).first), static_cast<double>(-179 * deg),
                  1e-4);
    }
  }
}

TYPED_TEST(Euler, ContinuityKeepsTheBranch) {
  using T = TypeParam;
  const T deg = pi_v<T> / T(180);
  // (0, 100°, 0) is canonically (180°, 80°, 180°); next to (0, 80°, 0) it stays (0, 100°, 0).
  for (frame f : both_frames) {
    const quat<T> q = to_quat(euler<T>(0, 100 * deg, 0), axes::xyz, f);
    const euler<T> c = to_euler(q, axes::xyz, f);
    EXPECT_NEAR(static_cast<double>(std::fabs(c.first)), static_cast<double>(pi_v<T>), 1e-5);
    EXPECT_NEAR(static_cast<double>(c.second), static_cast<double>(80 * deg), 1e-5);
    const euler<T> e = to_euler(q, axes::xyz, f, euler<T>(0, 80 * deg, 0));
    EXPECT_NEAR(static_cast<double>(e.first), 0.0, 1e-5);
    EXPECT_NEAR(static_cast<double>(e.second), static_cast<double>(100 * deg), 1e-5);
    EXPECT_NEAR(static_cast<double>(e.third), 0.0, 1e-5);
  }
}

TYPED_TEST(Euler, ContinuityIsTheNearestOfAllCandidates) {
  using T = TypeParam;
  orient_test::rng<T> r(19);
  for (axes a : all_axes) {
    for (frame f : both_frames) {
      for (int n = 0; n < 200; ++n) {
        const quat<T> q = r.unit_quat();
        const euler<T> prev(r.uniform(T(-10), T(10)), r.uniform(T(-10), T(10)),
                            r.uniform(T(-10), T(10)));
        const euler<T> e = to_euler(q, a, f, prev);
        ASSERT_TRUE(same_rotation(to_quat(e, a, f), q, ulps<T>(64))) << convention_name(a, f);
        // Brute force over both branches and shifts of −3..3 turns of each angle.
        const euler<T> c0 = to_euler(q, a, f);
        const euler<T> c1(c0.first + pi_v<T>, is_proper(a) ? -c0.second : pi_v<T> - c0.second,
                          c0.third + pi_v<T>);
        long double best = std::numeric_limits<long double>::max();
        for (const euler<T>& c : {c0, c1})
          for (int i = -3; i <= 3; ++i)
            for (int j = -3; j <= 3; ++j)
              for (int k = -3; k <= 3; ++k) {
                const euler<T> s(c.first + T(i) * two_pi_v<T>, c.second + T(j) * two_pi_v<T>,
                                 c.third + T(k) * two_pi_v<T>);
                best = std::fmin(best, cost(s, prev));
              }
        ASSERT_LE(cost(e, prev), best + ulps<T>(256)) << convention_name(a, f);
      }
    }
  }
}

TYPED_TEST(Euler, ContinuityThroughGimbalLock) {
  using T = TypeParam;
  // A path that crosses the lock with first and third held: fed back, the angles follow
  // the path through the lock instead of flipping to the other branch.
  for (axes a : all_axes) {
    for (frame f : both_frames) {
      const T lock = orient_test::lock_high<T>(a);
      euler<T> prev(T(0.5), lock - T(0.05), T(0.3));
      for (int n = -50; n <= 50; ++n) {
        const euler<T> truth(T(0.5), lock + T(n) * T(0.001), T(0.3));
        const quat<T> q = to_quat(truth, a, f);
        const euler<T> e = to_euler(q, a, f, prev);
        const long double dist = std::fabs(static_cast<long double>(n) * 0.001L);
        // Away from lock the first and third angles are ill-conditioned by 1/distance.
        const long double tol = ulps<T>(64) / std::fmax(dist, 1e-3L) + 1e-6L * (sizeof(T) == 4);
        ASSERT_TRUE(orient_test::near(e.first, truth.first, tol))
            << convention_name(a, f) << " step " << n;
        ASSERT_TRUE(orient_test::near(e.second, truth.second, ulps<T>(64)))
            << convention_name(a, f) << " step " << n;
        ASSERT_TRUE(orient_test::near(e.third, truth.third, tol))
            << convention_name(a, f) << " step " << n;
        ASSERT_TRUE(same_rotation(to_quat(e, a, f), q, ulps<T>(64)));
        prev = e;
      }
    }
  }
}

TYPED_TEST(Euler, ContinuityAtLockSplitsNearestPrevious) {
  using T = TypeParam;
  orient_test::rng<T> r(20);
  for (axes a : all_axes) {
    for (frame f : both_frames) {
      for (T middle : {orient_test::lock_low<T>(a), orient_test::lock_high<T>(a)}) {
        for (int n = 0; n < 50; ++n) {
          const quat<T> q = to_quat(euler<T>(r.angle(), middle, r.angle()), a, f);
          const euler<T> prev(r.uniform(T(-4), T(4)), middle + r.uniform(T(-0.1), T(0.1)),
                              r.uniform(T(-4), T(4)));
          const euler<T> e = to_euler(q, a, f, prev);
          const long double tol =
              round_trip_tol<T>() * 8 + 2 * orient_test::lock_distance(middle, a);
          ASSERT_TRUE(same_rotation(to_quat(e, a, f), q, tol)) << convention_name(a, f);
          // Any other split along the lock line is farther from previous.
          for (T t : {T(-0.01), T(0.01)}) {
            for (T sigma : {T(-1), T(1)}) {
              const euler<T> other(e.first + t, e.second, e.third - sigma * t);
              if (same_rotation(to_quat(other, a, f), q, tol * 4)) {
                EXPECT_GE(cost(other, prev), cost(e, prev)) << convention_name(a, f);
              }
            }
          }
        }
      }
    }
  }
}

TYPED_TEST(Euler, NanInNanOut) {
  using T = TypeParam;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  const quat<T> q = quat<T>::from_wxyz(nan, 0, 0, 0);
  for (axes a : all_axes) {
    for (frame f : both_frames) {
      const euler<T> e = to_euler(q, a, f);
      EXPECT_TRUE(std::isnan(e.first) && std::isnan(e.second)) << convention_name(a, f);
      EXPECT_TRUE(std::isnan(to_quat(euler<T>(nan, 0, 0), a, f).w));
    }
  }
}

}  // namespace

// The float half-angle sines and cosines (the polynomials within their range, std::sin/cos
// beyond it), all 12 sequences, against the same product in long double: ordinary angles,
// huge ones, ±0, and NaN and infinity giving NaN. 4 ε.
long double float_to_quat_worst(const std::vector<float>& angles, long double tol) {
  orient_test::rng<float> r(87);
  long double worst = 0;
  for (axes a : all_axes) {
    for (int n = 0; n < 3000; ++n) {
      const auto pick = [&] {
        return n % 3 == 0 ? angles[static_cast<std::size_t>(r.engine()() % angles.size())]
                          : r.uniform(-7.0f, 7.0f);
      };
      const float a1 = pick(), a2 = pick(), a3 = pick();
      const long double err = detail::with_axes(a, [&](auto i, auto j, auto k) {
        constexpr int I = decltype(i)::value, J = decltype(j)::value, K = decltype(k)::value;
        const quat<float> q = detail::extrinsic_to_quat<I, J, K, float>(a1, a2, a3);
        const quat<long double> ref = detail::extrinsic_to_quat<I, J, K, long double>(
            static_cast<long double>(a1), static_cast<long double>(a2),
            static_cast<long double>(a3));
        const quat<long double> ql = quat<long double>::from_xyzw(q.x, q.y, q.z, q.w);
        return 2 * std::fmin(norm(ql - ref), norm(ql + ref));  // the angle, to first order
      });
      worst = std::fmax(worst, err);
      EXPECT_LE(err, tol) << a1 << " " << a2 << " " << a3;
    }
    const float inf = std::numeric_limits<float>::infinity();
    for (float bad : {std::numeric_limits<float>::quiet_NaN(), inf, -inf}) {
      detail::with_axes(a, [&](auto i, auto j, auto k) {
        constexpr int I = decltype(i)::value, J = decltype(j)::value, K = decltype(k)::value;
        const quat<float> q = detail::extrinsic_to_quat<I, J, K, float>(0.5f, bad, 1);
        EXPECT_TRUE(std::isnan(q.w) && std::isnan(q.x) && std::isnan(q.y) && std::isnan(q.z));
      });
    }
  }
  return worst;
}

TEST(EulerFloat, HalfAnglesAllSequences) {
  const std::vector<float> angles = {0.0f,
                                     -0.0f,
                                     1e-30f,
                                     -1e-40f,
                                     3.14159274f,
                                     -6.28318548f,
                                     8191.9f,
                                     8192.5f,
                                     1e5f,
                                     -3e7f,
                                     1e20f,
                                     -1e30f,
                                     std::ldexp(16367173.0f, 73),
                                     std::numeric_limits<float>::max(),
                                     -std::numeric_limits<float>::max()};
  const long double poly = float_to_quat_worst(angles, ulps<float>(4));
  std::cout << "[measured] float euler -> quat " << static_cast<double>(poly) << " rad\n";
}

// Quaternion -> Euler by its fast paths (float: the three atan2 on SSE2 lanes; double:
// the lock test after all three) against the plain code (extrinsic_from_quat's lanes =
// false), all 12 sequences, both lock rules (zero_first, for frame::object): the same
// angles to the bit and the same lock state; with FMA contraction (where the compiler may
// contract the two paths differently), where both give the same lock state, angles within
// 16 ε. Random unit and non-unit quaternions, ones with zero, subnormal,
// infinite or NaN components, and scans across both edges of the gimbal tolerance (middle angles at
// the singular value ± (1 + k/64) tolerances).
template <class T>
void from_quat_fast_path_matches() {
  orient_test::rng<T> r(94);
  std::vector<quat<T>> qs;
  for (int n = 0; n < 3000; ++n) {
    const T s = n % 3 == 0 ? r.uniform(T(0.01), T(100)) : T(1);
    qs.push_back(normalize(quat<T>::from_xyzw(r.uniform(T(-1), T(1)), r.uniform(T(-1), T(1)),
                                              r.uniform(T(-1), T(1)), r.uniform(T(-1), T(1)))) *
                 s);
  }
  const T inf = std::numeric_limits<T>::infinity(), nan = std::numeric_limits<T>::quiet_NaN();
  for (T v : {T(0), T(-0.0), std::numeric_limits<T>::denorm_min() * 8, T(0.5), T(-1), inf, nan}) {
    qs.push_back(quat<T>::from_xyzw(v, T(0.5), T(-0.5), T(0.5)));
    qs.push_back(quat<T>::from_xyzw(T(0.5), v, T(0), T(-0.5)));
    qs.push_back(quat<T>::from_xyzw(T(-0.0), T(0.5), v, T(0.5)));
    qs.push_back(quat<T>::from_xyzw(T(0.5), T(-0.5), T(0.5), v));
  }
  const T tol = tolerance<T>::gimbal;
  for (axes a : all_axes) {
    for (bool high : {false, true}) {
      for (int k = -96; k <= 96; ++k) {
        const T from_edge = tol * (T(1) + static_cast<T>(k) / T(64));
        const T raw = high ? pi_v<T> - from_edge : from_edge;  // middle in [0, π]
        const T middle = is_proper(a) ? raw : raw - half_pi_v<T>;
        qs.push_back(to_quat(euler<T>(r.uniform(T(-3), T(3)), middle, r.uniform(T(-3), T(3))), a,
                             frame::world));
      }
    }
  }
  std::size_t compared = 0;
  for (axes a : all_axes) {
    for (bool zero_first : {false, true}) {
      for (const quat<T>& q : qs) {
        detail::with_axes(a, [&](auto i, auto j, auto k) {
          constexpr int I = decltype(i)::value, J = decltype(j)::value, K = decltype(k)::value;
          const detail::euler_solution<T> lanes =
              detail::extrinsic_from_quat<I, J, K>(q, zero_first);
          const detail::euler_solution<T> scalar =
              detail::extrinsic_from_quat<I, J, K, T, false>(q, zero_first);
          const euler<T>&e = lanes.angles, &f = scalar.angles;
          // With FMA contraction each inlined copy may be contracted its own way (within
          // 16 ε then, where both give the same lock state).
#if defined(__FMA__)
          constexpr bool strict = false;
#else
          constexpr bool strict = true;
#endif
          if (strict) {
            EXPECT_TRUE(lanes.lock == scalar.lock) << convention_name(a, frame::world);
            EXPECT_TRUE(orient_test::same_value(e.first, f.first) &&
                        orient_test::same_value(e.second, f.second) &&
                        orient_test::same_value(e.third, f.third))
                << convention_name(a, frame::world) << " " << zero_first << ": " << q.x << " "
                << q.y << " " << q.z << " " << q.w;
            ++compared;
          } else if (lanes.lock == scalar.lock && std::isfinite(f.first + f.second + f.third)) {
            const T d = std::fmax(
                std::fabs(wrap_rad(e.first - f.first)),
                std::fmax(std::fabs(e.second - f.second), std::fabs(wrap_rad(e.third - f.third))));
            EXPECT_LE(d, 16 * std::numeric_limits<T>::epsilon())
                << convention_name(a, frame::world);
            ++compared;
          }
        });
      }
    }
  }
  EXPECT_GT(compared, qs.size() * 12);  // most of the 24 × qs pairs compared
}
TEST(EulerFastFromQuat, SameAnglesAsThePlainCode) {
  from_quat_fast_path_matches<float>();
  from_quat_fast_path_matches<double>();
}

#if ORIENT_DETAIL_SSE2_LANES
// The SSE2 float lanes (x86-64 builds without AVX2 and FMA) run the scalar code's
// operations in its order: without FMA its bits, signs of zeros included, wherever each
// |a/2| is at most 8192 (where the scalar code takes the polynomials too); with FMA (which
// the scalar code may contract) within its 4 ε. Beyond that range, for infinity and for
// NaN the lanes decline. All 12 sequences; random angles, ±0, tiny and subnormal ones,
// neighbours of multiples of π/2, the limit, sums of the three beyond it.
TEST(EulerSse2Lanes, ScalarBitsAllSequences) {
  orient_test::rng<float> r(93);
  const std::vector<float> angles = {0.0f,    -0.0f,       1e-30f,       -3e-8f,      1e-40f,
                                     -1e-45f, pi_v<float>, -pi_v<float>, 1.57079637f, -4.71238899f,
                                     100.53f, -1e4f,       16383.9f,     -16384.0f};
  for (axes a : all_axes) {
    for (int n = 0; n < 4000; ++n) {
      const auto pick = [&] {
        return n % 2 == 0 ? angles[static_cast<std::size_t>(r.engine()() % angles.size())]
                          : r.uniform(-7.0f, 7.0f);
      };
      const float a1 = pick(), a2 = pick(), a3 = pick();
      detail::with_axes(a, [&](auto i, auto j, auto k) {
        constexpr int I = decltype(i)::value, J = decltype(j)::value, K = decltype(k)::value;
        quat<float> q;
        ASSERT_TRUE((detail::extrinsic_to_quat_sse2<I, J, K>(a1, a2, a3, q)));
        const quat<float> s = detail::extrinsic_to_quat<I, J, K>(a1, a2, a3);
#if !defined(__FMA__)
        EXPECT_TRUE(orient_test::same_value(q, s))
            << convention_name(a, frame::world) << ": " << a1 << " " << a2 << " " << a3;
#else
        EXPECT_LE(rotation_angle_error(q, s), 2 * to_quat_tol<float>())
            << convention_name(a, frame::world) << ": " << a1 << " " << a2 << " " << a3;
#endif
        const quat<long double> ref = detail::extrinsic_to_quat<I, J, K, long double>(a1, a2, a3);
        const quat<long double> ql = quat<long double>::from_xyzw(q.x, q.y, q.z, q.w);
        EXPECT_LE(2 * std::fmin(norm(ql - ref), norm(ql + ref)), to_quat_tol<float>())
            << convention_name(a, frame::world) << ": " << a1 << " " << a2 << " " << a3;
        EXPECT_TRUE(orient_test::same_value(detail::euler_to_quat<I, J, K>(a1, a2, a3), q));
      });
    }
    const float inf = std::numeric_limits<float>::infinity();
    for (float bad : {std::numeric_limits<float>::quiet_NaN(), inf, -inf, 16384.01f, -1e30f}) {
      detail::with_axes(a, [&](auto i, auto j, auto k) {
        constexpr int I = decltype(i)::value, J = decltype(j)::value, K = decltype(k)::value;
        quat<float> q = quat<float>::identity();
        EXPECT_FALSE((detail::extrinsic_to_quat_sse2<I, J, K>(0.5f, bad, 1.0f, q)));
        EXPECT_FALSE((detail::extrinsic_to_quat_sse2<I, J, K>(bad, 0.5f, 1.0f, q)));
        EXPECT_FALSE((detail::extrinsic_to_quat_sse2<I, J, K>(0.5f, 1.0f, bad, q)));
        EXPECT_EQ(q.w, 1.0f);  // untouched
        // The public path: the scalar code's result (with FMA contraction, two inlined copies
        // of it may be contracted differently: within its 4 ε then).
        const quat<float> pub = detail::euler_to_quat<I, J, K>(0.5f, bad, 1.0f);
        const quat<float> sca = detail::extrinsic_to_quat<I, J, K>(0.5f, bad, 1.0f);
#if defined(__FMA__)
        if (std::isfinite(bad)) {
          EXPECT_TRUE(orient_test::near(pub, sca, ulps<float>(4)) ||
                      orient_test::near(pub, -sca, ulps<float>(4)));
        } else {
          EXPECT_TRUE(orient_test::same_value(pub, sca));
        }
#else
        EXPECT_TRUE(orient_test::same_value(pub, sca));
#endif
      });
    }
  }
}
#endif
