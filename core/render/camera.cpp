#include "camera.h"

#include <algorithm>
#include <cmath>

#include "../glm_convert.h"

namespace bl::render {

namespace {
constexpr double kPi = 3.14159265358979323846;

// a / |a| (0 for 0). Not glm::normalize: that multiplies by inversesqrt(dot(a, a)), another
// rounding than the division, and would move every ray (and the GPU trace constants) by an ulp
// (GlmHost.NormalizeIsNotDivisionByLength).
glm::dvec3 normalized(const glm::dvec3& a) {
  const double l = glm::length(a);
  return l > 0 ? a / l : glm::dvec3(0.0);
}
}  // namespace

Camera frameBox(const Aabb& box, double aspect, double fovDegrees) {
  Camera cam;
  cam.fovDegrees = fovDegrees;
  glm::dvec3 centre(0.0);
  double radius = 1;
  if (!box.empty) {
    const glm::dvec3 lo = toGlm(box.lo), hi = toGlm(box.hi);
    centre = 0.5 * (lo + hi);
    const glm::dvec3 half = 0.5 * (hi - lo);
    radius = std::max(glm::length(half), 1e-6);
  }
  double halfY = 0.5 * fovDegrees * kPi / 180.0;
  double halfX = std::atan(std::tan(halfY) * aspect);
  double distance = radius / std::sin(std::min(halfY, halfX));
  cam.target = fromGlm(centre);
  cam.eye = fromGlm(centre + normalized(toGlm(kDefaultViewFrom)) * distance);
  return cam;
}

Pinhole makePinhole(const Camera& camera, int width, int height) {
  Pinhole p;
  p.eye = camera.eye;
  p.width = width;
  p.height = height;
  glm::dvec3 f = normalized(toGlm(camera.target) - toGlm(camera.eye));
  if (glm::dot(f, f) == 0) f = {0, 0, -1};
  const glm::dvec3 worldUp = std::fabs(f.y) > 0.999 ? glm::dvec3(0, 0, 1) : glm::dvec3(0, 1, 0);
  const glm::dvec3 right = normalized(glm::cross(f, worldUp));
  p.forward = fromGlm(f);
  p.right = fromGlm(right);
  p.up = fromGlm(glm::cross(right, f));
  p.tanHalfY = std::tan(0.5 * camera.fovDegrees * kPi / 180.0);
  p.tanHalfX = p.tanHalfY * (height > 0 ? double(width) / double(height) : 1.0);
  return p;
}

dvec3 pixelDirection(const Pinhole& p, int i, int j) {
  double x = (2.0 * (i + 0.5) / p.width - 1.0) * p.tanHalfX;
  double y = (1.0 - 2.0 * (j + 0.5) / p.height) * p.tanHalfY;
  return fromGlm(normalized(toGlm(p.forward) + x * toGlm(p.right) + y * toGlm(p.up)));
}

}  // namespace bl::render
