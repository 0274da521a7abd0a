// mesh_checks.cpp — edge counts, degenerate triangles, area and volume of a mesh (mesh.h).
#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "mesh.h"

namespace bl::mesh {
namespace {
using Vec = std::array<double, 3>;
Vec at(const Mesh& m, uint32_t i) {
  const auto& p = m.positions[i];
  return {double(p[0]), double(p[1]), double(p[2])};
}
Vec sub(Vec a, Vec b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
Vec cross(Vec a, Vec b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(Vec a, Vec b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
}  // namespace

EdgeCounts countEdges(const Mesh& m) {
  std::unordered_map<uint64_t, uint32_t> uses;
  uses.reserve(m.triangles.size() * 2);
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) {
      uint64_t a = t[k], b = t[(k + 1) % 3];
      ++uses[std::min(a, b) << 32 | std::max(a, b)];
    }
  EdgeCounts c;
  c.edges = uses.size();
  for (const auto& [edge, n] : uses) {
    c.boundary += n == 1;
    c.nonManifold += n > 2;
  }
  return c;
}

uint64_t degenerateTriangles(const Mesh& m) {
  uint64_t n = 0;
  for (const auto& t : m.triangles) {
    bool repeated = t[0] == t[1] || t[1] == t[2] || t[0] == t[2];
    Vec c = cross(sub(at(m, t[1]), at(m, t[0])), sub(at(m, t[2]), at(m, t[0])));
    n += repeated || !(dot(c, c) > 0);
  }
  return n;
}

double surfaceArea(const Mesh& m) {
  double a = 0;
  for (const auto& t : m.triangles) {
    Vec c = cross(sub(at(m, t[1]), at(m, t[0])), sub(at(m, t[2]), at(m, t[0])));
    a += 0.5 * std::sqrt(dot(c, c));
  }
  return a;
}

double enclosedVolume(const Mesh& m) {
  double v = 0;  // sum of signed tetrahedra (origin, triangle)
  for (const auto& t : m.triangles) v += dot(at(m, t[0]), cross(at(m, t[1]), at(m, t[2]))) / 6.0;
  return v;
}

}  // namespace bl::mesh
