#pragma once
// Shared inputs and registration for orient_bench.
//
// Every benchmark is named "<operation>/<type>/<implementation>/<elements>" and processes
// one whole array per iteration: out[i] = f(in[i]) for i < n, every element independent
// of the others (the out-of-order core keeps many in flight), then DoNotOptimize on the
// output and ClobberMemory, so the compiler can neither hoist nor delete the work.
// An operation "a.b" is a variant of "a" (for example rotate1.batch_soa); run_bench.py
// compares it with GLM's "a".

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <map>
#include <memory>
#include <orient/quat.hpp>
#include <orient/vec.hpp>
#include <random>
#include <string>
#include <vector>

namespace orient_bench {

/// 1,024 elements stay in L1/L2; 1,000,000 are memory bound.
inline const std::vector<std::size_t>& sizes() {
  static const std::vector<std::size_t> s{1024, 1000000};
  return s;
}

template <class T>
const char* type_name();
template <>
inline const char* type_name<float>() {
  return "f32";
}
template <>
inline const char* type_name<double>() {
  return "f64";
}

template <class T>
glm::vec<3, T> to_glm(const orient::vec3<T>& v) {
  return glm::vec<3, T>(v.x, v.y, v.z);
}
template <class T>
glm::qua<T> to_glm(const orient::quat<T>& q) {
  return glm::qua<T>(q.w, glm::vec<3, T>(q.x, q.y, q.z));
}

/// Fixed-seed inputs of one type and size, with the same values as GLM types.
template <class T>
struct inputs {
  std::vector<orient::quat<T>> q0, q1;  // unit, uniform on the 3-sphere, both signs of w
  std::vector<orient::vec3<T>> v;       // components in [-10, 10)
  std::vector<T> t;                     // in [0, 1)
  std::vector<T> a0, a1, a2;            // angles in [-pi, pi), [-pi/2, pi/2), [-pi, pi)
  std::vector<glm::qua<T>> g0, g1;
  std::vector<glm::vec<3, T>> gv;

  explicit inputs(std::size_t n) {
    std::mt19937_64 engine(0x5eed0000u + n * (sizeof(T) + 1u));
    std::normal_distribution<double> normal(0.0, 1.0);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    auto unit_quat = [&] {
      for (;;) {
        const double w = normal(engine), x = normal(engine), y = normal(engine), z = normal(engine);
        const double len = std::sqrt(w * w + x * x + y * y + z * z);
        if (len > 1e-3) {
          return orient::normalize(
              orient::quat<T>::from_wxyz(static_cast<T>(w / len), static_cast<T>(x / len),
                                         static_cast<T>(y / len), static_cast<T>(z / len)));
        }
      }
    };
    const double pi = 3.141592653589793;
    for (std::size_t i = 0; i < n; ++i) {
      q0.push_back(unit_quat());
      q1.push_back(unit_quat());
      v.push_back({static_cast<T>(20 * unit(engine) - 10), static_cast<T>(20 * unit(engine) - 10),
                   static_cast<T>(20 * unit(engine) - 10)});
      t.push_back(static_cast<T>(unit(engine)));
      a0.push_back(static_cast<T>(pi * (2 * unit(engine) - 1)));
      a1.push_back(static_cast<T>(pi * (unit(engine) - 0.5)));
      a2.push_back(static_cast<T>(pi * (2 * unit(engine) - 1)));
      g0.push_back(to_glm(q0.back()));
      g1.push_back(to_glm(q1.back()));
      gv.push_back(to_glm(v.back()));
    }
  }
};

/// The inputs for T and n, made once (outside any timed region) and shared.
template <class T>
const inputs<T>& data(std::size_t n) {
  static std::map<std::size_t, std::unique_ptr<inputs<T>>> cache;
  auto& slot = cache[n];
  if (!slot) slot = std::make_unique<inputs<T>>(n);
  return *slot;
}

using body = std::function<void(benchmark::State&, std::size_t)>;

/// Registers op/type/impl at every size.
inline void add(const std::string& op, const char* type, const char* impl, body fn) {
  for (const std::size_t n : sizes()) {
    const std::string name = op + "/" + type + "/" + impl + "/" + std::to_string(n);
    benchmark::RegisterBenchmark(name.c_str(), [fn, n](benchmark::State& s) {
      fn(s, n);
      s.SetItemsProcessed(static_cast<std::int64_t>(s.iterations()) * static_cast<std::int64_t>(n));
    })->Unit(benchmark::kMicrosecond);
  }
}

/// Runs `loop` (which fills `out`) once per benchmark iteration, so nothing is hoisted
/// or deleted: the output escapes and memory is clobbered after every pass. The loops
/// read their arrays and count from locals, as a user's loop over arrays does: through
/// the lambda's references clang++ cannot prove that the stores leave them alone and keeps
/// such loops scalar (double to_rpy, clang++ -O3 -march=native: 52 -> 6 ns per element). Never
/// inlined, so that bench/callgrind.py can count the instructions of exactly this timed region
/// (valgrind --toggle-collect='*orient_bench::run<*').
template <class Out, class Loop>
__attribute__((noinline)) void run(benchmark::State& state, std::vector<Out>& out, Loop&& loop) {
  for (auto _ : state) {
    loop();
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
}

/// Each bench_<part>.cpp defines one registrar; bench_main.cpp calls them all.
struct registrar {
  explicit registrar(void (*fn)()) { list().push_back(fn); }
  static std::vector<void (*)()>& list() {
    static std::vector<void (*)()> l;
    return l;
  }
};

}  // namespace orient_bench
