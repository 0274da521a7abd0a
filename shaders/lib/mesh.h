// mesh.h — the mesh export's formulas (shared C++/GLSL): marching tetrahedra over the cells of
// a leaf brick (docs/DESIGN.md, "Mesh export"). The CPU reference (core/mesh/extract_mesh.cpp)
// and the GPU passes (shaders/mesh_count.comp.glsl, mesh_emit.comp.glsl) call these and nothing
// else, so both produce the same vertices, bit for bit, and the same triangles.
//
// Only integer arithmetic and float add, sub and mul appear (no division, no sqrt, no fma, no
// subnormal operand: every device computes the same bits; GPU_FACTS.md):
//   - a vertex's place on its edge is a fixed-point fraction k / 65536 from the inside end,
//     k = round(-q_in * 65536 / (q_out - q_in)) in integers, clamped to [64, 65472] (1/1024 of
//     an edge from either end, so no two vertices coincide and no triangle is degenerate);
//   - its normal is the gradient of the trilinear interpolant of one cell (meshNormalCell) at
//     that point, from the integer samples, normalized by a Newton reciprocal square root
//     (meshInvSqrt) made of multiplies only;
//   - its colour mixes the two samples' RGBA8 colours by k in integers;
//   - a triangle's winding comes from which corners of its tetrahedron are inside, never from
//     the vertices' floats (meshFlipWinding).
// Lattice: sample (x, y, z) of a brick is point x + 8 y + 64 z; a cell is the 2^3 samples from
// (x, y, z), x, y, z < 7, index x + 7 y + 49 z; its corner k is (k & 1, k >> 1 & 1, k >> 2 & 1).
// Each cell is split along its (0,0,0)-(1,1,1) diagonal into the 6 tetrahedra 0, c1, c2, 7 with
// c1 = 1 << a, c2 = c1 | 1 << b over the permutations (a, b, c) of the axes (Kuhn), so every
// tetrahedron edge runs from a corner to one with more bits: the lattice edge (p, d), d in 1..7
// the direction bits. A brick's vertices are its edges whose ends differ in sign (inside: q < 0)
// in the order of the edge names p * 8 + d; its triangles in cell order, then tetrahedron, then
// the one or two triangles of the tetrahedron.
#ifndef BL_MESH_H
#define BL_MESH_H
#include "../shared/bl_types.h"

BL_BEGIN

BL_CONST uint kMeshFractionOne = 65536u;  // a vertex's fraction k: k / 65536 along the edge
BL_CONST uint kMeshFractionMin = 64u;     // 1/1024 of an edge
BL_CONST float kMeshFractionScale = 1.52587890625e-05f;  // 2^-16, exact

// Offset of cell corner k (or of direction bits d) along `axis`: 0 or 1.
BL_FN uint meshBit(uint k, uint axis) { return (k >> axis) & 1u; }

// Brick point index of lattice point (x, y, z).
BL_FN uint meshPoint(uint x, uint y, uint z) { return x + 8u * y + 64u * z; }

// Brick point index of p + the offset of corner (or direction bits) k.
BL_FN uint meshCornerPoint(uvec3 p, uint k) {
  return meshPoint(p.x + meshBit(k, 0u), p.y + meshBit(k, 1u), p.z + meshBit(k, 2u));
}

// The fraction from the inside end of the edge (q_in < 0 <= q_out) to the zero of the linear
// interpolant, in 1/65536, rounded to nearest (ties up), clamped. -q_in <= 32768, so
// -q_in * 65536 + (q_out - q_in) / 2 < 2^32.
BL_FN uint meshEdgeFraction(int qIn, int qOut) {
  uint a = uint(-qIn);
  uint den = a + uint(qOut);
  uint k = (a * kMeshFractionOne + den / 2u) / den;
  return min(max(k, kMeshFractionMin), kMeshFractionOne - kMeshFractionMin);
}

// The edge directions d (bit d of the mask, d in 1..7) at point (x, y, z) whose far end
// (x, y, z) + d lies in the brick and differs in sign from the point: `inside` is whether the
// point is inside, bit d of `farInside` whether point + d is (ignored where it leaves the brick).
BL_FN uint meshEdgeMask(uint x, uint y, uint z, bool inside, uint farInside) {
  uint mask = 0u;
  for (uint d = 1u; d < 8u; ++d) {
    bool fits = x + meshBit(d, 0u) < 8u && y + meshBit(d, 1u) < 8u && z + meshBit(d, 2u) < 8u;
    bool farIn = ((farInside >> d) & 1u) != 0u;
    if (fits && farIn != inside) mask |= 1u << d;
  }
  return mask;
}

// The cell whose interpolant gives the normal of edge (p, d): along the edge's axes the cell
// starting at p, along the others the cell above p (below it on the brick's far face).
BL_FN uvec3 meshNormalCell(uvec3 p, uint d) {
  return uvec3(meshBit(d, 0u) != 0u ? p.x : min(p.x, 6u), meshBit(d, 1u) != 0u ? p.y : min(p.y, 6u),
               meshBit(d, 2u) != 0u ? p.z : min(p.z, 6u));
}

// 1 / sqrt(x) for x in [2^-64, 2^40] to about 2 ulps: the classic integer first guess and three
// Newton steps, multiplies and subtracts only.
BL_FN float meshInvSqrt(float x) {
  float y = uintBitsToFloat(0x5f3759dfu - (floatBitsToUint(x) >> 1u));
  BL_PRECISE float h = 0.5f * x;
  for (int i = 0; i < 3; ++i) {
    BL_PRECISE float t = 1.5f - h * y * y;
    BL_PRECISE float yn = y * t;
    y = yn;
  }
  return y;
}

// The gradient of the trilinear interpolant of a cell's corner values at u in [0, 1]^3
// (lo: corners 0..3, z = 0; hi: corners 4..7). Corner values are integers (|q| <= 32767) and
// every u a multiple of 2^-16, so each nonzero product is at least 2^-32: no subnormals.
BL_FN vec3 meshGradient(vec4 lo, vec4 hi, vec3 u) {
  BL_PRECISE float vx = 1.0f - u.x;
  BL_PRECISE float vy = 1.0f - u.y;
  BL_PRECISE float vz = 1.0f - u.z;
  BL_PRECISE float gx =
      ((lo.y - lo.x) * vy + (lo.w - lo.z) * u.y) * vz + ((hi.y - hi.x) * vy + (hi.w - hi.z) * u.y) * u.z;
  BL_PRECISE float gy =
      ((lo.z - lo.x) * vx + (lo.w - lo.y) * u.x) * vz + ((hi.z - hi.x) * vx + (hi.w - hi.y) * u.x) * u.z;
  BL_PRECISE float gz =
      ((hi.x - lo.x) * vx + (hi.y - lo.y) * u.x) * vy + ((hi.z - lo.z) * vx + (hi.w - lo.w) * u.x) * u.y;
  return vec3(gx, gy, gz);
}

// The RGBA8 colour at fraction k from the inside end: each channel (c_in (65536 - k) + c_out k
// + 32768) >> 16, alpha 255.
BL_FN uint meshMixColor(uint cIn, uint cOut, uint k) {
  uint rgba = 255u << 24u;
  for (uint shift = 0u; shift < 24u; shift += 8u) {
    uint a = (cIn >> shift) & 255u, b = (cOut >> shift) & 255u;
    uint c = (a * (kMeshFractionOne - k) + b * k + 32768u) >> 16u;
    rgba |= c << shift;
  }
  return rgba;
}

// The vertex on edge (p, d) of the brick at leaf coordinate `coord`: qP, qQ the samples at p
// and at its far end p + d, colP, colQ their colours (`color` false: none), lo / hi the corner
// samples of meshNormalCell(p, d) as floats, originVoxel the grid origin (xyz) and voxel size (w)
// as floats.
BL_FN MeshVertex meshEdgeVertex(uvec3 coord, uvec3 p, uint d, int qP, int qQ, bool color,
                                uint colP, uint colQ, vec4 lo, vec4 hi, vec4 originVoxel) {
  bool pInside = qP < 0;
  uint k = pInside ? meshEdgeFraction(qP, qQ) : meshEdgeFraction(qQ, qP);
  uint s = pInside ? k : kMeshFractionOne - k;  // fraction from p
  float sf = float(s) * kMeshFractionScale;
  float dx = float(meshBit(d, 0u)), dy = float(meshBit(d, 1u)), dz = float(meshBit(d, 2u));
  BL_PRECISE float lx = float(coord.x * 7u + p.x) + sf * dx;
  BL_PRECISE float ly = float(coord.y * 7u + p.y) + sf * dy;
  BL_PRECISE float lz = float(coord.z * 7u + p.z) + sf * dz;
  BL_PRECISE float wx = originVoxel.x + lx * originVoxel.w;
  BL_PRECISE float wy = originVoxel.y + ly * originVoxel.w;
  BL_PRECISE float wz = originVoxel.z + lz * originVoxel.w;
  uvec3 c = meshNormalCell(p, d);
  vec3 u = vec3(float(p.x - c.x) + sf * dx, float(p.y - c.y) + sf * dy, float(p.z - c.z) + sf * dz);
  vec3 g = meshGradient(lo, hi, u);
  BL_PRECISE float g2 = g.x * g.x + g.y * g.y + g.z * g.z;
  if (!(g2 > 0.0f)) {  // a flat cell: the edge's direction, inside to outside
    float sg = pInside ? 1.0f : -1.0f;
    g = vec3(sg * dx, sg * dy, sg * dz);
    g2 = dx + dy + dz;
  }
  float inv = meshInvSqrt(g2);
  MeshVertex v;
  v.position = vec4(wx, wy, wz, g.x * inv);
  v.normalYZ = vec2(g.y * inv, g.z * inv);
  v.color = color ? (pInside ? meshMixColor(colP, colQ, k) : meshMixColor(colQ, colP, k)) : 0u;
  v.edge = meshPoint(p.x, p.y, p.z) * 8u + d;
  return v;
}

// Whether the edge lies in a face of the brick (a neighbour brick may meet it too): along some
// axis it does not move and sits at 0 or 7.
BL_FN bool meshEdgeOnFace(uint edge) {
  uint point = edge >> 3u, d = edge & 7u;
  uint x = point & 7u, y = (point >> 3u) & 7u, z = point >> 6u;
  return (meshBit(d, 0u) == 0u && (x == 0u || x == 7u)) ||
         (meshBit(d, 1u) == 0u && (y == 0u || y == 7u)) ||
         (meshBit(d, 2u) == 0u && (z == 0u || z == 7u));
}

// Corners of tetrahedron t (0..5) of a cell, in path order 0, c1, c2, 7.
BL_FN uvec4 meshTetCorners(uint t) {
  uint a = t / 2u;
  uint r0 = a == 0u ? 1u : 0u, r1 = a == 2u ? 1u : 2u;
  uint b = (t & 1u) == 0u ? r0 : r1;
  uint c1 = 1u << a;
  return uvec4(0u, c1, c1 | (1u << b), 7u);
}

// Triangles of tetrahedron t of a cell whose corner k is inside where bit k of insideMask is:
// 0, 1 (one corner apart from the rest) or 2 (two and two: a quad).
BL_FN uint meshTetTriangleCount(uint insideMask, uint t) {
  uvec4 c = meshTetCorners(t);
  uint n = 0u;
  for (uint i = 0u; i < 4u; ++i) n += (insideMask >> c[i]) & 1u;
  return n == 0u || n == 4u ? 0u : (n == 2u ? 2u : 1u);
}

BL_FN uint meshCellTriangleCount(uint insideMask) {
  if (insideMask == 0u || insideMask == 255u) return 0u;
  uint n = 0u;
  for (uint t = 0u; t < 6u; ++t) n += meshTetTriangleCount(insideMask, t);
  return n;
}

// An edge of a cell as the pair of corners (a, b), a's bits within b's: a | b << 3.
BL_FN uint meshCornerEdge(uint a, uint b) { return a < b ? a | (b << 3u) : b | (a << 3u); }

// Twice the position of the midpoint of cell edge e, along `axis` (0, 1 or 2).
BL_FN int meshMid2(uint e, uint axis) { return int(meshBit(e & 7u, axis) + meshBit(e >> 3u, axis)); }

// Whether triangle (e0, e1, e2) must be wound the other way to face from corner `from`
// (inside) towards corner `to` (outside). The zero set in a tetrahedron separates its inside
// corners from its outside ones, so the triangle never contains the segment from-to and never
// degenerates while its vertices stay inside their edges: the sign of n . (to - from) is the
// same for every vertex placement, and the edges' midpoints (integers when doubled) decide it.
BL_FN bool meshFlipWinding(uint e0, uint e1, uint e2, uint from, uint to) {
  int ax = meshMid2(e1, 0u) - meshMid2(e0, 0u), ay = meshMid2(e1, 1u) - meshMid2(e0, 1u),
      az = meshMid2(e1, 2u) - meshMid2(e0, 2u);
  int bx = meshMid2(e2, 0u) - meshMid2(e0, 0u), by = meshMid2(e2, 1u) - meshMid2(e0, 1u),
      bz = meshMid2(e2, 2u) - meshMid2(e0, 2u);
  int nx = ay * bz - az * by, ny = az * bx - ax * bz, nz = ax * by - ay * bx;
  int dx = int(meshBit(to, 0u)) - int(meshBit(from, 0u));
  int dy = int(meshBit(to, 1u)) - int(meshBit(from, 1u));
  int dz = int(meshBit(to, 2u)) - int(meshBit(from, 2u));
  return nx * dx + ny * dy + nz * dz < 0;
}

// Triangle `which` (< meshTetTriangleCount) of tetrahedron t: its three cell edges
// (meshCornerEdge), wound counter-clockwise seen from outside.
BL_FN uvec3 meshTetTriangle(uint insideMask, uint t, uint which) {
  uvec4 c = meshTetCorners(t);
  uvec4 ins = uvec4(0u, 0u, 0u, 0u);
  uvec4 outs = uvec4(0u, 0u, 0u, 0u);
  uint ni = 0u, no = 0u;
  for (uint i = 0u; i < 4u; ++i) {
    uint k = c[i];
    if (((insideMask >> k) & 1u) != 0u) {
      ins[ni] = k;
      ni += 1u;
    } else {
      outs[no] = k;
      no += 1u;
    }
  }
  uint e0, e1, e2, from, to;
  if (ni == 1u || no == 1u) {  // a triangle around the lone corner
    uint lone = ni == 1u ? ins[0] : outs[0];
    uint o0 = ni == 1u ? outs[0] : ins[0], o1 = ni == 1u ? outs[1] : ins[1],
         o2 = ni == 1u ? outs[2] : ins[2];
    e0 = meshCornerEdge(lone, o0);
    e1 = meshCornerEdge(lone, o1);
    e2 = meshCornerEdge(lone, o2);
    from = ni == 1u ? lone : o0;
    to = ni == 1u ? o0 : lone;
  } else {  // the quad (i0 o0) (i0 o1) (i1 o1) (i1 o0) as two triangles
    uint q0 = meshCornerEdge(ins[0], outs[0]), q1 = meshCornerEdge(ins[0], outs[1]),
         q2 = meshCornerEdge(ins[1], outs[1]), q3 = meshCornerEdge(ins[1], outs[0]);
    e0 = q0;
    e1 = which == 0u ? q1 : q2;
    e2 = which == 0u ? q2 : q3;
    from = ins[0];
    to = outs[0];
  }
  if (meshFlipWinding(e0, e1, e2, from, to)) return uvec3(e0, e2, e1);
  return uvec3(e0, e1, e2);
}

// The brick point and direction of cell edge e of the cell at (cx, cy, cz), as an edge name
// (point * 8 + d).
BL_FN uint meshCellEdgeName(uint cx, uint cy, uint cz, uint e) {
  uint a = e & 7u, b = e >> 3u;
  return meshPoint(cx + meshBit(a, 0u), cy + meshBit(a, 1u), cz + meshBit(a, 2u)) * 8u + (a ^ b);
}

BL_END
#endif  // BL_MESH_H
