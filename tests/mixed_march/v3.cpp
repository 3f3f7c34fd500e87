// The mixed_march cases compiled with -march=x86-64-v3 (tests/CMakeLists.txt).
#define MIXED_NS v3_tu
#include "mixed_march_cases.hpp"
