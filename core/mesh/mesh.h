// mesh.h — a triangle mesh of the field's zero level set, extracted from the leaf bricks of an
// atlas (core/mesh/extract_mesh.cpp), and what can be measured on it (core/mesh/mesh_checks.cpp).
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "../../shaders/shared/bl_types.h"
#include "../atlas.h"
#include "../result.h"

namespace bl::mesh {

struct Mesh {
  std::vector<std::array<float, 3>> positions;     // world units
  std::vector<std::array<float, 3>> normals;       // unit, outward (towards positive distance)
  std::vector<std::array<uint32_t, 3>> triangles;  // counter-clockwise seen from outside
  // Per vertex RGB (8 bits): the stored colours of the edge's two samples, mixed at the vertex;
  // empty when the atlas has no colours.
  std::vector<std::array<uint8_t, 3>> colors;
};

// Marching tetrahedra over every cell of every leaf brick (docs/DESIGN.md, "Mesh export";
// the formulas are shaders/lib/mesh.h, shared with the GPU passes): each cell of 8 samples is
// split into 6 tetrahedra along its (0,0,0)-(1,1,1) diagonal, the same way in every cell, and
// the zero set of the linear interpolant in each tetrahedron is a triangle or a quad. A sample
// is inside where its stored value is negative. Vertices sit on lattice edges and are shared by
// every triangle that meets the edge, in this brick or a neighbour (the bricks share their face
// samples), so the mesh is welded and crack-free. Deterministic: the same atlas gives the same
// mesh on any thread count and, through the GPU passes, on any backend.
//
// In two steps, as on the GPU: every brick's vertices and triangles (the soup: mesh_count, an
// exclusive scan, mesh_emit), then the weld of the vertices on brick faces in brick order.

// The vertices and triangles of every leaf brick before the weld, as the GPU writes them.
struct MeshSoup {
  std::vector<glsl::MeshVertex> vertices;       // brick after brick, each in edge-name order
  std::vector<uint32_t> triangles;              // 3 indices into vertices per triangle
  std::vector<uint32_t> brickVertexOffsets;     // per brick: its first vertex
  bool colors = false;                          // MeshVertex::color holds colours
};

// mesh_count: the vertices and triangles of one brick (the atlas holds samples).
struct MeshCounts {
  uint32_t vertices = 0, triangles = 0;
};
MeshCounts meshCount(const BrickAtlas& atlas, size_t brick);
// mesh_emit: one brick's vertices (numbered from vertexBase) and triangles, written at
// `vertices` and `triangles` (3 indices each), as many as meshCount says.
void meshEmit(const BrickAtlas& atlas, size_t brick, uint32_t vertexBase,
              glsl::MeshVertex* vertices, uint32_t* triangles);

// Every brick through meshCount, a scan and meshEmit. `threads` 0: all cores. The atlas must
// hold samples.
MeshSoup extractMeshSoup(const BrickAtlas& atlas, unsigned threads = 0);
// The welded mesh of a soup; `atlas` gives the leaf coordinates (samples are not needed).
Result<Mesh> weldMesh(const MeshSoup& soup, const BrickAtlas& atlas);
// extractMeshSoup then weldMesh.
Mesh extractMesh(const BrickAtlas& atlas, unsigned threads = 0);

// Edges of the mesh: how many triangles use each undirected edge, summarized.
struct EdgeCounts {
  uint64_t edges = 0;        // distinct edges
  uint64_t boundary = 0;     // used by one triangle (a hole or the grid's border)
  uint64_t nonManifold = 0;  // used by three or more triangles
};
EdgeCounts countEdges(const Mesh& m);
// Triangles with a repeated index or zero area.
uint64_t degenerateTriangles(const Mesh& m);
// Area (world units^2) and enclosed volume (divergence theorem; meaningful for a closed mesh).
double surfaceArea(const Mesh& m);
double enclosedVolume(const Mesh& m);

}  // namespace bl::mesh
