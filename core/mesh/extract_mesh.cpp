// extract_mesh.cpp — the CPU reference of the mesh passes (mesh_count, mesh_emit) and the weld
// (core/mesh/mesh.h). The formulas are shaders/lib/mesh.h's; this file only walks a brick's
// points and cells in the order the GPU passes number them.
//
// Lattice: sample (x, y, z) of the brick at c is lattice point 7c + (x, y, z); neighbours share
// their face samples, so a lattice point on a brick face is the same point in both bricks, and
// an edge in a face gets the same vertex position from both (the same samples, the same
// integer fraction). The weld keeps, for every edge in a brick face, the vertex of the first
// brick (in brick order) that meets it.
#include <unordered_map>

#include "../../shaders/lib/mesh.h"
#include "../parallel.h"
#include "mesh.h"

namespace bl::mesh {
namespace {

using glsl::MeshVertex;
using glsl::uvec3;
using glsl::uvec4;
using glsl::vec4;

// One brick's samples and colours, and the per-point edge masks the passes derive from them.
class BrickLattice {
 public:
  BrickLattice(const BrickAtlas& a, size_t brick) : m_atlas(a), m_brick(brick) {
    for (uint32_t i = 0; i < 512; ++i) m_q[i] = a.sample(brick, i % 8, i / 8 % 8, i / 64);
    m_colors = a.hasColors() ? a.colors.data() + brick * 512 : nullptr;
    for (uint32_t p = 0; p < 512; ++p) m_mask[p] = edgeMask(p);
  }

  bool inside(uint32_t p) const { return m_q[p] < 0; }
  uint32_t mask(uint32_t p) const { return m_mask[p]; }

  uint32_t cellMask(uint32_t cx, uint32_t cy, uint32_t cz) const {
    uint32_t m = 0;
    for (uint32_t k = 0; k < 8; ++k) m |= uint32_t(inside(glsl::meshCornerPoint(uvec3(cx, cy, cz), k))) << k;
    return m;
  }

  MeshVertex vertex(uint32_t p, uint32_t d) const {
    const uvec3 pt(p % 8, p / 8 % 8, p / 64);
    const uint32_t far = glsl::meshCornerPoint(pt, d);
    const uvec3 c = glsl::meshNormalCell(pt, d);
    auto at = [&](uint32_t k) { return float(m_q[glsl::meshCornerPoint(c, k)]); };
    const vec4 lo(at(0), at(1), at(2), at(3)), hi(at(4), at(5), at(6), at(7));
    const auto& coord = m_atlas.coords[m_brick];
    const vec4 originVoxel(float(m_atlas.origin[0]), float(m_atlas.origin[1]),
                           float(m_atlas.origin[2]), float(m_atlas.voxelSize));
    return glsl::meshEdgeVertex(uvec3(coord[0], coord[1], coord[2]), pt, d, m_q[p], m_q[far],
                                m_colors != nullptr, m_colors ? m_colors[p] : 0u,
                                m_colors ? m_colors[far] : 0u, lo, hi, originVoxel);
  }

 private:
  uint32_t edgeMask(uint32_t p) const {
    const uint32_t x = p % 8, y = p / 8 % 8, z = p / 64;
    uint32_t far = 0;
    for (uint32_t d = 1; d < 8; ++d) {
      const uint32_t fx = x + glsl::meshBit(d, 0), fy = y + glsl::meshBit(d, 1),
                     fz = z + glsl::meshBit(d, 2);
      if (fx < 8 && fy < 8 && fz < 8) far |= uint32_t(inside(glsl::meshPoint(fx, fy, fz))) << d;
    }
    return glsl::meshEdgeMask(x, y, z, inside(p), far);
  }

  const BrickAtlas& m_atlas;
  size_t m_brick;
  const uint32_t* m_colors = nullptr;
  int m_q[512];
  uint32_t m_mask[512];
};

}  // namespace

MeshCounts meshCount(const BrickAtlas& atlas, size_t brick) {
  const BrickLattice l(atlas, brick);
  MeshCounts n;
  for (uint32_t p = 0; p < 512; ++p) n.vertices += uint32_t(glsl::bitCount(l.mask(p)));
  for (uint32_t cz = 0; cz < 7; ++cz)
    for (uint32_t cy = 0; cy < 7; ++cy)
      for (uint32_t cx = 0; cx < 7; ++cx)
        n.triangles += glsl::meshCellTriangleCount(l.cellMask(cx, cy, cz));
  return n;
}

void meshEmit(const BrickAtlas& atlas, size_t brick, uint32_t vertexBase, MeshVertex* vertices,
              uint32_t* triangles) {
  const BrickLattice l(atlas, brick);
  uint32_t rank[512];
  uint32_t next = 0;
  for (uint32_t p = 0; p < 512; ++p) {
    rank[p] = next;
    for (uint32_t d = 1; d < 8; ++d)
      if (l.mask(p) >> d & 1) vertices[next++] = l.vertex(p, d);
  }
  auto index = [&](uint32_t name) {
    const uint32_t p = name >> 3, d = name & 7;
    return vertexBase + rank[p] + uint32_t(glsl::bitCount(l.mask(p) & ((1u << d) - 1)));
  };
  uint32_t t = 0;
  for (uint32_t cz = 0; cz < 7; ++cz)
    for (uint32_t cy = 0; cy < 7; ++cy)
      for (uint32_t cx = 0; cx < 7; ++cx) {
        const uint32_t m = l.cellMask(cx, cy, cz);
        if (m == 0 || m == 255) continue;
        for (uint32_t tet = 0; tet < 6; ++tet) {
          const uint32_t n = glsl::meshTetTriangleCount(m, tet);
          for (uint32_t k = 0; k < n; ++k, ++t) {
            const uvec3 e = glsl::meshTetTriangle(m, tet, k);
            triangles[3 * t + 0] = index(glsl::meshCellEdgeName(cx, cy, cz, e.x));
            triangles[3 * t + 1] = index(glsl::meshCellEdgeName(cx, cy, cz, e.y));
            triangles[3 * t + 2] = index(glsl::meshCellEdgeName(cx, cy, cz, e.z));
          }
        }
      }
}

MeshSoup extractMeshSoup(const BrickAtlas& atlas, unsigned threads) {
  const size_t n = atlas.brickCount();
  std::vector<MeshCounts> counts(n);
  parallelFor(n, threads, [&](size_t begin, size_t end) {
    for (size_t b = begin; b < end; ++b) counts[b] = meshCount(atlas, b);
  });
  MeshSoup soup;
  soup.colors = atlas.hasColors();
  soup.brickVertexOffsets.resize(n);
  std::vector<uint32_t> firstTriangle(n);
  uint64_t v = 0, t = 0;
  for (size_t b = 0; b < n; ++b) {
    soup.brickVertexOffsets[b] = uint32_t(v);
    firstTriangle[b] = uint32_t(t);
    v += counts[b].vertices;
    t += counts[b].triangles;
  }
  soup.vertices.resize(v);
  soup.triangles.resize(3 * t);
  parallelFor(n, threads, [&](size_t begin, size_t end) {
    for (size_t b = begin; b < end; ++b)
      meshEmit(atlas, b, soup.brickVertexOffsets[b], soup.vertices.data() + soup.brickVertexOffsets[b],
               soup.triangles.data() + 3 * size_t(firstTriangle[b]));
  });
  return soup;
}

namespace {
// The global name of an edge: lattice point (x, y, z) and direction bits d.
struct EdgeName {
  uint64_t xy;
  uint32_t z, d;
  bool operator==(const EdgeName&) const = default;
};
struct EdgeNameHash {
  size_t operator()(const EdgeName& e) const {
    uint64_t h = e.xy ^ (uint64_t(e.z) << 3 | e.d) * 0x9E3779B97F4A7C15ull;
    h ^= h >> 31;
    h *= 0xBF58476D1CE4E5B9ull;
    return size_t(h ^ (h >> 29));
  }
};
}  // namespace

Result<Mesh> weldMesh(const MeshSoup& soup, const BrickAtlas& atlas) {
  const size_t bricks = atlas.brickCount();
  if (soup.brickVertexOffsets.size() != bricks || soup.triangles.size() % 3 != 0)
    return Error{"mesh soup does not match the atlas's bricks"};
  Mesh m;
  std::unordered_map<EdgeName, uint32_t, EdgeNameHash> shared;
  std::vector<uint32_t> global(soup.vertices.size());
  for (size_t b = 0; b < bricks; ++b) {
    const auto& c = atlas.coords[b];
    const size_t begin = soup.brickVertexOffsets[b];
    const size_t end = b + 1 < bricks ? soup.brickVertexOffsets[b + 1] : soup.vertices.size();
    if (begin > end || end > soup.vertices.size())
      return Error{"mesh soup's brick offsets are not increasing"};
    for (size_t i = begin; i < end; ++i) {
      const MeshVertex& v = soup.vertices[i];
      const uint32_t next = uint32_t(m.positions.size());
      if (glsl::meshEdgeOnFace(v.edge)) {
        const uint32_t p = v.edge >> 3;
        const uint64_t gx = uint64_t(c[0]) * 7 + p % 8, gy = uint64_t(c[1]) * 7 + p / 8 % 8;
        const EdgeName name{gx << 32 | gy, uint32_t(uint64_t(c[2]) * 7 + p / 64), v.edge & 7};
        auto [it, fresh] = shared.try_emplace(name, next);
        global[i] = it->second;
        if (!fresh) continue;
      } else {
        global[i] = next;
      }
      m.positions.push_back({v.position.x, v.position.y, v.position.z});
      m.normals.push_back({v.position.w, v.normalYZ.x, v.normalYZ.y});
      if (soup.colors)
        m.colors.push_back({uint8_t(v.color), uint8_t(v.color >> 8), uint8_t(v.color >> 16)});
    }
  }
  m.triangles.resize(soup.triangles.size() / 3);
  for (size_t t = 0; t < m.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const uint32_t i = soup.triangles[3 * t + k];
      if (i >= global.size()) return Error{"mesh soup's triangle refers past its vertices"};
      m.triangles[t][k] = global[i];
    }
  return m;
}

Mesh extractMesh(const BrickAtlas& atlas, unsigned threads) {
  auto m = weldMesh(extractMeshSoup(atlas, threads), atlas);
  return std::move(*m);  // a soup made from the atlas always matches it
}

}  // namespace bl::mesh
