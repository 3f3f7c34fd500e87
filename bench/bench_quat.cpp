// Quaternion kernels from quat.hpp: rotate (q * v), q * q, normalize.

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <orient/quat.hpp>

#include "bench_common.hpp"

namespace orient_bench {
namespace {

template <class T>
void register_quat() {
  const char* ty = type_name<T>();
  using q_t = orient::quat<T>;
  using v_t = orient::vec3<T>;
  using gq_t = glm::qua<T>;
  using gv_t = glm::vec<3, T>;

  // rotate: arrays of (q, v) pairs, out[i] = q[i] * v[i].
  add("rotate", ty, "orient", [](benchmark::State& s, std::size_t n) {
    const inputs<T>& d = data<T>(n);
    std::vector<v_t> out(n);
    run(s, out, [&] {
      const std::size_t count = n;
      auto* const o = out.data();
      const auto* const d_q0 = d.q0.data();
      const auto* const d_v = d.v.data();
      for (std::size_t i = 0; i < count; ++i) o[i] = d_q0[i] * d_v[i];
    });
  });
  add("rotate", ty, "glm", [](benchmark::State& s, std::size_t n) {
    const inputs<T>& d = data<T>(n);
    std::vector<gv_t> out(n);
    run(s, out, [&] {
      const std::size_t count = n;
      auto* const o = out.data();
      const auto* const d_g0 = d.g0.data();
      const auto* const d_gv = d.gv.data();
      for (std::size_t i = 0; i < count; ++i) o[i] = d_g0[i] * d_gv[i];
    });
  });

  // rotate1: many vectors by one quaternion, out[i] = q * v[i].
  add("rotate1", ty, "orient", [](benchmark::State& s, std::size_t n) {
    const inputs<T>& d = data<T>(n);
    std::vector<v_t> out(n);
    q_t q = d.q0[0];
    run(s, out, [&] {
      const std::size_t count = n;
      auto* const o = out.data();
      const auto* const d_v = d.v.data();
      benchmark::DoNotOptimize(q);
      for (std::size_t i = 0; i < count; ++i) o[i] = q * d_v[i];
    });
  });
  add("rotate1", ty, "glm", [](benchmark::State& s, std::size_t n) {
    const inputs<T>& d = data<T>(n);
    std::vector<gv_t> out(n);
    gq_t q = d.g0[0];
    run(s, out, [&] {
      const std::size_t count = n;
      auto* const o = out.data();
      const auto* const d_gv = d.gv.data();
      benchmark::DoNotOptimize(q);
      for (std::size_t i = 0; i < count; ++i) o[i] = q * d_gv[i];
    });
  });

  add("mul", ty, "orient", [](benchmark::State& s, std::size_t n) {
    const inputs<T>& d = data<T>(n);
    std::vector<q_t> out(n);
    run(s, out, [&] {
      const std::size_t count = n;
      auto* const o = out.data();
      const auto* const d_q0 = d.q0.data();
      const auto* const d_q1 = d.q1.data();
      for (std::size_t i = 0; i < count; ++i) o[i] = d_q0[i] * d_q1[i];
    });
  });
  add("mul", ty, "glm", [](benchmark::State& s, std::size_t n) {
    const inputs<T>& d = data<T>(n);
    std::vector<gq_t> out(n);
    run(s, out, [&] {
      const std::size_t count = n;
      auto* const o = out.data();
      const auto* const d_g0 = d.g0.data();
      const auto* const d_g1 = d.g1.data();
      for (std::size_t i = 0; i < count; ++i) o[i] = d_g0[i] * d_g1[i];
    });
  });

  // normalize of a non-unit quaternion (q0 + q1), so no input is already unit.
  add("normalize", ty, "orient", [](benchmark::State& s, std::size_t n) {
    const inputs<T>& d = data<T>(n);
    std::vector<q_t> out(n);
    run(s, out, [&] {
      const std::size_t count = n;
      auto* const o = out.data();
      const auto* const d_q0 = d.q0.data();
      const auto* const d_q1 = d.q1.data();
      for (std::size_t i = 0; i < count; ++i) o[i] = orient::normalize(d_q0[i] + d_q1[i]);
    });
  });
  add("normalize", ty, "glm", [](benchmark::State& s, std::size_t n) {
    const inputs<T>& d = data<T>(n);
    std::vector<gq_t> out(n);
    run(s, out, [&] {
      const std::size_t count = n;
      auto* const o = out.data();
      const auto* const d_g0 = d.g0.data();
      const auto* const d_g1 = d.g1.data();
      for (std::size_t i = 0; i < count; ++i) o[i] = glm::normalize(d_g0[i] + d_g1[i]);
    });
  });
}

const registrar reg([] {
  register_quat<float>();
  register_quat<double>();
});

}  // namespace
}  // namespace orient_bench
