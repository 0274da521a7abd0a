#include "shapes.h"

#include <algorithm>
#include <cmath>

#include "glm_convert.h"

namespace bl {

dvec3 shapeLocalHalfExtents(const Edit& e) {
  const auto& a = e.params;
  switch (e.shape) {
    case Shape::Sphere: return {a[0], a[0], a[0]};
    case Shape::Box: return {a[0], a[1], a[2]};
    case Shape::Torus: return {a[0] + a[1], a[1], a[0] + a[1]};
    case Shape::Capsule: return {a[1], a[0] + a[1], a[1]};
    case Shape::Cylinder: return {a[1], a[0], a[1]};
    case Shape::Cone: {
      double r = std::max(a[1], a[2]);
      return {r, a[0], r};
    }
    case Shape::Octahedron: return {a[0], a[0], a[0]};
    case Shape::BoxFrame: return {a[0], a[1], a[2]};
  }
  return {0, 0, 0};
}

void Aabb::extend(const Aabb& o) {
  if (o.empty) return;
  if (empty) {
    *this = o;
    return;
  }
  for (int i = 0; i < 3; ++i) {
    lo[i] = std::min(lo[i], o.lo[i]);
    hi[i] = std::max(hi[i], o.hi[i]);
  }
}

// Rotation matrix (local -> world) of a unit quaternion: glm::mat3_cast, column-major (m[c][r]),
// the same products and sums as the row-major formula it replaced
// (GlmHost.Mat3CastIsTheWrittenFormula).
static glm::dmat3 rotationMatrix(const dquat& q) { return glm::mat3_cast(toGlm(q)); }

Aabb editWorldBounds(const Edit& e, double margin) {
  dvec3 h = shapeLocalHalfExtents(e);
  const glm::dmat3 m = rotationMatrix(e.rotation);
  Aabb box;
  box.empty = false;
  for (int i = 0; i < 3; ++i) {
    // Half extent of the rotated box along world axis i: sum_j |m(row i, column j)| * h[j].
    double r = (std::fabs(m[0][i]) * h[0] + std::fabs(m[1][i]) * h[1] + std::fabs(m[2][i]) * h[2]) *
                   e.scale + margin;
    box.lo[i] = e.position[i] - r;
    box.hi[i] = e.position[i] + r;
  }
  return box;
}

glsl::Edit toGpuEdit(const Edit& e, const dvec3& origin) {
  // local -> world; world -> local is the transpose, whose row r is column r of m.
  const glm::dmat3 m = rotationMatrix(e.rotation);
  glsl::Edit g{};
  dvec3 t{e.position[0] - origin[0], e.position[1] - origin[1], e.position[2] - origin[2]};
  g.rot0 = {float(m[0][0]), float(m[0][1]), float(m[0][2]), float(t[0])};
  g.rot1 = {float(m[1][0]), float(m[1][1]), float(m[1][2]), float(t[1])};
  g.rot2 = {float(m[2][0]), float(m[2][1]), float(m[2][2]), float(t[2])};
  const auto& a = e.params;
  switch (e.shape) {
    case Shape::Box:
      g.params = {float(a[0] - a[3]), float(a[1] - a[3]), float(a[2] - a[3]), float(a[3])};
      break;
    case Shape::Cone: {
      double k2x = a[2] - a[1], k2y = 2 * a[0];
      g.params = {float(a[0]), float(a[1]), float(a[2]), float(1.0 / (k2x * k2x + k2y * k2y))};
      break;
    }
    default: g.params = {float(a[0]), float(a[1]), float(a[2]), float(a[3])}; break;
  }
  float r = float(e.blend);
  g.transform = {float(e.scale), float(1.0 / e.scale), r, r > 0 ? float(0.25 / e.blend) : 0.0f};
  auto c8 = [](float c) { return uint32_t(std::lround(std::clamp(c, 0.0f, 1.0f) * 255.0f)); };
  g.kind = {uint32_t(e.shape), uint32_t(e.op),
            c8(e.color[0]) | (c8(e.color[1]) << 8) | (c8(e.color[2]) << 16) | (255u << 24), 0};
  return g;
}

}  // namespace bl
