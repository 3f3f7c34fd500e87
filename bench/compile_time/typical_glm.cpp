// The work of typical_orient.cpp written with GLM, timed by bench/compile_time.py: a
// quaternion from Euler angles, a rotated vector, a slerp, a round trip through a 3x3
// matrix and the Euler angles back.
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

struct typical_result {
  glm::vec3 rotated;
  glm::quat blended;
  glm::vec3 angles;
};

// Declared first so the definition is an ordinary external, non-inline function.
typical_result typical_use(float roll, float pitch, float yaw, glm::vec3 v, glm::quat other,
                           float t);

typical_result typical_use(float roll, float pitch, float yaw, glm::vec3 v, glm::quat other,
                           float t) {
  // GLM's quat(vec3) takes (pitch about x, yaw about y, roll about z).
  const glm::quat q = glm::quat(glm::vec3(pitch, yaw, roll));
  const glm::vec3 rotated = q * v;
  const glm::quat blended = glm::slerp(q, other, t);
  const glm::mat3 m = glm::mat3_cast(blended);
  const glm::quat back = glm::quat_cast(m);
  return {rotated, back, glm::eulerAngles(back)};
}
