// extract_mesh.cpp — marching tetrahedra over the leaf bricks of an atlas (core/mesh/mesh.h).
//
// Lattice: sample (x, y, z) of the brick at c is lattice point 7c + (x, y, z); neighbours share
// their face samples, so a lattice point on a brick face is the same point in both bricks. A
// cell is 2^3 samples; corner k of a cell is offset (k & 1, k >> 1 & 1, k >> 2 & 1). Every cell
// is split into the 6 tetrahedra 0 -> e_a -> e_a + e_b -> 7 along the permutations (a, b, c) of
// the axes (Kuhn's triangulation), the same in every cell, so neighbouring cells' tetrahedra
// meet face to face. Along such a path the corners only gain bits, so every tetrahedron edge
// runs from a lattice point p to p + d with d in {0,1}^3: (p, d) names the edge, and the mesh
// vertex on it, wherever it is met.
//
// Two passes keep the result independent of the thread count: each brick, in parallel, welds
// the vertices of its own edges through a table indexed by the edge's local name; then, in brick
// order on one thread, the vertices on edges that lie in a brick face (the only ones a
// neighbour can meet too) are welded across bricks through a hash table of global names.
#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "../parallel.h"
#include "mesh.h"

namespace bl::mesh {
namespace {

constexpr int kAxes[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};

struct LocalVertex {
  std::array<float, 3> position, normal;
  std::array<uint8_t, 3> color;
  double lattice[3];  // position in brick-local lattice units (for the orientation test)
  bool onFace;        // the edge lies in a face of the brick: a neighbour may meet it too
  uint32_t p[3], d;   // the edge: local lattice point and direction bits
};

struct BrickMesh {
  std::vector<LocalVertex> vertices;
  std::vector<std::array<uint32_t, 3>> triangles;  // local vertex indices
};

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

class BrickMesher {
 public:
  BrickMesher(const BrickAtlas& a, size_t brick) : m_atlas(a), m_brick(brick) {
    for (uint32_t i = 0; i < 512; ++i) {
      int32_t q = a.sample(brick, i % 8, i / 8 % 8, i / 64);
      m_value[i] = float(q) / a.qmax() * a.band;
      m_inside[i] = q < 0;
    }
    m_colors = a.hasColors() ? a.colors.data() + brick * 512 : nullptr;
    std::fill(std::begin(m_local), std::end(m_local), UINT32_MAX);
  }

  BrickMesh run() {
    for (uint32_t z = 0; z < 7; ++z)
      for (uint32_t y = 0; y < 7; ++y)
        for (uint32_t x = 0; x < 7; ++x) cell(x, y, z);
    return std::move(m_out);
  }

 private:
  static uint32_t index(uint32_t x, uint32_t y, uint32_t z) { return x + 8 * y + 64 * z; }
  uint32_t cornerIndex(uint32_t k) const {
    return index(m_cell[0] + (k & 1), m_cell[1] + (k >> 1 & 1), m_cell[2] + (k >> 2 & 1));
  }

  void cell(uint32_t x, uint32_t y, uint32_t z) {
    m_cell[0] = x, m_cell[1] = y, m_cell[2] = z;
    int inside = 0;
    for (uint32_t k = 0; k < 8; ++k) {
      m_corner[k] = m_value[cornerIndex(k)];
      m_cornerInside[k] = m_inside[cornerIndex(k)];
      inside += m_cornerInside[k];
    }
    if (inside == 0 || inside == 8) return;
    for (const auto& axes : kAxes) {
      uint32_t c1 = 1u << axes[0], c2 = c1 | 1u << axes[1];
      tetrahedron({0u, c1, c2, 7u});
    }
  }

  // The mesh vertex on the edge between cell corners a and b (b's bits include a's).
  uint32_t vertex(uint32_t a, uint32_t b) {
    uint32_t d = a ^ b;
    uint32_t p[3] = {m_cell[0] + (a & 1), m_cell[1] + (a >> 1 & 1), m_cell[2] + (a >> 2 & 1)};
    uint32_t name = ((p[2] * 8 + p[1]) * 8 + p[0]) * 8 + d;
    if (m_local[name] != UINT32_MAX) return m_local[name];
    LocalVertex v{};
    // From the inside end: the zero of the linear interpolant, clamped off the ends.
    uint32_t in = m_cornerInside[a] ? a : b, out = in == a ? b : a;
    double fi = m_corner[in], fo = m_corner[out];
    double t = std::clamp(fi / (fi - fo), kEdgeClamp, 1.0 - kEdgeClamp);
    double u[3];  // position in the cell, 0..1 per axis
    for (int i = 0; i < 3; ++i) {
      double ui = in >> i & 1, uo = out >> i & 1;
      u[i] = ui + t * (uo - ui);
    }
    const BrickAtlas& at = m_atlas;
    const auto& c = at.coords[m_brick];
    for (int i = 0; i < 3; ++i) v.lattice[i] = double(m_cell[i]) + u[i];
    if (m_colors) {  // the two samples' colours, mixed at t from the inside end
      uint32_t ci = m_colors[cornerIndex(in)], co = m_colors[cornerIndex(out)];
      for (int k = 0; k < 3; ++k) {
        double a = double(ci >> (8 * k) & 255), b = double(co >> (8 * k) & 255);
        v.color[k] = uint8_t(std::lround(a + t * (b - a)));
      }
    }
    for (int i = 0; i < 3; ++i)
      v.position[i] =
          float(at.origin[i] + (double(c[i]) * 7.0 + double(m_cell[i]) + u[i]) * at.voxelSize);
    // The trilinear interpolant's gradient there (uniform scale: lattice units will do).
    double g[3] = {0, 0, 0};
    for (uint32_t k = 0; k < 8; ++k)
      for (int i = 0; i < 3; ++i) {
        double w = 1;
        for (int j = 0; j < 3; ++j)
          if (j != i) w *= (k >> j & 1) ? u[j] : 1 - u[j];
        g[i] += ((k >> i & 1) ? w : -w) * m_corner[k];
      }
    double len = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
    if (!(len > 0)) {  // a flat cell: the edge's direction, inside to outside
      for (int i = 0; i < 3; ++i) g[i] = double(out >> i & 1) - double(in >> i & 1);
      len = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
    }
    for (int i = 0; i < 3; ++i) v.normal[i] = float(g[i] / len);
    for (int i = 0; i < 3; ++i) {
      v.p[i] = p[i];
      // Both ends on the face x = 0 or x = 7 (d has no x bit): the edge lies in that face.
      if (!(d >> i & 1) && (p[i] == 0 || p[i] == 7)) v.onFace = true;
    }
    v.d = d;
    m_out.vertices.push_back(v);
    m_local[name] = uint32_t(m_out.vertices.size() - 1);
    return m_local[name];
  }

  // Appends triangle (i0, i1, i2), wound counter-clockwise seen from outside: its normal points
  // from cell corner `in` (inside) towards corner `out` (outside) of the same tetrahedron; the
  // zero set in a tetrahedron is planar, so that fixes the side.
  void emit(uint32_t i0, uint32_t i1, uint32_t i2, uint32_t in, uint32_t out) {
    const double* p0 = m_out.vertices[i0].lattice;
    const double* p1 = m_out.vertices[i1].lattice;
    const double* p2 = m_out.vertices[i2].lattice;
    double e1[3], e2[3], n[3], dir[3];
    for (int i = 0; i < 3; ++i) {
      e1[i] = p1[i] - p0[i];
      e2[i] = p2[i] - p0[i];
      dir[i] = double(out >> i & 1) - double(in >> i & 1);
    }
    n[0] = e1[1] * e2[2] - e1[2] * e2[1];
    n[1] = e1[2] * e2[0] - e1[0] * e2[2];
    n[2] = e1[0] * e2[1] - e1[1] * e2[0];
    if (n[0] * dir[0] + n[1] * dir[1] + n[2] * dir[2] < 0) std::swap(i1, i2);
    m_out.triangles.push_back({i0, i1, i2});
  }

  // The zero set in tetrahedron t (cell corners along the path, each includes the former's bits).
  void tetrahedron(std::array<uint32_t, 4> t) {
    uint32_t in[4], out[4], ni = 0, no = 0;
    for (uint32_t k : t) (m_cornerInside[k] ? in[ni++] : out[no++]) = k;
    if (ni == 0 || no == 0) return;
    auto edge = [&](uint32_t a, uint32_t b) { return a < b ? vertex(a, b) : vertex(b, a); };
    if (ni == 1 || no == 1) {  // a triangle around the lone corner
      uint32_t lone = ni == 1 ? in[0] : out[0];
      const uint32_t* others = ni == 1 ? out : in;
      uint32_t v0 = edge(lone, others[0]), v1 = edge(lone, others[1]), v2 = edge(lone, others[2]);
      emit(v0, v1, v2, ni == 1 ? lone : others[0], ni == 1 ? others[0] : lone);
      return;
    }
    // Two and two: the quad (i0 o0) (i0 o1) (i1 o1) (i1 o0), as two triangles.
    uint32_t q0 = edge(in[0], out[0]), q1 = edge(in[0], out[1]), q2 = edge(in[1], out[1]),
             q3 = edge(in[1], out[0]);
    emit(q0, q1, q2, in[0], out[0]);
    emit(q0, q2, q3, in[0], out[0]);
  }

  const BrickAtlas& m_atlas;
  size_t m_brick;
  const uint32_t* m_colors = nullptr;  // this brick's 512 RGBA8 colours, or none
  float m_value[512];
  bool m_inside[512];
  uint32_t m_local[4096];  // local edge name -> local vertex
  uint32_t m_cell[3] = {0, 0, 0};
  float m_corner[8];
  bool m_cornerInside[8];
  BrickMesh m_out;
};

}  // namespace

Mesh extractMesh(const BrickAtlas& atlas, unsigned threads) {
  std::vector<BrickMesh> bricks(atlas.brickCount());
  parallelFor(atlas.brickCount(), threads, [&](size_t begin, size_t end) {
    for (size_t b = begin; b < end; ++b) bricks[b] = BrickMesher(atlas, b).run();
  });
  Mesh m;
  const bool colors = atlas.hasColors();
  std::unordered_map<EdgeName, uint32_t, EdgeNameHash> shared;
  std::vector<uint32_t> global;
  for (size_t b = 0; b < bricks.size(); ++b) {
    const auto& c = atlas.coords[b];
    global.resize(bricks[b].vertices.size());
    for (size_t i = 0; i < bricks[b].vertices.size(); ++i) {
      const LocalVertex& v = bricks[b].vertices[i];
      uint32_t next = uint32_t(m.positions.size());
      if (v.onFace) {
        uint64_t gx = uint64_t(c[0]) * 7 + v.p[0], gy = uint64_t(c[1]) * 7 + v.p[1];
        EdgeName name{gx << 32 | gy, uint32_t(uint64_t(c[2]) * 7 + v.p[2]), v.d};
        auto [it, fresh] = shared.try_emplace(name, next);
        global[i] = it->second;
        if (!fresh) continue;
      } else {
        global[i] = next;
      }
      m.positions.push_back(v.position);
      m.normals.push_back(v.normal);
      if (colors) m.colors.push_back(v.color);
    }
    for (const auto& t : bricks[b].triangles)
      m.triangles.push_back({global[t[0]], global[t[1]], global[t[2]]});
    bricks[b] = {};  // release as we go
  }
  return m;
}

}  // namespace bl::mesh
