// Interpolation (orient/interpolate.hpp): slerp, nlerp, slerp_fast beside GLM.
// GLM has no nlerp: its stand-in is normalize(lerp(a, ±b, t)) with the same shortest-path
// sign flip. slerp_fast is compared with GLM's (accurate) slerp, the thing it replaces.

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <type_traits>
#include <utility>

#include "bench_common.hpp"

#if __has_include(<orient/interpolate.hpp>)
#include <orient/interpolate.hpp>
#define ORIENT_BENCH_HAVE_INTERPOLATE 1
#endif

namespace orient_bench {
namespace {

// slerp_fast may land after slerp: found by argument-dependent lookup when it exists.
template <class Q, class = void>
struct has_slerp_fast : std::false_type {};
template <class Q>
struct has_slerp_fast<Q, std::void_t<decltype(slerp_fast(std::declval<Q>(), std::declval<Q>(),
                                                         typename Q::value_type()))>>
    : std::true_type {};

template <class T>
void register_interpolate() {
  const char* ty = type_name<T>();
  using q_t = orient::quat<T>;
  using gq_t = glm::qua<T>;

  add("slerp", ty, "glm", [](benchmark::State& s, std::size_t n) {
    const inputs<T>& d = data<T>(n);
    std::vector<gq_t> out(n);
    run(s, out, [&] {
      const std::size_t count = n;
      auto* const o = out.data();
      const auto* const d_g0 = d.g0.data();
      const auto* const d_g1 = d.g1.data();
      const auto* const d_t = d.t.data();
      for (std::size_t i = 0; i < count; ++i) o[i] = glm::slerp(d_g0[i], d_g1[i], d_t[i]);
    });
  });
  add("nlerp", ty, "glm", [](benchmark::State& s, std::size_t n) {
    const inputs<T>& d = data<T>(n);
    std::vector<gq_t> out(n);
    run(s, out, [&] {
      const std::size_t count = n;
      auto* const o = out.data();
      const auto* const d_g0 = d.g0.data();
      const auto* const d_g1 = d.g1.data();
      const auto* const d_t = d.t.data();
      for (std::size_t i = 0; i < count; ++i) {
        const gq_t b = glm::dot(d_g0[i], d_g1[i]) < T(0) ? -d_g1[i] : d_g1[i];
        o[i] = glm::normalize(glm::lerp(d_g0[i], b, d_t[i]));
      }
    });
  });
#ifdef ORIENT_BENCH_HAVE_INTERPOLATE
  add("slerp", ty, "orient", [](benchmark::State& s, std::size_t n) {
    const inputs<T>& d = data<T>(n);
    std::vector<q_t> out(n);
    run(s, out, [&] {
      const std::size_t count = n;
      auto* const o = out.data();
      const auto* const d_q0 = d.q0.data();
      const auto* const d_q1 = d.q1.data();
      const auto* const d_t = d.t.data();
      for (std::size_t i = 0; i < count; ++i) o[i] = orient::slerp(d_q0[i], d_q1[i], d_t[i]);
    });
  });
  if constexpr (has_slerp_fast<q_t>::value) {
    add("slerp.fast", ty, "orient", [](benchmark::State& s, std::size_t n) {
      const inputs<T>& d = data<T>(n);
      std::vector<q_t> out(n);
      run(s, out, [&] {
        const std::size_t count = n;
        auto* const o = out.data();
        const auto* const d_q0 = d.q0.data();
        const auto* const d_q1 = d.q1.data();
        const auto* const d_t = d.t.data();
        for (std::size_t i = 0; i < count; ++i) o[i] = slerp_fast(d_q0[i], d_q1[i], d_t[i]);
      });
    });
  }
  add("nlerp", ty, "orient", [](benchmark::State& s, std::size_t n) {
    const inputs<T>& d = data<T>(n);
    std::vector<q_t> out(n);
    run(s, out, [&] {
      const std::size_t count = n;
      auto* const o = out.data();
      const auto* const d_q0 = d.q0.data();
      const auto* const d_q1 = d.q1.data();
      const auto* const d_t = d.t.data();
      for (std::size_t i = 0; i < count; ++i) o[i] = orient::nlerp(d_q0[i], d_q1[i], d_t[i]);
    });
  });
#endif
}

const registrar reg([] {
  register_interpolate<float>();
  register_interpolate<double>();
});

}  // namespace
}  // namespace orient_bench
