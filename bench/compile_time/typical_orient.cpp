// A typical use of orient, timed by bench/compile_time.py against typical_glm.cpp (the
// same work written with GLM): a quaternion from roll/pitch/yaw, a rotated vector, a
// slerp, a round trip through a 3x3 matrix and the Euler angles back.
#include <orient/convert.hpp>
#include <orient/euler.hpp>
#include <orient/interpolate.hpp>
#include <orient/quat.hpp>

struct typical_result {
  orient::vec3f rotated;
  orient::quatf blended;
  orient::rpyf angles;
};

// Declared first so the definition is an ordinary external, non-inline function.
typical_result typical_use(float roll, float pitch, float yaw, orient::vec3f v, orient::quatf other,
                           float t);

typical_result typical_use(float roll, float pitch, float yaw, orient::vec3f v, orient::quatf other,
                           float t) {
  const orient::quatf q = orient::to_quat(orient::rpyf{roll, pitch, yaw}, orient::frame::world);
  const orient::vec3f rotated = q * v;
  const orient::quatf blended = orient::slerp(q, other, t);
  const orient::mat3f m = orient::to_mat3(blended);
  const orient::quatf back = orient::to_quat(m);
  return {rotated, back, orient::to_rpy(back, orient::frame::world)};
}
