#include "scene.h"

#include <cmath>
#include <numbers>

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

static dquat quatMul(const dquat& a, const dquat& b) {
  return {a[3] * b[0] + a[0] * b[3] + a[1] * b[2] - a[2] * b[1],
          a[3] * b[1] - a[0] * b[2] + a[1] * b[3] + a[2] * b[0],
          a[3] * b[2] + a[0] * b[1] - a[1] * b[0] + a[2] * b[3],
          a[3] * b[3] - a[0] * b[0] - a[1] * b[1] - a[2] * b[2]};
}

dquat quatFromEulerDegrees(double rx, double ry, double rz) {
  const double k = std::numbers::pi / 360.0;  // half angle in radians per degree
  dquat qx{std::sin(rx * k), 0, 0, std::cos(rx * k)};
  dquat qy{0, std::sin(ry * k), 0, std::cos(ry * k)};
  dquat qz{0, 0, std::sin(rz * k), std::cos(rz * k)};
  return quatMul(qz, quatMul(qy, qx));
}

}  // namespace bl
