#version 460
#extension GL_GOOGLE_include_directive : require
// mesh_emit — the mesh export's last pass: every vertex and triangle of every leaf brick, at
// the brick's first vertex and first triangle (meshVertexOffsets / meshTriangleOffsets, scanned
// from mesh_count's counts), in the order of the CPU reference (bl::mesh::meshEmit,
// core/mesh/extract_mesh.cpp): vertices by edge name, triangles by cell, tetrahedron, triangle;
// the formulas are shaders/lib/mesh.h's. The capacities were checked after the scans: an
// overflow gives this pass zero workgroups, so every index below is inside its buffer.
// One workgroup of BL_WG_MESH threads per leaf brick; thread t numbers the 8 consecutive points
// 8t .. 8t+7 and the cells 6t .. 6t+5, and a scan of the threads' totals places them.
// Constants: MeshConstants (bl_passes.h; with pc.color = 1 colors holds RGBA8 per sample).
// Variants mesh_emit_8 / mesh_emit_16 (-DBL_ATLAS_BITS).
#define BL_CONSTANTS MeshConstants
#define BL_USE_SRC_BRICKS
#define BL_USE_COUNTERS
#define BL_USE_ATLAS
#define BL_READ_ATLAS
#define BL_USE_COLORS
#define BL_USE_MESH
#define BL_USE_MESH_OUTPUT
#include "pass_common.glsl"
#include "mesh_brick.glsl"

layout(local_size_x = BL_WG_MESH) in;

shared uint pointMask[BL_BRICK_SAMPLE_COUNT];
shared uint pointRank[BL_BRICK_SAMPLE_COUNT];  // the point's first vertex in the brick
shared uint threadBase[BL_WG_MESH];

// threadBase[i] = the sum of threadBase[0 .. i) (every thread calls it: it has barriers).
void scanThreadTotals(uint total) {
  threadBase[gl_LocalInvocationIndex] = total;
  barrier();
  if (gl_LocalInvocationIndex == 0u) {
    uint sum = 0u;
    for (uint i = 0u; i < BL_WG_MESH; ++i) {
      uint v = threadBase[i];
      threadBase[i] = sum;
      sum += v;
    }
  }
  barrier();
}

int sampleAt(uvec3 c, uint k) { return meshQ[meshCornerPoint(c, k)]; }

uint vertexIndex(uint base, uint name) {
  uint p = name >> 3u, d = name & 7u;
  return base + pointRank[p] + uint(bitCount(pointMask[p] & ((1u << d) - 1u)));
}

void main() {
  uint b = linearGroupIndex();
  if (b >= counters[BL_CTR_BRICKS + pc.level.index]) return;  // uniform per workgroup
  uint t = gl_LocalInvocationIndex;
  meshLoadBrick(b);

  uint run = 0u;
  for (uint i = 0u; i < 8u; ++i) {
    uint p = 8u * t + i;
    uint m = meshPointMask(p);
    pointMask[p] = m;
    pointRank[p] = run;
    run += uint(bitCount(m));
  }
  scanThreadTotals(run);
  for (uint i = 0u; i < 8u; ++i) pointRank[8u * t + i] += threadBase[t];
  barrier();

  uint vertexBase = meshVertexOffsets[b];
  uvec3 coord = uvec3(srcBricks[b].coord.x, srcBricks[b].coord.y, srcBricks[b].coord.z);
  bool color = pc.color != 0u;
  vec4 originVoxel = vec4(pc.originX, pc.originY, pc.originZ, pc.voxelSize);
  for (uint i = 0u; i < 8u; ++i) {
    uint p = 8u * t + i;
    uint m = pointMask[p];
    uint r = vertexBase + pointRank[p];
    uvec3 pt = uvec3(p % 8u, (p / 8u) % 8u, p / 64u);
    for (uint d = 1u; d < 8u; ++d) {
      if (((m >> d) & 1u) == 0u) continue;
      uint far = meshCornerPoint(pt, d);
      uvec3 c = meshNormalCell(pt, d);
      vec4 lo = vec4(float(sampleAt(c, 0u)), float(sampleAt(c, 1u)), float(sampleAt(c, 2u)), float(sampleAt(c, 3u)));
      vec4 hi = vec4(float(sampleAt(c, 4u)), float(sampleAt(c, 5u)), float(sampleAt(c, 6u)), float(sampleAt(c, 7u)));
      uint colP = color ? colors[b * BL_BRICK_SAMPLE_COUNT + p] : 0u;
      uint colQ = color ? colors[b * BL_BRICK_SAMPLE_COUNT + far] : 0u;
      meshVertices[r] = meshEdgeVertex(coord, pt, d, meshQ[p], meshQ[far], color, colP, colQ, lo, hi, originVoxel);
      r += 1u;
    }
  }

  uint triangles = 0u;
  for (uint i = 0u; i < 6u; ++i) {
    uint c = 6u * t + i;
    if (c < 343u) triangles += meshCellTriangleCount(meshCellMask(meshCell(c)));
  }
  barrier();  // threadBase is read above
  scanThreadTotals(triangles);
  uint tri = meshTriangleOffsets[b] + threadBase[t];
  for (uint i = 0u; i < 6u; ++i) {
    uint ci = 6u * t + i;
    if (ci >= 343u) break;
    uvec3 c = meshCell(ci);
    uint m = meshCellMask(c);
    if (m == 0u || m == 255u) continue;
    for (uint tet = 0u; tet < 6u; ++tet) {
      uint n = meshTetTriangleCount(m, tet);
      for (uint k = 0u; k < n; ++k) {
        uvec3 e = meshTetTriangle(m, tet, k);
        meshTriangles[3u * tri + 0u] = vertexIndex(vertexBase, meshCellEdgeName(c.x, c.y, c.z, e.x));
        meshTriangles[3u * tri + 1u] = vertexIndex(vertexBase, meshCellEdgeName(c.x, c.y, c.z, e.y));
        meshTriangles[3u * tri + 2u] = vertexIndex(vertexBase, meshCellEdgeName(c.x, c.y, c.z, e.z));
        tri += 1u;
      }
    }
  }
}
