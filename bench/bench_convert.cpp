// Conversions (orient/convert.hpp, orient/euler.hpp) beside GLM:
//   to_mat3(q)          vs glm::mat3_cast(q)
//   to_quat(mat3)       vs glm::quat_cast(m)     (rotation matrices made from the inputs)
//   to_quat(rpy, world) vs glm::quat(vec3(a, b, c))  GLM's only Euler -> quaternion (xyz
//                       sequence; the same work: three half-angle sin/cos and a product)
//   to_rpy(q, world)    vs glm::eulerAngles(q)   GLM's quaternion -> Euler (xyz sequence)
//   to_quat_*.batch_*   the batch to_quat(mat3*, quat*, n) and to_quat(rpy*, quat*, n) of
//                       orient/batch.hpp, vs the same GLM loops

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <orient/batch.hpp>
#include <orient/convert.hpp>
#include <orient/euler.hpp>

#include "bench_common.hpp"

namespace orient_bench {
namespace {

template <class T>
struct matrices {
  std::vector<orient::mat3<T>> m;
  std::vector<glm::mat<3, 3, T>> g;
  std::vector<orient::rpy<T>> e;
  std::vector<glm::vec<3, T>> ge;
  explicit matrices(const inputs<T>& d) {
    for (std::size_t i = 0; i < d.q0.size(); ++i) {
      m.push_back(orient::to_mat3(d.q0[i]));
      g.push_back(glm::mat3_cast(d.g0[i]));
      e.push_back(orient::rpy<T>(d.a0[i], d.a1[i], d.a2[i]));
      ge.push_back(glm::vec<3, T>(d.a1[i], d.a2[i], d.a0[i]));
    }
  }
};
template <class T>
const matrices<T>& mats(std::size_t n) {
  static std::map<std::size_t, std::unique_ptr<matrices<T>>> cache;
  auto& slot = cache[n];
  if (!slot) slot = std::make_unique<matrices<T>>(data<T>(n));
  return *slot;
}

template <class T>
void register_convert() {
  const char* ty = type_name<T>();
  using q_t = orient::quat<T>;
  using gq_t = glm::qua<T>;

  add("to_mat3", ty, "orient", [](benchmark::State& s, std::size_t n) {
    const inputs<T>& d = data<T>(n);
    std::vector<orient::mat3<T>> out(n);
    run(s, out, [&] {
      const std::size_t count = n;
      auto* const o = out.data();
      const auto* const d_q0 = d.q0.data();
      for (std::size_t i = 0; i < count; ++i) o[i] = orient::to_mat3(d_q0[i]);
    });
  });
  add("to_mat3", ty, "glm", [](benchmark::State& s, std::size_t n) {
    const inputs<T>& d = data<T>(n);
    std::vector<glm::mat<3, 3, T>> out(n);
    run(s, out, [&] {
      const std::size_t count = n;
      auto* const o = out.data();
      const auto* const d_g0 = d.g0.data();
      for (std::size_t i = 0; i < count; ++i) o[i] = glm::mat3_cast(d_g0[i]);
    });
  });
  add("to_quat_mat3", ty, "orient", [](benchmark::State& s, std::size_t n) {
    const matrices<T>& m = mats<T>(n);
    std::vector<q_t> out(n);
    run(s, out, [&] {
      const std::size_t count = n;
      auto* const o = out.data();
      const auto* const m_m = m.m.data();
      for (std::size_t i = 0; i < count; ++i) o[i] = orient::to_quat(m_m[i]);
    });
  });
  add("to_quat_mat3.batch_aos", ty, "orient", [](benchmark::State& s, std::size_t n) {
    const matrices<T>& m = mats<T>(n);
    std::vector<q_t> out(n);
    run(s, out, [&] { orient::to_quat(m.m.data(), out.data(), n); });
  });
  add("to_quat_mat3.batch_scalar", ty, "orient", [](benchmark::State& s, std::size_t n) {
    const matrices<T>& m = mats<T>(n);
    std::vector<q_t> out(n);
    run(s, out, [&] { orient::to_quat(m.m.data(), out.data(), n, orient::batch_path::scalar); });
  });
  add("to_quat_mat3", ty, "glm", [](benchmark::State& s, std::size_t n) {
    const matrices<T>& m = mats<T>(n);
    std::vector<gq_t> out(n);
    run(s, out, [&] {
      const std::size_t count = n;
      auto* const o = out.data();
      const auto* const m_g = m.g.data();
      for (std::size_t i = 0; i < count; ++i) o[i] = glm::quat_cast(m_g[i]);
    });
  });
  add("to_quat_rpy", ty, "orient", [](benchmark::State& s, std::size_t n) {
    const matrices<T>& m = mats<T>(n);
    std::vector<q_t> out(n);
    run(s, out, [&] {
      const std::size_t count = n;
      auto* const o = out.data();
      const auto* const m_e = m.e.data();
      for (std::size_t i = 0; i < count; ++i) o[i] = orient::to_quat(m_e[i], orient::frame::world);
    });
  });
  // The batch conversion (orient/batch.hpp) on the same angles: automatic path, and the
  // scalar path forced (a loop of the scalar function).
  add("to_quat_rpy.batch_aos", ty, "orient", [](benchmark::State& s, std::size_t n) {
    const matrices<T>& m = mats<T>(n);
    std::vector<q_t> out(n);
    run(s, out, [&] { orient::to_quat(m.e.data(), out.data(), n, orient::frame::world); });
  });
  add("to_quat_rpy.batch_scalar", ty, "orient", [](benchmark::State& s, std::size_t n) {
    const matrices<T>& m = mats<T>(n);
    std::vector<q_t> out(n);
    run(s, out, [&] {
      orient::to_quat(m.e.data(), out.data(), n, orient::frame::world, orient::batch_path::scalar);
    });
  });
  add("to_quat_rpy", ty, "glm", [](benchmark::State& s, std::size_t n) {
    const matrices<T>& m = mats<T>(n);
    std::vector<gq_t> out(n);
    run(s, out, [&] {
      const std::size_t count = n;
      auto* const o = out.data();
      const auto* const m_ge = m.ge.data();
      for (std::size_t i = 0; i < count; ++i) o[i] = gq_t(m_ge[i]);
    });
  });
  add("to_rpy", ty, "orient", [](benchmark::State& s, std::size_t n) {
    const inputs<T>& d = data<T>(n);
    std::vector<orient::rpy<T>> out(n);
    run(s, out, [&] {
      const std::size_t count = n;
      auto* const o = out.data();
      const auto* const d_q0 = d.q0.data();
      for (std::size_t i = 0; i < count; ++i) o[i] = orient::to_rpy(d_q0[i], orient::frame::world);
    });
  });
  add("to_rpy", ty, "glm", [](benchmark::State& s, std::size_t n) {
    const inputs<T>& d = data<T>(n);
    std::vector<glm::vec<3, T>> out(n);
    run(s, out, [&] {
      const std::size_t count = n;
      auto* const o = out.data();
      const auto* const d_g0 = d.g0.data();
      for (std::size_t i = 0; i < count; ++i) o[i] = glm::eulerAngles(d_g0[i]);
    });
  });
}

const registrar reg([] {
  register_convert<float>();
  register_convert<double>();
});

}  // namespace
}  // namespace orient_bench
