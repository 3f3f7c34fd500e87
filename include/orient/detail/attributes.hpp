#pragma once
/// Private: the function attributes orient's hot paths use, in one place. Each is empty
/// (or plain `inline`) on compilers that do not know it.

// Inlined into every caller, so that a caller's loop sees the whole kernel (g++ otherwise
// keeps some of them out of line: a call per element).
#if defined(__GNUC__) || defined(__clang__)
#define ORIENT_DETAIL_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define ORIENT_DETAIL_ALWAYS_INLINE inline
#endif

// Keeps a rarely taken path out of the caller's loop.
#if defined(__GNUC__) || defined(__clang__)
#define ORIENT_DETAIL_NOINLINE __attribute__((noinline))
#elif defined(_MSC_VER)
#define ORIENT_DETAIL_NOINLINE __declspec(noinline)
#else
#define ORIENT_DETAIL_NOINLINE
#endif

// A function with no side effect that reads no memory but its value arguments.
#if defined(__GNUC__) || defined(__clang__)
#define ORIENT_DETAIL_CONST __attribute__((const))
#else
#define ORIENT_DETAIL_CONST
#endif
