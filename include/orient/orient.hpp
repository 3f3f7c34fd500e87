#pragma once
/// orient: orientation math for games and simulation. This umbrella header includes
/// every public part except the opt-in orient/batch.hpp (the SIMD batch kernels, whose
/// <immintrin.h> alone costs more to compile than the rest of orient). Each part also
/// has its own header.

#include "angle.hpp"
#include "config.hpp"
#include "convert.hpp"
#include "direction.hpp"
#include "euler.hpp"
#include "frame.hpp"
#include "interpolate.hpp"
#include "io.hpp"
#include "mat3.hpp"
#include "mat4.hpp"
#include "pose.hpp"
#include "quat.hpp"
#include "rot2.hpp"
#include "scalar.hpp"
#include "vec.hpp"
#include "version.hpp"
