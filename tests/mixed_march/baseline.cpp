// The mixed_march cases compiled for the baseline x86-64 (no -march; tests/CMakeLists.txt).
#define MIXED_NS baseline_tu
#include "mixed_march_cases.hpp"
