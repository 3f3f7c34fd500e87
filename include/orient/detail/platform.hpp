#pragma once
/// Private: the platform layer, the one place in orient that reads compiler and
/// instruction-set macros. Every other header asks the ORIENT_DETAIL_* names below.
///
/// The user's switch: define ORIENT_NO_INTRINSICS before including orient to get the
/// portable C++ code everywhere (no intrinsics header, no builtin, no run-time dispatch).
///
/// The rules the rest of orient keeps:
/// - A single-element function (one quaternion, one matrix, one triple) has one
///   algorithm. It gives the same bits in every x86-64 build of one compiler where FMA
///   contraction is off, whatever the translation unit's -march: nothing below depends on
///   -march except the last exception, which keeps the bits too.
/// - Batch kernels (batch.hpp) for AVX2 and AVX-512 carry target attributes and run only
///   after the CPU has been asked (__builtin_cpu_supports), so no result of them depends on
///   the translation unit's -march either.
/// - Exceptions in single-element functions, each measured to pay at least 1.3x on the
///   README's speed table (docs/performance.md has the figures), each giving the scalar
///   code's bits:
///   1. ORIENT_DETAIL_SSE2_LANES: float Euler -> quaternion and float quaternion -> Euler
///      take their three sin/cos or atan2, and float nlerp its sums, on SSE2's four float
///      lanes (SSE2 is in every x86-64 CPU). to_quat(rpy) float 1.38 -> 0.86 of GLM's time
///      (g++ -O2), to_rpy float 1.23 -> 0.64 (clang++ -O2), nlerp float 1.18 -> 0.85
///      (g++ -O2).
///   2. ORIENT_DETAIL_SQRT_BUILTIN: the square-root instruction for std::sqrt's value
///      without its errno compare and call, where the argument is known positive, and with
///      clang++ for every non-negative one (to_rpy double, clang++ -O2: 53 -> 36 ns).
///   3. ORIENT_DETAIL_LOCK_TEST_FIRST: clang++ targeting AVX2 tests for gimbal lock before
///      its three atan2 in double quaternion -> Euler, because its loop of the branch-free
///      code then vectorizes (clang++ -O3 -march=native: 0.22 of GLM's time, against 1.05
///      with the other order). Both orders give the same bits (tests/test_euler.cpp).
///
/// Fast math (-ffast-math, -fassociative-math): where the compiler says it reassociates
/// (ORIENT_DETAIL_REASSOCIATES), an optimization barrier (detail::in_order) keeps the steps
/// of the exact argument reductions and of the x + magic − magic rounding apart, which
/// reassociation would fold away; sign masks are built from integers (-fno-signed-zeros may
/// fold −0.0 to +0.0); the compensated sums only lose their last bit when reassociated. With
/// -ffinite-math-only the compiler assumes there is no NaN or infinity, so NaN propagation cannot
/// be promised there (ORIENT_DETAIL_FINITE_MATH says so to the tests and assertions).

// g++ and clang++ (attributes, builtins, inline asm, vector extensions).
#if defined(__GNUC__) || defined(__clang__)
#define ORIENT_DETAIL_GNU 1
#else
#define ORIENT_DETAIL_GNU 0
#endif

// x86-64 with g++ or clang++ and intrinsics allowed: SSE2 is always there.
#if ORIENT_DETAIL_GNU && (defined(__x86_64__) || defined(_M_X64)) && defined(__SSE2_MATH__) && \
    !defined(ORIENT_NO_INTRINSICS)
#define ORIENT_DETAIL_X86 1
#else
#define ORIENT_DETAIL_X86 0
#endif

// Exception 1: the float Euler conversions on SSE2 lanes (detail/euler_sse2.hpp,
// detail/atan2_lanes.hpp).
#define ORIENT_DETAIL_SSE2_LANES ORIENT_DETAIL_X86

// Exception 2: the square-root instruction without errno (detail/sqrt.hpp).
#define ORIENT_DETAIL_SQRT_BUILTIN ORIENT_DETAIL_X86
#if ORIENT_DETAIL_X86 && defined(__clang__)
#define ORIENT_DETAIL_SQRT_NONNEG_BUILTIN 1
#else
#define ORIENT_DETAIL_SQRT_NONNEG_BUILTIN 0
#endif

// Exception 3: double to_euler's lock test before its atan2 (euler.hpp).
#if defined(__clang__) && defined(__AVX2__)
#define ORIENT_DETAIL_LOCK_TEST_FIRST 1
#else
#define ORIENT_DETAIL_LOCK_TEST_FIRST 0
#endif

// The batch kernels' AVX2 + FMA and AVX-512 code, dispatched at run time (batch.hpp).
#define ORIENT_DETAIL_BATCH_SIMD ORIENT_DETAIL_X86
#if ORIENT_DETAIL_BATCH_SIMD
#define ORIENT_DETAIL_TARGET_AVX2 __attribute__((target("avx2,fma")))
#define ORIENT_DETAIL_TARGET_AVX512 \
  __attribute__((target("avx512f,avx512dq,avx512vl,avx512bw,avx2,fma")))
#endif

// -ffast-math / -fassociative-math (g++ says so with __ASSOCIATIVE_MATH__, clang++ with
// __FAST_MATH__ only): the compiler may reorder sums, which would fold an exact argument
// reduction away; detail::in_order keeps its steps apart there (detail/trig.hpp).
#if defined(__FAST_MATH__) || defined(__ASSOCIATIVE_MATH__)
#define ORIENT_DETAIL_REASSOCIATES 1
#else
#define ORIENT_DETAIL_REASSOCIATES 0
#endif
// The inline-asm constraint of a floating-point register, for that barrier.
#if ORIENT_DETAIL_X86
#define ORIENT_DETAIL_FP_REGISTER "+x"
#elif ORIENT_DETAIL_GNU && defined(__aarch64__) && !defined(ORIENT_NO_INTRINSICS)
#define ORIENT_DETAIL_FP_REGISTER "+w"
#endif

// -ffinite-math-only (part of -ffast-math): NaN and infinity are assumed away.
#if defined(__FINITE_MATH_ONLY__) && __FINITE_MATH_ONLY__
#define ORIENT_DETAIL_FINITE_MATH 1
#else
#define ORIENT_DETAIL_FINITE_MATH 0
#endif

// Inlined into every caller, so that a caller's loop sees the whole kernel (g++ otherwise
// keeps some of them out of line: a call per element).
#if ORIENT_DETAIL_GNU
#define ORIENT_DETAIL_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define ORIENT_DETAIL_ALWAYS_INLINE inline
#endif

// Keeps a rarely taken path out of the caller's loop.
#if ORIENT_DETAIL_GNU
#define ORIENT_DETAIL_NOINLINE __attribute__((noinline))
#elif defined(_MSC_VER)
#define ORIENT_DETAIL_NOINLINE __declspec(noinline)
#else
#define ORIENT_DETAIL_NOINLINE
#endif

// A function with no side effect that reads no memory but its value arguments.
#if ORIENT_DETAIL_GNU
#define ORIENT_DETAIL_CONST __attribute__((const))
#else
#define ORIENT_DETAIL_CONST
#endif

// A branch the caller expects not to take.
#if ORIENT_DETAIL_GNU
#define ORIENT_DETAIL_UNLIKELY(x) __builtin_expect(!!(x), 0)
#else
#define ORIENT_DETAIL_UNLIKELY(x) (x)
#endif
