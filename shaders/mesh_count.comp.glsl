#version 460
#extension GL_GOOGLE_include_directive : require
// mesh_count — the mesh export's first pass (BuildOptions::mesh, `bricklayer mesh`): per leaf
// brick the number of its vertices (edges whose ends differ in sign) and of its triangles
// (marching tetrahedra, shaders/lib/mesh.h), into meshVertexOffsets[b] and
// meshTriangleOffsets[b], which two scans then turn into each brick's first vertex and first
// triangle (CPU reference: bl::mesh::meshCount, core/mesh/extract_mesh.cpp). One workgroup of
// BL_WG_MESH threads per leaf brick (args BL_ARGS_PER_ITEM of bricks[leaf]).
// Constants: MeshConstants (bl_passes.h).
// Variants mesh_count_8 / mesh_count_16 (-DBL_ATLAS_BITS).
#define BL_CONSTANTS MeshConstants
#define BL_USE_COUNTERS
#define BL_USE_ATLAS
#define BL_READ_ATLAS
#define BL_USE_MESH
#include "pass_common.glsl"
#include "mesh_brick.glsl"

layout(local_size_x = BL_WG_MESH) in;

shared uint vertexTotal, triangleTotal;

void main() {
  uint b = linearGroupIndex();
  if (b >= counters[BL_CTR_BRICKS + pc.level.index]) return;  // uniform per workgroup
  uint t = gl_LocalInvocationIndex;
  if (t == 0u) {
    vertexTotal = 0u;
    triangleTotal = 0u;
  }
  meshLoadBrick(b);
  uint vertices = 0u, triangles = 0u;
  for (uint p = t; p < BL_BRICK_SAMPLE_COUNT; p += BL_WG_MESH) vertices += uint(bitCount(meshPointMask(p)));
  for (uint c = t; c < 343u; c += BL_WG_MESH) triangles += meshCellTriangleCount(meshCellMask(meshCell(c)));
  atomicAdd(vertexTotal, vertices);
  atomicAdd(triangleTotal, triangles);
  barrier();
  if (t == 0u) {
    meshVertexOffsets[b] = vertexTotal;
    meshTriangleOffsets[b] = triangleTotal;
  }
}
