#include "camera.h"

#include <algorithm>
#include <cmath>

namespace bl::render {

namespace {
constexpr double kPi = 3.14159265358979323846;

dvec3 sub(const dvec3& a, const dvec3& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
dvec3 cross(const dvec3& a, const dvec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const dvec3& a, const dvec3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
dvec3 normalized(const dvec3& a) {
  double l = std::sqrt(dot(a, a));
  return l > 0 ? dvec3{a[0] / l, a[1] / l, a[2] / l} : dvec3{0, 0, 0};
}
}  // namespace

Camera frameBox(const Aabb& box, double aspect, double fovDegrees) {
  Camera cam;
  cam.fovDegrees = fovDegrees;
  dvec3 centre{0, 0, 0};
  double radius = 1;
  if (!box.empty) {
    dvec3 half;
    for (int a = 0; a < 3; ++a) {
      centre[a] = 0.5 * (box.lo[a] + box.hi[a]);
      half[a] = 0.5 * (box.hi[a] - box.lo[a]);
    }
    radius = std::max(std::sqrt(dot(half, half)), 1e-6);
  }
  double halfY = 0.5 * fovDegrees * kPi / 180.0;
  double halfX = std::atan(std::tan(halfY) * aspect);
  double distance = radius / std::sin(std::min(halfY, halfX));
  dvec3 from = normalized(kDefaultViewFrom);
  cam.target = centre;
  for (int a = 0; a < 3; ++a) cam.eye[a] = centre[a] + from[a] * distance;
  return cam;
}

Pinhole makePinhole(const Camera& camera, int width, int height) {
  Pinhole p;
  p.eye = camera.eye;
  p.width = width;
  p.height = height;
  dvec3 f = normalized(sub(camera.target, camera.eye));
  if (dot(f, f) == 0) f = {0, 0, -1};
  dvec3 worldUp = std::fabs(f[1]) > 0.999 ? dvec3{0, 0, 1} : dvec3{0, 1, 0};
  p.forward = f;
  p.right = normalized(cross(f, worldUp));
  p.up = cross(p.right, f);
  p.tanHalfY = std::tan(0.5 * camera.fovDegrees * kPi / 180.0);
  p.tanHalfX = p.tanHalfY * (height > 0 ? double(width) / double(height) : 1.0);
  return p;
}

dvec3 pixelDirection(const Pinhole& p, int i, int j) {
  double x = (2.0 * (i + 0.5) / p.width - 1.0) * p.tanHalfX;
  double y = (1.0 - 2.0 * (j + 0.5) / p.height) * p.tanHalfY;
  dvec3 d;
  for (int a = 0; a < 3; ++a) d[a] = p.forward[a] + x * p.right[a] + y * p.up[a];
  return normalized(d);
}

}  // namespace bl::render
