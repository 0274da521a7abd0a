#include "scene.h"

#include <cmath>
#include <numbers>

#include "glm_convert.h"

namespace bl {

namespace {
constexpr const char* kShapeNames[kShapeCount] = {"sphere",   "box",  "torus",      "capsule",
                                                  "cylinder", "cone", "octahedron", "box_frame"};
constexpr const char* kOpNames[3] = {"union", "subtract", "intersect"};
}  // namespace

const char* shapeName(Shape s) { return kShapeNames[static_cast<uint32_t>(s)]; }
const char* opName(Op o) { return kOpNames[static_cast<uint32_t>(o)]; }

std::optional<Shape> shapeFromName(const std::string& name) {
  for (uint32_t i = 0; i < kShapeCount; ++i)
    if (name == kShapeNames[i]) return static_cast<Shape>(i);
  return std::nullopt;
}

std::optional<Op> opFromName(const std::string& name) {
  for (uint32_t i = 0; i < 3; ++i)
    if (name == kOpNames[i]) return static_cast<Op>(i);
  return std::nullopt;
}

dquat quatFromEulerDegrees(double rx, double ry, double rz) {
  const double k = std::numbers::pi / 360.0;  // half angle in radians per degree
  // glm::dquat(w, x, y, z). GLM's product sums each component's four terms in another order
  // than the hand-written product this replaced, but with these axis quaternions only two terms
  // of each are non-zero, so every bit (signs of zero included) is the same:
  // GlmHost.EulerQuaternionIsTheWrittenProduct.
  const glm::dquat qx(std::cos(rx * k), std::sin(rx * k), 0, 0);
  const glm::dquat qy(std::cos(ry * k), 0, std::sin(ry * k), 0);
  const glm::dquat qz(std::cos(rz * k), 0, 0, std::sin(rz * k));
  return fromGlm(qz * (qy * qx));
}

}  // namespace bl
