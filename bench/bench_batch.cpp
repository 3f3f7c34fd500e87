// Batch APIs (orient/batch.hpp) beside GLM's plain loops over the same data. Variants:
//   .batch_aos     pointer + count on the arrays of structs (automatic path)
//   .batch_soa     the structure-of-arrays types (automatic path)
//   .batch_scalar  pointer + count, batch_path::scalar forced (the portable fallback)
//   slerp.fast_batch_*  the batch slerp_fast, the same three ways; like slerp.fast, compared
//                       with GLM's (accurate) slerp, the thing it replaces
// (automatic = AVX2 chosen at run time, or AVX-512 when the build targets it)

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <orient/batch.hpp>

#include "bench_common.hpp"

namespace orient_bench {
namespace {

template <class T>
void register_batch() {
  const char* ty = type_name<T>();
  using v_t = orient::vec3<T>;
  using q_t = orient::quat<T>;

  add("rotate1.batch_aos", ty, "orient", [](benchmark::State& s, std::size_t n) {
    const inputs<T>& d = data<T>(n);
    std::vector<v_t> out(n);
    q_t q = d.q0[0];
    run(s, out, [&] {
      benchmark::DoNotOptimize(q);
      orient::rotate(q, d.v.data(), out.data(), n);
    });
  });
  add("rotate1.batch_scalar", ty, "orient", [](benchmark::State& s, std::size_t n) {
    const inputs<T>& d = data<T>(n);
    std::vector<v_t> out(n);
    q_t q = d.q0[0];
    run(s, out, [&] {
      benchmark::DoNotOptimize(q);
      orient::rotate(q, d.v.data(), out.data(), n, orient::batch_path::scalar);
    });
  });
  add("rotate1.batch_soa", ty, "orient", [](benchmark::State& s, std::size_t n) {
    const inputs<T>& d = data<T>(n);
    const orient::vec3_soa<T> in(d.v.data(), n);
    orient::vec3_soa<T> out(n);
    q_t q = d.q0[0];
    run(s, out.x, [&] {
      benchmark::DoNotOptimize(q);
      orient::rotate(q, in, out);
      benchmark::DoNotOptimize(out.y.data());
      benchmark::DoNotOptimize(out.z.data());
    });
  });

  add("rotate.batch_aos", ty, "orient", [](benchmark::State& s, std::size_t n) {
    const inputs<T>& d = data<T>(n);
    std::vector<v_t> out(n);
    run(s, out, [&] { orient::rotate(d.q0.data(), d.v.data(), out.data(), n); });
  });
  add("rotate.batch_scalar", ty, "orient", [](benchmark::State& s, std::size_t n) {
    const inputs<T>& d = data<T>(n);
    std::vector<v_t> out(n);
    run(s, out, [&] {
      orient::rotate(d.q0.data(), d.v.data(), out.data(), n, orient::batch_path::scalar);
    });
  });
  add("rotate.batch_soa", ty, "orient", [](benchmark::State& s, std::size_t n) {
    const inputs<T>& d = data<T>(n);
    const orient::quat_soa<T> q(d.q0.data(), n);
    const orient::vec3_soa<T> in(d.v.data(), n);
    orient::vec3_soa<T> out(n);
    run(s, out.x, [&] {
      orient::rotate(q, in, out);
      benchmark::DoNotOptimize(out.y.data());
      benchmark::DoNotOptimize(out.z.data());
    });
  });

  add("slerp.batch_aos", ty, "orient", [](benchmark::State& s, std::size_t n) {
    const inputs<T>& d = data<T>(n);
    std::vector<q_t> out(n);
    run(s, out, [&] { orient::slerp(d.q0.data(), d.q1.data(), d.t.data(), out.data(), n); });
  });
  add("slerp.batch_scalar", ty, "orient", [](benchmark::State& s, std::size_t n) {
    const inputs<T>& d = data<T>(n);
    std::vector<q_t> out(n);
    run(s, out, [&] {
      orient::slerp(d.q0.data(), d.q1.data(), d.t.data(), out.data(), n,
                    orient::batch_path::scalar);
    });
  });
  add("slerp.batch_soa", ty, "orient", [](benchmark::State& s, std::size_t n) {
    const inputs<T>& d = data<T>(n);
    const orient::quat_soa<T> a(d.q0.data(), n), b(d.q1.data(), n);
    orient::quat_soa<T> out(n);
    run(s, out.x, [&] {
      orient::slerp(a, b, d.t, out);
      benchmark::DoNotOptimize(out.y.data());
      benchmark::DoNotOptimize(out.z.data());
      benchmark::DoNotOptimize(out.w.data());
    });
  });

  add("slerp.fast_batch_aos", ty, "orient", [](benchmark::State& s, std::size_t n) {
    const inputs<T>& d = data<T>(n);
    std::vector<q_t> out(n);
    run(s, out, [&] { orient::slerp_fast(d.q0.data(), d.q1.data(), d.t.data(), out.data(), n); });
  });
  add("slerp.fast_batch_scalar", ty, "orient", [](benchmark::State& s, std::size_t n) {
    const inputs<T>& d = data<T>(n);
    std::vector<q_t> out(n);
    run(s, out, [&] {
      orient::slerp_fast(d.q0.data(), d.q1.data(), d.t.data(), out.data(), n,
                         orient::batch_path::scalar);
    });
  });
  add("slerp.fast_batch_soa", ty, "orient", [](benchmark::State& s, std::size_t n) {
    const inputs<T>& d = data<T>(n);
    const orient::quat_soa<T> a(d.q0.data(), n), b(d.q1.data(), n);
    orient::quat_soa<T> out(n);
    run(s, out.x, [&] {
      orient::slerp_fast(a, b, d.t, out);
      benchmark::DoNotOptimize(out.y.data());
      benchmark::DoNotOptimize(out.z.data());
      benchmark::DoNotOptimize(out.w.data());
    });
  });
}

const registrar reg([] {
  register_batch<float>();
  register_batch<double>();
});

}  // namespace
}  // namespace orient_bench
