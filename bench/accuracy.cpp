// orient_accuracy: each kernel's worst error against a long-double reference, orient and
// GLM side by side, float and double, over fixed-seed inputs (1,000,000 per kernel by
// default; `orient_accuracy N` for another count).
//
// Errors are angles in radians, computed in long double: for quaternions the angle of the
// rotation between the result and the reference (q and -q equal); for rotated vectors the
// angle between the result and the reference vector; for matrices the largest element
// error (an upper bound on the angle for a rotation matrix, to first order). Euler angles
// are judged by the rotation they rebuild, so each library is held to its own convention.
// slerp inputs: a third random pairs, a third nearly equal (angles 1e-7 .. 1e-1, log-
// uniform), a third nearly opposite (the same, with b negated); t uniform in [0, 1].

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <orient/batch.hpp>
#include <orient/convert.hpp>
#include <orient/euler.hpp>
#include <orient/interpolate.hpp>
#include <orient/quat.hpp>
#include <random>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace {

using L = long double;
using orient::quat;
using orient::vec3;
using ql = quat<L>;

template <class T>
const char* type_name() {
  return std::is_same_v<T, float> ? "f32" : "f64";
}

template <class T>
ql widen(const quat<T>& q) {
  return ql::from_xyzw(q.x, q.y, q.z, q.w);
}
template <class T>
ql widen(const glm::qua<T>& q) {
  return ql::from_xyzw(q.x, q.y, q.z, q.w);
}
template <class T>
glm::qua<T> to_glm(const quat<T>& q) {
  return glm::qua<T>(q.w, glm::vec<3, T>(q.x, q.y, q.z));
}
ql unit(const ql& q) { return q * (1 / std::sqrt(orient::norm_sq(q))); }

/// The angle of the rotation between a and b (q and -q equal), in long double.
L rot_err(ql a, ql b) {
  a = unit(a), b = unit(b);
  if (orient::dot(a, b) < 0) b = -b;
  return 4 * std::atan2(orient::norm(a - b), orient::norm(a + b));
}
L vec_angle(vec3<L> a, vec3<L> b) {
  return std::atan2(orient::length(orient::cross(a, b)), orient::dot(a, b));
}

/// Shortest-arc slerp of unit long-double quaternions; theta from atan2 (accurate at
/// both ends), the linear limit at theta = 0.
ql ref_slerp(ql p, ql q, L t) {
  p = unit(p), q = unit(q);
  if (orient::dot(p, q) < 0) q = -q;
  const L theta = 2 * std::atan2(orient::norm(p - q), orient::norm(p + q));
  if (theta == 0) return p * (1 - t) + q * t;
  const L s = std::sin(theta);
  return p * (std::sin((1 - t) * theta) / s) + q * (std::sin(t * theta) / s);
}
ql ref_nlerp(ql p, ql q, L t) {
  if (orient::dot(p, q) < 0) q = -q;
  return unit(p * (1 - t) + q * t);
}
ql axis_turn(int axis, L angle) {
  vec3<L> v{};
  v[static_cast<std::size_t>(axis)] = std::sin(angle / 2);
  return ql(std::cos(angle / 2), v);
}

// slerp_fast may land after slerp: found by argument-dependent lookup when it exists.
template <class Q, class = void>
struct has_slerp_fast : std::false_type {};
template <class Q>
struct has_slerp_fast<Q, std::void_t<decltype(slerp_fast(std::declval<Q>(), std::declval<Q>(),
                                                         typename Q::value_type()))>>
    : std::true_type {};

struct worst {
  L orient = 0, glm = -1;  // glm < 0: no GLM counterpart
  void o(L e) { orient = std::isnan(e) || e > orient ? e : orient; }
  void g(L e) { glm = std::isnan(e) || e > glm ? e : glm; }
};

void row(const char* kernel, const char* type, std::size_t n, const worst& w,
         const char* note = "") {
  char g[32] = "-";
  if (w.glm >= 0 || std::isnan(w.glm)) std::snprintf(g, sizeof g, "%.3Le", w.glm);
  std::printf("| %s | %s | %zu | %.3Le | %s | %s |\n", kernel, type, n, w.orient, g, note);
}

template <class T>
struct gen {
  std::mt19937_64 e;
  explicit gen(std::uint64_t seed) : e(seed) {}
  L normal() { return std::normal_distribution<L>(0, 1)(e); }
  L uniform(L lo, L hi) { return std::uniform_real_distribution<L>(lo, hi)(e); }
  vec3<L> unit_vec() {
    for (;;) {
      const vec3<L> v{normal(), normal(), normal()};
      const L n = orient::length(v);
      if (n > 1e-3L) return v / n;
    }
  }
  ql unit_quat() {
    for (;;) {
      const ql q = ql::from_wxyz(normal(), normal(), normal(), normal());
      if (orient::norm(q) > 1e-3L) return unit(q);
    }
  }
  /// Rounded to T and renormalized in T, as a caller's data would be.
  quat<T> round(const ql& q) {
    return orient::normalize(quat<T>::from_xyzw(T(q.x), T(q.y), T(q.z), T(q.w)));
  }
};

template <class T>
void report(std::size_t n) {
  const char* ty = type_name<T>();
  gen<T> r(0xacc0000u + sizeof(T));

  {  // rotate
    worst w;
    for (std::size_t i = 0; i < n; ++i) {
      const quat<T> q = r.round(r.unit_quat());
      const vec3<T> v{T(r.uniform(-10, 10)), T(r.uniform(-10, 10)), T(r.uniform(-10, 10))};
      const ql ql_ = widen(q);
      const vec3<L> ref = unit(ql_) * vec3<L>{v.x, v.y, v.z};
      const vec3<T> a = q * v;
      const glm::vec<3, T> g = to_glm(q) * glm::vec<3, T>(v.x, v.y, v.z);
      w.o(vec_angle({a.x, a.y, a.z}, ref));
      w.g(vec_angle({g.x, g.y, g.z}, ref));
    }
    row("rotate (q * v)", ty, n, w);
  }
  {  // batch rotate, both paths
    const std::size_t m = n;
    std::vector<quat<T>> qs(m);
    std::vector<vec3<T>> vs(m), o1(m), o2(m);
    for (std::size_t i = 0; i < m; ++i) {
      qs[i] = r.round(r.unit_quat());
      vs[i] = {T(r.uniform(-10, 10)), T(r.uniform(-10, 10)), T(r.uniform(-10, 10))};
    }
    orient::rotate(qs.data(), vs.data(), o1.data(), m, orient::batch_path::scalar);
    orient::rotate(qs.data(), vs.data(), o2.data(), m, orient::batch_path::avx2);
    worst w1, w2;
    for (std::size_t i = 0; i < m; ++i) {
      const vec3<L> ref = unit(widen(qs[i])) * vec3<L>{vs[i].x, vs[i].y, vs[i].z};
      w1.o(vec_angle({o1[i].x, o1[i].y, o1[i].z}, ref));
      w2.o(vec_angle({o2[i].x, o2[i].y, o2[i].z}, ref));
    }
    row("batch rotate, scalar path", ty, m, w1);
    row("batch rotate, avx2 path", ty, m, w2,
        orient::active_batch_path() != orient::batch_path::scalar ? "" : "(no AVX2: scalar)");
  }
  {  // q * q
    worst w;
    for (std::size_t i = 0; i < n; ++i) {
      const quat<T> a = r.round(r.unit_quat()), b = r.round(r.unit_quat());
      const ql ref = widen(a) * widen(b);
      w.o(rot_err(widen(a * b), ref));
      w.g(rot_err(widen(to_glm(a) * to_glm(b)), ref));
    }
    row("q * q", ty, n, w);
  }

  // slerp family: random, nearly equal, nearly opposite pairs
  std::vector<quat<T>> A(n), B(n);
  std::vector<T> t(n);
  for (std::size_t i = 0; i < n; ++i) {
    const ql a = r.unit_quat();
    ql b;
    if (i % 3 == 0) {
      b = r.unit_quat();
    } else {
      const L ang = std::pow(L(10), r.uniform(-7, -1));
      const vec3<L> ax = r.unit_vec();
      b = ql(std::cos(ang / 2), ax * std::sin(ang / 2)) * a;
      if (i % 3 == 2) b = -b;
    }
    A[i] = r.round(a), B[i] = r.round(b), t[i] = T(r.uniform(0, 1));
  }
  std::vector<quat<T>> bs(n), ba(n), bz(n), bf(n);
  orient::slerp(A.data(), B.data(), t.data(), bs.data(), n, orient::batch_path::scalar);
  orient::slerp(A.data(), B.data(), t.data(), ba.data(), n, orient::batch_path::avx2);
  // the path this build picks by itself (avx512 when the build targets AVX-512)
  const orient::batch_path active = orient::active_batch_path();
  const bool wide = active == orient::batch_path::avx512;
  orient::slerp(A.data(), B.data(), t.data(), bz.data(), n, active);
  orient::slerp_fast(A.data(), B.data(), t.data(), bf.data(), n, active);
  const std::string active_name = orient::batch_path_name(active);
  const char* cls[3] = {"random", "nearly equal", "nearly opposite"};
  for (int c = 0; c < 3; ++c) {
    worst ws, wbs, wba, wbz, wbf, wf, wn;
    std::size_t count = 0;
    for (std::size_t i = static_cast<std::size_t>(c); i < n; i += 3, ++count) {
      const ql ref = ref_slerp(widen(A[i]), widen(B[i]), t[i]);
      ws.o(rot_err(widen(orient::slerp(A[i], B[i], t[i])), ref));
      ws.g(rot_err(widen(glm::slerp(to_glm(A[i]), to_glm(B[i]), t[i])), ref));
      wbs.o(rot_err(widen(bs[i]), ref));
      wba.o(rot_err(widen(ba[i]), ref));
      wbz.o(rot_err(widen(bz[i]), ref));
      wbf.o(rot_err(widen(bf[i]), ref));
      if constexpr (has_slerp_fast<quat<T>>::value) {
        wf.o(rot_err(widen(slerp_fast(A[i], B[i], t[i])), ref));
        wf.g(rot_err(widen(glm::slerp(to_glm(A[i]), to_glm(B[i]), t[i])), ref));
      }
      const ql refn = ref_nlerp(widen(A[i]), widen(B[i]), t[i]);
      wn.o(rot_err(widen(orient::nlerp(A[i], B[i], t[i])), refn));
      const glm::qua<T> ga = to_glm(A[i]), gb0 = to_glm(B[i]);
      const glm::qua<T> gb = glm::dot(ga, gb0) < T(0) ? -gb0 : gb0;
      wn.g(rot_err(widen(glm::normalize(glm::lerp(ga, gb, t[i]))), refn));
    }
    const std::string suffix = std::string(", ") + cls[c];
    row(("slerp" + suffix).c_str(), ty, count, ws);
    row(("batch slerp, scalar path" + suffix).c_str(), ty, count, wbs, "GLM column: -");
    row(("batch slerp, avx2 path" + suffix).c_str(), ty, count, wba,
        active != orient::batch_path::scalar ? "" : "(no AVX2: scalar)");
    if (wide) row(("batch slerp, avx512 path" + suffix).c_str(), ty, count, wbz);
    row(("batch slerp_fast, " + active_name + " path" + suffix).c_str(), ty, count, wbf,
        "GLM column: -");
    if constexpr (has_slerp_fast<quat<T>>::value) {
      row(("slerp_fast" + suffix).c_str(), ty, count, wf, "GLM column: GLM's slerp");
    }
    row(("nlerp" + suffix).c_str(), ty, count, wn, "GLM: normalize(lerp(a, +-b, t))");
  }

  {  // to_mat3
    worst w;
    for (std::size_t i = 0; i < n; ++i) {
      const quat<T> q = r.round(r.unit_quat());
      const ql u = unit(widen(q));
      const orient::mat3<T> m = orient::to_mat3(q);
      const glm::mat<3, 3, T> g = glm::mat3_cast(to_glm(q));
      L eo = 0, eg = 0;
      const vec3<L> basis[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
      for (int c = 0; c < 3; ++c) {
        const vec3<L> ref = u * basis[c];
        for (int k = 0; k < 3; ++k) {
          const L rk = ref[static_cast<std::size_t>(k)];
          eo = std::fmax(eo, std::fabs(L(m.c[c][static_cast<std::size_t>(k)]) - rk));
          eg = std::fmax(eg, std::fabs(L(g[c][k]) - rk));
        }
      }
      w.o(eo), w.g(eg);
    }
    row("to_mat3(q)", ty, n, w, "largest element error");
  }
  {  // to_quat(mat3): matrices rounded from exact rotations; every fourth one a half turn
    worst w;
    for (std::size_t i = 0; i < n; ++i) {
      ql q = r.unit_quat();
      if (i % 4 == 0) q = ql(0, r.unit_vec());
      const vec3<L> basis[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
      orient::mat3<T> m;
      glm::mat<3, 3, T> g;
      for (int c = 0; c < 3; ++c) {
        const vec3<L> col = q * basis[c];
        m.c[c] = {T(col.x), T(col.y), T(col.z)};
        g[c] = glm::vec<3, T>(T(col.x), T(col.y), T(col.z));
      }
      w.o(rot_err(widen(orient::to_quat(m)), q));
      w.g(rot_err(widen(glm::quat_cast(g)), q));
    }
    row("to_quat(mat3)", ty, n, w, "1/4 half turns");
  }
  {  // to_quat(rpy, world) = Ry(yaw) Rx(pitch) Rz(roll); GLM quat(vec3(a, b, c)) = Rz Ry Rx
    worst w;
    for (std::size_t i = 0; i < n; ++i) {
      const T a = T(r.uniform(-3.14159L, 3.14159L)), b = T(r.uniform(-1.5707L, 1.5707L)),
              c = T(r.uniform(-3.14159L, 3.14159L));
      const ql ref = axis_turn(1, c) * axis_turn(0, b) * axis_turn(2, a);
      w.o(rot_err(widen(orient::to_quat(orient::rpy<T>(a, b, c), orient::frame::world)), ref));
      const ql gref = axis_turn(2, c) * axis_turn(1, b) * axis_turn(0, a);
      w.g(rot_err(widen(glm::qua<T>(glm::vec<3, T>(a, b, c))), gref));
    }
    row("to_quat(rpy, world)", ty, n, w, "GLM: quat(vec3), xyz");
  }
  {  // to_rpy(q, world): the angles must rebuild q
    worst w;
    for (std::size_t i = 0; i < n; ++i) {
      ql q = r.unit_quat();
      if (i % 5 == 0) {  // near gimbal lock: pitch within 1e-3 of +-pi/2
        const L p = (i % 10 ? 1 : -1) * (1.5707963267948966L - std::pow(L(10), r.uniform(-7, -3)));
        q = axis_turn(1, r.uniform(-3, 3)) * axis_turn(0, p) * axis_turn(2, r.uniform(-3, 3));
      }
      const quat<T> qt = r.round(q);
      const ql qtl = widen(qt);
      const orient::rpy<T> e = orient::to_rpy(qt, orient::frame::world);
      w.o(rot_err(axis_turn(1, e.yaw) * axis_turn(0, e.pitch) * axis_turn(2, e.roll), qtl));
      const glm::vec<3, T> g = glm::eulerAngles(to_glm(qt));
      w.g(rot_err(axis_turn(2, g.z) * axis_turn(1, g.y) * axis_turn(0, g.x), qtl));
    }
    row("to_rpy(q, world)", ty, n, w, "GLM: eulerAngles, xyz; 1/5 near lock");
  }
}

}  // namespace

int main(int argc, char** argv) {
  const std::size_t n = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 1000000;
  std::printf("orient_accuracy: worst error (radians) against long double, %zu inputs per kernel\n",
              n);
  std::printf("Compiler: %s; flags: `%s`; batch path: %s\n\n", ORIENT_BENCH_COMPILER,
              ORIENT_BENCH_FLAGS, orient::batch_path_name(orient::active_batch_path()));
  std::printf("| kernel | type | inputs | orient worst | GLM worst | note |\n");
  std::printf("|---|---|---:|---:|---:|---|\n");
  report<float>(n);
  report<double>(n);
  return 0;
}
